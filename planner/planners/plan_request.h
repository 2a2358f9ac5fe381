#pragma once
// One planning request, as `graspsim plan` and the Python bindings make it: which planner
// (Grasp-RRT, the bimanual Grasp-RRT, or a classical baseline), its options and the seed; the
// checks of those options and the dispatch to the planner. One place for both front ends, so
// that the same request gives the same plan from either.
//
// Error messages name the request's fields ("termination.timeout_s", "baseline.grasp_count");
// the front ends say them in their own words (tools/graspsim/option_names.h).

#include <cstdint>
#include <memory>
#include <string>

#include "planners/baseline_common.h"
#include "planners/bimanual_grasp_rrt.h"
#include "planners/grasp_rrt.h"
#include "plan/plan.h"
#include "scene/scene.h"

namespace graspsim {

/// The bimanual planner's own settings (the rest comes from the single-arm options).
struct BimanualPlanArgs {
  bool single_hand_force_closure = false;
  int min_contacts_per_hand = 0;  ///< 0: the number of fingers
  bool deterministic = false;     ///< one thread, both searches stepped alternately
};

/// The classical baselines' own settings (planners "rrt" and "ik-rrt").
struct BaselinePlanArgs {
  std::string grasps_file;        ///< offline grasp set (skips grasp planning)
  std::string reachability_file;  ///< reachability map for the filter
  int grasp_count = 50;
  double ik_probability = 0.1;
};

struct PlanRequest {
  std::string planner = "grasp-rrt";  ///< grasp-rrt, bimanual, rrt, ik-rrt
  std::uint64_t seed = 1;
  GraspRrtOptions rrt;  ///< termination, hand, criterion (rrt.evaluation.criterion), ...: shared by all planners
  BimanualPlanArgs bimanual;
  BaselinePlanArgs baseline;
};

/// Throws Error naming the field when the request cannot be planned: GraspRrtOptions::validate
/// (the termination, the shared search settings), an unknown planner, baseline or bimanual
/// settings out of range, the lift criterion for a baseline.
void checkPlanRequest(const PlanRequest& request);

/// Checks the request and plans it with the planner it names (the bimanual one also for a
/// scene whose task has two hands when the planner is left at grasp-rrt and no hand is named).
Plan planRequest(std::shared_ptr<const Scene> scene, const PlanRequest& request);

bool isBaselinePlanner(const std::string& planner);

/// The bimanual planner plans when named ("bimanual"), or for a task with two hands when the
/// planner is left at Grasp-RRT and no single hand is named.
bool useBimanualPlanner(const std::string& planner, const Scene& scene, const std::string& hand);

/// Runs the bimanual planner: `rrt` gives each side's Grasp-RRT settings and the termination
/// (the time-out overall, the iteration budget per side; evaluation.min_quality = ϱ_min of the
/// union). Throws Error naming the field for options the bimanual planner does not have
/// (anytime_s, record_search, group, hand, evaluation.min_contacts other than its default).
Plan planBimanual(std::shared_ptr<const Scene> scene, const GraspRrtOptions& rrt, const BimanualPlanArgs& o,
                  std::uint64_t seed);

/// Checks the baseline arguments (throws Error naming the field, "baseline.grasp_count").
void validateBaselineArgs(const BaselinePlanArgs& args);
/// The baseline options from the shared Grasp-RRT options (hand, group, preshape, budget,
/// quality, edge resolution) and the baseline arguments; loads the files named there.
BaselineOptions baselineOptions(const GraspRrtOptions& common, const BaselinePlanArgs& args);
/// Runs planner "rrt" or "ik-rrt".
Plan planBaseline(const std::string& planner, std::shared_ptr<const Scene> scene, const BaselineOptions& options,
                  std::uint64_t seed);

}  // namespace graspsim
