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
// No grasp set and no IK solver: the only robot-specific inputs are the URDF and the hand
// description. Deterministic for a given seed when stopped by the iteration budget.

#include <cstdint>
#include <memory>
#include <string>

#include "grasp/approach.h"
#include "grasp/grasp_evaluation.h"
#include "grasp/hand_closing.h"
#include "motion/path_pruning.h"
#include "plan/plan.h"
#include "scene/scene.h"

namespace graspsim {

struct GraspRrtOptions {
  std::string hand;                  ///< "" = the scene task's (first) hand
  std::string group;                 ///< "" = the scene's group for that hand
  std::string preshape;              ///< "" = the hand's default preshape
  double grasp_probability = 0.1;    ///< per iteration (the authors' default)
  double timeout_s = 10.0;           ///< wall clock; <= 0: none
  long max_iterations = 0;           ///< 0: unlimited
  double anytime_s = 0.0;            ///< > 0: keep searching this long and return the best grasp
  double edge_resolution_m = 0.01;   ///< no robot point moves more than this between edge checks (validate: 2 mm)
  double extend_step = 0.1;          ///< rad: spacing of intermediate tree nodes on an extension
  double max_extend = 1.0;           ///< rad: longest extension toward one sample
  double sphere_radius = 0.6;        ///< m: nodes whose GCP lies within this of the object join the ApproachSphere
  int sphere_subdivisions = 2;       ///< 20 * 4^2 = 320 faces
  bool record_search = false;        ///< keep tree and approach edges in the plan (for pictures)
  ApproachOptions approach;
  HandClosingOptions closing;
  GraspEvaluationOptions evaluation;
  PruningOptions pruning;
};

/// Plans a reach-and-grasp motion. Returns a Plan with status "success" or "timeout" (no
/// accepted grasp within the budget). Throws Error for bad options (unknown hand, group,
/// preshape) or an invalid start configuration.
Plan planGraspRrt(std::shared_ptr<const Scene> scene, const GraspRrtOptions& options, std::uint64_t seed);

}  // namespace graspsim
