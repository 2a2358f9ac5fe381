#include "planners/grasp_rrt.h"

#include <chrono>

#include "collision/collision_world.h"
#include "core/error.h"
#include "grasp/approach_sphere.h"
#include "motion/motion_validator.h"
#include "motion/tree.h"

namespace graspsim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// ε′ depends only on the object mesh and the wrench parameters: compute it once per process.
OwsCache& sharedOwsCache() {
  static OwsCache cache;
  return cache;
}

/// A grasp found during the search.
struct FoundGrasp {
  int node = -1;
  HandClosingResult closing;
  GraspScore score;
};

class GraspRrtSearch {
 public:
  GraspRrtSearch(std::shared_ptr<const Scene> scene, const GraspRrtOptions& o, std::uint64_t seed)
      : scene_(std::move(scene)),
        o_(o),
        hand_(scene_->robot->requireHand(o.hand.empty() ? scene_->task.hands.front() : o.hand, "--hand")),
        group_(o.group.empty() ? scene_->groupForHand(hand_.name) : scene_->robot->requireGroup(o.group, "--group")),
        world_(scene_),
        rng_(seed),
        tree_(group_.size()),
        sphere_(scene_->object.X_WO * scene_->object.com_O, o.sphere_radius, o.sphere_subdivisions),
        evaluator_(*scene_, o.evaluation, sharedOwsCache()) {
    // Start: the scene's start with the hand in its preshape.
    Eigen::VectorXd q0 = scene_->q_start;
    applyPreshape(hand_, preshapeIndex(), q0);
    const CollisionReport start = world_.check(q0);
    if (!start.valid) throw Error(scene_->source, "start configuration is invalid: " + start.describe());
    validator_ = std::make_unique<MotionValidator>(world_, group_, o.edge_resolution_m);
    lower_ = group_.gather(scene_->robot->model.lowerLimits());
    upper_ = group_.gather(scene_->robot->model.upperLimits());
    addNode(group_.gather(q0), -1, false);
  }

  Plan run() {
    const auto t0 = Clock::now();
    const bool anytime = o_.anytime_s > 0.0;
    const double budget = anytime ? o_.anytime_s : o_.timeout_s;
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    long iteration = 0;
    for (;; ++iteration) {
      if (o_.max_iterations > 0 && iteration >= o_.max_iterations) break;
      if (budget > 0.0 && seconds(t0, Clock::now()) >= budget) break;
      if (u01(rng_) < o_.grasp_probability) {
        graspAttempt(t0);
        if (best_.score.accepted && !anytime) break;
      } else {
        const auto t = Clock::now();
        extendRandomly();
        stats_.rrt_time_s += seconds(t, Clock::now());
      }
    }
    stats_.iterations = iteration;
    return buildPlan(seconds(t0, Clock::now()));
  }

 private:
  int preshapeIndex() const {
    if (o_.preshape.empty()) return 0;
    for (std::size_t i = 0; i < hand_.preshapes.size(); ++i)
      if (hand_.preshapes[i].name == o_.preshape) return static_cast<int>(i);
    throw Error("--preshape", "hand '" + hand_.name + "' has no preshape '" + o_.preshape + "'");
  }

