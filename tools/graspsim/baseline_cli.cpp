#include "baseline_cli.h"

#include <iomanip>
#include <sstream>

namespace graspsim::cli {

void addBaselinePlanOptions(CLI::App* sub, BaselinePlanArgs& a) {
  sub->add_option("--grasps", a.grasps_file,
                  "rrt / ik-rrt: use this grasp set (graspsim grasps) instead of planning one");
  sub->add_option("--grasp-count", a.grasp_count, "rrt / ik-rrt: grasps planned per query")->capture_default_str();
  sub->add_option("--reachability", a.reachability_file,
                  "rrt / ik-rrt: reachability map (graspsim reachability) to filter grasps");
  sub->add_option("--ik-probability", a.ik_probability, "ik-rrt: probability of an IK sample per iteration")
      ->capture_default_str();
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
