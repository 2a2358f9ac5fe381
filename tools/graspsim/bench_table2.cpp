// The Table II study: for each scene and seed, the stepwise pipeline ("RRT"), IK-RRT and
// Grasp-RRT answer the same query with the same seed. The baselines plan their grasp set per
// query (no grasp data exists beforehand) and filter it with a reachability map that is built
// once, before all runs, and reported on its own line. Times are wall clock; the table shows
// means over the solved runs (the paper reports averages) and the median total.

#include "bench_table2.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>

#include "planners/plan_request.h"
#include "cli_util.h"
#include "core/error.h"
#include "ompl_log.h"
#include "planners/grasp_rrt.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct Row {
  int runs = 0, solved = 0;
  std::vector<double> total, grasp, ik, motion, quality;
};

double mean(const std::vector<double>& v) {
  return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}
std::string ms(double s) {
  if (std::isnan(s)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(0) << 1000.0 * s << " ms";
  return o.str();
}
double extra(const Plan& p, const char* key) {
  const auto it = p.stats.extra.find(key);
  return it == p.stats.extra.end() ? 0.0 : it->second;
}

}  // namespace

int runTable2Suite(const Table2Options& o) {
  if (o.runs < 1) throw Error("--runs", "must be at least 1");
  requireSeconds("--timeout", o.timeout, kMaxPlanningSeconds);
  if (!(o.timeout > 0.0)) throw Error("--timeout", "must be positive");
  const std::vector<std::pair<std::string, int>> cases = {{"compare_free", 50}, {"compare_obstacle", 200}};
  const std::vector<std::string> planners = {"rrt", "ik-rrt", "grasp-rrt"};
  std::ofstream jsonl;
  if (!o.out.empty()) {
    jsonl.open(o.out);
    if (!jsonl) throw Error(o.out, "cannot open for writing");
  }
  std::unique_ptr<OmplLogWriter> ompl;
  if (!o.ompl_log.empty()) ompl = std::make_unique<OmplLogWriter>(o.ompl_log, "graspsim_table2", o.timeout, o.runs);
  const bool tty = isatty(STDERR_FILENO);
  const auto t_suite = std::chrono::steady_clock::now();

  // The reachability map: built once for the (shared) planning group, before any query.
  std::vector<std::shared_ptr<const Scene>> scenes;
  if (o.collision_sets != "full" && o.collision_sets != "paper")
    throw Error("--collision-sets", "expected full or paper, not '" + o.collision_sets + "'");
  const std::string variant = o.collision_sets == "paper" ? "_paper_sets" : "";
  for (const auto& [name, count] : cases) scenes.push_back(loadScene(o.scenes_dir + "/" + name + variant + ".yaml"));
  const Scene& s0 = *scenes.front();
  const HandSpec& hand = s0.robot->requireHand(s0.task.hands.front(), "scene");
  const JointGroup& group = s0.groupForHand(hand.name);
  for (const auto& s : scenes)
    if (s->groupForHand(s->task.hands.front()).name != group.name || s->task.hands.front() != hand.name ||
        !(s->q_start - s0.q_start).isZero() || !s->X_WR.isApprox(s0.X_WR))
      throw Error(s->source,
                  "the Table II scenes must share the hand, group, robot pose and start (one reachability map)");
  ReachabilityOptions ro;
  ro.samples = o.reachability_samples;
  const auto map = std::make_shared<ReachabilityMap>(
      ReachabilityMap::build(*s0.robot, group, hand.gcp_frame, hand.approach_G, s0.q_start, ro, o.seed));

  std::map<std::string, std::map<std::string, Row>> rows;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& scene = scenes[c];
    const int grasp_count = cases[c].second;
    for (int r = 0; r < o.runs; ++r) {
      const unsigned long long seed = o.seed + static_cast<unsigned long long>(r);
      for (const auto& planner : planners) {
        Plan plan;
        if (planner == "grasp-rrt") {
          GraspRrtOptions g;
          g.termination.timeout_s = o.timeout;
          g.grasp_probability = o.grasp_probability;
          g.approach_rule = o.approach;
          plan = planGraspRrt(scene, g, seed);
        } else {
          GraspRrtOptions common;
          common.termination.timeout_s = o.timeout;
          BaselinePlanArgs args;
          args.grasp_count = grasp_count;
          BaselineOptions b = baselineOptions(common, args);
          b.reachability = map;
          plan = planBaseline(planner, scene, b, seed);
        }
        const PlanStats& s = plan.stats;
        const double t_grasp = extra(plan, "grasp_planning_time_s"), t_ik = extra(plan, "ik_time_s");
        const double t_motion = planner == "grasp-rrt" ? s.total_time_s : extra(plan, "motion_planning_time_s");
        Row& row = rows[cases[c].first][planner];
        ++row.runs;
        if (plan.success()) {
          ++row.solved;
          row.total.push_back(s.total_time_s);
          row.grasp.push_back(t_grasp);
          row.ik.push_back(t_ik);
          row.motion.push_back(t_motion);
          row.quality.push_back(plan.grasp.quality);
        }
        nlohmann::json j{{"suite", "table2"},
                         {"scene", scene->name},
                         {"planner", plan.planner},
                         {"seed", seed},
                         {"status", toString(plan.status)},
                         {"total_time_s", s.total_time_s},
                         {"grasp_planning_time_s", t_grasp},
                         {"ik_time_s", t_ik},
                         {"motion_planning_time_s", t_motion},
                         {"quality", plan.grasp.quality},
                         {"contacts", plan.grasp.contacts.size()},
                         {"nodes", s.nodes},
                         {"iterations", s.iterations},
                         {"collision_checks", s.collision_checks},
                         {"approach_trajectories", s.approach_trajectories},
                         {"grasp_scores", s.grasp_scores},
                         {"ik_calls", extra(plan, "ik_calls")},
                         {"planned_grasps", extra(plan, "planned_grasps")},
                         {"reachable_grasps", extra(plan, "reachable_grasps")},
                         {"timeout_s", o.timeout}};
        if (jsonl) jsonl << j.dump() << '\n' << std::flush;
        if (ompl) ompl->addRun(scene->name, planner, plan, seed, t_grasp, t_ik, t_motion);
      }
      if (tty) std::cerr << "\r" << scene->name << ": run " << r + 1 << "/" << o.runs << "   " << std::flush;
    }
    if (tty) std::cerr << '\n';
  }
  if (ompl) ompl->write(std::chrono::duration<double>(std::chrono::steady_clock::now() - t_suite).count());

  std::cout << "Table II: RRT (stepwise), IK-RRT and Grasp-RRT, " << o.runs << " runs each, seeds " << o.seed << ".."
            << o.seed + o.runs - 1 << ", time-out " << o.timeout << " s per query, Grasp-RRT grasp probability "
            << o.grasp_probability << ", approach " << toString(o.approach) << "; means over the solved runs\n";
  std::cout << "collision sets: "
            << (o.collision_sets == "paper" ? "the authors' (scenes/*_paper_sets.yaml: only the moving arm against the body)"
                                            : "full (every link pair the hand description does not allow)")
            << "\n";
  std::cout << "reachability map (built once, not in the rows): group " << group.name << ", " << map->samples()
            << " samples, " << map->filledBins() << "/" << map->totalBins() << " bins, " << ms(map->buildTime())
            << "\n\n";
  std::cout << "| | solved | Total | Grasp Planning | IK-Solving | Motion Planning | median total | 90th pct total | quality |\n"
               "|---|---|---|---|---|---|---|---|---|\n";
  const std::map<std::string, std::string> label = {{"rrt", "RRT"}, {"ik-rrt", "IK-RRT"}, {"grasp-rrt", "Grasp-RRT"}};
  for (const auto& [name, count] : cases) {
    std::cout << "| " << (name == "compare_free" ? "No Obstacle" : "With Obstacle") << ", " << count
              << " grasps | | | | | | | | |\n";
    for (const auto& planner : planners) {
      const Row& row = rows[name][planner];
      const bool baseline = planner != "grasp-rrt";
      std::cout << "| " << label.at(planner) << " | " << row.solved << "/" << row.runs << " | " << ms(mean(row.total))
                << " | " << (baseline ? ms(mean(row.grasp)) : "-") << " | "
                << (planner == "rrt" ? ms(mean(row.ik)) : "-") << " | " << ms(mean(row.motion)) << " | "
                << ms(median(row.total)) << " | " << ms(quantile(row.total, 0.9)) << " | " << std::setprecision(4) << std::fixed << mean(row.quality) << " |\n";
    }
  }
  std::cout << '\n';
  for (const auto& [name, count] : cases) {
    const double g = mean(rows[name]["grasp-rrt"].total);
    for (const char* b : {"rrt", "ik-rrt"}) {
      const double t = mean(rows[name][b].total);
      const Row &gr = rows[name]["grasp-rrt"], &br = rows[name][b];
      std::cout << name << ": Grasp-RRT is " << std::setprecision(1) << std::fixed << t / g << "x faster than "
                << label.at(b) << " (mean totals over solved runs: Grasp-RRT solved " << gr.solved << "/" << gr.runs
                << ", " << label.at(b) << " " << br.solved << "/" << br.runs
                << "; the paper: " << (name == std::string("compare_free") ? ">= 8x" : ">= 2.4x") << ")\n";
    }
  }
  return 0;
}

}  // namespace graspsim::cli
