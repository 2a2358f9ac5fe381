#pragma once
// Command-line glue for the bimanual planner, shared by plan, bench and run: its options and a
// settings line for table headers. When it plans and how the single-arm options become its
// settings is the library's (planners/plan_request.h: useBimanualPlanner, planBimanual).

#include <CLI/CLI.hpp>
#include <string>

#include "planners/plan_request.h"
#include "scene/scene.h"

namespace graspsim::cli {

/// --single-hand-force-closure, --min-contacts-per-hand, --deterministic.
void addBimanualOptions(CLI::App& sub, BimanualPlanArgs& o);

/// "bimanual settings: hands left+right, n_contact = fingers, force closure of the union, two
/// threads; ..." for table headers.
std::string bimanualSettings(const Scene& scene, const BimanualPlanArgs& o);

}  // namespace graspsim::cli
