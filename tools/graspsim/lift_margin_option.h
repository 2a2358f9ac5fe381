#pragma once
// --min-lift-margin on the commands that run Grasp-RRT (plan, run, bench): the lift margin a
// grasp needs under the lift criterion (grasp/lift_criterion.h, LiftCriterionOptions::min_margin;
// GraspRrtOptions::validate refuses one that is not a finite number > 0).

#include <CLI/CLI.hpp>

namespace graspsim::cli {

inline void addMinLiftMarginOption(CLI::App& sub, double& min_margin) {
  sub.add_option("--min-lift-margin", min_margin,
                 "With --criterion lift: the lift margin a grasp needs (1: it holds the lift's wrenches within the grip; "
                 "more asks for headroom)")
      ->capture_default_str();
}

}  // namespace graspsim::cli
