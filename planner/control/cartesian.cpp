#include "control/cartesian.h"

#include <Eigen/Cholesky>
#include <algorithm>

#include "core/math.h"

namespace graspsim {

Eigen::VectorXd dampedLeastSquares(const Eigen::MatrixXd& J, const Eigen::VectorXd& V, double lambda) {
  const Eigen::MatrixXd A = J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(J.rows(), J.rows());
  return J.transpose() * A.ldlt().solve(V);
}

CartesianController::CartesianController(const RobotModel& model, const Eigen::Isometry3d& X_WB, JointGroup group,
                                         std::vector<int> frames, Eigen::VectorXd vmax, const Eigen::VectorXd& q_full,
                                         CartesianOptions options)
    : model_(model), X_WB_(X_WB), group_(std::move(group)), frames_(std::move(frames)), vmax_(std::move(vmax)), options_(options) {
  lower_ = group_.gather(model_.lowerLimits());
  upper_ = group_.gather(model_.upperLimits());
  state_.q = q_full;
  updateKinematics(model_, X_WB_, state_);
}

std::vector<Eigen::Isometry3d> CartesianController::framePoses() const {
  std::vector<Eigen::Isometry3d> out;
  for (int f : frames_) out.push_back(framePose(model_, state_, f));
  return out;
}

Eigen::VectorXd CartesianController::step(const std::vector<Eigen::Isometry3d>& X_des, const std::vector<Eigen::Vector3d>& v_ff,
                                          double dt) {
  const int nf = static_cast<int>(frames_.size());
  // Stacked task: feed-forward twist plus pose-error feedback for every frame.
  Eigen::MatrixXd J(6 * nf, group_.size());
  Eigen::VectorXd V(6 * nf);
  for (int i = 0; i < nf; ++i) {
    const Eigen::Isometry3d X = framePose(model_, state_, frames_[i]);
    J.middleRows(6 * i, 6) = frameJacobian(model_, state_, group_, frames_[i]);
    V.segment<3>(6 * i) = v_ff[i] + options_.gain * (X_des[i].translation() - X.translation());
    V.segment<3>(6 * i + 3) = options_.gain * rotationVector(X_des[i].linear() * X.linear().transpose());
  }
  Eigen::VectorXd qdot = dampedLeastSquares(J, V, options_.damping);
  // Respect the velocity limits by scaling all joints together (keeps the direction).
  double scale = 1.0;
  for (int k = 0; k < group_.size(); ++k)
    if (std::abs(qdot[k]) > vmax_[k]) scale = std::min(scale, vmax_[k] / std::abs(qdot[k]));
  qdot *= scale;
  Eigen::VectorXd q = group_.gather(state_.q) + qdot * dt;
  q = q.cwiseMax(lower_).cwiseMin(upper_);
  group_.scatter(q, state_.q);
  updateKinematics(model_, X_WB_, state_);
  return qdot;
}

}  // namespace graspsim
