// graspsim bench --scene NAME|FILE [--runs N] [--timeout S] [--min-quality Q] [--hand H]
//                [--seed S0] [--out runs.jsonl]
// Runs Grasp-RRT (the bimanual one for a two-hand task, see bimanual_cli.h) with seeds S0,
// S0+1, ... and prints a table in the layout of the paper's
// Table I (total, RRT, approach and scoring times; approach trajectories; grasp scores) with
// the success rate and medians over the solved runs. One JSON object per run goes to --out
// (or nowhere); a progress line goes to stderr when it is a terminal.
// graspsim bench --suite table2 [--runs N] [--seed S0] [--timeout S] [--out runs.jsonl] [--ompl-log F]
// runs the paper's comparative study instead (bench_table2.cpp).

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench_table2.h"
#include "bimanual_cli.h"
#include "approach_option.h"
#include "lift_margin_option.h"
#include "cli_util.h"
#include "commands.h"
#include "core/error.h"
#include "planners/grasp_rrt.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct BenchOptions {
  std::string scene, out, hand, suite, ompl_log, collision_sets = "full";
  long reachability_samples = 1000000;
  bool timeout_given = false;
  int runs = 50;
  unsigned long long seed = 1;
  double timeout = 10.0, min_quality = 0.0, grasp_probability = 0.1;
  double min_lift_margin = LiftCriterionOptions{}.min_margin;
  BimanualPlanArgs bimanual;
  std::string criterion = "force-closure";
  ApproachRule approach = GraspRrtOptions{}.approach_rule;
};

std::string resolveScene(const std::string& s) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(s, ec)) return s;
  const std::string guess = "scenes/" + s + ".yaml";
  if (std::filesystem::is_regular_file(guess, ec)) return guess;
  throw Error("--scene", "no scene file '" + s + "' (nor " + guess + ")");
}

int runBench(const BenchOptions& o) {
  if (!(o.grasp_probability > 0.0 && o.grasp_probability <= 1.0)) throw Error("--grasp-probability", "must be in (0, 1]");
  if (!o.suite.empty()) {
    if (o.suite != "table2") throw Error("--suite", "unknown suite '" + o.suite + "' (available: table2)");
    if (!o.scene.empty()) throw Error("--scene", "the table2 suite sets its own scenes");
    if (!o.hand.empty() || o.min_quality != 0.0) throw Error(o.hand.empty() ? "--min-quality" : "--hand", "the table2 suite sets its own");
    if (o.criterion != "force-closure") throw Error("--criterion", "the table2 suite compares force-closure planners");
    // The baselines plan 200 grasps per query on compare_obstacle (the paper: 9.6 s): 30 s unless told.
    Table2Options t;
    t.runs = o.runs;
    t.seed = o.seed;
    t.timeout = o.timeout_given ? o.timeout : 30.0;
    t.out = o.out;
    t.ompl_log = o.ompl_log;
    t.reachability_samples = o.reachability_samples;
    t.grasp_probability = o.grasp_probability;
    t.approach = o.approach;
    t.collision_sets = o.collision_sets;
    return runTable2Suite(t);
  }
  if (o.scene.empty()) throw Error("--scene", "give a scene (or --suite table2)");
  if (!o.ompl_log.empty()) throw Error("--ompl-log", "only with --suite table2");
  if (o.collision_sets != "full") throw Error("--collision-sets", "only with --suite table2");
  if (o.runs < 1) throw Error("--runs", "must be at least 1");
  requireSeconds("--timeout", o.timeout, kMaxPlanningSeconds);
  if (!(o.timeout > 0.0)) throw Error("--timeout", "must be positive");
  if (!(o.min_quality >= 0.0)) throw Error("--min-quality", "must be >= 0");
  const auto scene = loadScene(resolveScene(o.scene));
  std::ofstream jsonl;
  if (!o.out.empty()) {
    jsonl.open(o.out);
    if (!jsonl) throw Error(o.out, "cannot open for writing");
  }
  GraspRrtOptions rrt;
  rrt.hand = o.hand;
  rrt.termination.timeout_s = o.timeout;
  rrt.evaluation.min_quality = o.min_quality;
  rrt.evaluation.criterion = parseGraspCriterion(o.criterion, "--criterion");
  rrt.evaluation.lift.min_margin = o.min_lift_margin;
  rrt.grasp_probability = o.grasp_probability;
  rrt.approach_rule = o.approach;
  const bool bimanual = useBimanualPlanner("grasp-rrt", *scene, o.hand);
  const bool tty = isatty(STDERR_FILENO);
  std::vector<double> total, t_rrt, t_app, t_score, n_app, n_score, quality;
  int solved = 0;
  for (int r = 0; r < o.runs; ++r) {
    const unsigned long long seed = o.seed + static_cast<unsigned long long>(r);
    const Plan plan = bimanual ? planBimanual(scene, rrt, o.bimanual, seed) : planGraspRrt(scene, rrt, seed);
    const PlanStats& s = plan.stats;
    if (plan.success()) {
      ++solved;
      total.push_back(s.total_time_s);
      t_rrt.push_back(s.rrt_time_s);
      t_app.push_back(s.approach_time_s);
      t_score.push_back(s.score_time_s);
      n_app.push_back(static_cast<double>(s.approach_trajectories));
      n_score.push_back(static_cast<double>(s.grasp_scores));
      quality.push_back(plan.grasp.quality);
    }
    if (jsonl) {
      nlohmann::json line{{"scene", scene->name},      {"planner", plan.planner},
                              {"seed", seed},              {"status", toString(plan.status)},
                              {"total_time_s", s.total_time_s}, {"rrt_time_s", s.rrt_time_s},
                              {"approach_time_s", s.approach_time_s}, {"score_time_s", s.score_time_s},
                              {"approach_trajectories", s.approach_trajectories}, {"grasp_scores", s.grasp_scores},
                              {"nodes", s.nodes},          {"collision_checks", s.collision_checks},
                              {"quality", plan.grasp.quality}, {"contacts", plan.grasp.contacts.size()},
                              {"min_quality", o.min_quality}};
      if (o.criterion != "force-closure") {  // the paper's lines stay as they were
        line["criterion"] = o.criterion;
        line["lift_margin"] = plan.grasp.lift_margin ? nlohmann::json(*plan.grasp.lift_margin) : nlohmann::json(nullptr);
      }
      jsonl << line.dump() << '\n' << std::flush;
    }
    if (tty)
      std::cerr << "\r" << scene->name << ": run " << r + 1 << "/" << o.runs << ", solved " << solved << "   " << std::flush;
  }
  if (tty) std::cerr << '\n';
  std::cout << std::fixed << std::setprecision(3);
  std::cout << (bimanual ? "Bimanual Grasp-RRT on " : "Grasp-RRT on ") << scene->name << " (hand "
            << (bimanual ? std::string("both") : o.hand.empty() ? scene->task.hands.front() : o.hand)
            << ", min quality " << o.min_quality << (o.criterion == "lift" ? ", criterion lift" : "") << ", grasp probability " << o.grasp_probability << ", approach " << toString(o.approach) << ", time-out "
            << o.timeout << " s, seeds " << o.seed << ".."
            << o.seed + o.runs - 1 << ")\n";
  if (bimanual) std::cout << bimanualSettings(*scene, o.bimanual) << '\n';
  std::cout << "solved " << solved << "/" << o.runs << "; medians over the solved runs:\n";
  std::cout << "| total (s) | RRT (s) | approach (s) | scoring (s) | approach trajectories | grasp scores | quality |\n"
               "|---|---|---|---|---|---|---|\n";
  if (solved == 0) {
    std::cout << "| - | - | - | - | - | - | - |\n";
    return 0;
  }
  std::cout << "| " << median(total) << " | " << median(t_rrt) << " | " << median(t_app) << " | " << median(t_score)
            << " | " << std::setprecision(1) << median(n_app) << " | " << median(n_score) << " | " << std::setprecision(4)
            << median(quality) << " |\n";
  return 0;
}

}  // namespace

