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
// `max_tangent_angle` of the sample face's inward normal; its contact normal is the face's
// (reversed: out of the object, toward the link), since a flat face pushes along its own normal.
// If no sample is tangent, the link touches with an edge or a corner: the closest sample becomes
// the one contact, with the object's normal there.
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
};

/// The patch contacts of `link` at the world's current configuration (empty if none of its
/// samples is within the distance).
std::vector<GraspContactPoint> contactPatch(const CollisionWorld& world, int link, const ContactPatchOptions& options);

}  // namespace graspsim
