#pragma once
// MotionValidator: configuration and edge validity for one planning group, with edges checked
// at a resolution stated in metres of robot motion: no point of the robot moves more than
// `resolution` between two checked configurations of an edge.
//
// The bound. Rotating joint k by dq_k moves a point at distance rho from its axis by at most
// rho |dq_k|. At the edge's start q0, rho_k(q0) is the largest distance from joint k's axis to
// a corner of the bounding boxes of the shapes it moves. During the edge the joints below k
// move too, which can carry points farther from k's axis by at most R_j |dq_j| for each such
// revolute joint j (|dq_j| for a prismatic one), with R_j a configuration-independent radius
// (the chain of joint offsets down to the farthest shape, by the triangle inequality). So
//   displacement <= sum_k |dq_k| (rho_k(q0) + sum_{j below k} R_j |dq_j|)   (revolute k),
// plus |dq_k| for a prismatic k. Checking an edge at ceil(bound / resolution) evenly spaced
// points keeps every step within the resolution.
//
// The cross terms grow with the square of the edge's length, so a long edge (a shortcut while
// pruning) is bounded piece by piece: m pieces shrink the cross terms m-fold, each piece is
// bounded from its own start configuration (where rho is exact), and the edge is checked at the
// even spacing its worst piece needs; m balances the checks saved against one forward
// kinematics per piece. For a 3 rad shortcut of ARMAR-III's arm this needs a
// fraction of the checks one bound from q0 asks for.

#include <Eigen/Core>
#include <vector>

#include "collision/collision_world.h"
#include "motion/path_pruning.h"
#include "robot/kinematics.h"

namespace graspsim {

class MotionValidator {
 public:
  /// `base` is the full configuration whose joints outside the group stay where they are (the
  /// rest of the robot, the hand in its preshape). It must be valid: configurations are then
  /// checked only for what the group's motion changes. The world's current configuration plays
  /// no part: every check sets the configuration it tests.
  MotionValidator(CollisionWorld& world, const JointGroup& group, const Eigen::VectorXd& base, double resolution_m);

  bool isValid(const Eigen::VectorXd& q_group);
  /// Checks the segment q0 -> q1 (q0 is assumed valid) in bisection order.
  bool isEdgeValid(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);
  /// Upper bound of any robot point's displacement for the move q0 -> q1 (m).
  double displacementBound(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;
  /// Cost of bounding one piece (a forward kinematics) in collision checks.
  static constexpr double kPieceCost = 4.0;
  /// Points checked on an edge (excluding q0).
  int edgeChecks(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;

  const JointGroup& group() const { return group_; }
  CollisionWorld& world() { return world_; }
  double resolution() const { return resolution_; }
  const Eigen::VectorXd& radii() const { return radii_; }

  /// The full configuration with the group's joints set to q_group (others from the base).
  Eigen::VectorXd fullConfiguration(const Eigen::VectorXd& q_group) const;

 private:
  CollisionWorld& world_;
  JointGroup group_;
  double resolution_;
  Eigen::VectorXd radii_;                        // R_k: configuration-independent swept radii
  Eigen::VectorXd growth_;                       // per group joint: R_k, or 1 for a prismatic joint
  std::vector<std::vector<int>> moved_links_;    // per group joint: the links with geometry it moves
  std::vector<std::vector<int>> below_;          // per group joint: the group joints below it
  std::vector<std::vector<Eigen::Vector3d>> corners_;  // per link: shape bounding-box corners (link frame)
  Eigen::VectorXd base_;  // full configuration for the joints outside the group (the constructor's)
  CheckSubset subset_;    // what the group's motion can change
  std::vector<int> swept_links_;  // links any group joint moves
  mutable RobotState state_;  // scratch for the bounds' forward kinematics
  mutable std::vector<std::vector<Eigen::Vector3d>> world_corners_;  // per swept link, at the piece's start

  /// The bound for the move q0 -> q0 + dq (dq: absolute joint steps).
  double pieceBound(const Eigen::VectorXd& q0, const Eigen::VectorXd& dq) const;
  int pieceCount(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;
  struct PieceBounds {
    int pieces = 1;
    double sum = 0.0, worst = 0.0;  ///< of the pieces' bounds (m)
  };
  PieceBounds boundPieces(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;
};

/// v's edge check as an EdgeValidator (for pruning); v must outlive it.
inline EdgeValidator edgeValidator(MotionValidator& v) {
  return [&v](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return v.isEdgeValid(a, b); };
}

/// The per-joint radii described above, for a group of `model`.
Eigen::VectorXd sweptRadii(const RobotModel& model, const JointGroup& group);

}  // namespace graspsim
