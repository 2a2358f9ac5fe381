#include "control/retime.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graspsim {

// A segment moves s from 0 to 1 along q(s) = q0 + s * d. With the fraction rate sdot limited
// by r_max = min_i vmax_i / |d_i| and the fraction acceleration by a_max = min_i amax_i / |d_i|,
// the fastest rest-to-rest profile is a trapezoid (or a triangle when the segment is too short
// to reach r_max).
TimedPath retimePath(const std::vector<Eigen::VectorXd>& waypoints, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax) {
  if (waypoints.empty()) throw std::invalid_argument("retimePath: no waypoints");
  const auto n = waypoints.front().size();
  if (vmax.size() != n || amax.size() != n) throw std::invalid_argument("retimePath: limit vectors do not match the path");
  if (!vmax.allFinite() || !amax.allFinite() || (vmax.array() <= 0).any() || (amax.array() <= 0).any())
    throw std::invalid_argument("retimePath: limits must be finite and positive");
  TimedPath out;
  out.waypoints = waypoints;
  out.times.push_back(0.0);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    if (waypoints[k].size() != n || !waypoints[k].allFinite()) throw std::invalid_argument("retimePath: bad waypoint");
    const Eigen::VectorXd d = (waypoints[k] - waypoints[k - 1]).cwiseAbs();
    double r_max = INFINITY, a_max = INFINITY;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (d[i] <= 0.0) continue;
      r_max = std::min(r_max, vmax[i] / d[i]);
      a_max = std::min(a_max, amax[i] / d[i]);
    }
    double t_acc = 0.0, duration = 0.0, peak = 0.0;
    if (std::isfinite(r_max)) {
      t_acc = r_max / a_max;
      if (r_max * t_acc >= 1.0) {  // triangle: never reaches r_max
        t_acc = std::sqrt(1.0 / a_max);
        peak = a_max * t_acc;
        duration = 2.0 * t_acc;
      } else {
        peak = r_max;
        duration = 2.0 * t_acc + (1.0 - r_max * t_acc) / r_max;
      }
    }
    out.accel_time.push_back(t_acc);
    out.peak_rate.push_back(peak);
    out.times.push_back(out.times.back() + duration);
  }
  return out;
}

void TimedPath::sample(double t, Eigen::VectorXd& q, Eigen::VectorXd& qdot) const {
  q = waypoints.back();
  qdot = Eigen::VectorXd::Zero(q.size());
  if (waypoints.size() < 2 || t >= duration()) return;
  t = std::max(t, 0.0);
  const std::size_t k = std::upper_bound(times.begin(), times.end(), t) - times.begin();  // segment k-1 -> k
  const double tau = t - times[k - 1], T = times[k] - times[k - 1];
  const double ta = accel_time[k - 1], r = peak_rate[k - 1];
  const double a = ta > 0.0 ? r / ta : 0.0;
  double s, sdot;
  if (tau < ta) {
    s = 0.5 * a * tau * tau;
    sdot = a * tau;
  } else if (tau <= T - ta) {
    s = 0.5 * a * ta * ta + r * (tau - ta);
    sdot = r;
  } else {
    const double rem = T - tau;
    s = 1.0 - 0.5 * a * rem * rem;
    sdot = a * rem;
  }
  const Eigen::VectorXd d = waypoints[k] - waypoints[k - 1];
  q = waypoints[k - 1] + s * d;
  qdot = sdot * d;
}

}  // namespace graspsim
