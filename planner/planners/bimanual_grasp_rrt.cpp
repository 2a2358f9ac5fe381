#include "planners/bimanual_grasp_rrt.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>

#include "collision/collision_world.h"
#include "core/arguments.h"
#include "core/error.h"
#include "motion/motion_validator.h"
#include "motion/path_pruning.h"
#include "motion/simultaneous_motion.h"
#include "planners/plan_record.h"

namespace graspsim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// Grasping trajectories from the side threads to the main loop, plus the end of each thread
/// (and the first error one of them hit).
class TrajectoryQueue {
 public:
  void push(int side, GraspingTrajectory t) {
    {
      std::lock_guard lock(mutex_);
      items_.emplace_back(side, std::move(t));
    }
    ready_.notify_one();
  }
  void finish(int /*side*/, std::exception_ptr error) {
    {
      std::lock_guard lock(mutex_);
      ++finished_;
      if (error && !error_) error_ = error;
    }
    ready_.notify_one();
  }
  enum class Wait { kItem, kTimeout, kAllFinished };
  /// Waits until an item is there, every side has finished (and nothing is left), or `deadline`.
  Wait pop(int sides, std::optional<Clock::time_point> deadline, std::pair<int, GraspingTrajectory>& out) {
    std::unique_lock lock(mutex_);
    auto done = [&] { return !items_.empty() || finished_ == sides || error_; };
    if (deadline) {
      if (!ready_.wait_until(lock, *deadline, done)) return Wait::kTimeout;
    } else {
      ready_.wait(lock, done);
    }
    if (error_) std::rethrow_exception(error_);
    if (items_.empty()) return Wait::kAllFinished;
    out = std::move(items_.front());
    items_.pop_front();
    return Wait::kItem;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::pair<int, GraspingTrajectory>> items_;
  int finished_ = 0;
  std::exception_ptr error_;
};

struct StoredTrajectory {
  GraspingTrajectory trajectory;
  HandGrasp grasp;
  enum class Path { kUnchecked, kValid, kInvalid } path = Path::kUnchecked;  ///< at the solution resolution
};

/// Alg. 4's main loop state: the stored trajectories of both sides and the pair checks.
class PairFinder {
 public:
  PairFinder(std::shared_ptr<const Scene> scene, const std::array<const GraspRrt*, 2>& sides,
             const BiGraspEvaluationOptions& evaluation, double resolution, double search_resolution,
             double solution_resolution, const PruningOptions& pruning)
      : sides_(sides), evaluator_(*scene, evaluation, sharedOwsCache()), world_(scene), resolution_(resolution),
        pruning_(pruning) {
    // Both hands in their preshapes, the arms at the start.
    q_base_ = scene->q_start;
    for (const GraspRrt* s : sides) {
      for (int qi : s->hand().fingerQIndices()) q_base_[qi] = s->startConfiguration()[qi];
    }
    const CollisionReport start = world_.check(q_base_);
    if (!start.valid)
      throw Error(scene->source, "start configuration with both hands in their preshapes is invalid: " + start.describe());
    // One arm moving, the other at the start: the side searches' own check of their paths.
    for (int k = 0; k < 2; ++k) {
      coarse_[k] = std::make_unique<MotionValidator>(world_, sides[k]->group(), q_base_, search_resolution);
      fine_[k] = std::make_unique<MotionValidator>(world_, sides[k]->group(), q_base_, solution_resolution);
    }
  }

