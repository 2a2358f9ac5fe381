#include "planners/ik_rrt.h"

#include <map>

namespace graspsim {

Plan planIkRrt(std::shared_ptr<const Scene> scene, const BaselineOptions& options, std::uint64_t seed) {
  using Clock = BaselineContext::Clock;
  BaselineContext c(std::move(scene), options, seed);
  c.obtainGrasps();

  const auto t = Clock::now();
  const std::vector<int> candidates = c.reachableGrasps();
  c.stats.extra["reachable_grasps"] = static_cast<double>(candidates.size());
  BiRrt rrt(*c.validator, c.q_start, c.o.rrt);
  std::map<int, GraspGoal> goals;  // goal-tree root -> its grasp
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double ik_time = 0.0;
  long iteration = 0;
  for (; !rrt.solved() && !candidates.empty(); ++iteration) {
    if (c.o.max_iterations > 0 && iteration >= c.o.max_iterations) break;
    if (c.outOfTime()) break;
    if (u01(c.rng) >= c.o.ik_probability) {
      rrt.iterate(c.rng);
      continue;
    }
    // Sample the goal region: IK of a random grasp (first attempt from the start configuration).
    const auto t_ik = Clock::now();
    const int i = candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(c.rng)];
    GraspGoal goal = c.goalFor(i, c.q_start, c.o.ik);
    ik_time += BaselineContext::seconds(t_ik, Clock::now());
    if (goal.grasp < 0) continue;
    const int root = rrt.addGoalRoot(goal.q);
    goals.emplace(root, std::move(goal));
    rrt.connectStartTreeTo(root);
  }
  c.motion_s += BaselineContext::seconds(t, Clock::now());
  c.stats.extra["ik_time_in_motion_planning_s"] = ik_time;
  c.stats.extra["goal_roots"] = rrt.goalRoots();
  c.stats.iterations = iteration;
  c.stats.nodes = rrt.nodes();
  if (!rrt.solved()) return c.buildPlan("ik-rrt", nullptr, {});
  const GraspGoal& goal = goals.at(rrt.solutionGoalRoot());
  return c.buildPlan("ik-rrt", &goal, rrt.solution());
}

}  // namespace graspsim
