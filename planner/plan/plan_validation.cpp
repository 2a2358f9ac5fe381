// What is wrong with a plan, checked independently of the planner (plan_validation.h): the start,
// every waypoint and edge of each arm's pruned path at a fine resolution, the closed hand; and for
// a plan whose arms move together (bimanual) every arm's pruned path, timed together as the
// bimanual planner times them (motion/simultaneous_motion.h), against everything, arm against arm
// included, with each hand in its planned preshape, and the final grasp with every hand closed,
// against everything but the object.

#include "plan/plan_validation.h"

#include "collision/collision_world.h"
#include "grasp/hand_closing.h"
#include "motion/motion_validator.h"
#include "motion/simultaneous_motion.h"
#include "plan/plan_check.h"
#include "plan/plan_scene_match.h"

namespace graspsim {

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
  if (!plan.success()) problems.push_back(std::string("plan status is '") + toString(plan.status) + "'");
  for (std::size_t k = 0; k < plan.arms.size(); ++k) {
    const PlanArm& arm = plan.arms[k];
    const MatchedArm matched = matchArm(scene, plan, k, plan_file);
    // Waypoints and edges with the hand open as planned: the start with its preshape.
    Eigen::VectorXd q_open = scene.q_start;
    applyPreshape(*matched.hand, plannedPreshape(*matched.hand, arm), q_open);
    MotionValidator validator(world, matched.group, q_open, resolution);
    for (std::size_t i = 0; i < arm.pruned_path.size(); ++i) {
      const CollisionReport r = world.check(validator.fullConfiguration(arm.pruned_path[i]));
      if (!r.valid) problems.push_back(arm.hand + " arm: waypoint " + std::to_string(i) + ": " + r.describe());
      if (i > 0 && !validator.isEdgeValid(arm.pruned_path[i - 1], arm.pruned_path[i])) {
        const CollisionReport e = world.check(world.configuration());
        problems.push_back(arm.hand + " arm: edge " + std::to_string(i - 1) + "-" + std::to_string(i) + " collides (" + e.describe() + ")");
      }
    }
    // The closed hand at the grasp: everything but the object.
    if (!arm.pruned_path.empty() && !matched.finger_values.empty()) {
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

std::vector<std::string> simultaneousMotionProblems(const std::shared_ptr<const Scene>& scene, const Plan& plan,
                                                    double resolution, const std::string& plan_file) {
  std::vector<std::string> problems;
  if (plan.arms.size() < 2) return problems;
  std::vector<MatchedArm> matched;
  for (std::size_t k = 0; k < plan.arms.size(); ++k) matched.push_back(matchArm(*scene, plan, k, plan_file));
  Eigen::VectorXd q_open = scene->q_start;
  std::vector<ArmMotion> arms;
  for (std::size_t k = 0; k < plan.arms.size(); ++k) {
    const PlanArm& arm = plan.arms[k];
    if (arm.pruned_path.empty()) return problems;  // nothing to move (a timeout plan)
    applyPreshape(*matched[k].hand, plannedPreshape(*matched[k].hand, arm), q_open);
    arms.push_back({&matched[k].group, arm.pruned_path});
  }
  for (std::size_t a = 0; a < arms.size(); ++a)
    for (std::size_t b = a + 1; b < arms.size(); ++b)
      for (int qa : arms[a].group->q_indices)
        for (int qb : arms[b].group->q_indices)
          if (qa == qb)
            throw Error(plan_file, "arms: " + plan.arms[a].hand + " and " + plan.arms[b].hand + " share joints");
  CollisionWorld world(scene);
  const SimultaneousCheck together = checkSimultaneousMotion(world, q_open, arms, resolution);
  if (!together.valid)
    problems.push_back("arms moving together: at t = " + std::to_string(together.t) + " s: " +
                       together.report.describe());
  Eigen::VectorXd q = q_open;
  for (std::size_t k = 0; k < arms.size(); ++k) {
    arms[k].group->scatter(arms[k].path.back(), q);
    for (const auto& [qi, v] : matched[k].finger_values) q[qi] = v;
  }
  CheckFilter filter;
  filter.object = false;
  const CollisionReport closed = world.check(q, filter);
  if (!closed.valid) problems.push_back("all hands closed at the grasp: " + closed.describe());
  return problems;
}

}  // namespace graspsim
