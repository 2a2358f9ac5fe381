#pragma once
// Convex pieces of a closed triangle mesh for dynamics (Bullet collides convex shapes; a
// concave object such as a cup, bowl or wok must be a compound of convex parts so that it
// behaves as hollow instead of as its filled convex hull).
//
// Method, chosen over Bullet's packaged HACD (libbullet-extras-dev ships HACD and the older
// ConvexDecomposition) because it is deterministic, needs no tuning per object, and its error
// is bounded by construction — and HACD's hulls of surface patches of a 3 mm wall are lenses as
// thin as their sagitta, which fingers push through:
//  1. The mesh is split into connected parts (the generator builds objects as unions of closed
//     parts, e.g. cup body + handle).
//  2. A part whose every vertex lies behind every one of its face planes (within
//     `convex_tolerance`) is convex: it becomes one hull, exactly.
//  3. Any other part becomes "surface-region slabs": faces are grown into connected regions
//     (a) whose vertices all lie within `surface_tolerance` (1 mm) of every region face plane,
//     on either side — this bounds the chord sagitta of curved walls, convex or concave; (b)
//     whose convex outline, projected along the mean normal, exceeds the region by at most
//     `max_area_ratio` — a ring such as a cup's rim is not spanned by one hull; (c) whose wall
//     thickness is like the seed's. Each region is thickened inward along its mean normal by
//     the local wall thickness (a ray cast from each face into the solid, capped at
//     `max_thickness`). A slab of a cup's outer wall thus reaches the inner wall, and faces a
//     slab already contains (the inner wall behind it, the rim above it) get no slab of their
//     own. The cup's 3 mm wall is solid, its cavity stays empty (the slabs' inner chords reach
//     at most ~1 mm into it).
//  4. Merge pass: two touching pieces become one when the hull of their union lies in the
//     material, tested on a voxel grid of the solid (`merge_spacing`, 1 mm, dilated by one
//     voxel: a tolerance of 1-2 mm). Thick solids fuse into a few large chunks (the spray bottle:
//     207 slabs -> 2 pieces; the cup's handle: ~190 -> a few), thin walls fuse nothing that would
//     bridge a cavity. Fewer pieces mean fewer contacts and cheaper steps.
// Mass properties do not come from the pieces but from the mesh (mass_properties.h).

#include <Eigen/Core>
#include <vector>

#include "geometry/mesh.h"

namespace graspsim {

struct ConvexDecompositionOptions {
  double normal_cone_deg = 45.0;     ///< max angle between a region face's normal and the seed's
  double surface_tolerance = 0.001;  ///< m, max distance of a region vertex from any region face plane
  double max_area_ratio = 1.25;      ///< max (projected hull area) / (projected region area)
  double cover_tolerance = 1e-5;     ///< m, a face inside a slab by this much needs no slab of its own
  /// m, voxel size of the merge pass's solid test (its tolerance band is one voxel); 0: no merging.
  double merge_spacing = 0.001;
  double max_thickness = 0.010;    ///< m, cap of the inward slab depth
  double min_thickness = 0.0005;   ///< m, floor of the slab depth (coincident surfaces)
  double convex_tolerance = 1e-5;  ///< m, how far a vertex may lie in front of a face plane of a convex part
};

/// One convex piece: a point cloud whose convex hull is the piece (mesh frame).
struct ConvexPiece {
  std::vector<Eigen::Vector3d> points;
  bool whole_part = false;  ///< true if the piece is an entire convex part (exact), false for a slab
};

/// Signed distance (m) of a point from the convex hull of a piece's points, along the hull's
/// face normals: the largest n . p - d over the hull faces (< 0 inside, > 0 outside; exact
/// outside only near faces, a lower bound elsewhere). NaN for a degenerate hull.
double pieceHullDistance(const ConvexPiece& piece, const Eigen::Vector3d& p);

/// Convex pieces of a closed mesh (see the file comment). Deterministic: the same mesh gives the
/// same pieces in the same order. An empty mesh gives no pieces.
std::vector<ConvexPiece> decomposeConvex(const TriangleMesh& mesh, const ConvexDecompositionOptions& options = {});

}  // namespace graspsim
