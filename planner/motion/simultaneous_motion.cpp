#include "motion/simultaneous_motion.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "motion/motion_validator.h"

namespace graspsim {

std::vector<double> uniformArrivalTimes(const RobotModel& model, const JointGroup& group,
                                        const std::vector<Eigen::VectorXd>& path, double default_velocity) {
  if (!(default_velocity > 0.0)) throw Error("uniform timing", "default velocity must be positive");
  Eigen::VectorXd vmax(group.size());
  for (int i = 0; i < group.size(); ++i) {
    const double v = model.joints[group.joints[i]].max_velocity;
    vmax[i] = v > 0.0 ? v : default_velocity;
  }
  std::vector<double> times;
  times.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != group.size()) throw Error("uniform timing", "a waypoint does not match group " + group.name);
    times.push_back(i == 0 ? 0.0 : times.back() + (path[i] - path[i - 1]).cwiseAbs().cwiseQuotient(vmax).maxCoeff());
  }
  return times;
}

Eigen::VectorXd sampleTimedPath(const std::vector<Eigen::VectorXd>& path, const std::vector<double>& times, double t) {
  if (path.empty() || path.size() != times.size()) throw Error("timed path", "waypoints and times differ in number");
  if (t <= times.front()) return path.front();
  if (t >= times.back()) return path.back();
  // times[i-1] <= t < times[i]
  const auto i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const double span = times[i] - times[i - 1];
  const double s = span > 0.0 ? (t - times[i - 1]) / span : 1.0;
  return path[i - 1] + s * (path[i] - path[i - 1]);
}

SimultaneousTiming simultaneousTiming(const RobotModel& model, const std::vector<ArmMotion>& arms) {
  SimultaneousTiming timing;
  for (const auto& a : arms) {
    if (a.group == nullptr || a.path.empty()) throw Error("simultaneous motion", "an arm has no group or no path");
    timing.times.push_back(uniformArrivalTimes(model, *a.group, a.path));
    timing.duration = std::max(timing.duration, timing.times.back().back());
  }
  for (auto& times : timing.times) {
    const double own = times.back();
    // A motionless arm waits at its start; a moving one is slowed to the common duration.
    for (double& t : times) t = own > 0.0 ? t * (timing.duration / own) : 0.0;
  }
  return timing;
}

SimultaneousCheck checkSimultaneousMotion(CollisionWorld& world, const Eigen::VectorXd& q_base,
                                          const std::vector<ArmMotion>& arms, double resolution,
                                          const CheckFilter& filter) {
  if (!(resolution > 0.0)) throw Error("simultaneous motion", "resolution must be positive");
  const RobotModel& model = world.model();
  const SimultaneousTiming timing = simultaneousTiming(model, arms);
  // Validators only for their displacement bound (at the base configuration).
  std::vector<std::unique_ptr<MotionValidator>> bounds;
  for (const auto& a : arms) bounds.push_back(std::make_unique<MotionValidator>(world, *a.group, q_base, resolution));
  // Every arm moves linearly between consecutive breakpoints (the union of all arrival times).
  std::vector<double> breaks;
  for (const auto& times : timing.times) breaks.insert(breaks.end(), times.begin(), times.end());
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  SimultaneousCheck result;
  auto configurationAt = [&](double t) {
    Eigen::VectorXd q = q_base;
    for (std::size_t a = 0; a < arms.size(); ++a)
      arms[a].group->scatter(sampleTimedPath(arms[a].path, timing.times[a], t), q);
    return q;
  };
  auto check = [&](double t) {
    ++result.checks;
    const CollisionReport r = world.check(configurationAt(t), filter);
    if (r.valid) return true;
    result.valid = false;
    result.t = t;
    result.report = r;
    return false;
  };
  if (!check(breaks.front())) return result;
  for (std::size_t b = 1; b < breaks.size(); ++b) {
    const double t0 = breaks[b - 1], t1 = breaks[b];
    int n = 1;
    for (std::size_t a = 0; a < arms.size(); ++a) {
      const Eigen::VectorXd q0 = sampleTimedPath(arms[a].path, timing.times[a], t0);
      const Eigen::VectorXd q1 = sampleTimedPath(arms[a].path, timing.times[a], t1);
      n = std::max(n, bounds[a]->edgeChecks(q0, q1));
    }
    for (int k = 1; k <= n; ++k)
      if (!check(k == n ? t1 : t0 + (t1 - t0) * (static_cast<double>(k) / n))) return result;
  }
  return result;
}

}  // namespace graspsim
