// graspsim grasps SCENE [--count N] [--hand H] [--preshape P] [--min-quality Q] [--trials N]
//                  [--timeout S] [--seed N] --out grasps.json
// Plans a grasp set for the free-floating hand (the offline step of the classical pipelines):
// force-closure grasps with quality >= Q, each as the GCP pose in the object frame, the closed
// finger values and the quality. Exit 0 when N grasps were found, 1 when fewer (the set is
// still written), 2 bad input.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "core/error.h"
#include "grasp/grasp_planner.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct GraspsOptions {
  std::string scene, out;
  unsigned long long seed = 1;
  GraspPlannerOptions planner;
};

int runGrasps(const GraspsOptions& o) {
  o.planner.validate();  // before the scene is read: usage mistakes fail fast
  requireOutputDirectory(o.out);
  const auto scene = loadScene(o.scene);
  const GraspSet set = planGrasps(scene, o.planner, o.seed);
  saveGraspSet(set, o.out);
  double best = 0.0;
  for (const auto& g : set.grasps) best = std::max(best, g.quality);
  std::cerr << std::fixed << std::setprecision(3) << "graspsim grasps: " << set.grasps.size() << "/" << o.planner.count
            << " force-closure grasps in " << set.time_s << " s (" << set.trials << " trials), best quality "
            << std::setprecision(4) << best << "; wrote " << o.out << '\n';
  return static_cast<int>(set.grasps.size()) == o.planner.count ? 0 : 1;
}

}  // namespace

void addGraspsCommand(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<GraspsOptions>();
  CLI::App* sub = root.add_subcommand(
      "grasps", "Plan a grasp set for the free-floating hand (exit 1 if fewer than --count were found)");
  sub->add_option("scene", o->scene, "Scene file")->required();
  sub->add_option("--out", o->out, "Write the grasp set (JSON) here")->required();
  sub->add_option("--count", o->planner.count, "Grasps wanted")->capture_default_str();
  sub->add_option("--hand", o->planner.hand, "Hand (default: the scene task's)");
  sub->add_option("--preshape", o->planner.preshape, "Hand preshape (default: the hand's first)");
  sub->add_option("--min-quality", o->planner.evaluation.min_quality,
                  "Minimum grasp quality rho (0: any force-closure grasp)")
      ->capture_default_str();
  sub->add_option("--min-contacts", o->planner.evaluation.min_contacts, "Minimum contacts on the object")
      ->capture_default_str();
  sub->add_option("--trials", o->planner.max_trials, "Approach trials (0: 200 per grasp wanted)")
      ->capture_default_str();
  sub->add_option("--timeout", o->planner.timeout_s, "Wall-clock limit in s (0: none)")->capture_default_str();
  sub->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  sub->callback([o, &exit_code] { exit_code = runGrasps(*o); });
}

}  // namespace graspsim::cli
