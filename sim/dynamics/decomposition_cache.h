#pragma once
// The convex decomposition of a mesh, computed once per mesh content: decomposing an object
// costs 50-550 ms (the merge pass's voxel tests), more than a second of simulated contact, and
// every replay of a campaign, every robustness variant and every test rebuilds the same
// objects. Two levels, both keyed by a hash of the mesh's vertices and triangles and of every
// decomposition option (a changed mesh or option is a different key, never a stale hit):
//  - in the process: always, for the process's lifetime;
//  - on disk: when a cache directory is set (the command line sets
//    $GRASPSIM_CACHE_DIR, else $XDG_CACHE_HOME/graspsim, else ~/.cache/graspsim; "" turns it
//    off), one file per mesh, written to a temporary name and renamed so that a reader never
//    sees a partial file. A file that is unreadable, of another format version or of the wrong
//    size is ignored and rewritten.
// The pieces are stored as the exact doubles decomposeConvex returned, so a cached replay is
// the same replay bit for bit.

#include <memory>
#include <string>
#include <vector>

#include "dynamics/convex_decomposition.h"

namespace graspsim {

/// decomposeConvex(mesh, options), from the cache when it holds them. Thread-safe.
std::shared_ptr<const std::vector<ConvexPiece>> decomposeConvexCached(const TriangleMesh& mesh,
                                                                      const ConvexDecompositionOptions& options = {});

/// Sets the on-disk cache directory ("" turns the disk level off, the default). Created on the
/// first write; a directory that cannot be written to only costs the recomputation.
void setDecompositionCacheDirectory(const std::string& directory);

/// The directory the command line uses: $GRASPSIM_CACHE_DIR if set (even to ""), else
/// $XDG_CACHE_HOME/graspsim, else $HOME/.cache/graspsim, else "".
std::string defaultDecompositionCacheDirectory();

struct DecompositionCacheStats {
  long memory_hits = 0, disk_hits = 0, computed = 0;
};
DecompositionCacheStats decompositionCacheStats();

}  // namespace graspsim
