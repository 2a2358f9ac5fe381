#include "core/text_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace graspsim {
namespace fs = std::filesystem;

namespace {

/// Why a file cannot be created at `path`, or "" if nothing is known to be in the way.
std::string whyNotWritable(const std::string& path) {
  if (path.empty()) return "empty file name";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "is a directory";
  const fs::path dir = fs::absolute(path, ec).parent_path();
  if (ec) return ec.message();
  if (!fs::exists(dir, ec)) return "the directory " + dir.string() + " does not exist";
  if (!fs::is_directory(dir, ec)) return dir.string() + " is not a directory";
  return "";
}

}  // namespace

void writeTextFile(const std::string& path, const std::string& text) {
  if (const std::string why = whyNotWritable(path); !why.empty()) throw Error(path, "cannot write: " + why);
  // Unique per process and call: two writers of one target never share a temporary file.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path, "cannot write: cannot create a file in its directory");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw Error(path, "write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(path, "cannot write: " + ec.message());
  }
}

std::string readTextFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path, "is a directory, not a " + what);
  if (!fs::exists(path, ec)) throw Error(path, what + " not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(path, "cannot read " + what);
  return ss.str();
}

void removeStaleFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return;
  if (fs::is_directory(path, ec)) throw Error(path, "is a directory, cannot replace it with a file");
  fs::remove(path, ec);
  if (ec) throw Error(path, "cannot remove the previous run's file: " + ec.message());
}

}  // namespace graspsim
