#pragma once
// 64-bit FNV-1a: a cheap content hash for cache keys (meshes) and content ids (plan files).
// Not for security.

#include <cstddef>
#include <cstdint>

namespace graspsim {

inline constexpr std::uint64_t kFnv1aOffset = 1469598103934665603ull;

/// Continues the hash `h` over n bytes.
inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = kFnv1aOffset) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace graspsim
