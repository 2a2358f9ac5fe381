// Basic physics of the simulator: gravity, resting contact, Coulomb friction with Bullet's
// product rule, the multibody matching the model, determinism, and numerical trouble as a status.

#include <gtest/gtest.h>

#include "dynamics/mass_properties.h"
#include "dynamics/simulation.h"
#include "scene/scene.h"
#include "physics_util.h"

namespace graspsim {
namespace {

using test::makeScene;
using test::ModelBuilder;
using test::staticBox;
using test::translation;

// A box released in free space falls as z0 - g t^2 / 2. Bullet integrates semi-implicitly
// (v += g dt, then z += v dt), which after n steps gives g dt^2 n (n + 1) / 2: a relative
// excess of 1/n, 0.2 % after 500 steps, inside the 1 %.
TEST(FreeFall, MatchesGravityWithinOnePercent) {
  auto robot = ModelBuilder().build();
  auto scene = makeScene(robot, Eigen::Vector3d(0.05, 0.05, 0.05), translation(0, 0, 2.0), 0.3, 0.5);
  Simulation sim(*scene, robot->model);
  const double z0 = sim.objectPose().translation().z();
  for (int k = 0; k < 500; ++k) ASSERT_EQ(sim.step(), SimStatus::Ok);
  const double t = sim.time();
  const double fallen = z0 - sim.objectPose().translation().z();
  const double expected = 0.5 * 9.81 * t * t;
  RecordProperty("relative_error", std::to_string(fallen / expected - 1.0));
  EXPECT_NEAR(fallen, expected, 0.01 * expected);
  EXPECT_NEAR(-sim.objectVelocity()[2], 9.81 * t, 0.01 * 9.81 * t);
  // No spurious drift or spin from the (zero) damping.
  EXPECT_LT(sim.objectVelocity().head<2>().norm(), 1e-12);
  EXPECT_LT(sim.objectVelocity().tail<3>().norm(), 1e-12);
}

// A 0.1 m box resting on a table: Bullet's contact solver may settle it into the margin by a
// fraction of a millimetre, nothing more; the issue allows 1 mm over 5 s.
TEST(RestingContact, BoxOnTableStaysWithinOneMillimetre) {
  auto robot = ModelBuilder().build();
  const Body table = staticBox("table", Eigen::Vector3d(1.0, 1.0, 0.8), translation(0, 0, 0.4), 0.5);
  auto scene = makeScene(robot, Eigen::Vector3d(0.1, 0.1, 0.1), translation(0.1, 0.05, 0.85), 1.0, 0.5, {table});
  Simulation sim(*scene, robot->model);
  const Eigen::Isometry3d X0 = sim.objectPose();
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    ASSERT_EQ(sim.step(), SimStatus::Ok);
    worst = std::max(worst, (sim.objectPose().translation() - X0.translation()).norm());
  }
  RecordProperty("max_displacement_m", std::to_string(worst));
  EXPECT_LT(worst, 1e-3);
  const Eigen::AngleAxisd turn(X0.linear().transpose() * sim.objectPose().linear());
  EXPECT_LT(turn.angle(), 1e-3);
  EXPECT_LT(sim.stats().max_penetration, 1e-3);
}

/// Two pads on prismatic joints squeeze a 0.3 kg box from both sides with a motor force F each
/// (the motor's bound is F * dt per step, and the target lies 1 cm inside the box, so the motor
/// is saturated and pushes with exactly F). Returns how far the box slid down in 2 s.
double padSqueezeDrop(double force, double mu_object, double mu_pads) {
  ModelBuilder mb;
  const Eigen::Vector3d pad(0.01, 0.06, 0.06);
  // Pad centres at x = -/+ 0.03 at q = 0: their faces touch the 5 cm box at x = -/+ 0.025.
  mb.add("left_pad", 0, JointType::Prismatic, translation(-0.03, 0, 0.5), Eigen::Vector3d::UnitX(), -0.05, 0.05, force, 0.1, pad);
  mb.add("right_pad", 0, JointType::Prismatic, translation(0.03, 0, 0.5), -Eigen::Vector3d::UnitX(), -0.05, 0.05, force, 0.1, pad);
  auto robot = mb.build();
  auto scene = makeScene(robot, Eigen::Vector3d(0.05, 0.05, 0.08), translation(0, 0, 0.5), 0.3, mu_object);
  SimOptions so;
  so.robot_friction = mu_pads;
  Simulation sim(*scene, robot->model, so);
  for (int q = 0; q < 2; ++q) sim.setJointTarget(q, 0.01, 0.0, force);
  const double z0 = sim.objectPose().translation().z();
  for (int k = 0; k < 2000; ++k)
    if (sim.step() != SimStatus::Ok) return INFINITY;
  return z0 - sim.objectPose().translation().z();
}

// Coulomb: two contacts with normal force F hold a weight mg iff 2 μ F > mg, where μ is the
// contact's coefficient. Bullet multiplies the two bodies' coefficients, so the simulator
// gives the pads μ = 1 and the object keeps the scene's μ = 0.5: threshold F* = mg / (2 μ)
// = 2.943 N. At 1.25 F* friction has 25 % reserve: the box stays (slip only while the pads'
// force builds up in the first steps, well under 1 mm). At 0.8 F* the net downward force is
// 0.2 mg, so the box slides ~0.2 g t^2 / 2 = 3.9 m in 2 s if unobstructed; "dropped" = > 5 cm.
TEST(FrictionThreshold, TwoPadsHoldAboveAndDropBelowCoulombLimit) {
  const double m = 0.3, g = 9.81, mu = 0.5;
  const double threshold = m * g / (2 * mu);
  const double held = padSqueezeDrop(1.25 * threshold, mu, 1.0);
  const double dropped = padSqueezeDrop(0.8 * threshold, mu, 1.0);
  RecordProperty("drop_at_1.25x_m", std::to_string(held));
  RecordProperty("drop_at_0.8x_m", std::to_string(dropped));
  EXPECT_LT(held, 1e-3) << "1.25 x threshold";
  EXPECT_GT(dropped, 0.05) << "0.8 x threshold";
  // The product rule made visible: pads with μ = 0.5 as well halve the contact coefficient to
  // 0.25, and the same 1.25 x force (0.625 of the new threshold) no longer holds.
  EXPECT_GT(padSqueezeDrop(1.25 * threshold, mu, 0.5), 0.05) << "product rule: 0.5 x 0.5";
}

// The multibody is the model: Bullet's link frames agree with the model's forward kinematics
// for ARMAR-III in a non-trivial configuration, all joints free, and after stepping.
TEST(Multibody, MatchesModelKinematics) {
  Scene scene_copy = *loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  scene_copy.environment.clear();                                  // nothing to bump into
  scene_copy.object.X_WO.translation() += Eigen::Vector3d(3, 0, 0);  // nor the cup
  const Scene* scene = &scene_copy;
  Simulation sim(*scene, scene->robot->model);
  EXPECT_LT(sim.kinematicsMismatch(), 1e-12);
  Eigen::VectorXd q = scene->q_start;
  const auto& model = scene->robot->model;
  for (int i = 0; i < model.nq(); ++i) q[i] = 0.5 * (model.lowerLimits()[i] + model.upperLimits()[i]) * 0.3 + 0.7 * q[i];
  sim.setConfiguration(q);
  EXPECT_LT(sim.kinematicsMismatch(), 1e-12);
  EXPECT_LT((sim.jointPositions() - q).cwiseAbs().maxCoeff(), 1e-15);
  for (int k = 0; k < 10; ++k) sim.step();
  EXPECT_LT(sim.kinematicsMismatch(), 1e-9);
}

// Locked joints stay exactly where they started; free ones are reported as free.
TEST(Multibody, LockedJointsStayPut) {
  auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const auto& group = scene->robot->groups.at("torso_right_arm");
  SimOptions so;
  so.active_joints = group.q_indices;
  Simulation sim(*scene, scene->robot->model, so);
  for (int k = 0; k < 100; ++k) ASSERT_EQ(sim.step(), SimStatus::Ok);
  const int elbow_l = scene->robot->model.joints[scene->robot->model.findJoint("Elbow_L")].q_index;
  EXPECT_FALSE(sim.isActive(elbow_l));
  EXPECT_TRUE(sim.isActive(group.q_indices[0]));
  // jointPositions() reports locked joints at their start values, so the real check is Bullet's
  // link placement against forward kinematics at those values: the locked links did not move.
  EXPECT_LT(sim.kinematicsMismatch(), 1e-9);
}

// Both arms and hands of a bimanual task (hip locked) hang from the locked base apart: as two
// multibodies (SimOptions::split_chains) they move as they do as one, because their joint-space
// inertia is block-diagonal. What differs is the order in which the solver sweeps the joints'
// rows (Bullet sorts them by island, and its sort is not stable), and 50 sweeps leave a residual
// that depends on the order: in either run the fingers' motors hold their targets to within
// ~0.4 mrad, and the two runs differ by about that much. The bound, 1 mrad, is a fifth of the
// replay's tracking bound (5 mrad, tracking_test.cpp); a coupling or a lost row between the arms
// would show up as the arms' 0.4 rad motion.
TEST(Multibody, TwoArmsApartMoveAsTheyDoTogether) {
  Scene scene = *loadScene(test::sourcePath("scenes/sideboard_wok.yaml"));
  scene.environment.clear();                                  // nothing to bump into
  scene.object.X_WO.translation() += Eigen::Vector3d(3, 0, 0);  // nor the wok
  const auto& robot = *scene.robot;
  const auto& model = robot.model;
  std::vector<int> arms, joints;
  for (const char* g : {"left_arm", "right_arm"})
    for (int q : robot.groups.at(g).q_indices) arms.push_back(q);
  joints = arms;
  for (const char* h : {"left", "right"})
    for (int q : robot.findHand(h)->fingerQIndices()) joints.push_back(q);
  auto run = [&](bool split, int* multibodies) {
    SimOptions so;
    so.active_joints = joints;
    so.split_chains = split;
    Simulation sim(scene, model, so);
    *multibodies = sim.stats().multibodies;
    std::vector<Eigen::VectorXd> trajectory;
    for (int k = 0; k < 1500; ++k) {
      const double s = std::min(1.0, k / 1000.0);
      for (int q : arms) sim.setJointTarget(q, scene.q_start[q] + 0.4 * s, 0.0, model.joints[model.q_joints[q]].max_effort);
      EXPECT_EQ(sim.step(), SimStatus::Ok);
      if (k % 100 == 99) trajectory.push_back(sim.jointPositions());
    }
    EXPECT_LT(sim.kinematicsMismatch(), 1e-9);
    return trajectory;
  };
  int apart = 0, together = 0;
  const auto a = run(true, &apart), b = run(false, &together);
  EXPECT_EQ(apart, 2);
  EXPECT_EQ(together, 1);
  double worst = 0.0, moved = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).cwiseAbs().maxCoeff());
  for (int q : arms) moved = std::max(moved, std::abs(a.back()[q] - scene.q_start[q]));
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(moved, 0.39);  // the arms did move
}

