#pragma once
// The command-line side of the classical baselines (planners rrt and ik-rrt): their extra
// options for `graspsim plan` and a summary line. Mapping the shared plan options onto them
// and running them is the library's (planners/plan_request.h: baselineOptions, planBaseline).

#include <CLI/CLI.hpp>
#include <string>

#include "plan/plan.h"
#include "planners/plan_request.h"

namespace graspsim::cli {

void addBaselinePlanOptions(CLI::App* sub, BaselinePlanArgs& args);

/// One line with the phase times and grasp-set figures of a baseline plan.
std::string baselineSummary(const Plan& plan);

}  // namespace graspsim::cli
