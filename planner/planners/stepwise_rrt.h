#pragma once
// The stepwise pipeline the paper compares Grasp-RRT with ("RRT" in its Table II): plan a grasp
// set for the free hand (per query: no grasp data exists beforehand), drop the grasps the
// reachability map says the arm cannot reach, solve IK for the remaining ones (best quality
// first) until one gives a collision-free goal whose grasp holds on the robot, then plan a
// motion to it with RRT-Connect and prune the path. Phase times: grasp planning, IK solving
// (filter, IK and the grasp check), motion planning (RRT-Connect and pruning).

#include <cstdint>
#include <memory>

#include "planners/baseline_common.h"

namespace graspsim {

/// Returns "success" or "timeout" (also when no grasp yields a goal). Throws Error for bad
/// options or an invalid start configuration.
Plan planStepwiseRrt(std::shared_ptr<const Scene> scene, const BaselineOptions& options, std::uint64_t seed);

}  // namespace graspsim
