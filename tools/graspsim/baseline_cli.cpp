#include "baseline_cli.h"

#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "planners/ik_rrt.h"
#include "planners/stepwise_rrt.h"

namespace graspsim::cli {

bool isBaselinePlanner(const std::string& planner) { return planner == "rrt" || planner == "ik-rrt"; }

void addBaselinePlanOptions(CLI::App* sub, BaselineArgs& a) {
  sub->add_option("--grasps", a.grasps_file,
                  "rrt / ik-rrt: use this grasp set (graspsim grasps) instead of planning one");
  sub->add_option("--grasp-count", a.grasp_count, "rrt / ik-rrt: grasps planned per query")->capture_default_str();
  sub->add_option("--reachability", a.reachability_file,
                  "rrt / ik-rrt: reachability map (graspsim reachability) to filter grasps");
  sub->add_option("--ik-probability", a.ik_probability, "ik-rrt: probability of an IK sample per iteration")
      ->capture_default_str();
}

void validateBaselineArgs(const BaselineArgs& a) {
  if (a.grasp_count < 1) throw Error("--grasp-count", "must be at least 1");
  if (!(a.ik_probability > 0.0 && a.ik_probability <= 1.0)) throw Error("--ik-probability", "must lie in (0, 1]");
}

BaselineOptions baselineOptions(const GraspRrtOptions& c, const BaselineArgs& a) {
  validateBaselineArgs(a);
  BaselineOptions o;
  o.hand = c.hand;
  o.group = c.group;
  o.preshape = c.preshape;
  o.timeout_s = c.timeout_s;
  o.max_iterations = c.max_iterations;
  o.edge_resolution_m = c.edge_resolution_m;
  o.rrt.extend_step = c.extend_step;
  o.rrt.max_extend = c.max_extend;
  o.closing = c.closing;
  o.evaluation = c.evaluation;
  o.pruning = c.pruning;
  o.grasp_planner.count = a.grasp_count;
  o.ik_probability = a.ik_probability;
  if (!a.grasps_file.empty()) o.grasps = std::make_shared<GraspSet>(loadGraspSet(a.grasps_file));
  if (!a.reachability_file.empty())
    o.reachability = std::make_shared<ReachabilityMap>(ReachabilityMap::load(a.reachability_file));
  return o;
}

Plan planBaseline(const std::string& planner, std::shared_ptr<const Scene> scene, const BaselineOptions& options,
                  std::uint64_t seed) {
  if (planner == "rrt") return planStepwiseRrt(std::move(scene), options, seed);
  if (planner == "ik-rrt") return planIkRrt(std::move(scene), options, seed);
  throw Error("--planner", "unknown baseline '" + planner + "'");
}

std::string baselineSummary(const Plan& plan) {
  auto x = [&](const char* k) {
    const auto it = plan.stats.extra.find(k);
    return it == plan.stats.extra.end() ? 0.0 : it->second;
  };
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << "graspsim plan: " << plan.planner << " phases: grasp planning "
    << x("grasp_planning_time_s") << " s (" << x("planned_grasps") << " grasps, " << x("reachable_grasps")
    << " reachable), IK " << x("ik_time_s") << " s (" << x("ik_calls") << " calls), motion planning "
    << x("motion_planning_time_s") << " s";
  return o.str();
}

}  // namespace graspsim::cli
