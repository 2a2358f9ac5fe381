#include "planners/planning_arm.h"

#include "core/error.h"
#include "grasp/hand_closing.h"

namespace graspsim {

const HandSpec& planningHand(const Scene& scene, const std::string& hand) {
  return scene.robot->requireHand(hand.empty() ? scene.task.hands.front() : hand, "hand");
}

const JointGroup& planningGroup(const Scene& scene, const HandSpec& hand, const std::string& group) {
  return group.empty() ? scene.groupForHand(hand.name) : scene.robot->requireGroup(group, "group");
}

Eigen::VectorXd validStart(CollisionWorld& world, const Scene& scene, const HandSpec& hand, int preshape) {
  Eigen::VectorXd q0 = scene.q_start;
  applyPreshape(hand, preshape, q0);
  const CollisionReport start = world.check(q0);
  if (!start.valid) throw Error(scene.source, "start configuration is invalid: " + start.describe());
  return q0;
}

}  // namespace graspsim
