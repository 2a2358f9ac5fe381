// Joint tracking: ARMAR-III's torso + right arm follow a retimed trajectory (1 rad/s, 10 rad/s^2)
// with the position-controlled joint motors, and the Cartesian lift moves the GCP straight up.

#include <gtest/gtest.h>

#include "control/cartesian.h"
#include "control/retime.h"
#include "dynamics/simulation.h"
#include "physics_util.h"

namespace graspsim {
namespace {

/// The drawer scene without obstacles and with the cup far away: free space for the arm.
Scene freeSpaceScene() {
  Scene s = *loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  s.environment.clear();
  s.object.X_WO.translation() += Eigen::Vector3d(3, 0, 0);
  return s;
}

// Tolerance 5 mrad (measured: 1.0 mrad). The motors are velocity servos toward
// qdot* + 0.2 (q* - q) / dt, i.e. a 5 ms position time constant on top of the velocity
// feed-forward, bounded by the joint efforts; Bullet's 50 Gauss-Seidel iterations leave a
// residual (standing still the hip and shoulder sag ~3e-4 rad under gravity) and the 10 rad/s^2
// ramps add the unconverged part of the inertial torques. 5 mrad is 3 mm at the hand's 0.6 m
// reach, small against the planner's clearances, and still catches the likely mistakes: a
// missing velocity feed-forward lags 1 rad/s * 5 ms = 5 mrad at cruise, and a motor bound
// passed as a force instead of an impulse (1000x too weak) cannot hold the arm at all.
TEST(Tracking, ArmFollowsRetimedTrajectory) {
  const Scene scene = freeSpaceScene();
  const RobotModel& model = scene.robot->model;
  const JointGroup& group = scene.robot->groups.at("torso_right_arm");
  Eigen::VectorXd q0 = group.gather(scene.q_start);
  Eigen::VectorXd q1 = q0, q2 = q0;
  q1 << 0.1, -0.1, 0.2, 0.5, 0.3, -0.4, 0.9, 0.3, 0.2, -0.2;
  q2 << 0.0, 0.1, -0.2, 1.0, 0.1, 0.0, 0.3, -0.3, -0.2, 0.3;
  Eigen::VectorXd vmax(group.size()), amax = Eigen::VectorXd::Constant(group.size(), 10.0);
  for (int c = 0; c < group.size(); ++c) vmax[c] = model.joints[group.joints[c]].max_velocity;
  const TimedPath path = retimePath({q0, q1, q2, q0}, vmax, amax);

  SimOptions so;
  so.active_joints = group.q_indices;
  Simulation sim(scene, model, so);
  double worst = 0.0, worst_end = 0.0;
  const long n = static_cast<long>(std::ceil(path.duration() / sim.timeStep())) + 500;
  for (long k = 1; k <= n; ++k) {
    Eigen::VectorXd q, qd;
    path.sample(k * sim.timeStep(), q, qd);
    for (int c = 0; c < group.size(); ++c) {
      const int qi = group.q_indices[c];
      sim.setJointTarget(qi, q[c], qd[c], model.joints[group.joints[c]].max_effort);
    }
    ASSERT_EQ(sim.step(), SimStatus::Ok);
    const Eigen::VectorXd err = group.gather(sim.jointPositions()) - q;
    worst = std::max(worst, err.cwiseAbs().maxCoeff());
    if (k == n) worst_end = err.cwiseAbs().maxCoeff();
  }
  RecordProperty("max_tracking_error_rad", std::to_string(worst));
  EXPECT_LT(worst, 0.005);
  EXPECT_LT(worst_end, 1e-3);  // at rest again the error is the gravity residual only
}

// The lift motion: the right GCP rises 0.1 m along world z at <= 0.1 m/s; the measured GCP
// (forward kinematics of the simulated joints) follows within 5 mm and keeps its orientation
// within 1 deg. The commanded reference itself is exact to the controller's error feedback.
TEST(Tracking, CartesianLiftMovesGcpStraightUp) {
  const Scene scene = freeSpaceScene();
  const RobotModel& model = scene.robot->model;
  const JointGroup& group = scene.robot->groups.at("torso_right_arm");
  const HandSpec& hand = *scene.robot->findHand("right");
  SimOptions so;
  so.active_joints = group.q_indices;
  Simulation sim(scene, model, so);
  Eigen::VectorXd vmax = Eigen::VectorXd::Ones(group.size());
  CartesianController ctl(model, scene.X_WR, group, {hand.gcp_frame}, vmax, scene.q_start);
  const Eigen::Isometry3d X0 = ctl.framePoses()[0];
  const double h = 0.1, v = 0.1;
  double worst_pos = 0.0, worst_rot = 0.0, z = 0.0;
  for (int k = 1; k <= 1500; ++k) {
    const double vz = z < h ? v : 0.0;
    z = std::min(h, z + vz * sim.timeStep());
    Eigen::Isometry3d X_des = X0;
    X_des.translation().z() += z;
    const Eigen::VectorXd qd = ctl.step({X_des}, {Eigen::Vector3d(0, 0, vz)}, sim.timeStep());
    for (int c = 0; c < group.size(); ++c) {
      const int qi = group.q_indices[c];
      sim.setJointTarget(qi, ctl.command()[qi], qd[c], model.joints[group.joints[c]].max_effort);
    }
    ASSERT_EQ(sim.step(), SimStatus::Ok);
    const Eigen::Isometry3d X = sim.framePose(hand.gcp_frame);
    worst_pos = std::max(worst_pos, (X.translation() - X_des.translation()).norm());
    worst_rot = std::max(worst_rot, Eigen::AngleAxisd(X_des.linear().transpose() * X.linear()).angle());
  }
  EXPECT_LT(worst_pos, 0.005);
  EXPECT_LT(worst_rot, M_PI / 180.0);
  EXPECT_NEAR(sim.framePose(hand.gcp_frame).translation().z() - X0.translation().z(), h, 0.002);
}

}  // namespace
}  // namespace graspsim