  /// Stores a new trajectory of `side` and pairs it with the other side's; returns the pair
  /// (indices into stored(0), stored(1)) that passes, if one does. Pairing stops when the
  /// clock runs out: with hundreds of stored trajectories one call can otherwise outlast the
  /// whole budget.
  std::optional<std::array<std::size_t, 2>> add(int side, GraspingTrajectory t, const TerminationClock& clock) {
    const auto t_start = Clock::now();
    StoredTrajectory s{std::move(t), {}};
    s.grasp = evaluator_.scoreHand(sides_[static_cast<std::size_t>(side)]->hand(), s.trajectory.closing.q,
                                   s.trajectory.closing.contacts);
    stored_[side].push_back(std::move(s));
    std::optional<std::array<std::size_t, 2>> found;
    const int other = 1 - side;
    for (std::size_t j = 0; j < stored_[other].size() && !found && !clock.outOfTime(); ++j) {
      if (stored_[other][j].path == StoredTrajectory::Path::kInvalid) continue;
      std::array<std::size_t, 2> pair;
      pair[side] = stored_[side].size() - 1;
      pair[other] = j;
      ++pairs_evaluated_;
      const BiGraspScore score = evaluator_.evaluate(stored_[0][pair[0]].grasp, stored_[1][pair[1]].grasp);
      extra_[std::string("pairs_") + toString(score.verdict)] += 1;
      if (!score.accepted()) continue;
      if (!pathChecked(side, pair[side])) break;  // the new trajectory itself fails: pairs with nothing
      if (!pathChecked(other, j)) continue;
      if (!armsClear(pair)) {
        extra_["pairs_arm_collision"] += 1;
        continue;
      }
      found = pair;
      score_ = score;
    }
    pair_time_s_ += seconds(t_start, Clock::now());
    return found;
  }

  const StoredTrajectory& stored(int side, std::size_t i) const { return stored_[side][i]; }
  std::size_t storedCount(int side) const { return stored_[side].size(); }
  const BiGraspScore& acceptedScore() const { return score_; }
  const BiGraspEvaluator& evaluator() const { return evaluator_; }

  void addStats(PlanStats& s) const {
    for (const auto& [k, v] : extra_) s.extra[k] += v;
    s.extra["pairs_evaluated"] += static_cast<double>(pairs_evaluated_);
    s.extra["pair_time_s"] += pair_time_s_;
    s.extra["pair_collision_checks"] += static_cast<double>(world_.checkCount());
    s.collision_checks += world_.checkCount();
  }

 private:
  /// No collision along both pruned paths moving together, nor with both hands closed at the end.
  bool armsClear(const std::array<std::size_t, 2>& pair) {
    std::vector<ArmMotion> arms;
    for (int k = 0; k < 2; ++k) arms.push_back({&sides_[k]->group(), stored_[k][pair[k]].trajectory.pruned_path});
    if (!checkSimultaneousMotion(world_, q_base_, arms, resolution_).valid) return false;
    // The two-handed grasp: arms at their ends, both hands closed. The fingers touch the object
    // by construction (each side checked its own hand there); everything else is checked.
    Eigen::VectorXd q = q_base_;
    for (int k = 0; k < 2; ++k) {
      const GraspRrt& s = *sides_[k];
      s.group().scatter(arms[k].path.back(), q);
      for (int qi : s.hand().fingerQIndices()) q[qi] = stored_[k][pair[k]].trajectory.closing.q[qi];
    }
    CheckFilter filter;
    filter.object = false;
    return world_.check(q, filter).valid;
  }

  /// The tree path pruned and checked at the solution resolution, on first use: that costs more
  /// than the search step that found the trajectory, and only trajectories that pass
  /// BiGraspEvaluation with a partner need it.
  bool pathChecked(int side, std::size_t i) {
    StoredTrajectory& st = stored_[side][i];
    if (st.path == StoredTrajectory::Path::kUnchecked) {
      GraspingTrajectory& t = st.trajectory;
      std::mt19937_64 rng(t.prune_seed);
      auto pruned = prunePathVerified(t.path, edgeValidator(*coarse_[side]), edgeValidator(*fine_[side]), rng, pruning_);
      st.path = pruned ? StoredTrajectory::Path::kValid : StoredTrajectory::Path::kInvalid;
      if (pruned) {
        t.pruned_path = std::move(*pruned);
      } else {
        extra_["trajectories_failing_solution_check"] += 1;
      }
    }
    return st.path == StoredTrajectory::Path::kValid;
  }

