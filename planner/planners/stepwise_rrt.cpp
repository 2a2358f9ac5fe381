#include "planners/stepwise_rrt.h"

#include <algorithm>
#include <numeric>
#include <optional>

namespace graspsim {

Plan planStepwiseRrt(std::shared_ptr<const Scene> scene, const BaselineOptions& options, std::uint64_t seed) {
  using Clock = BaselineContext::Clock;
  BaselineContext c(std::move(scene), options, seed);
  c.obtainGrasps();

  // IK solving: reachable grasps, best quality first, until one gives a goal.
  auto t = Clock::now();
  std::vector<int> order = c.reachableGrasps();
  c.stats.extra["reachable_grasps"] = static_cast<double>(order.size());
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return c.grasps->grasps[a].quality > c.grasps->grasps[b].quality; });
  GraspGoal goal;
  for (int i : order) {
    if (c.clock.outOfTime()) break;
    goal = c.goalFor(i, c.q_start, c.o.ik);
    if (goal.grasp >= 0) break;
  }
  c.ik_s += BaselineContext::seconds(t, Clock::now());
  if (goal.grasp < 0) {
    c.stats.extra["no_goal"] = 1;
    return c.buildPlan("rrt", nullptr, {}, {});
  }

  // Motion planning: RRT-Connect to the goal until a path passes the solution check (a path
  // that fails it is planned again, in the time left).
  t = Clock::now();
  RrtConnectOptions rrt = c.o.rrt;
  std::vector<Eigen::VectorXd> path;
  std::optional<std::vector<Eigen::VectorXd>> pruned;
  long iterations = 0;
  int nodes = 0;
  while (!pruned && !c.clock.outOfTime()) {
    if (c.clock.iterationsDone(iterations)) break;
    rrt.termination = c.clock.remaining(iterations);
    RrtConnectResult r = planRrtConnect(*c.validator, c.q_start, goal.q, c.rng, rrt);
    iterations += r.iterations;
    nodes = r.nodes;
    if (!r.solved) break;
    pruned = c.verifiedPath(r.path);
    path = std::move(r.path);
  }
  c.motion_s += BaselineContext::seconds(t, Clock::now());
  c.stats.iterations = iterations;
  c.stats.nodes = nodes;
  if (!pruned) return c.buildPlan("rrt", nullptr, {}, {});
  return c.buildPlan("rrt", &goal, path, *pruned);
}

}  // namespace graspsim
