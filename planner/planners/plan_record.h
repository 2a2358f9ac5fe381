#pragma once
// What every planner writes into a Plan the same way: a closed hand as a PlanGrasp, the lift
// criterion's settings among the plan's options, and the joint names of a group.

#include <map>
#include <string>
#include <vector>

#include "grasp/grasp_evaluation.h"
#include "grasp/hand_closing.h"
#include "grasp/lift_criterion.h"
#include "plan/plan.h"
#include "robot/robot.h"

namespace graspsim {

/// The grasp of `hand` closed as `closing` (its finger values and contacts, by name) in
/// `preshape`, with the score's ε, ϱ and force closure. The lift margin is left to the caller:
/// not every planner records one for every grasp.
PlanGrasp recordGrasp(const RobotModel& model, const HandSpec& hand, const std::string& preshape,
                      const HandClosingResult& closing, const GraspScore& score);

/// The lift criterion's settings as plan options (criterion_lift = 1 and its parameters).
void recordLiftOptions(const LiftCriterionOptions& lift, std::map<std::string, double>& options);

/// The names of a group's joints, in path order.
std::vector<std::string> jointNames(const RobotModel& model, const JointGroup& group);

}  // namespace graspsim
