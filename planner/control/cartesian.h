#pragma once
// Resolved-rate Cartesian motion of one or more hand frames through the arm Jacobian, with
// damped least squares (Nakamura & Hanafusa 1986; Wampler 1986):
//
//   qdot = J^T (J J^T + lambda^2 I)^-1 V,   V = V_ff + K (X_des (-) X(q_cmd)),
//
// integrated on the *commanded* configuration q_cmd (a kinematic reference the joint motors
// then track), so the reference is smooth and free of measurement noise; the error term K pulls
// q_cmd back onto the desired pose when damping or clamping makes it lag. J is the geometric
// Jacobian (linear rows then angular, world frame) stacked for every frame. Joint velocities
// are scaled down together so that none exceeds its limit, and q_cmd stays within the limits.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace graspsim {

/// qdot = J^T (J J^T + lambda^2 I)^-1 V. lambda in the units of J (m and rad per rad).
Eigen::VectorXd dampedLeastSquares(const Eigen::MatrixXd& J, const Eigen::VectorXd& V, double lambda);

struct CartesianOptions {
  double damping = 0.02;  ///< lambda of the damped least squares
  double gain = 20.0;     ///< 1/s, pose error feedback K
};

/// Moves a group's commanded configuration so that the given frames follow desired world poses.
class CartesianController {
 public:
  /// `frames` are model frame indices (e.g. the GCPs of the hands), driven by the joints of
  /// `group`. vmax: per group joint velocity limit (rad/s or m/s). q_full: the starting
  /// commanded configuration (joints outside the group stay at these values).
  CartesianController(const RobotModel& model, const Eigen::Isometry3d& X_WB, JointGroup group, std::vector<int> frames,
                      Eigen::VectorXd vmax, const Eigen::VectorXd& q_full, CartesianOptions options = {});

  /// Current world poses of the frames at the commanded configuration.
  std::vector<Eigen::Isometry3d> framePoses() const;
  /// One step of length dt toward the desired poses X_des (one per frame) moving with linear
  /// velocities v_ff (world, m/s; angular feed-forward 0). Returns the group joint velocity
  /// used; the commanded configuration advances by it.
  Eigen::VectorXd step(const std::vector<Eigen::Isometry3d>& X_des, const std::vector<Eigen::Vector3d>& v_ff, double dt);

  /// The commanded full configuration.
  const Eigen::VectorXd& command() const { return state_.q; }
  const JointGroup& group() const { return group_; }

 private:
  const RobotModel& model_;
  Eigen::Isometry3d X_WB_;
  JointGroup group_;
  std::vector<int> frames_;
  Eigen::VectorXd vmax_, lower_, upper_;
  CartesianOptions options_;
  RobotState state_;
};

}  // namespace graspsim