void addBenchCommand(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = root.add_subcommand("bench", "Repeated Grasp-RRT runs with a table in the layout of the paper's Table I");
  sub->add_option("--scene", o->scene, "Scene name (scenes/NAME.yaml) or file");
  sub->add_option("--suite", o->suite, "table2: RRT, IK-RRT and Grasp-RRT on compare_free / compare_obstacle (Table II)");
  sub->add_option("--ompl-log", o->ompl_log, "table2: also write the runs in the OMPL benchmark log format");
  sub->add_option("--collision-sets", o->collision_sets,
                  "table2: full (every link pair) or paper (the authors' sets: scenes/*_paper_sets.yaml)")
      ->check(CLI::IsMember({"full", "paper"}))
      ->capture_default_str();
  sub->add_option("--reachability-samples", o->reachability_samples, "table2: samples of the reachability map")
      ->capture_default_str();
  sub->add_option("--runs", o->runs, "Number of runs (seeds seed, seed+1, ...)")->capture_default_str();
  sub->add_option("--seed", o->seed, "First seed")->capture_default_str();
  CLI::Option* timeout = sub->add_option("--timeout", o->timeout, "Time-out per run (s; table2: 30 unless given)")->capture_default_str();
  sub->add_option("--min-quality", o->min_quality, "Minimum grasp quality (0: any force-closure grasp)")->capture_default_str();
  sub->add_option("--hand", o->hand, "Hand (default: the scene task's)");
  sub->add_option("--criterion", o->criterion, "Grasp acceptance: force-closure (the paper's) or lift (see plan --help)")
      ->check(CLI::IsMember({"force-closure", "lift"}))
      ->capture_default_str();
  addMinLiftMarginOption(*sub, o->min_lift_margin);
  sub->add_option("--grasp-probability", o->grasp_probability,
                  "Grasp-RRT: probability of a grasp attempt per iteration (the authors' 0.1)")->capture_default_str();
  addApproachOption(*sub, o->approach);
  sub->add_option("--out", o->out, "Write one JSON object per run to this file");
  addBimanualOptions(*sub, o->bimanual);
  sub->callback([o, timeout, &exit_code] {
    o->timeout_given = timeout->count() > 0;
    exit_code = runBench(*o);
  });
}

}  // namespace graspsim::cli
