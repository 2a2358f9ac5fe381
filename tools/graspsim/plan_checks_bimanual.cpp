// The checks of a plan whose arms move together (bimanual): every arm's pruned path, timed
// together as the bimanual planner times them (motion/simultaneous_motion.h), against
// everything, arm against arm included, with each hand in its planned preshape; and the final
// grasp with every hand closed, against everything but the object. Each arm alone is checked
// by planProblems.

#include "collision/collision_world.h"
#include "grasp/hand_closing.h"
#include "motion/simultaneous_motion.h"
#include "plan_checks.h"
#include "plan_scene_match.h"

namespace graspsim::cli {

std::vector<std::string> simultaneousMotionProblems(const std::shared_ptr<const Scene>& scene, const Plan& plan,
                                                    double resolution, const std::string& plan_file) {
  std::vector<std::string> problems;
  if (plan.arms.size() < 2) return problems;
  std::vector<MatchedArm> matched;
  for (const PlanArm& arm : plan.arms) matched.push_back(matchArm(*scene, arm, plan_file));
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

}  // namespace graspsim::cli
