#pragma once
// Contact patches (ContactModel::Patch, robot.h): where a finger link lies flat against the
// object it touches along a line or an area, not at one point. The patch is found by sampling
// the link's collision surface on a regular grid (every triangle of each shape's mesh split
// into grid_divisions^2 sub-triangles; their corners are the samples) and keeping the samples
// where the link presses on the object; of those, at most `max_points` well spread ones
// (farthest-point selection, deterministic) become contacts, each at the object's closest
// surface point.
//
// A flat face presses where it lies against the surface: where the two are tangent. A sample
// is kept when it lies within `distance` of the object and the object's normal there is within
// `max_tangent_angle` of the sample face's inward normal. If one of the kept samples sees the
// surface within `flat_angle` of its face, the face lies flat on the surface (or on a convex
// edge of it, a pad across the mug's handle): the tangent point is on the face, and the kept
// samples press along the face's normal (reversed: out of the object, toward the link). Else
// the face meets a curved surface at an angle and touches it with its edge (a pad 25 deg off
// the mug's wall): the contact of two convex bodies, whose normal is the direction between
// their closest points, here the surface's normal at the link's closest sample, and all the kept
// samples take it; a squeeze along the face's normal is then a wedge that pushes the object out
// sideways. If no sample is tangent, the link touches with an edge or a corner: the closest
// sample becomes the one contact, with the object's normal there.
//
// Why the flat test (the second version gave every kept sample its face's normal): with the
// face's normal the lift criterion saw a pad touching the mug's wall with its edge, 24-28 deg
// off the wall, press straight across the mug, and accepted wedges that the simulator's
// squeeze pushed out of the jaws: all 6 drops of 99 planned mug grasps (seeds 1-100, lift
// criterion, 10 s; 93 planned and held) were such wedges. With the flat test: 98 planned, 97
// held (the drop: margin 1.02). Alternatives measured on the same seeds: every kept sample with
// the closest sample's normal, flat or not: 97 planned, 95 held (beside a tangent line the
// closest sample's normal is the curvature's, 8 deg off on a 30 mm wall: the face's is right
// there); each kept sample with the object's normal where it lies (seeds 1-50): 42 planned, 33
// held, 9 slipped during the lift (across the handle the samples beside the ridge took its
// 15 deg flanks' normals, and the criterion counted on the wedge those make with the lift);
// the face's normal with a tangent angle of atan(planning mu) = 25.6 deg: 99 planned, 94 held
// (new wedges at 24 deg); 20 deg (seeds 1-50): 46 planned, 46 held, 4 timed out.
//
// Why not every sample within the distance, each with the object's normal (the first version):
// near a surface that curves away from the face (the mug's 6 mm handle, its rim) that gave one
// pad cones tilted 45-139 deg apart, support and wrap where no pad presses, and the lift
// criterion accepted handle pinches that slid out of the simulator's pads. Rescoring 112 planned
// mug grasps (their lift tests known) with the tangent rule, by its angle: 20 deg accepted 23,
// all held; 30 deg 35, all held; 35 deg 38 (35 held); 40 deg 42 (35 held); the first version
// accepted 78, of which 39 held (with the lift criterion's press rule, lift_criterion.h, for
// all but the first version). On a later 296 (including plans of these rules): 167 accepted,
// 159 held (95 %), against the first version's 162 and 119 (73 %).
// 30 deg is the edge of what holds, and about the friction angle of the scenes' materials
// (atan 0.6 = 31 deg): a surface sloping away from the face faster than that is one the face
// slides off rather than presses.

#include <numbers>
#include <vector>

#include "collision/collision_world.h"
#include "grasp/hand_closing.h"

namespace graspsim {

struct ContactPatchOptions {
  double distance = 0.002;  ///< m: a surface sample this close to the object touches it
  int grid_divisions = 6;   ///< per triangle edge (a 20 mm pad face: samples every ~3-4 mm)
  int max_points = 4;
  double min_spacing = 0.002;  ///< m: samples closer than this to a chosen one add nothing
  /// rad (30 deg): the largest angle between a sample face's inward normal and the object's
  /// normal at which the face still lies against the surface (file comment).
  double max_tangent_angle = std::numbers::pi / 6;
  /// rad (15 deg): a face with a sample whose object normal is within this of its own lies flat
  /// on the surface (file comment). Samples every 3-4 mm see a 30 mm radius wall up to 8 deg off
  /// beside the tangent line, and a faceted handle's ridge up to its flanks' 15 deg; the mug's
  /// wedges were 24-28 deg.
  double flat_angle = std::numbers::pi / 12;
};

/// The patch contacts of `link` at the world's current configuration (empty if none of its
/// samples is within the distance).
std::vector<GraspContactPoint> contactPatch(const CollisionWorld& world, int link, const ContactPatchOptions& options);

}  // namespace graspsim