  std::array<const GraspRrt*, 2> sides_;
  BiGraspEvaluator evaluator_;
  CollisionWorld world_;
  double resolution_;
  PruningOptions pruning_;
  std::array<std::unique_ptr<MotionValidator>, 2> coarse_, fine_;  // per side: search and solution resolution
  Eigen::VectorXd q_base_;
  std::array<std::vector<StoredTrajectory>, 2> stored_;
  BiGraspScore score_;
  long pairs_evaluated_ = 0;
  double pair_time_s_ = 0.0;
  std::map<std::string, double> extra_;
};

void sumStats(PlanStats& total, const PlanStats& s) {
  total.rrt_time_s += s.rrt_time_s;
  total.approach_time_s += s.approach_time_s;
  total.score_time_s += s.score_time_s;
  total.nodes += s.nodes;
  total.collision_checks += s.collision_checks;
  total.approach_trajectories += s.approach_trajectories;
  total.grasp_scores += s.grasp_scores;
  total.iterations += s.iterations;
  for (const auto& [k, v] : s.extra) total.extra[k] += v;
}

/// The sides' searches as one source of grasping trajectories for Alg. 4's loop: next() gives
/// the next trajectory either side accepts, or nothing when the searches are over. Two ways to
/// run them, one pairing loop (pairUp) for both.
using SideTrajectory = std::pair<int, GraspingTrajectory>;
using Sides = std::array<std::unique_ptr<GraspRrt>, 2>;

/// Both searches stepped in turn on the calling thread, one iteration each: with an iteration
/// budget the same seed gives the same trajectories in the same order.
class InterleavedSides {
 public:
  InterleavedSides(Sides& sides, const TerminationClock& clock) : sides_(sides), clock_(clock) {}

  std::optional<SideTrajectory> next() {
    while (!(done(0) && done(1)) && !clock_.outOfTime()) {
      const int k = turn_;
      turn_ = 1 - turn_;
      GraspRrt& s = *sides_[static_cast<std::size_t>(k)];
      if (!done(k) && s.step()) return SideTrajectory{k, s.acceptedTrajectory()};
    }
    return std::nullopt;
  }

 private:
  bool done(int k) const { return clock_.iterationsDone(sides_[static_cast<std::size_t>(k)]->iterations()); }
  Sides& sides_;
  const TerminationClock& clock_;
  int turn_ = 0;
};

/// Each search on its own thread, handing its trajectories over through a queue; which pair is
/// found first depends on timing. The threads stop and are joined when this is destroyed (also
/// when the pairing loop throws), before anyone reads the searches again.
class ThreadedSides {
 public:
  ThreadedSides(Sides& sides, const TerminationClock& clock) : clock_(clock) {
    for (int k = 0; k < 2; ++k) {
      threads_[static_cast<std::size_t>(k)] = std::jthread([this, &sides, k](std::stop_token stop) {
        std::exception_ptr error;
        try {
          GraspRrt& s = *sides[static_cast<std::size_t>(k)];
          while (!stop.stop_requested() && !clock_.stopRequested() && !clock_.iterationsDone(s.iterations()))
            if (s.step()) queue_.push(k, s.acceptedTrajectory());
        } catch (...) {
          error = std::current_exception();
        }
        queue_.finish(k, error);
      });
    }
  }

  std::optional<SideTrajectory> next() {
    SideTrajectory item;
    if (queue_.pop(2, clock_.deadline(), item) != TrajectoryQueue::Wait::kItem) return std::nullopt;
    return item;
  }

