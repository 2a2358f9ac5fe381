#pragma once
// Several arms moving at once, as the bimanual planner executes two single-arm paths: each
// arm's path (piecewise linear in its planning group's coordinates) is timed at constant speed
// per segment, each segment as fast as the joint velocity limits allow, and every arm's timing
// is stretched to the longest one, so that all arms leave and arrive together. The combined
// motion is checked with the full-robot collision check (arm against arm included) at points
// where no point of any arm moves more than `resolution` (the MotionValidator bound).

#include <Eigen/Core>
#include <vector>

#include "collision/collision_world.h"
#include "robot/kinematics.h"

namespace graspsim {

struct ArmMotion {
  const JointGroup* group = nullptr;
  std::vector<Eigen::VectorXd> path;  ///< group coordinates, start first
};

/// Arrival times at the waypoints (s, the first 0): segment i takes max_j |Δq_j| / v_j, with v_j
/// the joint's velocity limit from the model, or `default_velocity` where the model gives none.
std::vector<double> uniformArrivalTimes(const RobotModel& model, const JointGroup& group,
                                        const std::vector<Eigen::VectorXd>& path, double default_velocity = 1.0);

/// The configuration at time t of a path with arrival times `times` (linear in between,
/// clamped to the ends).
Eigen::VectorXd sampleTimedPath(const std::vector<Eigen::VectorXd>& path, const std::vector<double>& times, double t);

/// The arms' paths as timed together: common duration, per-arm arrival times stretched to it.
struct SimultaneousTiming {
  double duration = 0.0;
  std::vector<std::vector<double>> times;  ///< per arm
};
SimultaneousTiming simultaneousTiming(const RobotModel& model, const std::vector<ArmMotion>& arms);

struct SimultaneousCheck {
  bool valid = true;
  double t = 0.0;          ///< time of the first colliding configuration found
  CollisionReport report;  ///< what collides there
  long checks = 0;         ///< configurations checked
};

/// Checks the arms' simultaneous motion from both ends inclusive. `q_base` gives every joint
/// outside the arms' groups (e.g. both hands in their preshape); the groups must not share
/// joints. Leaves the world at the last configuration checked.
SimultaneousCheck checkSimultaneousMotion(CollisionWorld& world, const Eigen::VectorXd& q_base,
                                          const std::vector<ArmMotion>& arms, double resolution,
                                          const CheckFilter& filter = {});

}  // namespace graspsim