// Same input, same output, bit for bit: two fresh worlds stepped identically.
TEST(Determinism, IdenticalRunsGiveIdenticalStates) {
  auto run = []() {
    ModelBuilder mb;
    mb.add("pad", 0, JointType::Prismatic, translation(-0.04, 0, 0.3), Eigen::Vector3d::UnitX(), -0.1, 0.1, 5.0, 0.1,
           Eigen::Vector3d(0.01, 0.06, 0.06));
    auto robot = mb.build();
    const Body table = staticBox("table", Eigen::Vector3d(1.0, 1.0, 0.2), translation(0, 0, 0.16), 0.5);
    auto scene = makeScene(robot, Eigen::Vector3d(0.05, 0.05, 0.08), translation(0.0, 0.0, 0.3), 0.3, 0.6, {table});
    Simulation sim(*scene, robot->model);
    for (int k = 0; k < 1500; ++k) {
      sim.setJointTarget(0, 0.05 * std::min(1.0, k / 500.0), 0.0, 5.0);  // push the box along the table
      sim.step();
    }
    return sim.objectPose();
  };
  const Eigen::Isometry3d a = run(), b = run();
  EXPECT_EQ(a.matrix(), b.matrix());
  EXPECT_GT(a.translation().x(), 0.005);  // it did move
}

