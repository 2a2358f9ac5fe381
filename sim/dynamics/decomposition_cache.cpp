#include "dynamics/decomposition_cache.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "core/error.h"
#include "core/hash.h"
#include "core/text_file.h"

namespace graspsim {
namespace {

// Bump when the file layout or decomposeConvex's method changes: old files then never match.
constexpr std::uint64_t kFormatVersion = 1;
constexpr char kMagic[8] = {'g', 's', 'h', 'u', 'l', 'l', 's', '\n'};

struct Cache {
  std::mutex mutex;
  std::map<std::uint64_t, std::shared_ptr<const std::vector<ConvexPiece>>> memory;
  std::string directory;
  DecompositionCacheStats stats;
};

Cache& cache() {
  static Cache c;
  return c;
}

template <class T>
std::uint64_t hashValue(const T& v, std::uint64_t h) {
  return fnv1a(&v, sizeof v, h);
}

std::uint64_t keyOf(const TriangleMesh& mesh, const ConvexDecompositionOptions& o) {
  std::uint64_t h = hashValue(kFormatVersion, kFnv1aOffset);
  h = hashValue(mesh.vertices.size(), h);
  for (const auto& v : mesh.vertices) h = fnv1a(v.data(), 3 * sizeof(double), h);
  h = hashValue(mesh.triangles.size(), h);
  for (const auto& t : mesh.triangles) h = fnv1a(t.data(), 3 * sizeof(int), h);
  for (double x : {o.normal_cone_deg, o.surface_tolerance, o.max_area_ratio, o.cover_tolerance, o.merge_spacing,
                   o.max_thickness, o.min_thickness, o.convex_tolerance})
    h = hashValue(x, h);
  return h;
}

std::filesystem::path fileOf(const std::string& directory, std::uint64_t key) {
  char name[40];
  std::snprintf(name, sizeof name, "hulls-%016llx.bin", static_cast<unsigned long long>(key));
  return std::filesystem::path(directory) / name;
}

// Layout: magic, version, key, piece count; per piece: whole_part (u64), point count (u64),
// the points' x y z as doubles.
std::shared_ptr<const std::vector<ConvexPiece>> readFile(const std::filesystem::path& file, std::uint64_t key) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return nullptr;
  char magic[8];
  std::uint64_t version = 0, stored_key = 0, count = 0;
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&version), 8);
  in.read(reinterpret_cast<char*>(&stored_key), 8);
  in.read(reinterpret_cast<char*>(&count), 8);
  if (!in || std::string(magic, 8) != std::string(kMagic, 8) || version != kFormatVersion || stored_key != key ||
      count > (1u << 20))
    return nullptr;
  auto pieces = std::make_shared<std::vector<ConvexPiece>>(count);
  for (ConvexPiece& p : *pieces) {
    std::uint64_t whole = 0, n = 0;
    in.read(reinterpret_cast<char*>(&whole), 8);
    in.read(reinterpret_cast<char*>(&n), 8);
    if (!in || n > (1u << 24)) return nullptr;
    p.whole_part = whole != 0;
    p.points.resize(n);
    for (auto& x : p.points) in.read(reinterpret_cast<char*>(x.data()), 3 * sizeof(double));
    if (!in) return nullptr;
  }
  if (in.peek() != std::char_traits<char>::eof()) return nullptr;  // trailing bytes: not ours
  return pieces;
}

void writeFile(const std::filesystem::path& file, std::uint64_t key, const std::vector<ConvexPiece>& pieces) {
  std::string bytes;
  const auto put = [&bytes](const void* data, std::size_t n) { bytes.append(static_cast<const char*>(data), n); };
  const std::uint64_t version = kFormatVersion, count = pieces.size();
  put(kMagic, 8);
  put(&version, 8);
  put(&key, 8);
  put(&count, 8);
  for (const ConvexPiece& p : pieces) {
    const std::uint64_t whole = p.whole_part ? 1 : 0, n = p.points.size();
    put(&whole, 8);
    put(&n, 8);
    for (const auto& x : p.points) put(x.data(), 3 * sizeof(double));
  }
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  // Through a temporary file and a rename, so that no reader sees a partial file. A directory
  // that cannot be written to only costs the next run the recomputation.
  if (ec) return;
  try {
    writeTextFile(file.string(), bytes);
  } catch (const Error&) {
  }
}

}  // namespace

std::shared_ptr<const std::vector<ConvexPiece>> decomposeConvexCached(const TriangleMesh& mesh,
                                                                      const ConvexDecompositionOptions& options) {
  const std::uint64_t key = keyOf(mesh, options);
  Cache& c = cache();
  std::string directory;
  {
    std::lock_guard lock(c.mutex);
    if (auto it = c.memory.find(key); it != c.memory.end()) {
      ++c.stats.memory_hits;
      return it->second;
    }
    directory = c.directory;
  }
  // Outside the lock: two threads decomposing the same new mesh both compute it (the same
  // pieces), which is cheaper than serialising every decomposition.
  std::shared_ptr<const std::vector<ConvexPiece>> pieces;
  bool from_disk = false;
  if (!directory.empty()) {
    pieces = readFile(fileOf(directory, key), key);
    from_disk = pieces != nullptr;
  }
  if (!pieces) {
    pieces = std::make_shared<const std::vector<ConvexPiece>>(decomposeConvex(mesh, options));
    if (!directory.empty()) writeFile(fileOf(directory, key), key, *pieces);
  }
  std::lock_guard lock(c.mutex);
  ++(from_disk ? c.stats.disk_hits : c.stats.computed);
  return c.memory.emplace(key, pieces).first->second;
}

void setDecompositionCacheDirectory(const std::string& directory) {
  std::lock_guard lock(cache().mutex);
  cache().directory = directory;
}

std::string defaultDecompositionCacheDirectory() {
  if (const char* d = std::getenv("GRASPSIM_CACHE_DIR")) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (std::filesystem::path(x) / "graspsim").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (std::filesystem::path(h) / ".cache" / "graspsim").string();
  return "";
}

DecompositionCacheStats decompositionCacheStats() {
  std::lock_guard lock(cache().mutex);
  return cache().stats;
}

}  // namespace graspsim
