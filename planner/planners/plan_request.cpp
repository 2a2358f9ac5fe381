#include "planners/plan_request.h"

#include <cmath>

#include "core/arguments.h"
#include "core/error.h"
#include "planners/ik_rrt.h"
#include "planners/stepwise_rrt.h"

namespace graspsim {

bool isBaselinePlanner(const std::string& planner) { return planner == "rrt" || planner == "ik-rrt"; }

void validateBaselineArgs(const BaselinePlanArgs& a) {
  if (a.grasp_count < 1) throw Error("--grasp-count", "must be at least 1");
  if (!(a.ik_probability > 0.0 && a.ik_probability <= 1.0)) throw Error("--ik-probability", "must lie in (0, 1]");
}

void checkPlanRequest(const PlanRequest& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw Error(name, "must be a positive number");
  };
  requireSeconds("--timeout", o.rrt.timeout_s, kMaxPlanningSeconds);
  requireSeconds("--anytime", o.rrt.anytime_s, kMaxPlanningSeconds);
  if (o.rrt.max_iterations < 0) throw Error("--iterations", "must be >= 0 (0: unlimited)");
  if (o.rrt.timeout_s == 0.0 && o.rrt.max_iterations == 0 && o.rrt.anytime_s == 0.0)
    throw Error("--timeout", "give a time-out or an iteration budget: an unbounded search may never end");
  if (!(o.rrt.evaluation.min_quality >= 0.0) || !std::isfinite(o.rrt.evaluation.min_quality))
    throw Error("--min-quality", "must be a finite number >= 0");
  if (o.rrt.grasp_probability <= 0.0 || o.rrt.grasp_probability > 1.0) throw Error("--grasp-probability", "must lie in (0, 1]");
  if (o.rrt.evaluation.min_contacts < 2) throw Error("--min-contacts", "must be at least 2");
  positive(o.rrt.edge_resolution_m, "--edge-resolution");
  requireInRange("--edge-resolution", o.rrt.edge_resolution_m, 1e-4, 1.0);
  if (o.planner != "grasp-rrt" && o.planner != "bimanual" && !isBaselinePlanner(o.planner))
    throw Error("--planner", "unknown planner '" + o.planner + "' (available: grasp-rrt, bimanual, rrt, ik-rrt)");
  validateBaselineArgs(o.baseline);
  if (isBaselinePlanner(o.planner) && o.rrt.evaluation.criterion != GraspCriterion::kForceClosure)
    throw Error("--criterion", "the baselines (rrt, ik-rrt) plan force-closure grasp sets; lift is for grasp-rrt and bimanual");
}

Plan planRequest(std::shared_ptr<const Scene> scene, const PlanRequest& o) {
  checkPlanRequest(o);
  if (isBaselinePlanner(o.planner)) return planBaseline(o.planner, std::move(scene), baselineOptions(o.rrt, o.baseline), o.seed);
  if (useBimanualPlanner(o.planner, *scene, o.rrt.hand)) return planBimanual(std::move(scene), o.rrt, o.bimanual, o.seed);
  return planGraspRrt(std::move(scene), o.rrt, o.seed);
}

bool useBimanualPlanner(const std::string& planner, const Scene& scene, const std::string& hand) {
  if (planner == "bimanual") return true;
  return planner == "grasp-rrt" && hand.empty() && isBimanualTask(scene);
}

Plan planBimanual(std::shared_ptr<const Scene> scene, const GraspRrtOptions& rrt, const BimanualPlanArgs& o,
                  std::uint64_t seed) {
  if (rrt.anytime_s > 0.0) throw Error("--anytime", "not available with the bimanual planner");
  if (rrt.record_search) throw Error("--save-search", "not available with the bimanual planner");
  if (!rrt.group.empty()) throw Error("--group", "the bimanual planner takes each hand's group from the scene");
  if (!rrt.hand.empty()) throw Error("--hand", "the bimanual planner plans for the scene task's two hands");
  if (rrt.evaluation.min_contacts != GraspEvaluationOptions{}.min_contacts)
    throw Error("--min-contacts", "the bimanual planner uses --min-contacts-per-hand");
  if (o.min_contacts_per_hand < 0) throw Error("--min-contacts-per-hand", "must be >= 0 (0: the number of fingers)");
  BimanualGraspRrtOptions b;
  b.side = rrt;
  b.timeout_s = rrt.timeout_s;
  b.max_iterations = rrt.max_iterations;
  b.deterministic = o.deterministic;
  b.evaluation.min_quality = rrt.evaluation.min_quality;
  b.evaluation.cone_sides = rrt.evaluation.cone_sides;
  b.evaluation.min_contacts_per_hand = o.min_contacts_per_hand;
  b.evaluation.single_hand_force_closure = o.single_hand_force_closure;
  b.evaluation.criterion = rrt.evaluation.criterion;
  b.evaluation.lift = rrt.evaluation.lift;
  b.pair_resolution_m = rrt.edge_resolution_m;
  return planBimanualGraspRrt(std::move(scene), b, seed);
}

BaselineOptions baselineOptions(const GraspRrtOptions& c, const BaselinePlanArgs& a) {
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

}  // namespace graspsim
