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
// them searching and collects every accepted grasping trajectory as it is found). What
// "accepted" means is the search's GraspAcceptance: Grasp-RRT's own, or the one its driver gives.
//
// No grasp set and no IK solver: the only robot-specific inputs are the URDF and the hand
// description. Deterministic for a given seed when stopped by the iteration budget.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "control/lift_motion.h"
#include "core/termination.h"
#include "grasp/approach.h"
#include "grasp/grasp_evaluation.h"
#include "grasp/hand_closing.h"
#include "motion/path_pruning.h"
#include "plan/plan.h"
#include "robot/robot.h"
#include "scene/scene.h"

namespace graspsim {

/// How a grasp attempt picks its tree node, its target on the object, the hand's roll and the
/// approach's joint motion.
enum class ApproachRule {
  /// The paper's (Alg. 2-3), kept for reproducing its tables (`--approach paper`): a node from
  /// the least used of a few random ApproachSphere faces, aimed at the object surface point
  /// closest to its GCP, the hand keeping the node's roll about its approach axis, the approach
  /// by the plain damped pseudo-inverse.
  kPaper,
  /// The default (`--approach learned`). Four changes:
  ///  - the face is drawn by what earlier attempts from it came to (ApproachSphere::drawLearned:
  ///    Thompson sampling with a floor of paper draws; a candidate grasp rewards its face fully,
  ///    enough contacts without one a quarter);
  ///  - the target must be reachable in a straight line: the closest surface point if the
  ///    corridor from the GCP to it is free of obstacles and the hand alone, carried along it,
  ///    touches the object before any obstacle (hand_sweep_step), else the nearest surface
  ///    sample facing the GCP whose way is open; a node with no open target is set aside
  ///    without an approach (its face learns that it was blocked) and another is drawn;
  ///  - the hand aimed at a target turns about its approach axis by a uniform random angle
  ///    within approach_roll;
  ///  - the approach's steps are inertia-weighted (ApproachOptions::inertia_weighted): the arm
  ///    moves the hand, the hip only what the arm cannot.
  /// Measured on compare_obstacle (seeds 1-20, 30 s, mean total): the corridor, faces and roll
  /// (±π) 604 ms; with the inertia weighting 364 ms (the hip's share of the steps had swung the
  /// idle left arm into the platform in half of the failed approaches); with the hand sweep
  /// 196 ms (the palm and fingers hitting the board were most of the rest). The roll's range
  /// over 50 seeds: ±π 227 ms here but 0.29 s median on the wok with single-hand force closure
  /// (whose handles want the tree's roll), ±0.8 rad 300 ms and 0.11 s (paper: 0.17 s); no roll
  /// 541 ms. Under the lift criterion (50 seeds, planned and held, paper -> learned): reference_can
  /// 48 -> 49, compare_free 46 -> 40, kitchen_drawer_cup 48 -> 48, panda_table_mug 47 -> 50,
  /// sideboard_wok 41 -> 33, sideboard_bowl_ketchup 32 -> 43. Without the roll compare_free holds
  /// 47 and the wok 36: the rolled hands reach grasps on the noisy bottle mesh that pass the
  /// criterion and drop; without it the obstacle row takes 541 ms and the bowl 0.24 s.
  /// With grasp_probability 0.5 instead of the authors' 0.1 the learned rule is faster on every
  /// row (50 seeds, medians: bowl 0.093 -> 0.053 s, drawer 0.068 -> 0.036 s, its lift
  /// criterion 0.226 -> 0.075 s, wok 0.051 -> 0.030 s; compare_obstacle mean 298 -> 260 ms), but
  /// its grasps hold no better (lift criterion, planned and held: compare_free 35, wok 41, bowl
  /// 42, the others as above) and the demo's seed 1 is pushed out of the hand while it closes;
  /// the default stays 0.1.
  kLearned,
};
const char* toString(ApproachRule rule);  ///< "paper", "learned"
/// The rule named by toString; throws Error(where, ...) for another name.
ApproachRule approachRuleFromName(const std::string& name, const std::string& where);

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
  /// The solution's edges are checked again at this finer resolution (validate's): Grasp-RRT's
  /// acceptance refuses a grasp whose tree path fails, and pruning keeps only shortcuts that pass
  /// it. Near the object a hand passes millimetres from it, closer than the search resolution
  /// can tell.
  double solution_resolution_m = 0.002;
  double extend_step = 0.1;          ///< rad: spacing of intermediate tree nodes on an extension
  double max_extend = 1.0;           ///< rad: longest extension toward one sample
  double sphere_radius = 0.6;        ///< m: nodes whose GCP lies within this of the object join the ApproachSphere
  int sphere_subdivisions = 2;       ///< 20 * 4^2 = 320 faces
  bool record_search = false;        ///< keep tree and approach edges in the plan (for pictures)
  ApproachRule approach_rule = ApproachRule::kLearned;
  double approach_floor = 0.1;       ///< learned: the share of draws made by the paper's rule, in [0, 1]
  double approach_roll = 0.8;        ///< learned: rad, the hand aimed at a target turns about its approach axis by a random angle in [-r, r]
  int approach_draws = 8;            ///< learned: nodes tried for an open target before the attempt becomes an RRT step
  double corridor_half_width = 0.01; ///< m: the straight way from the GCP to a target is this box, free of obstacles
  double corridor_standoff = 0.02;   ///< m: the corridor ends this short of the target (the object's support is near it)
  int surface_samples = 256;         ///< learned: candidate targets, area-uniform on the object (fixed seed)
  int retarget_candidates = 6;       ///< learned: surface samples tried, nearest first, when the closest point is blocked
  /// learned: m, the hand alone (in its preshape, oriented as at the target) is carried along
  /// the straight way to each target at this spacing; a target whose hand touches an obstacle
  /// before it touches the object is blocked (0: only the corridor is tested)
  double hand_sweep_step = 0.02;
  ApproachOptions approach;
  HandClosingOptions closing;
  GraspEvaluationOptions evaluation;
  PruningOptions pruning;
  /// Under the lift criterion, a grasp is accepted only if the arm can lift it: the lift test's
  /// commanded lift (control/lift_motion.h, its defaults those of the lift test, the scene's
  /// lift height) from the grasping configuration raises the GCP by at least this fraction of
  /// the height (the lift test's verdict asks 0.9). 0: no check. The hand's own arm alone: a
  /// bimanual grasp's two arms share no joints in our scenes, though the lift test scales both
  /// arms' velocities together. Measured on lift-criterion runs, seeds 1-50: of reference_can's
  /// and compare_free's 100 plans it changed only the two whose lift test had ended
  /// arm_could_not_follow (commanded rise 86 and 88 mm, 5 and 4 of 10 joints at their limits;
  /// two grasps refused in each), and both new plans held (47 -> 48 and 45 -> 46 of 50); on
  /// kitchen_drawer_cup, panda_table_mug, sideboard_wok and sideboard_bowl_ketchup it refused
  /// none.
  double lift_motion_min_rise = 0.9;
  LiftMotionOptions lift_motion;

