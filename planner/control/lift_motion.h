#pragma once
// The lift's commanded motion: the hands' GCPs raised along world z by the lift height with a
// trapezoidal speed profile, through the Cartesian controller (cartesian.h) on the arm joints,
// as the lift test commands it (sim/dynamics/lift_trial.h, phase 4). The controller integrates
// on its own commanded configuration, never on what the simulated arm does, so the whole command
// is known before the lift starts: the lift test replays it, and the planner asks it whether an
// arm can lift the hand from a grasp at all (a grasp whose arm has its joints against their
// limits in the lift's direction cannot, however well the hand holds the object).
//
// After the profile's time the hands are driven on toward the lift height for at most
// finish_time, until every commanded GCP is within finish_tolerance of it (a controller that
// fell behind its profile, its joint velocities scaled down near a singular arm pose, catches up
// as a real one would).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace graspsim {

struct LiftMotionOptions {
  double height = 0.10;            ///< m, the scene's lift height
  double speed = 0.1;              ///< m/s, the profile's top speed
  double acceleration = 0.5;       ///< m/s^2
  double time_step = 1e-3;         ///< s, one command per step (the simulation's)
  double finish_time = 2.0;        ///< s the hands may take beyond the profile
  double finish_tolerance = 1e-3;  ///< m below the height at which the lift is finished
};

struct LiftMotion {
  /// Per step: the commanded full configuration after it and the group's joint velocity
  /// (group order).
  std::vector<Eigen::VectorXd> q, qd;
  std::vector<Eigen::Isometry3d> start_poses;  ///< the frames at the lift start, in `frames` order
  long profile_steps = 0;          ///< steps of the profile; the rest are the finish
  double profile_duration = 0.0;   ///< s
  double commanded_rise = 0.0;     ///< m, the least rise of the commanded GCPs at the end
};

/// The velocity a command may ask of a joint: its URDF limit, 1 rad/s (or m/s) where the URDF
/// gives none. Every motion the lift test commands (approach, fingers, lift) keeps within it.
double commandVelocityLimit(const Joint& joint);
/// commandVelocityLimit of each of a group's joints, in group order.
Eigen::VectorXd liftVelocityLimits(const RobotModel& model, const JointGroup& group);

/// The commanded lift of `frames` (GCPs) by the joints of `group`, from q_full (the other joints
/// stay at its values). Throws std::invalid_argument for options no lift can use.
LiftMotion commandLift(const RobotModel& model, const Eigen::Isometry3d& X_WR, const JointGroup& group,
                       const std::vector<int>& frames, const Eigen::VectorXd& q_full, const LiftMotionOptions& options);

}  // namespace graspsim
