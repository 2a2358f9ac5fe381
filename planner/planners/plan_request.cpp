#include "planners/plan_request.h"

#include "core/error.h"
#include "planners/ik_rrt.h"
#include "planners/stepwise_rrt.h"

namespace graspsim {

bool isBaselinePlanner(const std::string& planner) { return planner == "rrt" || planner == "ik-rrt"; }

void validateBaselineArgs(const BaselinePlanArgs& a) {
  if (a.grasp_count < 1) throw Error("baseline.grasp_count", "must be at least 1");
  if (!(a.ik_probability > 0.0 && a.ik_probability <= 1.0)) throw Error("baseline.ik_probability", "must lie in (0, 1]");
}

void checkPlanRequest(const PlanRequest& o) {
  o.rrt.validate();
  if (o.planner != "grasp-rrt" && o.planner != "bimanual" && !isBaselinePlanner(o.planner))
    throw Error("planner", "unknown planner '" + o.planner + "' (available: grasp-rrt, bimanual, rrt, ik-rrt)");
  validateBaselineArgs(o.baseline);
  if (isBaselinePlanner(o.planner) && o.rrt.evaluation.criterion != GraspCriterion::kForceClosure)
    throw Error("evaluation.criterion",
                "the baselines (rrt, ik-rrt) plan force-closure grasp sets; lift is for grasp-rrt and bimanual");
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
  if (rrt.anytime_s > 0.0) throw Error("anytime_s", "not available with the bimanual planner");
  if (rrt.record_search) throw Error("record_search", "not available with the bimanual planner");
  if (!rrt.group.empty()) throw Error("group", "the bimanual planner takes each hand's group from the scene");
  if (!rrt.hand.empty()) throw Error("hand", "the bimanual planner plans for the scene task's two hands");
  if (rrt.evaluation.min_contacts != GraspEvaluationOptions{}.min_contacts)
    throw Error("evaluation.min_contacts", "the bimanual planner uses `bimanual.min_contacts_per_hand`");
  BimanualGraspRrtOptions b;
  b.side = rrt;
  b.termination = rrt.termination;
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
  o.termination = c.termination;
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
  throw Error("planner", "unknown baseline '" + planner + "'");
}

}  // namespace graspsim
