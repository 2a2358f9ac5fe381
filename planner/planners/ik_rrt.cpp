#include "planners/ik_rrt.h"

#include <map>
#include <memory>
#include <optional>

namespace graspsim {

Plan planIkRrt(std::shared_ptr<const Scene> scene, const BaselineOptions& options, std::uint64_t seed) {
  using Clock = BaselineContext::Clock;
  BaselineContext c(std::move(scene), options, seed);
  c.obtainGrasps();

  const auto t = Clock::now();
  const std::vector<int> candidates = c.reachableGrasps();
  c.stats.extra["reachable_grasps"] = static_cast<double>(candidates.size());
  auto rrt = std::make_unique<BiRrt>(*c.validator, c.q_start, c.o.rrt);
  std::map<int, GraspGoal> goals;  // goal-tree root -> its grasp
  std::optional<std::vector<Eigen::VectorXd>> pruned;
  std::vector<Eigen::VectorXd> path;
  const GraspGoal* solution_goal = nullptr;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double ik_time = 0.0;
  long iteration = 0;
  int restarts = 0;
  for (; !pruned && !candidates.empty(); ++iteration) {
    if (rrt->solved()) {
      path = rrt->solution();
      pruned = c.verifiedPath(path);
      if (pruned) {
        solution_goal = &goals.at(rrt->solutionGoalRoot());
        break;
      }
      // The trees hold an edge that fails the solution check: grow new ones from the start and
      // the goals found so far.
      ++restarts;
      rrt = std::make_unique<BiRrt>(*c.validator, c.q_start, c.o.rrt);
      std::map<int, GraspGoal> kept;
      for (auto& [root, g] : goals) {
        const int new_root = rrt->addGoalRoot(g.q);
        kept.emplace(new_root, std::move(g));
      }
      goals = std::move(kept);
    }
    if (c.clock.exhausted(iteration)) break;
    if (u01(c.rng) >= c.o.ik_probability) {
      rrt->iterate(c.rng);
      continue;
    }
    // Sample the goal region: IK of a random grasp (first attempt from the start configuration).
    const auto t_ik = Clock::now();
    const int i = candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(c.rng)];
    GraspGoal goal = c.goalFor(i, c.q_start, c.o.ik);
    ik_time += BaselineContext::seconds(t_ik, Clock::now());
    if (goal.grasp < 0) continue;
    const int root = rrt->addGoalRoot(goal.q);
    goals.emplace(root, std::move(goal));
    rrt->connectStartTreeTo(root);
  }
  c.motion_s += BaselineContext::seconds(t, Clock::now());
  c.stats.extra["ik_time_in_motion_planning_s"] = ik_time;
  c.stats.extra["goal_roots"] = rrt->goalRoots();
  if (restarts > 0) c.stats.extra["tree_restarts"] = restarts;
  c.stats.iterations = iteration;
  c.stats.nodes = rrt->nodes();
  if (!pruned) return c.buildPlan("ik-rrt", nullptr, {}, {});
  return c.buildPlan("ik-rrt", solution_goal, path, *pruned);
}

}  // namespace graspsim
