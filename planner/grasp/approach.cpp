#include "grasp/approach.h"

#include <Eigen/Cholesky>
#include <algorithm>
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

namespace {

/// dq = J⁺ e by the damped pseudo-inverse, V diag(s / (s² + λ²)) Uᵀ e, computed as the equal
/// Jᵀ (J Jᵀ + λ² I)⁻¹ e: a 6x6 LDLT instead of an SVD of the 6 x n Jacobian (with λ = 1e-3 the
/// system's condition number stays below ~1e6, far inside double precision). With joint
/// weights w (the step minimises Σ w_i dq_i², w_i ≥ 1): W⁻¹ Jᵀ (J W⁻¹ Jᵀ + λ² I)⁻¹ e.
Eigen::VectorXd dampedSolve(const Eigen::MatrixXd& J, const Eigen::Matrix<double, 6, 1>& e, double damping,
                            const Eigen::VectorXd& inverse_weights) {
  const Eigen::MatrixXd JW = J * inverse_weights.asDiagonal();
  Eigen::Matrix<double, 6, 6> A = JW * J.transpose();
  A.diagonal().array() += damping * damping;
  return JW.transpose() * A.ldlt().solve(e);
}

/// One step q -> q_next within [lower, upper]. Without clamping, false when q + J⁺e leaves the
/// limits. With clamping, joints that would cross a limit are set onto it and their columns
/// removed, and the rest of the error is solved again by the other joints (at most n rounds,
/// each locks at least one joint); false when the clamped step does not reduce the error.
bool limitedStep(const Eigen::MatrixXd& J, const Eigen::Matrix<double, 6, 1>& e, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const Eigen::VectorXd& inverse_weights,
                 const ApproachOptions& o, Eigen::VectorXd& q_next) {
  const auto outside = [&](const Eigen::VectorXd& x) {
    return (x.array() < lower.array()).any() || (x.array() > upper.array()).any();
  };
  Eigen::VectorXd dq = dampedSolve(J, e, o.damping, inverse_weights);
  q_next = q + dq;
  if (!outside(q_next)) return true;
  if (!o.clamp_joint_limits) return false;
  const Eigen::Index n = q.size();
  Eigen::MatrixXd J_free = J;
  Eigen::VectorXd dq_locked = Eigen::VectorXd::Zero(n);
  std::vector<bool> locked(static_cast<std::size_t>(n), false);
  for (Eigen::Index round = 0; round < n; ++round) {
    bool crossed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (locked[i]) continue;
      const double target = q[i] + dq[i];
      if (target < lower[i] || target > upper[i]) {
        locked[i] = true;
        dq_locked[i] = std::clamp(target, lower[i], upper[i]) - q[i];
        J_free.col(i).setZero();
        crossed = true;
      }
    }
    if (!crossed) {
      q_next = (q + dq).cwiseMax(lower).cwiseMin(upper);
      // Progress test: the linearised error must shrink, else the limits block this direction.
      return (e - J * (q_next - q)).norm() < e.norm() * (1.0 - 1e-3);
    }
    // The locked joints sit on their limits; the free ones solve the rest of the error.
    dq = dq_locked + dampedSolve(J_free, e - J * dq_locked, o.damping, inverse_weights);
  }
  return false;
}

/// ApproachOptions::inertia_weighted: 1 / w_i with w_i the joint's inertia over the lightest
/// joint's (so w_i ≥ 1 and the lightest joint's column is the plain rule's); all ones otherwise.
Eigen::VectorXd inverseJointWeights(const RobotModel& model, const RobotState& state, const JointGroup& group,
                                    const ApproachOptions& o) {
  if (!o.inertia_weighted) return Eigen::VectorXd::Ones(group.size());
  const Eigen::VectorXd m = jointInertiaDiagonal(model, state, group);
  const double lightest = m.minCoeff();
  // A joint moving nothing with mass (a massless model) weighs like the plain rule.
  if (!(lightest > 0.0)) return Eigen::VectorXd::Ones(group.size());
  return (lightest / m.array()).matrix();
}

}  // namespace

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
    Eigen::VectorXd q_next;
    if (!limitedStep(J, e, q, lower, upper, inverseJointWeights(model, state, group, o), o, q_next)) {
      out.status = ApproachStatus::JointLimit;
      return out;
    }
    if ((q_next - q).norm() < 1e-9) {
      out.status = ApproachStatus::Stuck;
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
