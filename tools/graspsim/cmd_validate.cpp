// graspsim validate SCENE PLAN [--resolution M] [--json]: checks a plan independently of the
// planner: the start configuration, every waypoint and every edge of the pruned path at a
// finer resolution than planning, the joint limits, and the closed-hand configuration against
// everything but the target object; for two arms also both moving together and both hands
// closed. Prints what fails; exit 0 valid, 1 invalid, 2 bad input.

#include <iostream>
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "core/error.h"
#include "plan/plan.h"
#include "plan/plan_validation.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct ValidateOptions {
  std::string scene, plan;
  double resolution = 0.002;
  bool json = false;
};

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
