#include "planners/grasp_rrt.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "collision/collision_world.h"
#include "core/arguments.h"
#include "core/error.h"
#include "grasp/approach_sphere.h"
#include "motion/motion_validator.h"
#include "motion/tree.h"
#include "planners/plan_record.h"
#include "planners/planning_arm.h"

namespace graspsim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// A grasp found during the search.
struct FoundGrasp {
  int node = -1;
  HandClosingResult closing;
  GraspScore score;
  double found_at_s = 0.0;
};

}  // namespace

struct GraspRrt::Impl {
  Impl(std::shared_ptr<const Scene> scene, const GraspRrtOptions& o, std::uint64_t seed, GraspAcceptance acceptance)
      : scene_(std::move(scene)),
        o_(o),
        acceptance_(std::move(acceptance)),
        hand_(planningHand(*scene_, o.hand)),
        group_(planningGroup(*scene_, hand_, o.group)),
        preshape_(requirePreshape(hand_, o.preshape, "preshape")),
        world_(scene_),
        rng_(seed),
        tree_(group_.size()),
        sphere_(scene_->object.X_WO * scene_->object.com_O, o.sphere_radius, o.sphere_subdivisions),
        evaluator_(*scene_, o.evaluation, sharedOwsCache()) {
    approach_ = o.approach;
    if (o.approach_rule == ApproachRule::kLearned) approach_.inertia_weighted = true;
    q0_ = validStart(world_, *scene_, hand_, preshape_);
    validator_ = std::make_unique<MotionValidator>(world_, group_, q0_, o.edge_resolution_m);
    solution_validator_ = std::make_unique<MotionValidator>(world_, group_, q0_, o.solution_resolution_m);
    lower_ = group_.gather(scene_->robot->model.samplingLower(q0_));
    upper_ = group_.gather(scene_->robot->model.samplingUpper(q0_));
    addNode(group_.gather(q0_), -1, false);
    if (o.approach_rule == ApproachRule::kLearned && scene_->object.mesh && o.surface_samples > 0) {
      std::mt19937_64 sampler(0x5eedu);  // fixed: the candidates are part of the scene, not of the run
      surface_ = sampleSurfaceUniform(*scene_->object.mesh, o.surface_samples, sampler);
      for (SurfacePoint& sp : surface_) {
        sp.p = scene_->object.X_WO * sp.p;
        sp.n = scene_->object.X_WO.linear() * sp.n;
      }
    }
  }

  bool step() {
    if (iterations_ == 0) t0_ = Clock::now();
    ++iterations_;
    if (u01_(rng_) < o_.grasp_probability) return graspAttempt();
    const auto t = Clock::now();
    extendRandomly();
    stats_.rrt_time_s += seconds(t, Clock::now());
    return false;
  }

  /// Adds a node and files it in the ApproachSphere by its GCP position.
  int addNode(const Eigen::VectorXd& q, int parent, bool approach_edge) {
    // Only the GCP's chain: every node needs its GCP pose, none the rest of the robot's.
    const Eigen::Isometry3d X_WG =
        framePoseAt(scene_->robot->model, scene_->X_WR, validator_->fullConfiguration(q), hand_.gcp_frame);
    const int id = tree_.add(q, parent, X_WG);
    sphere_.file(id, X_WG.translation());
    if (o_.record_search && parent >= 0) {
      auto& list = approach_edge ? search_.approach_edges : search_.tree_edges;
      list.emplace_back(tree_.node(parent).X_WG.translation(), X_WG.translation());
    }
    return id;
  }

