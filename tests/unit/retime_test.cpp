// Retiming: limits hold everywhere, waypoints are passed exactly, and the profile is as fast
// as the limits allow (the slowest joint saturates).

#include <gtest/gtest.h>

#include "control/retime.h"

namespace graspsim {
namespace {

TEST(Retime, RespectsLimitsAndPassesWaypoints) {
  const std::vector<Eigen::VectorXd> path = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.0, -0.2, 0.05),
                                             Eigen::Vector3d(1.0, 0.3, 0.05), Eigen::Vector3d(0.99, 0.3, 0.06)};
  const Eigen::Vector3d vmax(1.0, 1.0, 0.5), amax(10.0, 10.0, 10.0);
  const TimedPath tp = retimePath(path, vmax, amax);
  Eigen::VectorXd q, qd, q_prev, qd_prev;
  const double dt = 1e-4;
  tp.sample(0.0, q_prev, qd_prev);
  EXPECT_TRUE(q_prev.isApprox(path[0]));
  for (double t = dt; t <= tp.duration() + dt; t += dt) {
    tp.sample(t, q, qd);
    // Velocity within limits (tiny slack for rounding), acceleration by finite differences
    // within limits (slack for the one sample that straddles a phase switch).
    EXPECT_TRUE(((qd.cwiseAbs() - vmax).array() <= 1e-9).all()) << t;
    EXPECT_TRUE((((qd - qd_prev).cwiseAbs() / dt - amax).array() <= 1e-6 + 1e-9 / dt).all()) << t;
    q_prev = q;
    qd_prev = qd;
  }
  for (std::size_t k = 0; k < path.size(); ++k) {
    tp.sample(tp.times[k], q, qd);
    EXPECT_LT((q - path[k]).norm(), 1e-12) << k;
    EXPECT_LT(qd.norm(), 1e-9) << "rest at waypoint " << k;
  }
  // Segment 1: joint 0 moves 1 rad at vmax 1, amax 10 -> 0.1 s ramps + 0.9 s cruise = 1.1 s.
  EXPECT_NEAR(tp.times[1], 1.1, 1e-12);
  // Segment 3: 0.01 rad is too short to reach vmax: triangle, 2 sqrt(0.01 / 10) = 0.0632 s.
  EXPECT_NEAR(tp.times[3] - tp.times[2], 2 * std::sqrt(0.01 / 10), 1e-12);
}

TEST(Retime, RejectsBadInput) {
  const std::vector<Eigen::VectorXd> path = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)};
  EXPECT_THROW(retimePath({}, Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1)), std::invalid_argument);
  EXPECT_THROW(retimePath(path, Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1)), std::invalid_argument);
  EXPECT_THROW(retimePath(path, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(retimePath({Eigen::Vector2d(0, 0), Eigen::Vector2d(NAN, 1)}, Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace graspsim
