#include "control/lift_motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/cartesian.h"
#include "control/retime.h"

namespace graspsim {

double commandVelocityLimit(const Joint& joint) { return joint.max_velocity > 0 ? joint.max_velocity : 1.0; }

Eigen::VectorXd liftVelocityLimits(const RobotModel& model, const JointGroup& group) {
  Eigen::VectorXd vmax(group.size());
  for (int c = 0; c < group.size(); ++c) vmax[c] = commandVelocityLimit(model.joints[group.joints[c]]);
  return vmax;
}

LiftMotion commandLift(const RobotModel& model, const Eigen::Isometry3d& X_WR, const JointGroup& group,
                       const std::vector<int>& frames, const Eigen::VectorXd& q_full, const LiftMotionOptions& o) {
  const bool usable = o.height >= 0.0 && std::isfinite(o.height) && o.speed > 0.0 && std::isfinite(o.speed) &&
                      o.acceleration > 0.0 && std::isfinite(o.acceleration) && o.time_step > 0.0 && std::isfinite(o.time_step) &&
                      o.finish_time >= 0.0 && std::isfinite(o.finish_time) && o.finish_tolerance >= 0.0;
  if (!usable) throw std::invalid_argument("commandLift: lift options must be finite, height >= 0, speed, acceleration and time step > 0");
  LiftMotion out;
  CartesianController ctl(model, X_WR, group, frames, liftVelocityLimits(model, group), q_full);
  out.start_poses = ctl.framePoses();
  const std::vector<Eigen::Isometry3d>& X_start = out.start_poses;
  // The lift height as a one-dimensional rest-to-rest path.
  const TimedPath profile = retimePath({Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, o.height)},
                                       Eigen::VectorXd::Constant(1, o.speed), Eigen::VectorXd::Constant(1, o.acceleration));
  out.profile_duration = profile.duration();
  // As the lift test counts its steps: a duration takes the steps that cover it.
  auto steps = [&](double t) { return static_cast<long>(std::ceil(t / o.time_step - 1e-9)); };
  auto command = [&](double s, double sdot) {
    std::vector<Eigen::Isometry3d> X_des = X_start;
    for (auto& X : X_des) X.translation().z() += s;
    out.qd.push_back(ctl.step(X_des, std::vector<Eigen::Vector3d>(X_start.size(), Eigen::Vector3d(0, 0, sdot)), o.time_step));
    out.q.push_back(ctl.command());
  };
  Eigen::VectorXd s(1), sdot(1);
  for (long k = 1; k <= steps(profile.duration()); ++k) {
    profile.sample(k * o.time_step, s, sdot);
    command(s[0], sdot[0]);
  }
  out.profile_steps = static_cast<long>(out.q.size());
  auto rise = [&] {
    double least = INFINITY;
    const std::vector<Eigen::Isometry3d> X = ctl.framePoses();
    for (std::size_t i = 0; i < X.size(); ++i) least = std::min(least, X[i].translation().z() - X_start[i].translation().z());
    return least;
  };
  for (long k = 1; k <= steps(o.finish_time) && o.height - rise() > o.finish_tolerance; ++k) command(o.height, 0.0);
  out.commanded_rise = rise();
  return out;
}

}  // namespace graspsim
