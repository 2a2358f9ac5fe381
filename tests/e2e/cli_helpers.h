#pragma once
// Shared by the end-to-end tests: run the graspsim program and capture its exit code, stdout
// and stderr; per-test scratch directories.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace graspsim::e2e {

struct CliRun {
  int code = -1;
  std::string out, err;
  int errLines() const {
    int n = 0;
    for (char c : err) n += c == '\n';
    return n;
  }
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// temp/ROOT/SUITE.TEST, created fresh.
inline std::filesystem::path scratchFor(const std::string& root) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() / root / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `graspsim ARGS` (shell-quoted by the caller where needed), in `cwd` if given, with its
/// output captured in files under `capture_dir`.
inline CliRun runGraspsim(const std::string& args, const std::filesystem::path& capture_dir, const std::string& cwd = "") {
  static int counter = 0;
  std::filesystem::create_directories(capture_dir);
  const auto out = capture_dir / ("out" + std::to_string(++counter)), err = capture_dir / ("err" + std::to_string(counter));
  const std::string cmd = (cwd.empty() ? "" : "cd '" + cwd + "' && ") + std::string(GRASPSIM_EXE) + " " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace graspsim::e2e
