#pragma once
// Forward kinematics and geometric Jacobians on a RobotModel.
//
// RobotState holds the mutable scratch for one query: the full configuration q (model.nq()
// values, q order = model.q_joints) and the world pose of every link. Frame notation:
// X_WL is link L's pose in world W; the robot root is placed at X_WB.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace graspsim {

/// A named, ordered subset of the movable joints (a planning group).
struct JointGroup {
  std::string name;
  std::vector<int> joints;     ///< joint indices
  std::vector<int> q_indices;  ///< their indices in the full configuration
  int size() const { return static_cast<int>(q_indices.size()); }
  /// Writes the group's values into a full configuration.
  void scatter(const Eigen::VectorXd& q_group, Eigen::VectorXd& q_full) const {
    for (int i = 0; i < size(); ++i) q_full[q_indices[i]] = q_group[i];
  }
  /// Reads the group's values from a full configuration.
  Eigen::VectorXd gather(const Eigen::VectorXd& q_full) const {
    Eigen::VectorXd q(size());
    for (int i = 0; i < size(); ++i) q[i] = q_full[q_indices[i]];
    return q;
  }
};

/// Builds a group from joint names (throws Error naming `where` and the unknown or fixed joint).
JointGroup makeJointGroup(const RobotModel& model, const std::string& name, const std::vector<std::string>& joint_names,
                          const std::string& where);

struct RobotState {
  Eigen::VectorXd q;                    ///< full configuration (rad / m)
  std::vector<Eigen::Isometry3d> X_WL;  ///< world pose of every link
};

/// The pose of joint j's child link in its parent link's frame at configuration q.
Eigen::Isometry3d jointTransform(const Joint& j, const Eigen::VectorXd& q);

/// Fills state.X_WL from state.q. Throws nothing; q must have model.nq() entries.
void updateKinematics(const RobotModel& model, const Eigen::Isometry3d& X_WB, RobotState& state);

/// World pose of a frame (a link or a named frame) after updateKinematics.
Eigen::Isometry3d framePose(const RobotModel& model, const RobotState& state, int frame);

/// World pose of a frame at configuration q (model.nq() values), computed along its chain of
/// ancestors only: the same products in the same order as updateKinematics + framePose, so the
/// same bits, at the cost of a few joints instead of the whole robot.
Eigen::Isometry3d framePoseAt(const RobotModel& model, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q, int frame);

/// Geometric Jacobian (6 x group.size()) of a frame's origin, world frame, rows linear then
/// angular: [v; w] = J * qdot_group. Joints that do not move the frame give zero columns.
Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(const RobotModel& model, const RobotState& state,
                                                       const JointGroup& group, int frame);

/// The diagonal of the joint-space inertia matrix for a group's joints at a state (after
/// updateKinematics): per joint, the inertia about its axis of every link it moves (kg m^2;
/// for a prismatic joint the mass it moves, kg). What moving that joint alone costs in kinetic
/// energy per unit speed squared: a hip that carries the torso, the head and the other arm
/// weighs over a hundred times a wrist (ARMAR-III at "arms ready": hip pitch 16 kg m^2, shoulder
/// 1.2, wrist 0.11).
Eigen::VectorXd jointInertiaDiagonal(const RobotModel& model, const RobotState& state, const JointGroup& group);

/// Resolves a frame or link name (throws Error naming `where` if unknown).
int requireFrame(const RobotModel& model, const std::string& name, const std::string& where);

}  // namespace graspsim