  /// Adds a node and files it in the ApproachSphere by its GCP position.
  int addNode(const Eigen::VectorXd& q, int parent, bool approach_edge) {
    RobotState s;
    s.q = validator_->fullConfiguration(q);
    updateKinematics(scene_->robot->model, scene_->X_WR, s);
    const Eigen::Isometry3d X_WG = framePose(scene_->robot->model, s, hand_.gcp_frame);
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

  /// One grasp attempt: node from the ApproachSphere, target pose, approach, close, score.
  void graspAttempt(Clock::time_point t0) {
    const auto t_start = Clock::now();
    const int node = sphere_.draw(rng_);
    if (node < 0) {
      // Nothing near the object yet: grow the tree instead.
      extendRandomly();
      stats_.rrt_time_s += seconds(t_start, Clock::now());
      return;
    }
    ++stats_.approach_trajectories;
    const TreeNode& n = tree_.node(node);
    const auto surface = world_.closestObjectPoint(n.X_WG.translation());
    const Eigen::Isometry3d X_WT = graspingPose(n.X_WG, hand_.approach_G, surface.p_W);
    const ApproachResult approach = approachTarget(*validator_, hand_.gcp_frame, n.q, X_WT, o_.approach);
    stats_.extra[std::string("approach_") + toString(approach.status)] += 1;
    // The approach configurations join the tree (and the ApproachSphere).
    int last = node;
    for (const auto& q : approach.path) last = addNode(q, last, true);
    const auto t_score = Clock::now();
    stats_.approach_time_s += seconds(t_start, t_score);
    // Alg. 2-3: whatever ended the approach (contact, joint limit, the target reached), the
    // last valid node is the grasping pose that gets evaluated.
    scoreGrasp(last, t0);
    stats_.score_time_s += seconds(t_score, Clock::now());
  }

  void scoreGrasp(int node, Clock::time_point t0) {
    ++stats_.grasp_scores;
    FoundGrasp g;
    g.node = node;
    g.closing = closeHand(world_, hand_, validator_->fullConfiguration(tree_.node(node).q), o_.closing);
    g.score = evaluator_.score(g.closing.contacts);
    stats_.extra["contacts_total"] += g.score.contacts;
    if (g.score.contacts >= o_.evaluation.min_contacts) stats_.extra["scores_with_enough_contacts"] += 1;
    if (!g.score.force_closure) return;
    stats_.extra["force_closure_grasps"] += 1;
    const bool better = best_.node < 0 || (g.score.accepted && !best_.score.accepted) ||
                        (g.score.accepted == best_.score.accepted && g.score.quality > best_.score.quality);
    if (better) {
      best_ = g;
      stats_.quality_over_time.emplace_back(seconds(t0, Clock::now()), g.score.quality);
    }
  }

  Plan buildPlan(double total_time) {
    Plan plan;
    plan.scene = scene_->source;
    plan.planner = "grasp-rrt";
    plan.options = {{"grasp_probability", o_.grasp_probability}, {"timeout_s", o_.timeout_s},
                    {"max_iterations", static_cast<double>(o_.max_iterations)}, {"anytime_s", o_.anytime_s},
                    {"min_quality", o_.evaluation.min_quality}, {"min_contacts", o_.evaluation.min_contacts},
                    {"cone_sides", o_.evaluation.cone_sides}, {"edge_resolution_m", o_.edge_resolution_m},
                    {"extend_step", o_.extend_step}, {"sphere_radius", o_.sphere_radius},
                    {"sphere_faces", sphere_.faceCount()}, {"approach_max_translation", o_.approach.max_translation},
                    {"approach_max_rotation", o_.approach.max_rotation}, {"closing_step", o_.closing.step},
                    {"epsilon_ows", evaluator_.epsilonOws()}};
    PlanArm arm;
    arm.hand = hand_.name;
    arm.group = group_.name;
    for (int j : group_.joints) arm.joint_names.push_back(scene_->robot->model.joints[j].name);
    const RobotModel& m = scene_->robot->model;
    if (best_.node >= 0 && best_.score.accepted) {
      plan.status = "success";
      arm.path = tree_.pathTo(best_.node);
      std::mt19937_64 prune_rng(rng_());
      arm.pruned_path = prunePath(arm.path, [this](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
        return validator_->isEdgeValid(a, b);
      }, prune_rng, o_.pruning);
      PlanGrasp& g = arm.grasp;
      g.hand = hand_.name;
      g.preshape = hand_.preshapes[preshapeIndex()].name;
      for (int qi : hand_.fingerQIndices()) g.hand_joint_values[m.joints[m.q_joints[qi]].name] = best_.closing.q[qi];
      for (const auto& c : best_.closing.contacts) g.contacts.push_back({c.p_W, c.n_W, m.links[c.link].name});
      g.epsilon = best_.score.epsilon;
      g.quality = best_.score.quality;
      g.force_closure = best_.score.force_closure;
    } else {
      plan.status = "timeout";
      arm.grasp.hand = hand_.name;
    }
    plan.grasp = arm.grasp;
    plan.arms.push_back(arm);
    stats_.total_time_s = total_time;
    stats_.nodes = tree_.size();
    stats_.collision_checks = world_.checkCount();
    stats_.approach_sphere_counts = sphere_.filedCounts();
    plan.stats = stats_;
    if (o_.record_search) {
      search_.sphere_centre = sphere_.centre();
      search_.sphere_subdivisions = o_.sphere_subdivisions;
      plan.search = search_;
    }
    return plan;
  }

  std::shared_ptr<const Scene> scene_;
  GraspRrtOptions o_;
  const HandSpec& hand_;
  JointGroup group_;
  CollisionWorld world_;
  std::mt19937_64 rng_;
  Tree tree_;
  ApproachSphere sphere_;
  GraspEvaluator evaluator_;
  std::unique_ptr<MotionValidator> validator_;
  Eigen::VectorXd lower_, upper_;
  FoundGrasp best_;
  PlanStats stats_;
  PlanSearch search_;
};

}  // namespace

Plan planGraspRrt(std::shared_ptr<const Scene> scene, const GraspRrtOptions& options, std::uint64_t seed) {
  GraspRrtSearch search(std::move(scene), options, seed);
  return search.run();
}

}  // namespace graspsim
