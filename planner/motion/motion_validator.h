#pragma once
// MotionValidator: configuration and edge validity for one planning group, with edges checked
// at a resolution stated in metres of robot motion. For every group joint i a radius r_i bounds
// the distance from its axis to any point of the links it moves, in any configuration (the sum
// of the joint offsets down the chain plus the largest shape extent, by the triangle
// inequality). A move dq then displaces no robot point by more than sum_i r_i |dq_i|, so
// checking an edge at ceil(that / resolution) evenly spaced points means no point of the robot
// moves more than `resolution` between two checks.

#include <Eigen/Core>
#include <vector>

#include "collision/collision_world.h"
#include "robot/kinematics.h"

namespace graspsim {

class MotionValidator {
 public:
  /// `world` keeps the values of the joints outside the group (its current configuration).
  MotionValidator(CollisionWorld& world, const JointGroup& group, double resolution_m);

  bool isValid(const Eigen::VectorXd& q_group);
  /// Checks the segment q0 -> q1 (q0 is assumed valid) in bisection order.
  bool isEdgeValid(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);
  /// Upper bound of any robot point's displacement for the move q0 -> q1 (m).
  double displacementBound(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;
  /// Points checked on an edge (excluding q0).
  int edgeChecks(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;

  const JointGroup& group() const { return group_; }
  CollisionWorld& world() { return world_; }
  double resolution() const { return resolution_; }
  const Eigen::VectorXd& radii() const { return radii_; }

  /// The full configuration with the group's joints set to q_group (others from the world).
  Eigen::VectorXd fullConfiguration(const Eigen::VectorXd& q_group) const;

 private:
  CollisionWorld& world_;
  JointGroup group_;
  double resolution_;
  Eigen::VectorXd radii_;
  Eigen::VectorXd base_;  // full configuration for the joints outside the group
};

/// The per-joint radii described above, for a group of `model`.
Eigen::VectorXd sweptRadii(const RobotModel& model, const JointGroup& group);

}  // namespace graspsim
