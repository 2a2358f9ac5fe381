#pragma once
// What the classical baselines (stepwise "RRT" and IK-RRT) share: their options, the set-up
// (hand, group, collision world, validator and grasp evaluator built the way Grasp-RRT builds
// them), turning a planned grasp into a goal configuration (reachability filter, IK, then the
// hand closed and scored on the robot there), and the Plan they return.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "core/termination.h"
#include "grasp/grasp_evaluation.h"
#include "grasp/grasp_planner.h"
#include "grasp/hand_closing.h"
#include "motion/ik.h"
#include "motion/motion_validator.h"
#include "motion/path_pruning.h"
#include "motion/reachability.h"
#include "motion/rrt_connect.h"
#include "plan/plan.h"
#include "scene/scene.h"

namespace graspsim {

struct BaselineOptions {
  std::string hand;                 ///< "" = the scene task's (first) hand
  std::string group;                ///< "" = the scene's group for that hand
  std::string preshape;             ///< "" = the hand's default preshape
  /// The time-out covers the whole query, grasp planning included; the iteration budget counts
  /// RRT iterations.
  Termination termination;
  double edge_resolution_m = 0.01;  ///< as Grasp-RRT
  /// As Grasp-RRT: the returned path is checked at this resolution (graspsim validate's), and a
  /// path that fails it is not returned; the search goes on.
  double solution_resolution_m = 0.002;
  /// Grasps planned per query (no grasp data exists beforehand), unless `grasps` is given.
  GraspPlannerOptions grasp_planner;
  std::shared_ptr<const GraspSet> grasps;               ///< offline grasp set: skips grasp planning
  std::shared_ptr<const ReachabilityMap> reachability;  ///< filter before IK (none: every grasp is tried)
  IkOptions ik;
  RrtConnectOptions rrt;        ///< extension steps (its termination is what is left of the above)
  double ik_probability = 0.1;  ///< IK-RRT: chance per iteration of sampling the goal region
  HandClosingOptions closing;
  GraspEvaluationOptions evaluation;
  PruningOptions pruning;

  /// Throws Error naming the field: the termination, edge_resolution_m or solution_resolution_m
  /// not positive, ik_probability outside (0, 1], grasp_planner.count below 1. The grasp set and
  /// the reachability map are checked against the scene when the query starts.
  void validate() const;
};

/// A goal derived from a planned grasp.
struct GraspGoal {
  int grasp = -1;             ///< index in the grasp set
  Eigen::VectorXd q;          ///< group configuration, hand in the preshape
  HandClosingResult closing;  ///< the hand closed on the robot there
  GraspScore score;
};

class BaselineContext {
 public:
  using Clock = std::chrono::steady_clock;
  BaselineContext(std::shared_ptr<const Scene> scene, const BaselineOptions& options, std::uint64_t seed);

  /// The grasp set: the given one, or planned now (timed as grasp planning).
  void obtainGrasps();
  /// Indices of grasps that pass the reachability filter (all without a map).
  std::vector<int> reachableGrasps() const;
  /// IK for grasp i from q_seed, then closes and scores the hand on the robot; nullopt-like
  /// result (grasp -1) when IK fails or the grasp is not accepted there.
  GraspGoal goalFor(int grasp, const Eigen::VectorXd& q_seed, const IkOptions& ik);
  static double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }

  /// A found path pruned (shortcuts at the search resolution) and checked at the solution
  /// resolution (callers time it as motion planning); nullopt (and counted in
  /// stats.extra["paths_failing_solution_check"]) when the path itself fails the finer check.
  std::optional<std::vector<Eigen::VectorXd>> verifiedPath(const std::vector<Eigen::VectorXd>& path);

  /// The Plan: success with the goal, the found path and its verified pruned path, or timeout.
  Plan buildPlan(const std::string& planner, const GraspGoal* goal, const std::vector<Eigen::VectorXd>& path,
                 const std::vector<Eigen::VectorXd>& pruned_path);

  std::shared_ptr<const Scene> scene;
  BaselineOptions o;
  const HandSpec& hand;
  JointGroup group;
  int preshape = 0;
  CollisionWorld world;
  std::uint64_t seed;
  std::mt19937_64 rng;
  GraspEvaluator evaluator;
  std::unique_ptr<MotionValidator> validator;           ///< search resolution
  std::unique_ptr<MotionValidator> solution_validator;  ///< solution resolution
  Eigen::VectorXd q_start;  ///< group values
  std::shared_ptr<const GraspSet> grasps;
  /// The query's termination, started when the context is built (after the evaluator, as the
  /// query's time always began).
  TerminationClock clock;
  PlanStats stats;
  double grasp_planning_s = 0, ik_s = 0, motion_s = 0;
  long ik_calls = 0, ik_solved = 0, goals_rejected = 0;
};

}  // namespace graspsim
