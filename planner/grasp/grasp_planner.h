#pragma once
// Grasp planner for the free-floating hand (the offline step of the classical pipelines that
// the paper compares with, done as the wrench-space grasp planners do it): pick a point on the
// object surface, point the hand's approach axis against the surface normal there with a random
// roll about it, put the hand well back along that line in its preshape, move it forward until
// it touches (the object or an obstacle), close the fingers and score the grasp. Force-closure
// grasps with ϱ >= ϱ_min are kept until `count` are found or the budget runs out.
//
// The hand is the subtree of the hand's base link, moved rigidly (CollisionWorld floating
// links); the rest of the robot is ignored. Hand closing and scoring are the ones Grasp-RRT uses.

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "grasp/grasp_evaluation.h"
#include "grasp/hand_closing.h"
#include "scene/scene.h"

namespace graspsim {

struct GraspPlannerOptions {
  std::string hand;              ///< "" = the scene task's (first) hand
  std::string preshape;          ///< "" = the hand's default preshape
  int count = 50;                ///< grasps wanted
  long max_trials = 0;           ///< approach trials; 0: 200 * count
  double timeout_s = 0.0;        ///< wall clock; <= 0: none
  double standoff = 0.25;        ///< m: GCP distance from the surface point where the approach starts
  double approach_step = 0.005;  ///< m: forward step of the hand
  int refine_iterations = 4;     ///< bisection steps at contact (5 mm / 16 = 0.3 mm)
  double overshoot = 0.05;       ///< m: how far past the surface point the GCP may go before giving up
  HandClosingOptions closing;
  GraspEvaluationOptions evaluation;

  /// Throws Error naming the field: count below 1, negative max_trials, timeout_s not a finite
  /// number of seconds in [0, kMaxPlanningSeconds], a negative evaluation.min_quality. The hand
  /// and preshape are checked against the scene.
  void validate() const;
};

struct PlannedGrasp {
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();  ///< GCP pose (open hand, just touching) in the object frame
  std::map<std::string, double> finger_values;             ///< closed finger joints (rad)
  int contacts = 0;
  double epsilon = 0.0;
  double quality = 0.0;  ///< ϱ
};

struct GraspSet {
  std::string scene, object, hand, preshape;
  double min_quality = 0.0;
  std::vector<PlannedGrasp> grasps;
  long trials = 0;      ///< approach trials made
  double time_s = 0.0;  ///< wall clock spent planning
};

/// Plans up to options.count grasps. Deterministic for a given seed when the trial budget (not
/// the time-out) ends the search. Throws Error for an unknown hand or preshape.
GraspSet planGrasps(std::shared_ptr<const Scene> scene, const GraspPlannerOptions& options, std::uint64_t seed);

/// The hand's links that move with it when it floats free: the subtree of its base link.
std::vector<int> handSubtreeLinks(const RobotModel& model, const HandSpec& hand);

/// JSON round trip (format 1). Throws Error naming the file and field on bad input.
std::string graspSetToJson(const GraspSet& set);
GraspSet graspSetFromJson(const std::string& text, const std::string& where);
void saveGraspSet(const GraspSet& set, const std::string& path);
GraspSet loadGraspSet(const std::string& path);

}  // namespace graspsim