 private:
  const TerminationClock& clock_;
  TrajectoryQueue queue_;  // before the threads: it outlives them
  std::array<std::jthread, 2> threads_;
};

/// Alg. 4's main loop: each new trajectory is paired with the other side's stored ones until a
/// pair passes (indices into finder.stored), the sides have no more, or the clock runs out (the
/// threaded sides' queue may still hold trajectories then: they are dropped, not paired late).
template <class Source>
std::optional<std::array<std::size_t, 2>> pairUp(Source& source, PairFinder& finder, const TerminationClock& clock) {
  while (!clock.outOfTime()) {
    auto item = source.next();
    if (!item) break;
    if (auto pair = finder.add(item->first, std::move(item->second), clock)) return pair;
  }
  return std::nullopt;
}

/// The two hands: the options', else the scene task's.
std::array<std::string, 2> bimanualHands(const Scene& scene, const BimanualGraspRrtOptions& o) {
  std::array<std::string, 2> hands = o.hands;
  for (int k = 0; k < 2; ++k) {
    if (!hands[k].empty()) continue;
    if (!isBimanualTask(scene)) throw Error(scene.source, "task.hands: the bimanual planner needs two hands");
    hands[k] = scene.task.hands[static_cast<std::size_t>(k)];
  }
  if (hands[0] == hands[1])
    throw Error("hands", "the bimanual planner needs two different hands, got '" + hands[0] + "' twice");
  return hands;
}

/// How a side scores a hand alone: n_contact contacts and, if asked, force closure with any ϱ;
/// the pair is judged by its union (BiGraspEvaluation).
GraspEvaluationOptions sideEvaluation(const BiGraspEvaluationOptions& pair) {
  GraspEvaluationOptions e;
  e.min_contacts = pair.min_contacts_per_hand;
  e.min_quality = 0.0;
  e.cone_sides = pair.cone_sides;
  e.ows_samples = pair.ows_samples;
  e.criterion = GraspCriterion::kForceClosure;
  e.lift = pair.lift;
  return e;
}

/// A side accepts a grasp with n_contact contacts on the object (or, with
/// single_hand_force_closure, a force-closure grasp) without checking its tree path: the
/// PairFinder checks the few trajectories that pair up.
GraspAcceptance sideAcceptance(const BiGraspEvaluationOptions& pair) {
  if (pair.single_hand_force_closure)
    return [](const GraspUnderTest& g) {
      GraspScore s = g.evaluate();
      if (!s.candidate) s.accepted = false;
      return s;
    };
  return [n = pair.min_contacts_per_hand](const GraspUnderTest& g) {
    GraspScore s;
    s.contacts = static_cast<int>(g.closing.contacts.size());
    s.accepted = s.contacts >= n;
    return s;
  };
}

Plan bimanualPlan(const Scene& scene, const BimanualGraspRrtOptions& o, const BiGraspEvaluationOptions& evaluation,
                  std::uint64_t seed, const Sides& sides, const PairFinder& finder,
                  const std::optional<std::array<std::size_t, 2>>& pair, double total_time) {
  Plan plan;
  plan.scene = scene.source;
  plan.planner = "bimanual-grasp-rrt";
  plan.seed = seed;
  const GraspRrtOptions& so = o.side;
  plan.options = {{"grasp_probability", so.grasp_probability}, {"timeout_s", o.termination.timeout_s},
                  {"max_iterations", static_cast<double>(o.termination.max_iterations)},
                  {"deterministic", o.deterministic ? 1.0 : 0.0},
                  {"min_quality", evaluation.min_quality}, {"min_contacts_per_hand", evaluation.min_contacts_per_hand},
                  {"single_hand_force_closure", evaluation.single_hand_force_closure ? 1.0 : 0.0},
                  {"cone_sides", evaluation.cone_sides}, {"edge_resolution_m", so.edge_resolution_m},
                  {"pair_resolution_m", o.pair_resolution_m}, {"extend_step", so.extend_step},
                  {"sphere_radius", so.sphere_radius}, {"approach_max_translation", so.approach.max_translation},
                  {"approach_max_rotation", so.approach.max_rotation}, {"closing_step", so.closing.step},
                  {"epsilon_ows", finder.evaluator().epsilonOws()}};
  if (evaluation.criterion == GraspCriterion::kLift) recordLiftOptions(evaluation.lift, plan.options);
  const RobotModel& m = scene.robot->model;
  plan.status = pair ? PlanStatus::kSuccess : PlanStatus::kTimeout;
  plan.grasp.hand = "both";
  for (int k = 0; k < 2; ++k) {
    const GraspRrt& s = *sides[static_cast<std::size_t>(k)];
    PlanArm arm;
    arm.hand = s.hand().name;
    arm.group = s.group().name;
    arm.joint_names = jointNames(m, s.group());
    arm.grasp.hand = s.hand().name;
    if (pair) {
      const StoredTrajectory& st = finder.stored(k, (*pair)[static_cast<std::size_t>(k)]);
      arm.path = st.trajectory.path;
      arm.pruned_path = st.trajectory.pruned_path;
      // The hand's own wrench-space figures, for the record.
      arm.grasp = recordGrasp(m, s.hand(), s.preshapeName(), st.trajectory.closing,
                              finder.evaluator().score(st.trajectory.closing.contacts));
      plan.grasp.hand_joint_values.insert(arm.grasp.hand_joint_values.begin(), arm.grasp.hand_joint_values.end());
      plan.grasp.contacts.insert(plan.grasp.contacts.end(), arm.grasp.contacts.begin(), arm.grasp.contacts.end());
    }
    plan.arms.push_back(std::move(arm));
    PlanStats side = s.stats();
    side.extra["trajectories"] = static_cast<double>(finder.storedCount(k));
    plan.hand_stats[s.hand().name] = side;
    sumStats(plan.stats, side);
  }
  if (pair) {
    const GraspScore& c = finder.acceptedScore().combined;
    plan.grasp.epsilon = c.epsilon;
    plan.grasp.quality = c.quality;
    plan.grasp.force_closure = c.force_closure;
    plan.grasp.lift_margin = c.lift_margin;
    plan.stats.quality_over_time.emplace_back(total_time, c.lift_margin ? *c.lift_margin : c.quality);
  }
  finder.addStats(plan.stats);
  plan.stats.total_time_s = total_time;
  return plan;
}

}  // namespace

