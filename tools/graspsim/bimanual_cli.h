#pragma once
// Command-line glue for the bimanual planner, shared by plan, bench and run: its options, when
// it plans, and the translation of the single-arm options into its settings.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>

#include "planners/bimanual_grasp_rrt.h"
#include "planners/grasp_rrt.h"
#include "scene/scene.h"

namespace graspsim::cli {

struct BimanualCliOptions {
  bool single_hand_force_closure = false;
  int min_contacts_per_hand = 0;  ///< 0: the number of fingers
  bool deterministic = false;
};

/// --single-hand-force-closure, --min-contacts-per-hand, --deterministic.
void addBimanualOptions(CLI::App& sub, BimanualCliOptions& o);

/// The bimanual planner plans when named ("bimanual"), or for a task with two hands when the
/// planner is left at Grasp-RRT and no single hand is named.
bool useBimanualPlanner(const std::string& planner, const Scene& scene, const std::string& hand);

/// Runs the bimanual planner: `rrt` gives each side's Grasp-RRT settings and the budget
/// (timeout_s overall, max_iterations per side, evaluation.min_quality = ϱ_min of the union).
/// Throws Error for options the bimanual planner does not have (--anytime, --save-search,
/// --group, --min-contacts other than its default).
Plan planBimanual(std::shared_ptr<const Scene> scene, const GraspRrtOptions& rrt, const BimanualCliOptions& o,
                  std::uint64_t seed);

/// "bimanual settings: hands left+right, n_contact = fingers, force closure of the union, two
/// threads; ..." for table headers.
std::string bimanualSettings(const Scene& scene, const BimanualCliOptions& o);

}  // namespace graspsim::cli