  /// ExtendRandomly: a uniform sample within the joint limits, the nearest node, and a straight
  /// extension toward the sample (at most max_extend) that keeps its valid part, with nodes every
  /// extend_step.
  void extendRandomly() {
    Eigen::VectorXd sample(group_.size());
    for (int i = 0; i < group_.size(); ++i) sample[i] = std::uniform_real_distribution<double>(lower_[i], upper_[i])(rng_);
    int parent = tree_.nearest(sample);
    const Eigen::VectorXd from = tree_.node(parent).q;
    Eigen::VectorXd dir = sample - from;
    const double dist = dir.norm();
    if (dist < 1e-9) return;
    const double reach = std::min(dist, o_.max_extend);
    dir /= dist;
    const int steps = std::max(1, static_cast<int>(std::ceil(reach / o_.extend_step)));
    Eigen::VectorXd q_prev = from;
    for (int k = 1; k <= steps; ++k) {
      const Eigen::VectorXd q = from + dir * (reach * k / steps);
      if (!validator_->isEdgeValid(q_prev, q)) break;
      parent = addNode(q, parent, false);
      q_prev = q;
    }
  }

  /// True if the straight way from p to the target (a box corridor_half_width wide, ending
  /// corridor_standoff short of it) touches no obstacle.
  bool corridorOpen(const Eigen::Vector3d& p, const Eigen::Vector3d& target) const {
    const Eigen::Vector3d d = target - p;
    const double length = d.norm() - o_.corridor_standoff;
    if (length <= 1e-6) return true;  // already at the object: nothing in between to test
    const Eigen::Vector3d u = d.normalized();
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), u).toRotationMatrix();
    X.translation() = p + 0.5 * length * u;
    return !world_.boxHitsEnvironment(X, Eigen::Vector3d(0.5 * length, o_.corridor_half_width, o_.corridor_half_width));
  }

  /// The grasp attempt's target pose for a node aimed at `target`: the paper's grasping pose,
  /// turned about its approach axis by `roll`.
  Eigen::Isometry3d targetPose(const TreeNode& n, const Eigen::Vector3d& target, double roll) const {
    Eigen::Isometry3d X_WT = graspingPose(n.X_WG, hand_.approach_G, target);
    if (roll != 0.0) {
      const Eigen::Vector3d axis = (X_WT.linear() * hand_.approach_G).normalized();
      X_WT.linear() = Eigen::AngleAxisd(roll, axis).toRotationMatrix() * X_WT.linear();
    }
    return X_WT;
  }

  /// GraspRrtOptions::hand_sweep_step: true if the hand alone, in its preshape and oriented as
  /// at X_WT, can be carried along the straight way from the node's GCP to X_WT's until it
  /// touches the object (where the approach stops) without touching an obstacle first.
  bool handSweepOpen(const TreeNode& n, const Eigen::Isometry3d& X_WT) {
    if (!(o_.hand_sweep_step > 0.0)) return true;
    const Eigen::Vector3d p = n.X_WG.translation(), d = X_WT.translation() - p;
    const Eigen::Isometry3d X_GW = framePose(world_.model(), world_.state(), hand_.gcp_frame).inverse();
    const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / o_.hand_sweep_step)));
    for (int k = 0; k <= steps; ++k) {
      Eigen::Isometry3d X_WG = X_WT;
      X_WG.translation() = p + d * (static_cast<double>(k) / steps);
      switch (world_.linksTouchMoved(hand_.links, X_WG * X_GW)) {
        case CollisionKind::Environment: return false;
        case CollisionKind::Object: return true;
        default: break;
      }
    }
    return true;
  }

  /// The learned rule's target for a node: the closest surface point if the way to it is open
  /// (corridorOpen, then handSweepOpen), else the nearest surface sample facing the node whose
  /// way is open; none if all are blocked. The hand aimed at each target is turned about its
  /// approach axis by a random angle within approach_roll: a tree node's roll is whatever the
  /// RRT gave it, and behind an obstacle the few open ways need the fingers across the gap.
  std::optional<Eigen::Isometry3d> openTarget(const TreeNode& n) {
    const Eigen::Vector3d p = n.X_WG.translation();
    std::uniform_real_distribution<double> roll(-o_.approach_roll, o_.approach_roll);
    const auto open = [&](const Eigen::Vector3d& target) -> std::optional<Eigen::Isometry3d> {
      if (!corridorOpen(p, target)) return std::nullopt;
      const Eigen::Isometry3d X_WT = targetPose(n, target, o_.approach_roll > 0.0 ? roll(rng_) : 0.0);
      if (!handSweepOpen(n, X_WT)) {
        stats_.extra["approach_hand_sweep_blocked"] += 1;
        return std::nullopt;
      }
      return X_WT;
    };
    if (auto X_WT = open(world_.closestObjectPoint(p).p_W)) return X_WT;
    std::vector<std::pair<double, int>> facing;
    for (int i = 0; i < static_cast<int>(surface_.size()); ++i)
      if (surface_[i].n.dot(p - surface_[i].p) > 0.0) facing.emplace_back((p - surface_[i].p).squaredNorm(), i);
    const std::size_t k = std::min<std::size_t>(facing.size(), static_cast<std::size_t>(std::max(o_.retarget_candidates, 0)));
    std::partial_sort(facing.begin(), facing.begin() + static_cast<std::ptrdiff_t>(k), facing.end());
    for (std::size_t i = 0; i < k; ++i)
      if (auto X_WT = open(surface_[facing[i].second].p)) {
        stats_.extra["approach_retargeted"] += 1;
        return X_WT;
      }
    return std::nullopt;
  }

  /// The node and target pose of a grasp attempt by the options' rule; node -1 when there is none.
  std::pair<int, Eigen::Isometry3d> attemptNode() {
    if (o_.approach_rule == ApproachRule::kPaper) {
      const int node = sphere_.draw(rng_);
      if (node < 0) return {-1, Eigen::Isometry3d::Identity()};
      const TreeNode& n = tree_.node(node);
      return {node, targetPose(n, world_.closestObjectPoint(n.X_WG.translation()).p_W, 0.0)};
    }
    for (int k = 0; k < std::max(o_.approach_draws, 1); ++k) {
      const int node = sphere_.drawLearned(rng_, o_.approach_floor);
      if (node < 0) break;
      if (auto X_WT = openTarget(tree_.node(node))) return {node, *X_WT};
      sphere_.record(sphere_.faceOfNode(node), 0.0, false, true);
      stats_.extra["approach_blocked_at_start"] += 1;
    }
    return {-1, Eigen::Isometry3d::Identity()};
  }

  /// One grasp attempt: node from the ApproachSphere, target pose, approach, close, score.
  /// True if the grasp is accepted.
  bool graspAttempt() {
    const auto t_start = Clock::now();
    const auto [node, X_WT] = attemptNode();
    if (node < 0) {
      // Nothing near the object yet (or nothing with an open way to it): grow the tree instead.
      extendRandomly();
      stats_.rrt_time_s += seconds(t_start, Clock::now());
      return false;
    }
    ++stats_.approach_trajectories;
    const TreeNode& n = tree_.node(node);
    const ApproachResult approach = approachTarget(*validator_, hand_.gcp_frame, n.q, X_WT, approach_);
    stats_.extra[std::string("approach_") + toString(approach.status)] += 1;
    // The approach configurations join the tree (and the ApproachSphere).
    int last = node;
    for (const auto& q : approach.path) last = addNode(q, last, true);
    const auto t_score = Clock::now();
    stats_.approach_time_s += seconds(t_start, t_score);
    // Alg. 2-3: whatever ended the approach (contact, joint limit, the target reached), the
    // last valid node is the grasping pose that gets evaluated.
    const FoundGrasp g = scoreGrasp(last);
    stats_.score_time_s += seconds(t_score, Clock::now());
    // The face learns from how close the grasp came: a candidate (force closure, or the lift
    // criterion's pass) counts whole, enough contacts without it a quarter. Contacts alone
    // would teach a face whose grasps touch the object but never hold it (measured behind the
    // board of compare_obstacle: 219 and 489 grasps with enough contacts, one in force closure).
    const int contacts = static_cast<int>(g.closing.contacts.size());
    const bool blocked = approach.status == ApproachStatus::Collision && contacts == 0;
    const double reward = g.score.candidate ? 1.0 : contacts >= o_.evaluation.min_contacts ? 0.25 : 0.0;
    sphere_.record(sphere_.faceOfNode(node), reward, g.score.candidate, blocked);
    return g.score.accepted;
  }

  /// Closes the hand at a node and scores the grasp there; keeps it as the best or the last
  /// accepted one when it is.
  FoundGrasp scoreGrasp(int node) {
    ++stats_.grasp_scores;
    FoundGrasp g;
    g.node = node;
    g.found_at_s = seconds(t0_, Clock::now());
    g.closing = closeHand(world_, hand_, validator_->fullConfiguration(tree_.node(node).q), o_.closing);
    const int contacts = static_cast<int>(g.closing.contacts.size());
    stats_.extra["contacts_total"] += contacts;
    if (contacts >= o_.evaluation.min_contacts) stats_.extra["scores_with_enough_contacts"] += 1;
    g.score = acceptance_({g.closing, [&] { return evaluator_.score(hand_, g.closing.q, g.closing.contacts); },
                           [&] { return pathPassesSolutionCheck(node); }});
    if (g.score.candidate && !armCanLift(node)) {
      g.score.candidate = g.score.accepted = false;
      stats_.extra["lift_motion_short"] += 1;
    }
    if (g.score.candidate) stats_.extra[lift() ? "lift_candidate_grasps" : "force_closure_grasps"] += 1;
    if (g.score.accepted) {
      stats_.extra["accepted_grasps"] += 1;
      last_accepted_ = g;
    }
    if (!g.score.candidate) return g;
    const bool better = best_.node < 0 || (g.score.accepted && !best_.score.accepted) ||
                        (g.score.accepted == best_.score.accepted && rank(g.score) > rank(best_.score));
    if (better) {
      best_ = g;
      stats_.quality_over_time.emplace_back(g.found_at_s, rank(g.score));
    }
    return g;
  }

  bool lift() const { return o_.evaluation.criterion == GraspCriterion::kLift; }
  /// GraspRrtOptions::lift_motion_min_rise: can the arm lift the hand from this node?
  bool armCanLift(int node) const {
    if (!lift() || !(o_.lift_motion_min_rise > 0.0)) return true;
    LiftMotionOptions lo = o_.lift_motion;
    lo.height = scene_->task.lift_height;
    const LiftMotion m = commandLift(world_.model(), scene_->X_WR, group_, {hand_.gcp_frame},
                                     validator_->fullConfiguration(tree_.node(node).q), lo);
    return m.commanded_rise >= o_.lift_motion_min_rise * lo.height;
  }
  /// What "better" means: ϱ (the paper), or the lift margin under the lift criterion (there ϱ is
  /// 0 for every grasp that holds without force closure). quality_over_time records the same.
  double rank(const GraspScore& s) const { return lift() ? s.lift_margin.value_or(0.0) : s.quality; }

  /// The tree path to `node`, edge by edge at the solution resolution.
  bool pathPassesSolutionCheck(int node) {
    const std::vector<Eigen::VectorXd> path = tree_.pathTo(node);
    for (std::size_t i = 1; i < path.size(); ++i)
      if (!solution_validator_->isEdgeValid(path[i - 1], path[i])) {
        stats_.extra["grasps_failing_solution_check"] += 1;
        return false;
      }
    return true;
  }

  /// Shortcuts found at the search resolution, the result checked at the solution's (the tree
  /// path passed it when the grasp was accepted, so a shortcut that fails falls back to it).
  std::vector<Eigen::VectorXd> prune(const std::vector<Eigen::VectorXd>& path) {
    std::mt19937_64 prune_rng(rng_());
    auto pruned = prunePathVerified(path, edgeValidator(*validator_), edgeValidator(*solution_validator_), prune_rng,
                                    o_.pruning);
    // A broken invariant, not bad input: std::logic_error, which the command line reports as an
    // internal error (exit 3).
    if (!pruned) throw std::logic_error("Grasp-RRT: an accepted path fails its own solution check");
    return *pruned;
  }

  GraspingTrajectory acceptedTrajectory() {
    if (!last_accepted_) throw Error("Grasp-RRT", "no accepted grasp yet");
    GraspingTrajectory t;
    t.path = tree_.pathTo(last_accepted_->node);
    t.prune_seed = rng_();
    t.closing = last_accepted_->closing;
    t.score = last_accepted_->score;
    t.found_at_s = last_accepted_->found_at_s;
    return t;
  }

  PlanStats stats() const {
    PlanStats s = stats_;
    s.iterations = iterations_;
    s.total_time_s = iterations_ > 0 ? seconds(t0_, Clock::now()) : 0.0;
    s.nodes = tree_.size();
    s.collision_checks = world_.checkCount();
    s.approach_sphere_counts = sphere_.filedCounts();
    s.approach_sphere_attempts = sphere_.attemptCounts();
    s.approach_sphere_successes = sphere_.successCounts();
    s.approach_sphere_blocked = sphere_.blockedCounts();
    return s;
  }

  Plan plan() {
    Plan plan;
    plan.scene = scene_->source;
    plan.planner = "grasp-rrt";
    plan.options = {{"grasp_probability", o_.grasp_probability}, {"timeout_s", o_.termination.timeout_s},
                    {"max_iterations", static_cast<double>(o_.termination.max_iterations)}, {"anytime_s", o_.anytime_s},
                    {"min_quality", o_.evaluation.min_quality}, {"min_contacts", o_.evaluation.min_contacts},
                    {"cone_sides", o_.evaluation.cone_sides}, {"edge_resolution_m", o_.edge_resolution_m},
                    {"solution_resolution_m", o_.solution_resolution_m},
                    {"extend_step", o_.extend_step}, {"sphere_radius", o_.sphere_radius},
                    {"sphere_faces", sphere_.faceCount()}, {"approach_learned", o_.approach_rule == ApproachRule::kLearned ? 1.0 : 0.0}, {"approach_max_translation", o_.approach.max_translation},
                    {"approach_max_rotation", o_.approach.max_rotation}, {"closing_step", o_.closing.step},
                    {"epsilon_ows", evaluator_.epsilonOws()}};
    if (lift()) recordLiftOptions(o_.evaluation.lift, plan.options);
    PlanArm arm;
    arm.hand = hand_.name;
    arm.group = group_.name;
    arm.joint_names = jointNames(scene_->robot->model, group_);
    if (best_.node >= 0 && best_.score.accepted) {
      plan.status = PlanStatus::kSuccess;
      arm.path = tree_.pathTo(best_.node);
      const auto t_prune = Clock::now();
      arm.pruned_path = prune(arm.path);
      stats_.extra["pruning_time_s"] = seconds(t_prune, Clock::now());
      arm.grasp = recordGrasp(scene_->robot->model, hand_, hand_.preshapes[preshape_].name, best_.closing, best_.score);
      arm.grasp.lift_margin = best_.score.lift_margin;
    } else {
      plan.status = PlanStatus::kTimeout;
      arm.grasp.hand = hand_.name;
    }
    setSingleArm(plan, std::move(arm));
    // The total includes the final pruning, as the baselines' motion planning includes theirs.
    plan.stats = stats();
    if (o_.record_search) {
      search_.sphere_centre = sphere_.centre();
      search_.sphere_subdivisions = o_.sphere_subdivisions;
      plan.search = search_;
    }
    return plan;
  }

  std::shared_ptr<const Scene> scene_;
  GraspRrtOptions o_;
  GraspAcceptance acceptance_;
  const HandSpec& hand_;
  JointGroup group_;
  int preshape_;
  CollisionWorld world_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> u01_{0.0, 1.0};
  Tree tree_;
  ApproachSphere sphere_;
  GraspEvaluator evaluator_;
  ApproachOptions approach_;  ///< the options' approach, inertia-weighted under the learned rule
  std::unique_ptr<MotionValidator> validator_, solution_validator_;
  Eigen::VectorXd q0_, lower_, upper_;
  Clock::time_point t0_ = Clock::now();
  long iterations_ = 0;
  FoundGrasp best_;
  std::optional<FoundGrasp> last_accepted_;
  PlanStats stats_;
  PlanSearch search_;
  std::vector<SurfacePoint> surface_;  // the learned rule's candidate targets (world frame)
};

