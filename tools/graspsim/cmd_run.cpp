// graspsim run SCENE [--seed N] [--timeout S] [--min-quality Q] [--out DIR]: plan with
// Grasp-RRT (the bimanual one for a two-hand task), validate the plan, replay it in Bullet,
// and write DIR/plan.json and DIR/verdict.json. Exit 0 when a valid plan's grasp held, 1 otherwise (no plan, invalid, dropped).

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "bimanual_cli.h"
#include "commands.h"
#include "core/error.h"
#include "dynamics/lift_test.h"
#include "plan_checks.h"
#include "planners/grasp_rrt.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct RunOptions {
  std::string scene, out = "out/run";
  unsigned long long seed = 1;
  double timeout = 10.0, min_quality = 0.0;
};

int runRun(const RunOptions& o) {
  if (!(o.timeout > 0.0)) throw Error("--timeout", "must be positive");
  if (!(o.min_quality >= 0.0)) throw Error("--min-quality", "must be >= 0");
  const auto scene = loadScene(o.scene);
  std::filesystem::create_directories(o.out);
  const std::string plan_file = (std::filesystem::path(o.out) / "plan.json").string();
  const std::string verdict_file = (std::filesystem::path(o.out) / "verdict.json").string();

  GraspRrtOptions rrt;
  rrt.timeout_s = o.timeout;
  rrt.evaluation.min_quality = o.min_quality;
  const bool bimanual = useBimanualPlanner("grasp-rrt", *scene, "");
  rrt.record_search = !bimanual;  // the bimanual planner records no search
  const Plan plan = bimanual ? planBimanual(scene, rrt, {}, o.seed) : planGraspRrt(scene, rrt, o.seed);
  savePlan(plan, plan_file);
  std::cout << std::fixed << std::setprecision(3) << "plan: " << plan.status << " in " << plan.stats.total_time_s << " s -> "
            << plan_file << '\n';
  if (!plan.success()) return 1;

  const std::vector<std::string> problems = planProblems(scene, plan, 0.002, plan_file);
  std::cout << "validate: " << (problems.empty() ? "valid" : problems.front()) << '\n';
  if (!problems.empty()) return 1;

  const LiftVerdict v = runLiftTest(*scene, plan, {}, plan_file);
  std::ofstream f(verdict_file);
  if (!f) throw Error(verdict_file, "cannot open for writing");
  f << verdictToJson(v) << '\n';
  std::cout << "simulate: " << (v.held ? "HELD" : "DROPPED") << " (" << v.reason << ", rise " << v.rise_m << " m, slip " << v.slip_m
            << " m) -> " << verdict_file << '\n';
  return v.held ? 0 : 1;
}

}  // namespace

void addRunCommand(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = root.add_subcommand("run", "Plan, validate and simulate in one go; writes plan.json and verdict.json");
  sub->add_option("scene", o->scene, "Scene file")->required();
  sub->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  sub->add_option("--timeout", o->timeout, "Planning time-out (s)")->capture_default_str();
  sub->add_option("--min-quality", o->min_quality, "Minimum grasp quality")->capture_default_str();
  sub->add_option("--out", o->out, "Output directory")->capture_default_str();
  sub->callback([o, &exit_code] { exit_code = runRun(*o); });
}

}  // namespace graspsim::cli
