// graspsim reachability SCENE [--group G] [--hand H] [--samples N] [--voxel M] [--roll-bins N]
//                        [--seed N] --out map.bin
// Builds the reachability map of a planning group for its hand's GCP (the filter the classical
// pipelines apply before IK) and saves it. Joints outside the group keep the scene's start values.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "core/error.h"
#include "motion/reachability.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct ReachabilityArgs {
  std::string scene, out, group, hand;
  unsigned long long seed = 1;
  ReachabilityOptions map;
};

int runReachability(const ReachabilityArgs& a) {
  requireOutputDirectory(a.out);
  const auto scene = loadScene(a.scene);
  const HandSpec& hand = scene->robot->requireHand(a.hand.empty() ? scene->task.hands.front() : a.hand, "--hand");
  const JointGroup& group =
      a.group.empty() ? scene->groupForHand(hand.name) : scene->robot->requireGroup(a.group, "--group");
  const ReachabilityMap map =
      ReachabilityMap::build(*scene->robot, group, hand.gcp_frame, hand.approach_G, scene->q_start, a.map, a.seed);
  map.save(a.out);
  std::cerr << std::fixed << std::setprecision(3) << "graspsim reachability: group " << group.name << ", frame "
            << map.frame() << ", " << map.samples() << " samples, " << map.filledBins() << "/" << map.totalBins()
            << " bins reached, built in " << map.buildTime() << " s; wrote " << a.out << '\n';
  return 0;
}

}  // namespace

void addReachabilityCommand(CLI::App& root, int& exit_code) {
  auto a = std::make_shared<ReachabilityArgs>();
  CLI::App* sub = root.add_subcommand("reachability", "Build and save the reachability map of a planning group's GCP");
  sub->add_option("scene", a->scene, "Scene file")->required();
  sub->add_option("--out", a->out, "Write the map (binary) here")->required();
  sub->add_option("--group", a->group, "Planning group (default: the scene's for the hand)");
  sub->add_option("--hand", a->hand, "Hand whose GCP is mapped (default: the scene task's)");
  sub->add_option("--samples", a->map.samples, "Configurations sampled")->capture_default_str();
  sub->add_option("--voxel", a->map.voxel_size, "Voxel edge (m)")->capture_default_str();
  sub->add_option("--direction-subdivisions", a->map.direction_subdivisions, "Approach-axis bins: 20 * 4^s faces")
      ->capture_default_str();
  sub->add_option("--roll-bins", a->map.roll_bins, "Bins of the roll about the approach axis")->capture_default_str();
  sub->add_option("--seed", a->seed, "Random seed")->capture_default_str();
  sub->callback([a, &exit_code] { exit_code = runReachability(*a); });
}

}  // namespace graspsim::cli
