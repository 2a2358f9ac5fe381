#include "plan/plan_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "core/error.h"

namespace graspsim {

namespace {

std::string stemOf(const std::string& path) { return std::filesystem::path(path).stem().string(); }

std::string fmt(double v) { return messageNumber(v); }

}  // namespace

void checkPlanForScene(const Scene& scene, const Plan& plan, const std::string& where, PlanRequirement requirement) {
  const bool replay = requirement == PlanRequirement::Success;
  if (replay && !plan.success())
    throw Error(where, std::string("status: the plan is '") + toString(plan.status) + "', there is no grasp to simulate");
  if (!plan.scene.empty()) {
    const std::string ps = stemOf(plan.scene);
    if (ps != scene.name && ps != stemOf(scene.source))
      throw Error(where, "scene: the plan is for '" + plan.scene + "', not for scene '" + scene.name + "'");
  }
  if (replay && plan.arms.empty()) throw Error(where, "arms: no arm to replay");
  const Robot& robot = *scene.robot;
  const RobotModel& model = robot.model;
  const Eigen::VectorXd lower = model.lowerLimits(), upper = model.upperLimits();
  std::set<std::string> hands_seen;
  for (std::size_t i = 0; i < plan.arms.size(); ++i) {
    const PlanArm& arm = plan.arms[i];
    const std::string field = "arms[" + std::to_string(i) + "]";
    const HandSpec* hand = robot.findHand(arm.hand);
    if (!hand) throw Error(where, field + ".hand: the robot has no hand '" + arm.hand + "'");
    if (std::find(scene.task.hands.begin(), scene.task.hands.end(), arm.hand) == scene.task.hands.end())
      throw Error(where, field + ".hand: scene '" + scene.name + "' does not use hand '" + arm.hand + "'");
    if (!hands_seen.insert(arm.hand).second) throw Error(where, field + ".hand: hand '" + arm.hand + "' has two arms in the plan");
    const JointGroup group = makeJointGroup(model, arm.group.empty() ? "plan" : arm.group, arm.joint_names,
                                            where + ": " + field + ".joint_names");
    // A path moves its hand only through the joints between the robot's root and the hand:
    // another arm's joint or a finger joint in it is a plan for a different hand.
    for (int c = 0; c < group.size(); ++c) {
      const int j = model.q_joints[group.q_indices[c]];
      if (!model.isAncestorJoint(j, hand->base_link))
        throw Error(where, field + ".joint_names: '" + arm.joint_names[c] + "' does not move hand '" + arm.hand + "'");
    }
    if (!arm.grasp.preshape.empty() &&
        std::none_of(hand->preshapes.begin(), hand->preshapes.end(), [&](const Preshape& p) { return p.name == arm.grasp.preshape; }))
      throw Error(where, field + ".grasp.preshape: hand '" + arm.hand + "' has no preshape '" + arm.grasp.preshape + "'");
    if (replay && arm.pruned_path.empty()) throw Error(where, field + ".pruned_path: empty");
    if (replay && arm.pruned_path.size() < 2)
      throw Error(where, field + ".pruned_path: only the start configuration; a plan that grasps moves the hand");
    for (const auto* path : {&arm.path, &arm.pruned_path}) {
      const std::string name = path == &arm.path ? ".path" : ".pruned_path";
      for (std::size_t k = 0; k < path->size(); ++k) {
        const Eigen::VectorXd& w = (*path)[k];
        const std::string wf = field + name + "[" + std::to_string(k) + "]";
        if (w.size() != group.size())
          throw Error(where, wf + ": expected " + std::to_string(group.size()) + " values (one per joint name), got " +
                                 std::to_string(w.size()));
        for (int c = 0; c < group.size(); ++c) {
          const int q = group.q_indices[c];
          if (!std::isfinite(w[c])) throw Error(where, wf + ": not a finite number for " + arm.joint_names[c]);
          if (path == &arm.path) continue;  // the raw path is shown, not replayed
          if (w[c] < lower[q] - kPlanLimitTolerance || w[c] > upper[q] + kPlanLimitTolerance)
            throw Error(where, wf + ": " + arm.joint_names[c] + " = " + fmt(w[c]) + " is outside its limits [" + fmt(lower[q]) +
                                   ", " + fmt(upper[q]) + "]");
          if (k == 0 && std::abs(w[c] - scene.q_start[q]) > kPlanStartTolerance)
            throw Error(where, wf + ": does not start at the scene's start configuration (" + arm.joint_names[c] + " = " +
                                   fmt(w[c]) + ", scene start " + fmt(scene.q_start[q]) + ")");
        }
      }
    }
    const auto fingers = hand->fingerQIndices();
    const auto& values = closedFingerValues(plan, i);
    if (replay && values.empty()) throw Error(where, field + ".grasp.hand_joint_values: empty (no closed finger values)");
    for (const auto& [name, v] : values) {
      const int j = model.findJoint(name);
      if (j < 0 || !model.joints[j].movable()) throw Error(where, field + ".grasp.hand_joint_values: unknown joint '" + name + "'");
      const int q = model.joints[j].q_index;
      // In a bimanual plan's combined grasp the other hand's fingers appear too: skip them.
      if (std::find(fingers.begin(), fingers.end(), q) == fingers.end()) {
        bool other_hand = false;
        for (const auto& a : plan.arms)
          if (const HandSpec* h = robot.findHand(a.hand); h && h != hand) {
            const auto f = h->fingerQIndices();
            other_hand = other_hand || std::find(f.begin(), f.end(), q) != f.end();
          }
        if (!other_hand)
          throw Error(where, field + ".grasp.hand_joint_values: '" + name + "' is not a finger joint of hand '" + arm.hand + "'");
        continue;
      }
      if (!std::isfinite(v) || v < lower[q] - kPlanLimitTolerance || v > upper[q] + kPlanLimitTolerance)
        throw Error(where, field + ".grasp.hand_joint_values: " + name + " = " + fmt(v) + " is outside its limits");
    }
  }
  // Last, so that a plan edited in one copy only is named by what is wrong with that copy first.
  checkGraspCopies(plan, where);
}

}  // namespace graspsim
