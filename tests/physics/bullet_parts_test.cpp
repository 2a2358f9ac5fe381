// The simulator's own Bullet parts against the Bullet code they replace: HullShape's edge walk
// against btConvexHullShape's scan, JointSpaceInertia against btMultiBody's articulated-body
// responses, and JointMotor + JointLimit + MotorRowSolver against btMultiBodyJointMotor +
// btMultiBodyJointLimitConstraint + btMultiBodyConstraintSolver. They exist for speed only (their
// headers), so they must give the same answers.

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "dynamics/hull_shape.h"
#include "dynamics/joint_limit.h"
#include "dynamics/joint_motor.h"
#include "dynamics/joint_space_inertia.h"
#include "dynamics/motor_row_solver.h"

namespace {

using namespace graspsim;

// A bottle-like cloud: rings of a cylinder (exact ties along the axis and in the ring planes)
// under a dome, 400 points.
btConvexHullComputer bottleHull() {
  std::vector<double> xyz;
  for (int ring = 0; ring < 10; ++ring)
    for (int k = 0; k < 24; ++k) {
      const double a = 2 * M_PI * k / 24;
      xyz.insert(xyz.end(), {0.04 * std::cos(a), 0.04 * std::sin(a), 0.02 * ring});
    }
  for (int lat = 1; lat <= 6; ++lat)
    for (int k = 0; k < 24; ++k) {
      const double a = 2 * M_PI * (k + 0.5 * lat) / 24, e = 0.25 * M_PI * lat / 6;
      xyz.insert(xyz.end(), {0.04 * std::cos(e) * std::cos(a), 0.04 * std::cos(e) * std::sin(a), 0.18 + 0.04 * std::sin(e)});
    }
  btConvexHullComputer hc;
  hc.compute(xyz.data(), 3 * sizeof(double), static_cast<int>(xyz.size() / 3), 0.0, 0.0);
  return hc;
}

TEST(HullShape, SupportPointsAreTheScansOnes) {
  const btConvexHullComputer hc = bottleHull();
  ASSERT_GT(hc.vertices.size(), 150);
  HullShape walk(hc);
  btConvexHullShape scan;
  for (int i = 0; i < hc.vertices.size(); ++i) scan.addPoint(hc.vertices[i], i + 1 == hc.vertices.size());
  std::vector<btVector3> dirs = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 1, 0}, {0, 1, -1}};
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int i = 0; i < 2000; ++i) dirs.emplace_back(g(rng), g(rng), g(rng));
  for (int i = 0; i < 200; ++i) dirs.emplace_back(g(rng), g(rng), 0.0);  // ring planes: ties along z
  int ties = 0;
  for (const btVector3& d : dirs) {
    const btVector3 expected = scan.localGetSupportingVertexWithoutMargin(d);
    // GJK's entry point: with CUSTOM_CONVEX_SHAPE_TYPE it reaches the walk through the virtual.
    const btVector3 got = walk.localGetSupportVertexWithoutMarginNonVirtual(d);
    EXPECT_EQ(got, expected) << "direction " << d.x() << " " << d.y() << " " << d.z();
    int at_max = 0;
    for (int i = 0; i < hc.vertices.size(); ++i) at_max += d.dot(hc.vertices[i]) == d.dot(expected);
    ties += at_max > 1;
  }
  EXPECT_GT(ties, 100);  // the tie rule was exercised
  EXPECT_EQ(walk.getShapeType(), CUSTOM_CONVEX_SHAPE_TYPE);
}

// A fixed-base tree of seven links: revolute joints about oblique axes, a prismatic joint, two
// branches, unequal masses and inertias, at random configurations.
TEST(JointSpaceInertia, ColumnsAreBulletsUnitImpulseResponses) {
  btMultiBody body(7, 3.0, btVector3(0.1, 0.1, 0.1), true, false);
  const int parent[7] = {-1, 0, 1, 1, 3, 0, 5};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double s) { return btVector3(s * u(rng), s * u(rng), s * u(rng)); };
  for (int i = 0; i < 7; ++i) {
    const double mass = 0.2 + std::abs(u(rng));
    const btVector3 inertia(0.002 + 0.01 * std::abs(u(rng)), 0.002 + 0.01 * std::abs(u(rng)), 0.002 + 0.01 * std::abs(u(rng)));
    const btQuaternion rot(vec(1.0).normalized(), 0.7 * u(rng));
    const btVector3 axis = vec(1.0).normalized();
    if (i == 2)
      body.setupPrismatic(i, mass, inertia, parent[i], rot, axis, vec(0.1), vec(0.05), true);
    else
      body.setupRevolute(i, mass, inertia, parent[i], rot, axis, vec(0.1), vec(0.05), true);
  }
  body.finalizeMultiDof();
  ASSERT_TRUE(JointSpaceInertia::supports(body));
  JointSpaceInertia inertia;
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  const int n = body.getNumDofs();
  double largest = 0.0, norm = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    for (int i = 0; i < 7; ++i) body.setJointPos(i, 2.0 * u(rng));
    // Bullet's response needs the articulated-body quantities of this configuration.
    body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(1e-3, r, v, m, false, false, false);
    for (int k = 0; k < n; ++k) {
      std::vector<btScalar> impulse(6 + n, 0.0), expected(6 + n, 0.0);
      impulse[6 + k] = 1.0;
      body.calcAccelerationDeltasMultiDof(impulse.data(), expected.data(), r, v);
      const btScalar* got = inertia.response(body, k);
      for (int i = 0; i < 6 + n; ++i) {
        largest = std::max(largest, std::abs(got[i] - expected[i]));
        norm = std::max(norm, std::abs(expected[i]));
      }
    }
  }
  EXPECT_GT(norm, 1.0);
  EXPECT_LT(largest, 1e-9 * norm);
}