bool isBimanualTask(const Scene& scene) { return scene.task.hands.size() == 2; }

void BimanualGraspRrtOptions::validate() const {
  termination.validate();
  if (evaluation.min_contacts_per_hand < 0)
    throw Error("evaluation.min_contacts_per_hand", "must be >= 0 (0: the number of fingers)");
  requireInRange("pair_resolution_m", pair_resolution_m, 1e-4, 1.0);
}

Plan planBimanualGraspRrt(std::shared_ptr<const Scene> scene, const BimanualGraspRrtOptions& o, std::uint64_t seed) {
  o.validate();
  const std::array<std::string, 2> hands = bimanualHands(*scene, o);
  BiGraspEvaluationOptions evaluation = o.evaluation;
  if (evaluation.min_contacts_per_hand <= 0) {
    const std::size_t a = scene->robot->requireHand(hands[0], "hands").fingers.size();
    const std::size_t b = scene->robot->requireHand(hands[1], "hands").fingers.size();
    evaluation.min_contacts_per_hand = static_cast<int>(std::min(a, b));
  }

  // The two searches, each with its own random stream derived from the run seed.
  std::mt19937_64 seeder(seed);
  Sides sides;
  for (int k = 0; k < 2; ++k) {
    GraspRrtOptions so = o.side;
    so.hand = hands[k];
    so.group = o.groups[k];
    so.record_search = false;
    so.evaluation = sideEvaluation(evaluation);
    sides[static_cast<std::size_t>(k)] = std::make_unique<GraspRrt>(scene, so, seeder(), sideAcceptance(evaluation));
  }
  for (int a : sides[0]->group().q_indices)
    for (int b : sides[1]->group().q_indices)
      if (a == b)
        throw Error("groups", "groups " + sides[0]->group().name + " and " + sides[1]->group().name +
                                  " share joints: the bimanual planner needs independent arms");
  PairFinder finder(scene, {sides[0].get(), sides[1].get()}, evaluation, o.pair_resolution_m,
                    o.side.edge_resolution_m, o.side.solution_resolution_m, o.side.pruning);

  const TerminationClock clock(o.termination);
  std::optional<std::array<std::size_t, 2>> pair;
  if (o.deterministic) {
    InterleavedSides source(sides, clock);
    pair = pairUp(source, finder, clock);
  } else {
    ThreadedSides source(sides, clock);
    pair = pairUp(source, finder, clock);
  }  // threads joined: the searches are idle from here on
  return bimanualPlan(*scene, o, evaluation, seed, sides, finder, pair, clock.elapsedSeconds());
}

}  // namespace graspsim
