#pragma once
// --approach learned|paper on the commands that run Grasp-RRT (plan, run, bench): the learned
// ApproachSphere with open targets (the default), or the paper's grasp attempts for reproducing
// its tables (planners/grasp_rrt.h, ApproachRule).

#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "planners/grasp_rrt.h"

namespace graspsim::cli {

inline void addApproachOption(CLI::App& sub, ApproachRule& rule) {
  static const std::map<std::string, ApproachRule> names = {{"paper", ApproachRule::kPaper},
                                                            {"learned", ApproachRule::kLearned}};
  sub.add_option("--approach", rule,
                 "Grasp attempts: learned (ApproachSphere faces drawn by what their attempts came to, targets the "
                 "hand reaches in a straight line without touching an obstacle, its roll drawn, inertia-weighted "
                 "approach steps; planners/grasp_rrt.h) or paper (the authors' Alg. 2-3, for their tables)")
      ->transform(CLI::CheckedTransformer(names))
      ->default_str(toString(rule));
}

}  // namespace graspsim::cli
