#pragma once
// Independent checks of a plan against its scene: `graspsim validate`, `graspsim run` and the
// Python bindings' validate().

#include <memory>
#include <string>
#include <vector>

#include "plan/plan.h"
#include "scene/scene.h"

namespace graspsim {

/// What is wrong with a plan: the start, every waypoint and edge of the pruned path at
/// `resolution` metres of robot motion, the joint limits, the closed hand against everything
/// but the object. Empty when the plan is valid. Throws Error naming `plan_file` when the plan
/// does not fit the scene's robot.
std::vector<std::string> planProblems(const std::shared_ptr<const Scene>& scene, const Plan& plan, double resolution,
                                      const std::string& plan_file);

/// For plans with several arms (bimanual), part of planProblems: the arms' pruned paths moving
/// together (timed as the bimanual planner times them), arm against arm included, at `resolution`,
/// and the final grasp with every hand closed. Empty for a single arm.
std::vector<std::string> simultaneousMotionProblems(const std::shared_ptr<const Scene>& scene, const Plan& plan,
                                                    double resolution, const std::string& plan_file);

}  // namespace graspsim
