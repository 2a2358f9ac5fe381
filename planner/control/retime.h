#pragma once
// Time parametrisation of a joint-space path (piecewise linear between waypoints) within
// per-joint velocity and acceleration limits. Each segment is a synchronised trapezoidal
// (or triangular) velocity profile from rest to rest: every joint starts and stops together,
// the slowest joint sets the duration, and the path is followed exactly (no corner cutting),
// which is what a collision-checked path needs.

#include <Eigen/Core>
#include <vector>

namespace graspsim {

struct TimedPath {
  std::vector<Eigen::VectorXd> waypoints;
  std::vector<double> times;  ///< arrival time at each waypoint (s), times[0] = 0
  /// Per segment: duration of the acceleration phase (s), and the peak fraction-rate (1/s).
  std::vector<double> accel_time, peak_rate;

  double duration() const { return times.empty() ? 0.0 : times.back(); }
  /// Position and velocity at time t (clamped to [0, duration]).
  void sample(double t, Eigen::VectorXd& q, Eigen::VectorXd& qdot) const;
};

/// Retimes waypoints within |qdot_i| <= vmax_i and |qddot_i| <= amax_i (all limits > 0).
/// Throws std::invalid_argument for mismatched sizes, non-finite values or non-positive limits.
TimedPath retimePath(const std::vector<Eigen::VectorXd>& waypoints, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax);

}  // namespace graspsim
