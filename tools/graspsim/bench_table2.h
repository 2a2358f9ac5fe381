#pragma once
// `graspsim bench --suite table2`: the paper's comparative study (Table II).

#include <string>

#include "planners/grasp_rrt.h"

namespace graspsim::cli {

struct Table2Options {
  int runs = 50;
  unsigned long long seed = 1;
  double timeout = 30.0;  ///< s per query and planner (grasp planning included)
  std::string out;        ///< JSON lines, one per run
  std::string ompl_log;   ///< OMPL benchmark log (ompl_benchmark_statistics.py, Planner Arena)
  long reachability_samples = 1000000;
  double grasp_probability = 0.1;  ///< Grasp-RRT's p_grasp (the baselines have none)
  ApproachRule approach = GraspRrtOptions{}.approach_rule;  ///< Grasp-RRT's grasp attempts
  std::string scenes_dir = "scenes";
  /// "full": compare_free / compare_obstacle; "paper": their *_paper_sets variants, which check
  /// only the authors' collision sets (the scene files say which pairs).
  std::string collision_sets = "full";
};

/// Runs RRT, IK-RRT and Grasp-RRT on compare_free (50 grasps) and compare_obstacle (200 grasps)
/// with the same seeds and prints the Table II layout. Returns the exit code.
int runTable2Suite(const Table2Options& options);

}  // namespace graspsim::cli
