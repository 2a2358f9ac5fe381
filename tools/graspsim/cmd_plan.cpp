// graspsim plan SCENE [--hand H] [--seed N] [--timeout S] [--iterations N] [--min-quality Q]
//                [--anytime S] [--save-search] --out plan.json
// Plans a reach-and-grasp motion with Grasp-RRT, with the bimanual Grasp-RRT for a scene whose
// task has two hands (or --planner bimanual; see bimanual_cli.h), or with a classical baseline
// (--planner rrt|ik-rrt; see baseline_cli.h). Exit 0 success, 1 no solution within the budget
// (the plan is still written, with status "timeout"), 2 bad input.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "approach_option.h"
#include "lift_margin_option.h"
#include "cli_util.h"
#include "baseline_cli.h"
#include "bimanual_cli.h"
#include "commands.h"
#include "core/error.h"
#include "planners/plan_request.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct PlanOptions {
  std::string scene, out;
  PlanRequest request;  // planner, seed, options: planners/plan_request.h
  bool quiet = false;
  std::string criterion = "force-closure";
};

int runPlan(const PlanOptions& given) {
  PlanOptions o = given;
  o.request.rrt.evaluation.criterion = parseGraspCriterion(o.criterion, "--criterion");
  checkPlanRequest(o.request);  // before the scene is read: usage mistakes fail fast
  const auto scene = loadScene(o.scene);
  if (!o.out.empty()) {
    // Fail before planning, not after: a plan that cannot be written is lost.
    requireOutputDirectory(o.out);
  }
  const Plan plan = planRequest(scene, o.request);
  if (!o.out.empty()) savePlan(plan, o.out);
  if (!o.quiet) {
    const PlanStats& s = plan.stats;
    std::cerr << std::fixed << std::setprecision(3) << "graspsim plan: " << toString(plan.status) << " in " << s.total_time_s
              << " s (rrt " << s.rrt_time_s << ", approach " << s.approach_time_s << ", score " << s.score_time_s << "), "
              << s.nodes << " nodes, " << s.approach_trajectories << " approaches, " << s.grasp_scores << " grasp scores";
    if (plan.success()) {
      std::cerr << "; grasp: " << plan.grasp.contacts.size() << " contacts, quality " << std::setprecision(4)
                << plan.grasp.quality;
      if (plan.grasp.lift_margin) std::cerr << ", lift margin " << *plan.grasp.lift_margin;
      std::cerr << ", pruned path " << plan.arms[0].pruned_path.size() << " waypoints";
      for (std::size_t k = 1; k < plan.arms.size(); ++k)  // bimanual: one path per arm
        std::cerr << (k == 1 ? " (" + plan.arms[0].hand + ")" : "") << ", " << plan.arms[k].pruned_path.size() << " ("
                  << plan.arms[k].hand << ")";
    }
    std::cerr << (o.out.empty() ? "" : "; wrote " + o.out) << '\n';
    if (isBaselinePlanner(o.request.planner)) std::cerr << baselineSummary(plan) << '\n';
  }
  return plan.success() ? 0 : 1;
}

}  // namespace

void addPlanCommand(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* sub = root.add_subcommand("plan", "Plan a collision-free reach-and-grasp motion (exit 0 success, 1 no solution within the budget)");
  sub->add_option("scene", o->scene, "Scene file")->required();
  sub->add_option("--out", o->out, "Write the plan (JSON) here");
  sub->add_option("--planner", o->request.planner, "Planner")->capture_default_str();
  sub->add_option("--hand", o->request.rrt.hand, "Hand (default: the scene task's)");
  sub->add_option("--group", o->request.rrt.group, "Planning group (default: the scene's for the hand)");
  sub->add_option("--preshape", o->request.rrt.preshape, "Hand preshape (default: the hand's first)");
  sub->add_option("--seed", o->request.seed, "Random seed")->capture_default_str();
  sub->add_option("--timeout", o->request.rrt.termination.timeout_s, "Wall-clock time-out in s (0: none)")->capture_default_str();
  sub->add_option("--iterations", o->request.rrt.termination.max_iterations, "Iteration budget (0: unlimited)")->capture_default_str();
  sub->add_option("--min-quality", o->request.rrt.evaluation.min_quality, "Minimum grasp quality rho (0: any force-closure grasp)")
      ->capture_default_str();
  sub->add_option("--min-contacts", o->request.rrt.evaluation.min_contacts, "Minimum contacts on the object")->capture_default_str();
  sub->add_option("--criterion", o->criterion,
                  "Grasp acceptance: force-closure (the paper's) or lift (finger torques within the hand's grip hold the "
                  "lifted weight, grasp/lift_criterion.h)")
      ->check(CLI::IsMember({"force-closure", "lift"}))
      ->capture_default_str();
  addMinLiftMarginOption(*sub, o->request.rrt.evaluation.lift.min_margin);
  sub->add_option("--anytime", o->request.rrt.anytime_s, "Keep searching for S seconds and return the best grasp (0: stop at the first)")
      ->capture_default_str();
  sub->add_option("--grasp-probability", o->request.rrt.grasp_probability, "Probability of a grasp attempt per iteration")
      ->capture_default_str();
  sub->add_option("--edge-resolution", o->request.rrt.edge_resolution_m, "Edge check spacing: metres of robot motion")
      ->capture_default_str();
  addApproachOption(*sub, o->request.rrt.approach_rule);
  addBaselinePlanOptions(sub, o->request.baseline);
  sub->add_flag("--save-search", o->request.rrt.record_search, "Record the tree and approach edges in the plan (for render)");
  sub->add_flag("--quiet", o->quiet, "No summary line on stderr");
  addBimanualOptions(*sub, o->request.bimanual);
  sub->callback([o, &exit_code] { exit_code = runPlan(*o); });
}

}  // namespace graspsim::cli
