#include "motion/ik.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "core/math.h"

namespace graspsim {

const char* toString(IkStatus s) {
  switch (s) {
    case IkStatus::Solved:
      return "solved";
    case IkStatus::NotReached:
      return "not_reached";
    case IkStatus::InCollision:
      return "in_collision";
  }
  return "?";
}

IkResult solveIk(MotionValidator& validator, int frame, const Eigen::Isometry3d& X_WT, const Eigen::VectorXd& q_seed,
                 std::mt19937_64& rng, const IkOptions& o) {
  const RobotModel& model = validator.world().model();
  const Eigen::Isometry3d& X_WR = validator.world().scene().X_WR;
  const JointGroup& group = validator.group();
  IkResult out;
  RobotState state;
  state.q = validator.fullConfiguration(q_seed);
  const Eigen::VectorXd lower = group.gather(model.samplingLower(state.q)), upper = group.gather(model.samplingUpper(state.q));
  double best_score = INFINITY;
  for (int attempt = 0; attempt < o.max_attempts; ++attempt) {
    ++out.attempts;
    Eigen::VectorXd q(group.size());
    if (attempt == 0) {
      q = q_seed.cwiseMax(lower).cwiseMin(upper);
    } else {
      for (int i = 0; i < group.size(); ++i) q[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(rng);
    }
    for (int it = 0;; ++it) {
      group.scatter(q, state.q);
      updateKinematics(model, X_WR, state);
      const Eigen::Isometry3d X_WF = framePose(model, state, frame);
      const Eigen::Vector3d dp = X_WT.translation() - X_WF.translation();
      const Eigen::Vector3d dr = rotationVector(X_WT.linear() * X_WF.linear().transpose());
      const double ep = dp.norm(), er = dr.norm();
      if (ep / o.position_tolerance + er / o.rotation_tolerance < best_score) {
        best_score = ep / o.position_tolerance + er / o.rotation_tolerance;
        out.position_error = ep;
        out.rotation_error = er;
      }
      if (ep <= o.position_tolerance && er <= o.rotation_tolerance) {
        if (!o.check_collision || validator.isValid(q)) {
          out.status = IkStatus::Solved;
          out.q = q;
          return out;
        }
        ++out.collisions;
        break;
      }
      if (it >= o.max_iterations) break;
      ++out.iterations;
      Eigen::Matrix<double, 6, 1> e;
      e << dp, dr;
      const Eigen::MatrixXd J = frameJacobian(model, state, group, frame);
      const Eigen::Matrix<double, 6, 6> A =
          J * J.transpose() + o.damping * o.damping * Eigen::Matrix<double, 6, 6>::Identity();
      Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > o.max_step) dq *= o.max_step / largest;
      q = (q + dq).cwiseMax(lower).cwiseMin(upper);
    }
  }
  out.status = out.collisions > 0 ? IkStatus::InCollision : IkStatus::NotReached;
  return out;
}

}  // namespace graspsim
