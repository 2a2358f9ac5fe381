#pragma once
// Which arm a single-arm query plans with, as every planner resolves it: the hand (named, else
// the scene task's first), the group that moves it (named, else the scene's for that hand), and
// the start configuration with the hand in its preshape, which must be valid.

#include <Eigen/Core>
#include <string>

#include "collision/collision_world.h"
#include "robot/robot.h"
#include "scene/scene.h"

namespace graspsim {

/// Throws Error naming "hand" for a hand the robot does not have.
const HandSpec& planningHand(const Scene& scene, const std::string& hand);
/// Throws Error naming "group" for a group the robot does not have.
const JointGroup& planningGroup(const Scene& scene, const HandSpec& hand, const std::string& group);
/// The scene's start with `hand` in `preshape`, checked in `world`; throws Error naming the
/// scene when it is not valid (nothing could be planned from it).
Eigen::VectorXd validStart(CollisionWorld& world, const Scene& scene, const HandSpec& hand, int preshape);

}  // namespace graspsim
