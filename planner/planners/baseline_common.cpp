#include "planners/baseline_common.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "planners/plan_record.h"
#include "planners/planning_arm.h"

namespace graspsim {

void BaselineOptions::validate() const {
  termination.validate();
  if (!(edge_resolution_m > 0.0)) throw Error("edge_resolution_m", "must be positive");
  if (!(solution_resolution_m > 0.0)) throw Error("solution_resolution_m", "must be positive");
  if (!(ik_probability > 0.0 && ik_probability <= 1.0)) throw Error("ik_probability", "must lie in (0, 1]");
  if (grasp_planner.count < 1) throw Error("grasp_planner.count", "must be at least 1");
}

namespace {
/// The options, checked before anything is built from them.
const BaselineOptions& validated(const BaselineOptions& o) {
  o.validate();
  return o;
}
}  // namespace

BaselineContext::BaselineContext(std::shared_ptr<const Scene> s, const BaselineOptions& options, std::uint64_t seed_)
    : scene(std::move(s)),
      o(validated(options)),
      hand(planningHand(*scene, o.hand)),
      group(planningGroup(*scene, hand, o.group)),
      preshape(requirePreshape(hand, o.preshape, "preshape")),
      world(scene),
      seed(seed_),
      rng(seed_),
      evaluator(*scene, o.evaluation, sharedOwsCache()),
      clock(o.termination) {
  if (o.reachability && o.reachability->group() != group.name)
    throw Error("reachability",
                "the map is for group '" + o.reachability->group() + "', the query plans '" + group.name + "'");
  if (o.reachability && o.reachability->frame() != scene->robot->model.frames[hand.gcp_frame].name)
    throw Error("reachability", "the map is for frame '" + o.reachability->frame() + "', not the hand's GCP");
  const Eigen::VectorXd q0 = validStart(world, *scene, hand, preshape);
  validator = std::make_unique<MotionValidator>(world, group, q0, o.edge_resolution_m);
  solution_validator = std::make_unique<MotionValidator>(world, group, q0, o.solution_resolution_m);
  q_start = group.gather(q0);
  grasps = o.grasps;
  if (grasps && grasps->hand != hand.name)
    throw Error("grasps", "the grasp set is for hand '" + grasps->hand + "', the query uses '" + hand.name + "'");
}

void BaselineContext::obtainGrasps() {
  if (grasps) return;
  const auto t = Clock::now();
  GraspPlannerOptions gp = o.grasp_planner;
  gp.hand = hand.name;
  gp.preshape = hand.preshapes[preshape].name;
  gp.closing = o.closing;
  gp.evaluation = o.evaluation;
  if (o.termination.timeout_s > 0.0) {
    const double left = std::max(clock.remainingSeconds(), 1e-9);  // a time-out stays a time-out
    gp.timeout_s = gp.timeout_s > 0.0 ? std::min(gp.timeout_s, left) : left;
  }
  grasps = std::make_shared<GraspSet>(planGrasps(scene, gp, rng()));
  grasp_planning_s += seconds(t, Clock::now());
}

std::vector<int> BaselineContext::reachableGrasps() const {
  std::vector<int> out;
  const Eigen::Isometry3d X_RW = scene->X_WR.inverse();
  for (std::size_t i = 0; i < grasps->grasps.size(); ++i) {
    const Eigen::Isometry3d X_WG = scene->object.X_WO * grasps->grasps[i].X_OG;
    if (!o.reachability || o.reachability->isReachable(X_RW * X_WG)) out.push_back(static_cast<int>(i));
  }
  return out;
}

GraspGoal BaselineContext::goalFor(int i, const Eigen::VectorXd& q_seed, const IkOptions& ik) {
  GraspGoal goal;
  ++ik_calls;
  const Eigen::Isometry3d X_WG = scene->object.X_WO * grasps->grasps[static_cast<std::size_t>(i)].X_OG;
  const IkResult r = solveIk(*validator, hand.gcp_frame, X_WG, q_seed, rng, ik);
  if (!r.solved()) return goal;
  ++ik_solved;
  // The grasp the robot gets there (the free hand's grasp, up to the IK tolerance).
  HandClosingResult closing = closeHand(world, hand, validator->fullConfiguration(r.q), o.closing);
  const GraspScore score = evaluator.score(closing.contacts);
  if (!score.accepted) {
    ++goals_rejected;
    return goal;
  }
  goal.grasp = i;
  goal.q = r.q;
  goal.closing = std::move(closing);
  goal.score = score;
  return goal;
}

std::optional<std::vector<Eigen::VectorXd>> BaselineContext::verifiedPath(const std::vector<Eigen::VectorXd>& path) {
  std::mt19937_64 prune_rng(rng());
  auto pruned = prunePathVerified(path, edgeValidator(*validator), edgeValidator(*solution_validator), prune_rng,
                                  o.pruning);
  if (!pruned) stats.extra["paths_failing_solution_check"] += 1;
  return pruned;
}

Plan BaselineContext::buildPlan(const std::string& planner, const GraspGoal* goal,
                                const std::vector<Eigen::VectorXd>& path,
                                const std::vector<Eigen::VectorXd>& pruned_path) {
  Plan plan;
  plan.scene = scene->source;
  plan.planner = planner;
  plan.seed = seed;
  plan.options = {{"timeout_s", o.termination.timeout_s},
                  {"max_iterations", static_cast<double>(o.termination.max_iterations)},
                  {"edge_resolution_m", o.edge_resolution_m},
                  {"solution_resolution_m", o.solution_resolution_m},
                  {"extend_step", o.rrt.extend_step},
                  {"max_extend", o.rrt.max_extend},
                  {"grasp_count", static_cast<double>(o.grasp_planner.count)},
                  {"min_quality", o.evaluation.min_quality},
                  {"min_contacts", o.evaluation.min_contacts},
                  {"cone_sides", o.evaluation.cone_sides},
                  {"ik_attempts", o.ik.max_attempts},
                  {"ik_iterations", o.ik.max_iterations},
                  {"reachability_filter", o.reachability ? 1.0 : 0.0},
                  {"closing_step", o.closing.step},
                  {"epsilon_ows", evaluator.epsilonOws()}};
  if (planner == "ik-rrt") plan.options["ik_probability"] = o.ik_probability;
  PlanArm arm;
  arm.hand = hand.name;
  arm.group = group.name;
  const RobotModel& m = scene->robot->model;
  arm.joint_names = jointNames(m, group);
  if (goal && goal->grasp >= 0 && !path.empty()) {
    plan.status = PlanStatus::kSuccess;
    arm.path = path;
    arm.pruned_path = pruned_path;
    arm.grasp = recordGrasp(m, hand, hand.preshapes[preshape].name, goal->closing, goal->score);
  } else {
    plan.status = PlanStatus::kTimeout;
    arm.grasp.hand = hand.name;
  }
  setSingleArm(plan, std::move(arm));
  stats.total_time_s = clock.elapsedSeconds();
  stats.rrt_time_s = motion_s;
  stats.collision_checks = world.checkCount();
  stats.extra["grasp_planning_time_s"] = grasp_planning_s;
  stats.extra["ik_time_s"] = ik_s;
  stats.extra["motion_planning_time_s"] = motion_s;
  stats.extra["planned_grasps"] = grasps ? static_cast<double>(grasps->grasps.size()) : 0.0;
  stats.extra["grasp_trials"] = grasps ? static_cast<double>(grasps->trials) : 0.0;
  stats.extra["ik_calls"] = static_cast<double>(ik_calls);
  stats.extra["ik_solutions"] = static_cast<double>(ik_solved);
  stats.extra["goals_rejected_on_robot"] = static_cast<double>(goals_rejected);
  if (goal && goal->grasp >= 0) stats.extra["grasp_index"] = goal->grasp;
  plan.stats = stats;
  return plan;
}

}  // namespace graspsim
