// graspsim validate SCENE PLAN [--resolution M] [--json]: checks a plan independently of the
// planner: the start configuration, every waypoint and every edge of the pruned path at a
// finer resolution than planning, the joint limits, and the closed-hand configuration against
// everything but the target object; for two arms also both moving together and both hands
// closed. Prints what fails; exit 0 valid, 1 invalid, 2 bad input.

#include <iostream>
#include <memory>

#include "cli_util.h"
#include "collision/collision_world.h"
#include "commands.h"
#include "core/error.h"
#include "grasp/hand_closing.h"
#include "motion/motion_validator.h"
#include "plan/plan.h"
#include "plan/plan_check.h"
#include "plan_checks.h"
#include "plan_scene_match.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct ValidateOptions {
  std::string scene, plan;
  double resolution = 0.002;
  bool json = false;
};

}  // namespace

std::vector<std::string> planProblems(const std::shared_ptr<const Scene>& scene_ptr, const Plan& plan, double resolution,
                                      const std::string& plan_file) {
  const Scene& scene = *scene_ptr;
  // Whether the plan fits the scene at all is bad input (exit 2), the same check the lift test
  // makes; a timeout plan is still read, so that its status is reported as the problem.
  checkPlanForScene(scene, plan, plan_file, plan.success() ? PlanRequirement::Success : PlanRequirement::AnyStatus);
  std::vector<std::string> problems;
  CollisionWorld world(scene_ptr);
  const CollisionReport start = world.check(scene.q_start);
  if (!start.valid) problems.push_back("start configuration: " + start.describe());
  if (!plan.success()) problems.push_back("plan status is '" + plan.status + "'");
  for (const PlanArm& arm : plan.arms) {
    const MatchedArm matched = matchArm(scene, arm, plan_file);
    // Waypoints and edges with the hand open as planned: the start with its preshape.
    Eigen::VectorXd q_open = scene.q_start;
    applyPreshape(*matched.hand, plannedPreshape(*matched.hand, arm), q_open);
    world.setConfiguration(q_open);
    MotionValidator validator(world, matched.group, resolution);
    for (std::size_t i = 0; i < arm.pruned_path.size(); ++i) {
      const CollisionReport r = world.check(validator.fullConfiguration(arm.pruned_path[i]));
      if (!r.valid) problems.push_back(arm.hand + " arm: waypoint " + std::to_string(i) + ": " + r.describe());
      if (i > 0 && !validator.isEdgeValid(arm.pruned_path[i - 1], arm.pruned_path[i])) {
        const CollisionReport e = world.check(world.configuration());
        problems.push_back(arm.hand + " arm: edge " + std::to_string(i - 1) + "-" + std::to_string(i) + " collides (" + e.describe() + ")");
      }
    }
    // The closed hand at the grasp: everything but the object.
    if (!arm.pruned_path.empty() && !arm.grasp.hand_joint_values.empty()) {
      Eigen::VectorXd q = validator.fullConfiguration(arm.pruned_path.back());
      for (const auto& [qi, v] : matched.finger_values) q[qi] = v;
      CheckFilter filter;
      filter.object = false;
      const CollisionReport r = world.check(q, filter);
      if (!r.valid) problems.push_back(arm.hand + " arm: closed hand at the grasp: " + r.describe());
    }
  }
  for (auto& p : simultaneousMotionProblems(scene_ptr, plan, resolution, plan_file)) problems.push_back(std::move(p));
  return problems;
}

namespace {

int runValidate(const ValidateOptions& o) {
  // Below 0.1 mm the edge checks multiply without finding more (and 1e-300 would never end).
  requireInRange("--resolution", o.resolution, 1e-4, 1.0);
  const auto scene = loadScene(o.scene);
  const Plan plan = loadPlan(o.plan);
  const std::vector<std::string> problems = planProblems(scene, plan, o.resolution, o.plan);
  if (o.json) {
    std::cout << nlohmann::json{{"valid", problems.empty()}, {"problems", problems}}.dump(2) << '\n';
  } else {
    for (const auto& p : problems) std::cout << "INVALID: " << p << '\n';
    if (problems.empty()) std::cout << "valid\n";
  }
  return problems.empty() ? 0 : 1;
}

}  // namespace

void addValidateCommand(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* sub = root.add_subcommand("validate", "Check a plan: start, waypoints, edges at a fine resolution, limits, the closed hand (exit 0 valid, 1 invalid)");
  sub->add_option("scene", o->scene, "Scene file")->required();
  sub->add_option("plan", o->plan, "Plan file (JSON)")->required();
  sub->add_option("--resolution", o->resolution, "Edge check spacing in metres of robot motion")->capture_default_str();
  sub->add_flag("--json", o->json, "Print JSON");
  sub->callback([o, &exit_code] { exit_code = runValidate(*o); });
}

}  // namespace graspsim::cli
