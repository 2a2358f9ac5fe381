#include "planners/stepwise_rrt.h"

#include <algorithm>
#include <numeric>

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
    if (c.outOfTime()) break;
    goal = c.goalFor(i, c.q_start, c.o.ik);
    if (goal.grasp >= 0) break;
  }
  c.ik_s += BaselineContext::seconds(t, Clock::now());
  if (goal.grasp < 0) {
    c.stats.extra["no_goal"] = 1;
    return c.buildPlan("rrt", nullptr, {});
  }

  // Motion planning.
  t = Clock::now();
  RrtConnectOptions rrt = c.o.rrt;
  rrt.max_iterations = c.o.max_iterations;
  rrt.timeout_s = c.o.timeout_s > 0.0 ? std::max(c.remaining(), 1e-9) : 0.0;
  const RrtConnectResult r = planRrtConnect(*c.validator, c.q_start, goal.q, c.rng, rrt);
  c.motion_s += BaselineContext::seconds(t, Clock::now());
  c.stats.iterations = r.iterations;
  c.stats.nodes = r.nodes;
  return c.buildPlan("rrt", r.solved ? &goal : nullptr, r.path);
}

}  // namespace graspsim
