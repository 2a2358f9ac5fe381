#pragma once
// --approach paper|learned on the commands that run Grasp-RRT (plan, run, bench): the paper's
// grasp attempts for reproducing its tables, or the learned ApproachSphere with open targets
// (planners/grasp_rrt.h, ApproachRule).

#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "planners/grasp_rrt.h"

namespace graspsim::cli {

inline void addApproachOption(CLI::App& sub, ApproachRule& rule) {
  static const std::map<std::string, ApproachRule> names = {{"paper", ApproachRule::kPaper},
                                                            {"learned", ApproachRule::kLearned}};
  sub.add_option("--approach", rule,
                 "Grasp attempts: paper (the authors' Alg. 2-3, the default) or learned (for clutter: ApproachSphere "
                 "faces drawn by what their attempts came to, targets with a straight way free of obstacles, the "
                 "hand's roll drawn; planners/grasp_rrt.h)")
      ->transform(CLI::CheckedTransformer(names))
      ->default_str(toString(rule));
}

}  // namespace graspsim::cli