GraspScore acceptEvaluatedGraspOnACheckedPath(const GraspUnderTest& grasp) {
  GraspScore score = grasp.evaluate();
  if (!score.candidate) score.accepted = false;
  if (score.accepted && !grasp.tree_path_passes()) score.accepted = false;
  return score;
}

GraspRrt::GraspRrt(std::shared_ptr<const Scene> scene, const GraspRrtOptions& options, std::uint64_t seed,
                   GraspAcceptance acceptance)
    : impl_(std::make_unique<Impl>(std::move(scene), options, seed, std::move(acceptance))) {}
GraspRrt::~GraspRrt() = default;
bool GraspRrt::step() { return impl_->step(); }
GraspingTrajectory GraspRrt::acceptedTrajectory() { return impl_->acceptedTrajectory(); }
long GraspRrt::iterations() const { return impl_->iterations_; }
Plan GraspRrt::plan() { return impl_->plan(); }
const HandSpec& GraspRrt::hand() const { return impl_->hand_; }
const JointGroup& GraspRrt::group() const { return impl_->group_; }
const std::string& GraspRrt::preshapeName() const { return impl_->hand_.preshapes[impl_->preshape_].name; }
const Eigen::VectorXd& GraspRrt::startConfiguration() const { return impl_->q0_; }
PlanStats GraspRrt::stats() const { return impl_->stats(); }

