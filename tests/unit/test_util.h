#pragma once
// Shared helpers for the unit tests: repository paths and scratch files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace graspsim::test {

/// A path inside the repository.
inline std::string sourcePath(const std::string& relative) { return std::string(GRASPSIM_SOURCE_DIR) + "/" + relative; }

/// A scratch directory for the running test (created fresh).
inline std::filesystem::path scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() / "graspsim_tests" /
             (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes text to dir/name and returns the full path.
inline std::string writeFile(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const auto p = dir / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

/// Runs f and returns the graspsim::Error message ("" if nothing was thrown).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace graspsim::test
