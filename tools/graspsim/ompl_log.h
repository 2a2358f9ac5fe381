#pragma once
// Writes the OMPL benchmark log format (the text that ompl_benchmark_statistics.py turns into
// a database for Planner Arena) from graspsim runs: one experiment, one "planner" per
// (scene, planner) pair, with our run properties (times per phase, grasp quality, approach
// moves, IK calls) besides the standard time / solved / status fields.

#include <map>
#include <string>
#include <vector>

#include "plan/plan.h"

namespace graspsim::cli {

class OmplLogWriter {
 public:
  OmplLogWriter(std::string path, std::string experiment, double time_limit_s, int runs);
  void addRun(const std::string& scene, const std::string& planner, const Plan& plan, unsigned long long seed,
              double grasp_planning_s, double ik_s, double motion_s);
  /// Writes the file (throws Error naming it on failure).
  void write(double total_time_s) const;

 private:
  struct Run {
    std::vector<std::string> values;  // in property order
  };
  std::string path_, experiment_;
  double time_limit_s_;
  int runs_;
  std::vector<std::string> order_;                   // "planner@scene" in first-seen order
  std::map<std::string, std::vector<Run>> runs_by_;  // per planner@scene
};

}  // namespace graspsim::cli
