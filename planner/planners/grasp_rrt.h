#pragma once
// Grasp-RRT: Vahrenkamp, Asfour, Dillmann, "Simultaneous Grasp and Motion Planning:
// Humanoid Robot ARMAR-III", IEEE Robotics & Automation Magazine 2012 (Alg. 1-3).
//
// One tree of planning-group configurations grows from the start by ExtendRandomly. With
// probability p_grasp per iteration a grasp attempt replaces the extension: a node is drawn
// from the ApproachSphere (approach directions evenly around the object), its GCP is turned
// toward the closest point of the object surface, and the hand moves there by Jacobian steps
// until it touches (Alg. 3); the hand then closes and the grasp is scored by its wrench space.
// The first grasp that is force closure with ϱ >= ϱ_min ends the search (or, in anytime mode,
// the best one when the time is up); its tree path, pruned, is the plan.
//
// planGraspRrt runs the whole search. The GraspRrt class exposes it one iteration at a time,
// for planners that drive several searches (the bimanual planner runs one per hand, keeps
// them searching and collects every accepted grasping trajectory as it is found).
//
// No grasp set and no IK solver: the only robot-specific inputs are the URDF and the hand
// description. Deterministic for a given seed when stopped by the iteration budget.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/termination.h"
#include "grasp/approach.h"
#include "grasp/grasp_evaluation.h"
#include "grasp/hand_closing.h"
#include "motion/path_pruning.h"
#include "plan/plan.h"
#include "robot/robot.h"
#include "scene/scene.h"

namespace graspsim {

struct GraspRrtOptions {
  std::string hand;                  ///< "" = the scene task's (first) hand
  std::string group;                 ///< "" = the scene's group for that hand
  std::string preshape;              ///< "" = the hand's default preshape
  double grasp_probability = 0.1;    ///< per iteration (the authors' default)
  /// When planGraspRrt stops (the GraspRrt class itself is stepped by its caller).
  Termination termination;
  /// > 0: do not stop at the first accepted grasp; search this long (instead of
  /// termination.timeout_s) and return the best one.
  double anytime_s = 0.0;
  double edge_resolution_m = 0.01;   ///< no robot point moves more than this between edge checks (validate: 2 mm)
  /// The solution's edges are checked again at this finer resolution (validate's): a grasp whose
  /// tree path fails is not accepted, and pruning keeps only shortcuts that pass it. Near the
  /// object a hand passes millimetres from it, closer than the search resolution can tell.
  double solution_resolution_m = 0.002;
  /// false: accept a grasp without that check (the bimanual planner checks only the trajectories
  /// that pair up; acceptedTrajectory() then may fail it).
  bool check_solution_path = true;
  double extend_step = 0.1;          ///< rad: spacing of intermediate tree nodes on an extension
  double max_extend = 1.0;           ///< rad: longest extension toward one sample
  double sphere_radius = 0.6;        ///< m: nodes whose GCP lies within this of the object join the ApproachSphere
  int sphere_subdivisions = 2;       ///< 20 * 4^2 = 320 faces
  bool record_search = false;        ///< keep tree and approach edges in the plan (for pictures)
  /// Accept a grasp when it has at least evaluation.min_contacts contacts on the object, without
  /// its wrench space (the bimanual planner's sides: force closure is judged on the pair).
  bool accept_by_contacts = false;
  ApproachOptions approach;
  HandClosingOptions closing;
  GraspEvaluationOptions evaluation;
  PruningOptions pruning;

  /// The termination planGraspRrt runs under: `termination`, its time-out replaced by anytime_s
  /// in an anytime search.
  Termination searchTermination() const;
  /// Throws Error naming the field for values no search can use: the termination (an anytime
  /// search is bounded by anytime_s), anytime_s, grasp_probability outside (0, 1], a negative or
  /// non-finite evaluation.min_quality, evaluation.min_contacts below 2, edge_resolution_m or
  /// solution_resolution_m outside [1e-4, 1] m. The hand, group and preshape are checked against
  /// the scene by the search.
  void validate() const;
};

/// A grasping trajectory: the tree path from the start to a grasping pose, its pruned version
/// (planning-group coordinates, start first) and the grasp there.
struct GraspingTrajectory {
  std::vector<Eigen::VectorXd> path, pruned_path;  ///< pruned_path empty until someone prunes it
  std::uint64_t prune_seed = 0;  ///< for pruning it later with the same result on every run
  HandClosingResult closing;  ///< full configuration with the fingers closed, and the contacts
  GraspScore score;           ///< contacts only (force_closure false, ε 0) under accept_by_contacts
  double found_at_s = 0.0;    ///< since the search's first iteration
};

/// One Grasp-RRT search, advanced by step(). Owns its collision world and random generator, so
/// that searches on different threads share nothing mutable (the Scene is read-only; the
/// object wrench space cache is thread safe). Not thread-safe itself: one thread per instance.
class GraspRrt {
 public:
  /// Throws Error for bad options (unknown hand, group, preshape) or an invalid start.
  GraspRrt(std::shared_ptr<const Scene> scene, const GraspRrtOptions& options, std::uint64_t seed);
  ~GraspRrt();
  GraspRrt(const GraspRrt&) = delete;
  GraspRrt& operator=(const GraspRrt&) = delete;

  /// One iteration: a random extension, or with probability p_grasp a grasp attempt. True when
  /// the iteration found an accepted grasp (then acceptedTrajectory() describes it).
  bool step();
  /// The trajectory to the grasp accepted by the last successful step(), not yet pruned: pruning
  /// costs more than the search step that found it (shortcuts checked at the solution
  /// resolution), and the bimanual planner needs it only for the few trajectories that pair up.
  GraspingTrajectory acceptedTrajectory();

  long iterations() const;
  /// The result so far: the best grasp found, its path pruned ("success"), or "timeout".
  Plan plan();

  const HandSpec& hand() const;
  const JointGroup& group() const;
  const std::string& preshapeName() const;
  /// Full start configuration: the scene's start with this hand in its preshape.
  const Eigen::VectorXd& startConfiguration() const;
  /// Search figures so far (times, counts, nodes, collision checks, ApproachSphere counts).
  PlanStats stats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};


/// Plans a reach-and-grasp motion. Returns a Plan with status "success" or "timeout" (no
/// accepted grasp within the budget). Throws Error for bad options (unknown hand, group,
/// preshape) or an invalid start configuration.
Plan planGraspRrt(std::shared_ptr<const Scene> scene, const GraspRrtOptions& options, std::uint64_t seed);

}  // namespace graspsim
