#pragma once
// Bimanual Grasp-RRT (Vahrenkamp et al., Sec. IV, Alg. 4-5): two single-arm Grasp-RRT searches,
// one per hand, each on its own thread with its own collision world and random stream, keep
// searching and hand every grasping trajectory they find to the main loop through a queue.
// Each new trajectory of one side is paired with every stored trajectory of the other side:
// a pair whose union of contacts passes BiGraspEvaluation, and whose arms do not collide with
// each other along both pruned paths (timed together, see motion/simultaneous_motion.h) nor in
// the final two-handed grasp, stops both searches and is the plan.
//
// The arms share no joints (the paper: the hip stays where it is), so each side plans with the
// other arm at its start; only arm-against-arm contacts are new when both move.
//
// The sides accept a grasp with at least n_contact contacts on the object (its force closure is
// the pair's business), or, with single_hand_force_closure, only force-closure grasps: their
// GraspAcceptance, passed to each side's GraspRrt.
//
// One pairing loop (Alg. 4) takes the sides' trajectories from either of two sources.
// Deterministic mode: both searches are stepped alternately on the calling thread; with an
// iteration budget (no time-out) the same seed then gives the same plan. In threaded mode each
// side's search is still determined by the seed, but which pair is found first depends on timing.
//
// Plan layout: arms = [first hand, second hand] (the scene task's order), each with its own path,
// pruned path and single-hand grasp; grasp = the union (hand "both"); stats = sums over both
// sides plus the pairing figures in stats.extra; Plan::hand_stats = each side's own figures.

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "grasp/bimanual_evaluation.h"
#include "planners/grasp_rrt.h"

namespace graspsim {

struct BimanualGraspRrtOptions {
  /// Each side's Grasp-RRT settings. Its hand and group come from `hands` / `groups` below; its
  /// termination, anytime_s and record_search play no part (the sides run under `termination`);
  /// its evaluation is replaced by a hand's share of `evaluation` (n_contact contacts, force
  /// closure with any ϱ), and the sides accept grasps by the bimanual planner's rule.
  GraspRrtOptions side;
  std::array<std::string, 2> hands;   ///< "" = the scene task's two hands
  std::array<std::string, 2> groups;  ///< "" = the scene's group for each hand
  /// min_contacts_per_hand 0 = the number of fingers of the hand with fewer.
  BiGraspEvaluationOptions evaluation{.min_contacts_per_hand = 0};
  /// The time-out is overall, the iteration budget per side.
  Termination termination;
  bool deterministic = false;
  /// m: spacing of the arm-against-arm check of a pair (no robot point moves more than this).
  double pair_resolution_m = 0.01;

  /// Throws Error naming the field: the termination, a negative
  /// evaluation.min_contacts_per_hand, pair_resolution_m outside [1e-4, 1] m.
  void validate() const;
};

/// Plans a two-handed reach-and-grasp motion. Returns a Plan with status "success" or "timeout".
/// Throws Error for bad options (unknown hand, group, preshape, a hand given twice, groups that
/// share joints) or an invalid start configuration; an error inside a search thread is rethrown.
Plan planBimanualGraspRrt(std::shared_ptr<const Scene> scene, const BimanualGraspRrtOptions& options,
                          std::uint64_t seed);

/// True if the scene's task uses two hands (the bimanual planner's case).
bool isBimanualTask(const Scene& scene);

}  // namespace graspsim