const char* toString(ApproachRule rule) {
  switch (rule) {
    case ApproachRule::kPaper: return "paper";
    case ApproachRule::kLearned: return "learned";
  }
  return "?";
}

ApproachRule approachRuleFromName(const std::string& name, const std::string& where) {
  for (ApproachRule r : {ApproachRule::kPaper, ApproachRule::kLearned})
    if (name == toString(r)) return r;
  throw Error(where, "unknown approach rule '" + name + "' (paper, learned)");
}

Termination GraspRrtOptions::searchTermination() const {
  Termination t = termination;
  if (anytime_s > 0.0) t.timeout_s = anytime_s;
  return t;
}

void GraspRrtOptions::validate() const {
  requireSeconds("anytime_s", anytime_s, kMaxPlanningSeconds);
  searchTermination().validate();
  if (!(evaluation.min_quality >= 0.0) || !std::isfinite(evaluation.min_quality))
    throw Error("evaluation.min_quality", "must be a finite number >= 0");
  if (!(evaluation.lift.min_margin > 0.0) || !std::isfinite(evaluation.lift.min_margin))
    throw Error("evaluation.lift.min_margin", "must be a finite number > 0");
  if (!(grasp_probability > 0.0 && grasp_probability <= 1.0)) throw Error("grasp_probability", "must lie in (0, 1]");
  if (evaluation.min_contacts < 2) throw Error("evaluation.min_contacts", "must be at least 2");
  requireInRange("edge_resolution_m", edge_resolution_m, 1e-4, 1.0);
  requireInRange("solution_resolution_m", solution_resolution_m, 1e-4, 1.0);
  requireInRange("approach_floor", approach_floor, 0.0, 1.0);
  requireInRange("approach_roll", approach_roll, 0.0, M_PI);
  if (approach_draws < 1) throw Error("approach_draws", "must be at least 1");
  requireInRange("corridor_half_width", corridor_half_width, 0.0, 0.5);
  requireInRange("corridor_standoff", corridor_standoff, 0.0, 0.5);
  if (surface_samples < 0 || surface_samples > 100000) throw Error("surface_samples", "must lie in [0, 100000]");
  if (retarget_candidates < 0) throw Error("retarget_candidates", "must be >= 0");
  requireInRange("hand_sweep_step", hand_sweep_step, 0.0, 0.5);
}

Plan planGraspRrt(std::shared_ptr<const Scene> scene, const GraspRrtOptions& options, std::uint64_t seed) {
  options.validate();
  GraspRrt search(std::move(scene), options, seed);
  const bool anytime = options.anytime_s > 0.0;
  const TerminationClock clock(options.searchTermination());
  while (!clock.exhausted(search.iterations())) {
    if (search.step() && !anytime) break;
  }
  Plan plan = search.plan();
  plan.seed = seed;
  return plan;
}

}  // namespace graspsim