  /// The termination planGraspRrt runs under: `termination`, its time-out replaced by anytime_s
  /// in an anytime search.
  Termination searchTermination() const;
  /// Throws Error naming the field for values no search can use: the termination (an anytime
  /// search is bounded by anytime_s), anytime_s, grasp_probability outside (0, 1], a negative or
  /// non-finite evaluation.min_quality, evaluation.lift.min_margin not > 0, evaluation.min_contacts below 2, edge_resolution_m or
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
  GraspScore score;           ///< as the search's acceptance gave it
  double found_at_s = 0.0;    ///< since the search's first iteration
};

/// What an acceptance may ask about the grasp at the end of an approach (the hand closed there).
/// Both questions cost more than a search step, so an acceptance asks them only as far as its
/// verdict needs.
struct GraspUnderTest {
  const HandClosingResult& closing;
  /// The search's evaluation of the closed hand (GraspRrtOptions::evaluation: force closure and
  /// ϱ, or the lift criterion).
  std::function<GraspScore()> evaluate;
  /// The tree path to the grasp passes the check at GraspRrtOptions::solution_resolution_m.
  std::function<bool()> tree_path_passes;
};

/// How a search judges a grasp: the score whose `accepted` decides (it ends planGraspRrt, or
/// makes the grasp the search's acceptedTrajectory()) and whose `candidate` grasps are ranked
/// for the best one (the anytime search, stats.quality_over_time).
using GraspAcceptance = std::function<GraspScore(const GraspUnderTest&)>;

/// Grasp-RRT's own acceptance (Alg. 1): the evaluation's verdict, for a grasp whose tree path
/// passes the solution check.
GraspScore acceptEvaluatedGraspOnACheckedPath(const GraspUnderTest& grasp);

/// One Grasp-RRT search, advanced by step(). Owns its collision world and random generator, so
/// that searches on different threads share nothing mutable (the Scene is read-only; the
/// object wrench space cache is thread safe). Not thread-safe itself: one thread per instance.
class GraspRrt {
 public:
  /// Throws Error for bad options (unknown hand, group, preshape) or an invalid start.
  /// `acceptance` judges the grasps the search finds (Grasp-RRT's own by default; the bimanual
  /// planner passes its sides' rule, whose force closure is judged on the pair).
  GraspRrt(std::shared_ptr<const Scene> scene, const GraspRrtOptions& options, std::uint64_t seed,
           GraspAcceptance acceptance = acceptEvaluatedGraspOnACheckedPath);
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
