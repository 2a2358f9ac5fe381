// Simulation::saveState / restoreState: a snapshot puts joints, free bodies and the clock back
// where they were. Without contacts the continued run is the uninterrupted one exactly (nothing
// else carries over between steps); with contacts it differs by the warm start of Bullet's
// contact impulses, which restoring drops (simulation.h).

#include <gtest/gtest.h>

#include "core/error.h"
#include "dynamics/simulation.h"
#include "physics_util.h"

namespace graspsim {
namespace {

using test::makeScene;
using test::ModelBuilder;
using test::staticBox;
using test::translation;

/// A limp pendulum (0.5 kg, 0.3 m arm about x, released at 0.8 rad) and a box in free fall:
/// nothing touches anything.
std::shared_ptr<Scene> pendulumAndFallingBox() {
  ModelBuilder mb;
  Eigen::Isometry3d X_LS = translation(0, 0, -0.15);
  mb.add("arm", 0, JointType::Revolute, translation(0, 0, 1.0), Eigen::Vector3d::UnitX(), -3.0, 3.0, 0.0, 0.5,
         Eigen::Vector3d(0.02, 0.02, 0.3), X_LS);
  auto robot = mb.build();
  auto scene = makeScene(robot, Eigen::Vector3d(0.05, 0.05, 0.05), translation(1.0, 0, 3.0), 0.3, 0.5);
  scene->q_start = Eigen::VectorXd::Constant(1, 0.8);
  return scene;
}

TEST(SimState, RoundTripIsExact) {
  auto scene = pendulumAndFallingBox();
  Simulation sim(*scene, scene->robot->model);
  sim.setJointLimp(0);
  for (int k = 0; k < 200; ++k) ASSERT_EQ(sim.step(), SimStatus::Ok);
  // What the simulation reports now, read before the snapshot is taken ...
  const double time = sim.time();
  const Eigen::VectorXd q = sim.jointPositions(), qdot = sim.jointVelocities();
  const Eigen::Isometry3d X_WO = sim.objectPose();
  const SimState s = sim.saveState();
  // ... comes back after the run has gone on and the snapshot is restored.
  for (int k = 0; k < 50; ++k) ASSERT_EQ(sim.step(), SimStatus::Ok);
  ASSERT_NE(sim.jointPositions(), q);
  sim.restoreState(s);
  EXPECT_EQ(sim.time(), time);
  EXPECT_EQ(sim.jointPositions(), q);
  EXPECT_EQ(sim.jointVelocities(), qdot);
  EXPECT_TRUE(sim.objectPose().isApprox(X_WO, 1e-15));
  EXPECT_GT(std::abs(s.qdot[0]), 0.1);  // the pendulum is swinging: velocities are part of the state
}

// Save at 0.2 s, run on to 0.5 s; restore the snapshot and run the same 0.3 s again: the same
// pendulum angle and box pose, bit for bit (no contact, so no solver cache is involved).
TEST(SimState, RestartWithoutContactsRepeatsTheRun) {
  auto scene = pendulumAndFallingBox();
  Simulation sim(*scene, scene->robot->model);
  sim.setJointLimp(0);
  for (int k = 0; k < 200; ++k) ASSERT_EQ(sim.step(), SimStatus::Ok);
  const SimState s = sim.saveState();
  for (int k = 0; k < 300; ++k) ASSERT_EQ(sim.step(), SimStatus::Ok);
  const Eigen::VectorXd q_a = sim.jointPositions();
  const Eigen::Isometry3d X_a = sim.objectPose();
  const double t_a = sim.time();
  sim.restoreState(s);
  for (int k = 0; k < 300; ++k) ASSERT_EQ(sim.step(), SimStatus::Ok);
  EXPECT_EQ(sim.jointPositions(), q_a);
  EXPECT_EQ(sim.objectPose().matrix(), X_a.matrix());
  EXPECT_EQ(sim.time(), t_a);
  EXPECT_GT(std::abs(q_a[0] - s.q[0]), 0.1);  // it moved in between
}

// With contact: a pad pushes a box along a table (μ 0.6, 5 N motor). The restarted run starts
// with cold contact impulses instead of warm ones; the 50 iterations reconverge within the first
// steps, so the box ends within 0.1 mm of the uninterrupted run 1.2 s later (saved while the pad
// still pushes: it travels on by ~20 mm).
TEST(SimState, RestartWithContactsStaysClose) {
  ModelBuilder mb;
  mb.add("pad", 0, JointType::Prismatic, translation(-0.04, 0, 0.3), Eigen::Vector3d::UnitX(), -0.1, 0.1, 5.0, 0.1,
         Eigen::Vector3d(0.01, 0.06, 0.06));
  auto robot = mb.build();
  const Body table = staticBox("table", Eigen::Vector3d(1.0, 1.0, 0.2), translation(0, 0, 0.16), 0.5);
  auto scene = makeScene(robot, Eigen::Vector3d(0.05, 0.05, 0.08), translation(0.0, 0.0, 0.3), 0.3, 0.6, {table});
  Simulation sim(*scene, robot->model);
  auto push = [&](int k) { sim.setJointTarget(0, 0.05 * std::min(1.0, k / 500.0), 0.0, 5.0); };
  for (int k = 0; k < 300; ++k) {
    push(k);
    ASSERT_EQ(sim.step(), SimStatus::Ok);
  }
  const SimState s = sim.saveState();
  const double x_saved = sim.objectPose().translation().x();
  for (int k = 300; k < 1500; ++k) {
    push(k);
    ASSERT_EQ(sim.step(), SimStatus::Ok);
  }
  const Eigen::Vector3d p_a = sim.objectPose().translation();
  sim.restoreState(s);
  for (int k = 300; k < 1500; ++k) {
    push(k);
    ASSERT_EQ(sim.step(), SimStatus::Ok);
  }
  const Eigen::Vector3d p_b = sim.objectPose().translation();
  RecordProperty("restart_difference_m", std::to_string((p_a - p_b).norm()));
  EXPECT_GT(p_a.x() - x_saved, 0.005);  // the box was moving after the snapshot
  EXPECT_LT((p_a - p_b).norm(), 1e-4);
}

TEST(SimState, RejectsAStateOfAnotherSimulation) {
  auto scene = pendulumAndFallingBox();
  Simulation sim(*scene, scene->robot->model);
  SimState other = sim.saveState();
  other.q = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(sim.restoreState(other), Error);
}

}  // namespace
}  // namespace graspsim
