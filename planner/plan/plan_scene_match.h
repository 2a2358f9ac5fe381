#pragma once
// Matching a plan's arms to a scene: the planning group by the plan's joint names, and the
// closed finger values by name. Throws Error naming the plan file when they do not fit.

#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "plan/plan.h"
#include "scene/scene.h"

namespace graspsim {

struct MatchedArm {
  JointGroup group;
  const HandSpec* hand = nullptr;
  std::vector<std::pair<int, double>> finger_values;  ///< (q index, value)
};

/// The preshape an arm's hand was planned in: the one its grasp names, else the hand's first
/// (the planner's default).
inline int plannedPreshape(const HandSpec& hand, const PlanArm& arm) {
  for (std::size_t i = 0; i < hand.preshapes.size(); ++i)
    if (hand.preshapes[i].name == arm.grasp.preshape) return static_cast<int>(i);
  return 0;
}

/// Arm `i` of the plan; its closed finger values as every reader takes them (closedFingerValues).
inline MatchedArm matchArm(const Scene& scene, const Plan& plan, std::size_t i, const std::string& plan_file) {
  const PlanArm& arm = plan.arms[i];
  MatchedArm m;
  const RobotModel& model = scene.robot->model;
  m.hand = scene.robot->findHand(arm.hand);
  if (!m.hand) throw Error(plan_file, "arms: the scene's robot has no hand '" + arm.hand + "'");
  m.group = makeJointGroup(model, arm.group.empty() ? "plan" : arm.group, arm.joint_names, plan_file + ": joint_names");
  for (const auto& [name, v] : closedFingerValues(plan, i)) {
    const int j = model.findJoint(name);
    if (j < 0 || !model.joints[j].movable()) throw Error(plan_file, "grasp.hand_joint_values: unknown joint '" + name + "'");
    m.finger_values.emplace_back(model.joints[j].q_index, v);
  }
  return m;
}

}  // namespace graspsim
