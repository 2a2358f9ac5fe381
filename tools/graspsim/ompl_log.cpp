#include "ompl_log.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>
#include <utility>

#include "core/error.h"

namespace graspsim::cli {

namespace {

/// The per-run properties: name with its type, as the format wants them.
const std::vector<std::string>& propertyNames() {
  static const std::vector<std::string> names = {"time REAL",
                                                 "solved BOOLEAN",
                                                 "grasp planning time REAL",
                                                 "ik solving time REAL",
                                                 "motion planning time REAL",
                                                 "grasp quality REAL",
                                                 "grasp contacts INTEGER",
                                                 "approach moves INTEGER",
                                                 "ik calls INTEGER",
                                                 "graph states INTEGER",
                                                 "collision checks INTEGER",
                                                 "iterations INTEGER",
                                                 "seed INTEGER"};
  return names;
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}

}  // namespace

OmplLogWriter::OmplLogWriter(std::string path, std::string experiment, double time_limit_s, int runs)
    : path_(std::move(path)), experiment_(std::move(experiment)), time_limit_s_(time_limit_s), runs_(runs) {
  std::ofstream probe(path_);  // fail before the runs, not after
  if (!probe) throw Error(path_, "cannot open for writing");
}

void OmplLogWriter::addRun(const std::string& scene, const std::string& planner, const Plan& plan,
                           unsigned long long seed, double grasp_planning_s, double ik_s, double motion_s) {
  const std::string key = planner + "@" + scene;
  if (!runs_by_.count(key)) order_.push_back(key);
  auto extra = [&](const char* k) {
    const auto it = plan.stats.extra.find(k);
    return it == plan.stats.extra.end() ? 0.0 : it->second;
  };
  const PlanStats& s = plan.stats;
  Run run;
  run.values = {num(s.total_time_s),
                plan.success() ? "1" : "0",
                num(grasp_planning_s),
                num(ik_s),
                num(motion_s),
                plan.success() ? num(plan.grasp.quality) : "",
                plan.success() ? std::to_string(plan.grasp.contacts.size()) : "",
                std::to_string(s.approach_trajectories),
                num(extra("ik_calls")),
                std::to_string(s.nodes),
                std::to_string(s.collision_checks),
                std::to_string(s.iterations),
                std::to_string(seed)};
  runs_by_[key].push_back(std::move(run));
}

void OmplLogWriter::write(double total_time_s) const {
  std::ofstream f(path_);
  if (!f) throw Error(path_, "cannot open for writing");
  char host[256] = "unknown";
  gethostname(host, sizeof(host) - 1);
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  f << "graspsim version " << GRASPSIM_VERSION << '\n'
    << "Experiment " << experiment_ << '\n'
    << "Running on " << host << '\n'
    << "Starting at " << date << '\n'
    << "<<<|\n"
    << "graspsim bench: planners named planner@scene; seeds 1 + run index per query\n"
    << "|>>>\n"
    << "0 is the random seed\n"
    << time_limit_s_ << " seconds per run\n"
    << "0 MB per run\n"
    << runs_ << " runs per planner\n"
    << total_time_s << " seconds spent to collect the data\n"
    << order_.size() << " planners\n";
  for (const auto& key : order_) {
    const auto& runs = runs_by_.at(key);
    f << key << '\n' << "0 common properties\n" << propertyNames().size() << " properties for each run\n";
    for (const auto& p : propertyNames()) f << p << '\n';
    f << runs.size() << " runs\n";
    for (const auto& r : runs) {
      for (const auto& v : r.values) f << v << "; ";
      f << '\n';
    }
    f << ".\n";
  }
  if (!f) throw Error(path_, "write failed");
}

}  // namespace graspsim::cli
