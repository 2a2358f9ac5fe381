#pragma once
// Contact patches (ContactModel::Patch, robot.h): where a finger link lies flat against the
// object it touches along a line or an area, not at one point. The patch is found by sampling
// the link's collision surface on a regular grid (every triangle of each shape's mesh split
// into grid_divisions^2 sub-triangles; their corners are the samples) and keeping the samples
// within `distance` of the object surface; of those, at most `max_points` well spread ones
// (farthest-point selection, deterministic) become contacts, each at the object's closest
// surface point with the contact normal from there toward the sample (closestObjectPoint).

#include <vector>

#include "collision/collision_world.h"
#include "grasp/hand_closing.h"

namespace graspsim {

struct ContactPatchOptions {
  double distance = 0.002;  ///< m: a surface sample this close to the object touches it
  int grid_divisions = 6;   ///< per triangle edge (a 20 mm pad face: samples every ~3-4 mm)
  int max_points = 4;
  double min_spacing = 0.002;  ///< m: samples closer than this to a chosen one add nothing
};

/// The patch contacts of `link` at the world's current configuration (empty if none of its
/// samples is within the distance).
std::vector<GraspContactPoint> contactPatch(const CollisionWorld& world, int link, const ContactPatchOptions& options);

}  // namespace graspsim