// A fixed-base chain of four 1 kg links on revolute joints about y, in its own world.
struct Chain {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> limits;
  JointSpaceInertia inertia;  // the responses of our motors' rows
  btSphereShape ball{0.01};
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // Bullet solves only constraints of links with colliders

  // ours: JointMotor, JointLimit and MotorRowSolver instead of Bullet's classes.
  explicit Chain(bool ours) {
    solver = ours ? std::make_unique<MotorRowSolver>() : std::make_unique<btMultiBodyConstraintSolver>();
    world = std::make_unique<btMultiBodyDynamicsWorld>(&dispatcher, &broadphase, solver.get(), &config);
    world->setGravity(btVector3(0, 0, -9.81));
    world->getSolverInfo().m_numIterations = 50;
    const int n = 4;
    body = std::make_unique<btMultiBody>(n, 5.0, btVector3(1, 1, 1), true, false);
    for (int i = 0; i < n; ++i)
      body->setupRevolute(i, 1.0, btVector3(0.01 * (i + 1), 0.02, 0.01), i - 1, btQuaternion::getIdentity(), btVector3(0, 1, 0),
                          btVector3(0, 0, 0.15), btVector3(0, 0, 0.15), true);
    body->setLinearDamping(0);
    body->setAngularDamping(0);
    body->finalizeMultiDof();
    world->addMultiBody(body.get());
    btAlignedObjectArray<btQuaternion> w2l;
    btAlignedObjectArray<btVector3> lo;
    body->forwardKinematics(w2l, lo);
    for (int i = 0; i < n; ++i) {
      colliders.emplace_back(new btMultiBodyLinkCollider(body.get(), i));
      colliders.back()->setCollisionShape(&ball);
      colliders.back()->setWorldTransform(body->getLink(i).m_cachedWorldTransform);
      world->addCollisionObject(colliders.back().get());
      body->getLink(i).m_collider = colliders.back().get();
    }
    // Joints 1-3 stop at +-0.5 rad; the motors drive them to +-0.8 against the stops.
    for (int i = 1; i < n; ++i) {
      limits.emplace_back(ours ? static_cast<btMultiBodyConstraint*>(new JointLimit(body.get(), i, -0.5, 0.5, &inertia))
                               : new btMultiBodyJointLimitConstraint(body.get(), i, -0.5, 0.5));
      world->addMultiBodyConstraint(limits.back().get());
    }
    for (int i = 0; i < n; ++i) {
      motors.emplace_back(ours ? new JointMotor(body.get(), i, &inertia) : new btMultiBodyJointMotor(body.get(), i, 0, 0.0, 0.0));
      world->addMultiBodyConstraint(motors.back().get());
    }
  }
  ~Chain() {
    for (auto& m : motors) world->removeMultiBodyConstraint(m.get());
    for (auto& l : limits) world->removeMultiBodyConstraint(l.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    world->removeMultiBody(body.get());
  }
  void step(double t) {
    const double dt = 1e-3;
    for (int i = 0; i < 4; ++i) {
      motors[i]->setPositionTarget(0.8 * std::sin(2.0 * t + i), 0.2);
      motors[i]->setVelocityTarget(1.6 * std::cos(2.0 * t + i), 1.0);
      // Joint 0 carries the chain against gravity with at most 2 N m: it saturates. The others
      // press against their stops with 5 N m.
      motors[i]->setMaxAppliedImpulse((i == 0 ? 2.0 : 5.0) * dt);
    }
    world->stepSimulation(dt, 0, dt);
  }
};

TEST(MotorRowSolver, MatchesBulletsMotorsLimitsAndSolver) {
  Chain bullet(false), ours(true);
  double largest = 0.0, saturated = 0.0, deepest = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    bullet.step(k * 1e-3);
    ours.step(k * 1e-3);
    for (int i = 0; i < 4; ++i) {
      largest = std::max(largest, std::abs(ours.body->getJointPos(i) - bullet.body->getJointPos(i)));
      largest = std::max(largest, std::abs(ours.body->getJointVel(i) - bullet.body->getJointVel(i)));
    }
    saturated = std::max(saturated, std::abs(bullet.motors[0]->getAppliedImpulse(0)) / 2e-3);
    for (int i = 1; i < 4; ++i) deepest = std::max(deepest, std::abs(bullet.body->getJointPos(i)) - 0.5);
  }
  // The same rows in the same order; the responses come from M^-1 instead of articulated-body
  // passes and the multibody's velocity change is summed in another order: rounding only.
  EXPECT_LT(largest, 1e-9);
  EXPECT_NEAR(saturated, 1.0, 1e-12);  // the 2 N m bound was reached, so clamping was compared too
  EXPECT_GT(std::abs(bullet.body->getJointPos(3)), 1e-3);  // the chain moved
  EXPECT_GT(deepest, -1e-3);  // and the joints reached their stops, so the limit rows were compared
  EXPECT_LT(deepest, 0.02);   // and held there
}

}  // namespace
