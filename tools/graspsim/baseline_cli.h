#pragma once
// The command-line side of the classical baselines (planners rrt and ik-rrt): their extra
// options for `graspsim plan`, and one call that maps the shared plan options onto them.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>

#include "planners/baseline_common.h"
#include "planners/grasp_rrt.h"

namespace graspsim::cli {

struct BaselineArgs {
  std::string grasps_file;        ///< offline grasp set (skips grasp planning)
  std::string reachability_file;  ///< reachability map for the filter
  int grasp_count = 50;
  double ik_probability = 0.1;
};

bool isBaselinePlanner(const std::string& planner);
void addBaselinePlanOptions(CLI::App* sub, BaselineArgs& args);
/// Checks the baseline arguments (throws Error naming the option).
void validateBaselineArgs(const BaselineArgs& args);
/// The baseline options from the shared Grasp-RRT options (hand, group, preshape, budget,
/// quality, edge resolution) and the baseline arguments; loads the files named there.
BaselineOptions baselineOptions(const GraspRrtOptions& common, const BaselineArgs& args);
/// Runs planner "rrt" or "ik-rrt".
Plan planBaseline(const std::string& planner, std::shared_ptr<const Scene> scene, const BaselineOptions& options,
                  std::uint64_t seed);

/// One line with the phase times and grasp-set figures of a baseline plan.
std::string baselineSummary(const Plan& plan);

}  // namespace graspsim::cli
