#include "grasp/approach.h"

#include <Eigen/SVD>
#include <cmath>

#include "core/math.h"

namespace graspsim {

const char* toString(ApproachStatus s) {
  switch (s) {
    case ApproachStatus::Reached: return "reached";
    case ApproachStatus::Collision: return "collision";
    case ApproachStatus::JointLimit: return "joint_limit";
    case ApproachStatus::Stuck: return "stuck";
    case ApproachStatus::MaxSteps: return "max_steps";
  }
  return "?";
}

Eigen::Isometry3d graspingPose(const Eigen::Isometry3d& X_WG, const Eigen::Vector3d& approach_G, const Eigen::Vector3d& p_target_W) {
  const Eigen::Vector3d a_W = X_WG.linear() * approach_G;
  const Eigen::Vector3d d_W = p_target_W - X_WG.translation();
  Eigen::Isometry3d X = X_WG;
  if (d_W.norm() > 1e-9) {
    // Shortest-arc rotation taking the approach axis onto the direction to the target.
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(a_W, d_W.normalized());
    X.linear() = q.toRotationMatrix() * X_WG.linear();
  }
  X.translation() = p_target_W;
  return X;
}

ApproachResult approachTarget(MotionValidator& validator, int gcp_frame, const Eigen::VectorXd& q_start,
                              const Eigen::Isometry3d& X_WT, const ApproachOptions& o) {
  ApproachResult out;
  CollisionWorld& world = validator.world();
  const RobotModel& model = world.model();
  const JointGroup& group = validator.group();
  const Eigen::VectorXd lower = group.gather(model.lowerLimits()), upper = group.gather(model.upperLimits());
  RobotState state;
  state.q = validator.fullConfiguration(q_start);
  Eigen::VectorXd q = q_start;
  double best_error = INFINITY;

  for (int step = 0; step < o.max_steps; ++step) {
    // Pose error of the GCP at q.
    updateKinematics(model, world.scene().X_WR, state);
    const Eigen::Isometry3d X_WG = framePose(model, state, gcp_frame);
    const Eigen::Vector3d dp = X_WT.translation() - X_WG.translation();
    const Eigen::Vector3d dr = rotationVector(X_WT.linear() * X_WG.linear().transpose());
    if (dp.norm() <= o.reached_position && dr.norm() <= o.reached_rotation) {
      out.status = ApproachStatus::Reached;
      return out;
    }
    best_error = std::min(best_error, dp.norm());
    if (dp.norm() > best_error + o.max_error_growth) {
      out.status = ApproachStatus::Stuck;
      return out;
    }
    // One limited Cartesian step, mapped through the damped pseudo-inverse.
    const double scale = std::min({1.0, o.max_translation / std::max(dp.norm(), 1e-12), o.max_rotation / std::max(dr.norm(), 1e-12)});
    Eigen::Matrix<double, 6, 1> e;
    e << scale * dp, scale * dr;
    const Eigen::MatrixXd J = frameJacobian(model, state, group, gcp_frame);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    const Eigen::VectorXd s_inv = s.array() / (s.array().square() + o.damping * o.damping);
    const Eigen::VectorXd dq = svd.matrixV() * s_inv.asDiagonal() * (svd.matrixU().transpose() * e);
    if (dq.norm() < 1e-9) {
      out.status = ApproachStatus::Stuck;
      return out;
    }
    const Eigen::VectorXd q_next = q + dq;
    if ((q_next.array() < lower.array()).any() || (q_next.array() > upper.array()).any()) {
      out.status = ApproachStatus::JointLimit;
      return out;
    }
    if (!validator.isEdgeValid(q, q_next)) {
      out.status = ApproachStatus::Collision;
      return out;
    }
    q = q_next;
    group.scatter(q, state.q);
    out.path.push_back(q);
  }
  out.status = ApproachStatus::MaxSteps;
  return out;
}

}  // namespace graspsim