// Mass properties of the simulator's bodies: a box mesh against the closed form.
TEST(MassProperties, BoxMeshMatchesClosedForm) {
  const Eigen::Vector3d size(0.1, 0.2, 0.3);
  const TriangleMesh mesh = Shape::box(size).toMesh();
  const MassProperties mp = meshMassProperties(mesh, 2.0, Eigen::Vector3d::Constant(NAN), "box");
  const MassProperties ref = shapeMassProperties(Shape::box(size), 2.0, "box");
  EXPECT_LT((mp.inertia - ref.inertia).norm(), 1e-12);
  EXPECT_LT(mp.com.norm(), 1e-15);
}

// Every scene's target object, left alone in the simulator, rests on its support with its own
// weight: the supports' normal forces add up to m g upward, and their magnitudes add up to about
// that too. Support geometry that pinches the object shows up as large opposed normal forces:
// the bike stand's blocks, when they touched the tyre on both sides, pressed it with 1.8-3.1 kN
// (a 9 kg bike weighs 88 N) and their friction held the bike against the robot's lift. Averaged
// over 0.1 s after 0.5 s of settling; 10 % covers the solver's residual at 50 iterations and the
// vertical part of friction on sloping contacts, 50 % the sideways contacts of a leaning object.
class SceneObject : public ::testing::TestWithParam<const char*> {};

TEST_P(SceneObject, RestsOnItsSupportWithItsWeight) {
  const auto scene = loadScene(test::sourcePath(std::string("scenes/") + GetParam() + ".yaml"));
  Simulation sim(*scene, scene->robot->model);
  for (int k = 0; k < 500; ++k) ASSERT_EQ(sim.step(), SimStatus::Ok);
  double up = 0.0, magnitude = 0.0;
  const int n = 100;
  for (int k = 0; k < n; ++k) {
    ASSERT_EQ(sim.step(), SimStatus::Ok);
    for (const ObjectContact& c : sim.objectContacts()) {
      ASSERT_TRUE(c.link < 0) << "the robot touches the object at rest";
      up += -c.n_W.z() * c.normal_force / n;  // the support pushes along -n (into the object)
      magnitude += c.normal_force / n;
    }
  }
  const double weight = scene->object.mass * 9.81;
  RecordProperty("support_up_over_weight", std::to_string(up / weight));
  RecordProperty("support_sum_over_weight", std::to_string(magnitude / weight));
  EXPECT_NEAR(up, weight, 0.1 * weight);
  EXPECT_LT(magnitude, 1.5 * weight);
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneObject,
                         ::testing::Values("kitchen_drawer_cup", "sideboard_wok", "sideboard_bowl_ketchup", "bike",
                                           "compare_free", "compare_obstacle", "reference_can", "panda_table_mug"));

}  // namespace
}  // namespace graspsim
