// The collision world on a small inline scene with known distances, and on ARMAR-III in the
// drawer scene: configuration checks name the first colliding pair, edges are checked at
// their resolution, and the object contact query returns the object surface point and the
// object's outward normal.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collision/collision_world.h"
#include "geometry/shape.h"
#include "motion/motion_validator.h"
#include "scene/scene.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::scratchDir;
using test::sourcePath;
using test::writeFile;

// A one-joint "arm": a 0.5 m bar along the link's +x, on a yaw joint at the origin, plus a
// second bar on a fixed offset that can be made to overlap the base when allowed or not.
void writeBarFiles(const std::filesystem::path& dir, bool allow_stub) {
  writeFile(dir, "bar.urdf", R"(<robot name="bar">
  <link name="base"><collision><origin xyz="0 0 -0.1"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3.2" upper="3.2" effort="1" velocity="1"/></joint>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.05 0.05"/></geometry></collision></link>
  <joint name="tilt" type="revolute"><parent link="arm"/><child link="stub"/><origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.2" upper="3.2" effort="1" velocity="1"/></joint>
  <link name="stub"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><sphere radius="0.03"/></geometry></collision></link>
</robot>)");
  writeFile(dir, "bar.hands.yaml", std::string("groups: {yaw: [yaw], both: [yaw, tilt]}\n") +
                                       (allow_stub ? "allowed_collisions: [[stub, base]]\n" : ""));
  saveObj(Shape::cylinder(0.05, 0.2).toMesh(64), (dir / "cyl.obj").string());
}

// The bar robot has no hands, which a scene file requires: assemble the Scene directly.
std::shared_ptr<Scene> loadBarScene(bool allow_stub) {
  const auto dir = scratchDir();
  writeBarFiles(dir, allow_stub);
  auto scene = std::make_shared<Scene>();
  scene->source = (dir / "s.yaml").string();
  scene->robot = loadRobot((dir / "bar.urdf").string(), (dir / "bar.hands.yaml").string());
  scene->q_start = Eigen::VectorXd::Zero(2);
  Body wall{"wall", Shape::box({0.1, 0.1, 0.3}), Eigen::Isometry3d(Eigen::Translation3d(-0.45, 0, 0)), 0.5, false, 0};
  Body ball{"ball", Shape::sphere(0.05), Eigen::Isometry3d(Eigen::Translation3d(0, -0.45, 0)), 0.5, false, 0};
  scene->environment = {wall, ball};
  scene->object.name = "can";
  scene->object.mesh = std::make_shared<const TriangleMesh>(loadMesh((dir / "cyl.obj").string()));
  scene->object.sim_mesh = scene->object.mesh;
  scene->object.X_WO = Eigen::Isometry3d(Eigen::Translation3d(0, 0.6, 0));
  return scene;
}

Eigen::VectorXd q2(double yaw, double tilt = 0.0) { return Eigen::Vector2d(yaw, tilt); }

TEST(CollisionWorld, ChecksNameTheFirstCollidingPair) {
  CollisionWorld world(loadBarScene(false));
  EXPECT_TRUE(world.check(q2(0.0)).valid);
  // Pointing at the wall (-x): the bar reaches x = -0.5, the wall spans [-0.5, -0.4].
  CollisionReport r = world.check(q2(M_PI));
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.kind, CollisionKind::Environment);
  EXPECT_EQ(r.first, "arm");
  EXPECT_EQ(r.second, "wall");
  // Toward the sphere (-y): bar tip at y = -0.5, sphere spans [-0.5, -0.4] — the sphere's
  // radius (its Bullet margin) must count.
  r = world.check(q2(-M_PI / 2));
  EXPECT_EQ(r.kind, CollisionKind::Environment);
  EXPECT_EQ(r.second, "ball");
  // Toward the object (+y): tip at 0.5, can surface at 0.55: free.
  EXPECT_TRUE(world.check(q2(M_PI / 2)).valid);
  // Out of limits and NaN.
  EXPECT_EQ(world.check(q2(4.0)).kind, CollisionKind::JointLimit);
  EXPECT_EQ(world.check(q2(NAN)).kind, CollisionKind::NotFinite);
}

// A free-space box against the environment (the learned approach's corridor): through the wall
// it hits, beside it it does not; the object is not an obstacle.
TEST(CollisionWorld, BoxHitsEnvironmentSeesTheBodiesButNotTheObject) {
  CollisionWorld world(loadBarScene(false));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(-0.45, 0.0, 0.0);  // inside the wall's x span [-0.5, -0.4]
  EXPECT_TRUE(world.boxHitsEnvironment(X, Eigen::Vector3d(0.2, 0.01, 0.01)));
  X.translation() = Eigen::Vector3d(-0.3, 0.0, 0.0);  // reaches x = -0.39: 1 cm short of it
  EXPECT_FALSE(world.boxHitsEnvironment(X, Eigen::Vector3d(0.09, 0.01, 0.01)));
  X.translation() = Eigen::Vector3d(0.0, 0.6, 0.0);  // at the can (+y, surface at 0.55)
  EXPECT_FALSE(world.boxHitsEnvironment(X, Eigen::Vector3d(0.05, 0.05, 0.05)));
}

/// linksTouchMoved answers what a world with those links floating by the same offset answers
/// (an obstacle before the object), and leaves the links where the configuration puts them.
TEST(CollisionWorld, LinksTouchMovedMatchesFloatingLinksAndRestoresThePoses) {
  const auto scene = loadScene(sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const HandSpec& hand = scene->robot->requireHand("right", "t");
  CollisionWorld world(scene), floating(scene);
  world.setConfiguration(scene->q_start);
  floating.setConfiguration(scene->q_start);
  const Eigen::Vector3d gcp = framePose(scene->robot->model, world.state(), hand.gcp_frame).translation();
  const Eigen::Vector3d cup = scene->object.X_WO * scene->object.com_O;
  int seen[3] = {0, 0, 0};  // none, object, environment
  // From the start past the cup's centre into the drawer's bottom, and 10 cm to either side.
  for (double side : {-0.1, 0.0, 0.1})
    for (double t = 0.0; t <= 1.6; t += 0.05) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = t * (cup - gcp) + Eigen::Vector3d(side, 0.0, 0.0) - Eigen::Vector3d(0, 0, t > 1.0 ? 0.1 * (t - 1.0) : 0.0);
      const CollisionKind kind = world.linksTouchMoved(hand.links, X);
      floating.setFloatingLinks(hand.links, X);
      bool env = false, object = false;
      for (int l : hand.links) {
        env = env || floating.linkHitsEnvironment(l);
        object = object || floating.linkHitsObject(l);
      }
      const CollisionKind expected = env ? CollisionKind::Environment : object ? CollisionKind::Object : CollisionKind::None;
      EXPECT_EQ(kind, expected) << "t " << t << " side " << side;
      ++seen[kind == CollisionKind::None ? 0 : kind == CollisionKind::Object ? 1 : 2];
    }
  EXPECT_GT(seen[0], 0);
  EXPECT_GT(seen[1], 0);
  EXPECT_GT(seen[2], 0);
  // The links are back: the world answers as a fresh one at the start configuration.
  CollisionWorld fresh(scene);
  EXPECT_EQ(world.check(scene->q_start).describe(), fresh.check(scene->q_start).describe());
  for (int l : hand.links) EXPECT_EQ(world.linkHitsObject(l), fresh.linkHitsObject(l));
}

/// One joint changed by setJointValue gives exactly the poses (and the answers) of a full
/// setConfiguration, also with floating links, whose offset sits on top of the kinematics.
TEST(CollisionWorld, SetJointValueMatchesAFullUpdate) {
  const auto scene = loadScene(sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const RobotModel& m = scene->robot->model;
  const HandSpec& hand = scene->robot->requireHand("right", "t");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.05, -0.02, 0.03);
  X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  // The hand minus its thumb floats: the thumb's links stay on the arm, below a floating palm.
  std::vector<int> floating;
  for (int l : hand.links)
    if (m.links[l].name.find("Thumb") == std::string::npos) floating.push_back(l);
  for (bool with_floating : {false, true}) {
    CollisionWorld partial(scene), full(scene);
    if (with_floating) {
      partial.setFloatingLinks(floating, X);
      full.setFloatingLinks(floating, X);
    }
    Eigen::VectorXd q = scene->q_start;
    partial.setConfiguration(q);
    for (const auto& f : hand.fingers)
      for (const auto& fj : f.joints) {
        q[fj.q_index] += 0.4;
        partial.setJointValue(fj.q_index, q[fj.q_index]);
      }
    full.setConfiguration(q);
    for (std::size_t l = 0; l < m.links.size(); ++l)
      EXPECT_TRUE(partial.state().X_WL[l].isApprox(full.state().X_WL[l], 1e-15)) << m.links[l].name;
    for (int l : hand.contact_links) EXPECT_EQ(partial.linkHitsObject(l), full.linkHitsObject(l));
  }
}

TEST(CollisionWorld, SetConfigurationUpdatesOnlyWhatMovedYetMatchesAFreshWorld) {
  // setConfiguration recomputes only the links below changed joints; a world fed a sequence of
  // configurations must end where a fresh world set once ends, bit for bit.
  const auto scene = loadScene(sourcePath("scenes/sideboard_wok.yaml"));
  const RobotModel& m = scene->robot->model;
  CollisionWorld stepped(scene);
  std::mt19937_64 rng(5);
  Eigen::VectorXd q = scene->q_start;
  for (int trial = 0; trial < 50; ++trial) {
    // Change one arm, a single joint, or nothing, as the planners do.
    const JointGroup& g = scene->groupForHand(trial % 2 ? "left" : "right");
    const int changes = trial % 3 == 0 ? 0 : (trial % 3 == 1 ? 1 : g.size());
    for (int c = 0; c < changes; ++c) {
      const Joint& j = m.joints[g.joints[static_cast<std::size_t>(c)]];
      q[j.q_index] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    stepped.setConfiguration(q);
    CollisionWorld fresh(scene);
    fresh.setConfiguration(q);
    for (std::size_t l = 0; l < m.links.size(); ++l)
      ASSERT_TRUE(stepped.state().X_WL[l].matrix() == fresh.state().X_WL[l].matrix()) << "trial " << trial << " " << m.links[l].name;
    EXPECT_EQ(stepped.check(q).valid, fresh.check(q).valid) << "trial " << trial;
  }
}

TEST(CollisionWorld, AGroupsSubsetCheckAgreesWithTheFullCheck) {
  // check(q, subsetForGroup(g)) tests only what g's joints can change, with the self pairs of
  // still links settled by one box test against the moving links' union box. With the other
  // joints at a configuration that passed a full check, it must agree with the full check on
  // every configuration, including those in self-collision (hip + arm reaching into the torso).
  const auto scene = loadScene(sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const JointGroup& g = scene->groupForHand("right");
  CollisionWorld world(scene);
  ASSERT_TRUE(world.check(scene->q_start).valid);
  const CheckSubset subset = world.subsetForGroup(g);
  EXPECT_FALSE(subset.pair_groups.empty());
  const RobotModel& m = scene->robot->model;
  std::mt19937_64 rng(11);
  int self = 0, other = 0, valid = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Eigen::VectorXd q = scene->q_start;
    for (int j : g.joints) q[m.joints[j].q_index] = std::uniform_real_distribution<double>(m.joints[j].lower, m.joints[j].upper)(rng);
    const CollisionReport full = world.check(q);
    world.check(scene->q_start);  // the subset's precondition: the other joints passed a full check
    const CollisionReport part = world.check(q, subset);
    ASSERT_EQ(part.valid, full.valid) << "trial " << trial << ": full " << full.describe() << ", subset " << part.describe();
    if (!full.valid) {
      EXPECT_EQ(part.kind, full.kind) << "trial " << trial;
    }
    (full.valid ? valid : full.kind == CollisionKind::Self ? self : other) += 1;
  }
  // The sample exercises all three outcomes.
  EXPECT_GT(self, 10);
  EXPECT_GT(other, 10);
  EXPECT_GT(valid, 10);
}

TEST(CollisionWorld, SelfCollisionHonoursAllowedPairs) {
  // The stub's sphere (r 0.03, 0.15 m out along the stub's z) sits at
  // (0.1 + 0.15 sin t, 0, 0.15 cos t); at t = -pi + 0.6 that is (0.015, 0, -0.124), inside the
  // base box (x, y in [-0.05, 0.05], z in [-0.15, -0.05]).
  auto scene = loadBarScene(false);
  CollisionWorld strict(scene);
  const double t = -M_PI + 0.6;
  const CollisionReport r = strict.check(q2(0.0, t));
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.kind, CollisionKind::Self);
  EXPECT_TRUE((r.first == "base" && r.second == "stub") || (r.first == "stub" && r.second == "base")) << r.describe();
  CollisionWorld lenient(loadBarScene(true));
  EXPECT_TRUE(lenient.check(q2(0.0, t)).valid);
}

TEST(CollisionWorld, EdgesAreCheckedAtTheirResolution) {
  // Edges are the motion validator's: the world itself checks configurations only.
  auto scene = loadBarScene(false);
  CollisionWorld world(scene);
  const JointGroup& yaw = scene->robot->requireGroup("yaw", "t");
  MotionValidator fine(world, yaw, scene->q_start, 0.01);
  Eigen::VectorXd a(1), b(1);
  // From +x to +y sweeps through free space; from +x through -y hits the ball.
  a << 0.0;
  b << M_PI / 2;
  EXPECT_TRUE(fine.isEdgeValid(a, b));
  b << -M_PI / 2 - 0.3;
  const long before = world.checkCount();
  EXPECT_FALSE(fine.isEdgeValid(a, b));
  EXPECT_GT(world.checkCount(), before);
  // A coarse resolution checks fewer points: the checked count follows the validator's bound.
  b << M_PI / 2;
  MotionValidator coarse(world, yaw, scene->q_start, 0.1);
  const long c0 = world.checkCount();
  coarse.isEdgeValid(a, b);
  EXPECT_EQ(world.checkCount() - c0, coarse.edgeChecks(a, b));
  EXPECT_LT(coarse.edgeChecks(a, b), fine.edgeChecks(a, b));
}

TEST(CollisionWorld, ObjectProximityGivesSurfacePointAndOutwardNormal) {
  auto scene = loadBarScene(false);
  CollisionWorld world(scene);
  world.setConfiguration(q2(M_PI / 2));
  const int arm = scene->robot->model.findLink("arm");
  const LinkObjectProximity p = world.closestToObject({arm});
  ASSERT_EQ(p.link, arm);
  // Bar tip face at y = 0.5, a vertex of the 64-gon can at (0, 0.55): 50 mm.
  EXPECT_NEAR(p.distance, 0.05, 1e-9);
  EXPECT_NEAR(p.p_object_W.y(), 0.55, 1e-9);
  EXPECT_NEAR(p.p_link_W.y(), 0.5, 1e-9);
  // The face normal next to that vertex is 2.8 deg off -y (half a segment).
  EXPECT_GT(p.n_object_W.dot(Eigen::Vector3d(0, -1, 0)), std::cos(3.0 * M_PI / 180));
  EXPECT_TRUE(world.objectProximities({arm}, 0.04).empty());
  ASSERT_EQ(world.objectProximities({arm}, 0.06).size(), 1u);
  // Closer and penetrating: the distance turns negative and the check reports the object.
  Eigen::VectorXd q = q2(M_PI / 2);
  CollisionOptions wide;
  wide.clearance = 0.06;
  CollisionWorld cautious(scene, wide);
  EXPECT_EQ(cautious.check(q).kind, CollisionKind::Object);
}

// The contact normal is the direction between the closest points, not the closest triangle's
// face normal: a link beside a cube's edge, offset diagonally, touches the edge, and a rigid
// contact there pushes at 45 deg between the two faces (a fingertip on a cup's rim). Old code
// gave one face's normal, 45 deg off. Tolerance 1e-4 rad: Bullet's double GJK stops at a
// relative distance accuracy of 1e-12, a direction error of at most sqrt(2e-12) ~ 1.4e-6 rad.
TEST(CollisionWorld, ContactNormalAtAnEdgeLiesBetweenTheFaces) {
  auto scene = loadBarScene(false);
  // A 0.1 m cube at (0, 0.6, 0): faces y = 0.55 (normal -y) and z = 0.05 (+z) meet in the edge
  // along x at (y, z) = (0.55, 0.05).
  scene->object.mesh = std::make_shared<const TriangleMesh>(Shape::box({0.1, 0.1, 0.1}).toMesh());
  scene->object.sim_mesh = scene->object.mesh;
  CollisionWorld world(scene);
  const int arm = scene->robot->model.findLink("arm");
  // The arm's 0.5 x 0.05 x 0.05 box, centred at (0.25, 0, 0) at q = 0, moved so that its centre is at c.
  auto placeArm = [&](const Eigen::Vector3d& c) {
    world.setFloatingLinks({arm}, Eigen::Isometry3d(Eigen::Translation3d(c - Eigen::Vector3d(0.25, 0, 0))));
  };
  const double gap = 0.001, half = 0.025, tol = 1e-4;
  const Eigen::Vector3d diagonal = Eigen::Vector3d(0, -1, 1).normalized();
  auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); };

  // Diagonally off the edge: the arm's edge (-z, +y side) 1 mm out along -y and +z.
  placeArm({0, 0.55 - gap - half, 0.05 + gap + half});
  auto near = world.objectProximities({arm}, 0.002);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_NEAR(near[0].distance, gap * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(near[0].p_object_W.y(), 0.55, 1e-9);
  EXPECT_NEAR(near[0].p_object_W.z(), 0.05, 1e-9);
  EXPECT_NEAR(near[0].n_object_W.norm(), 1.0, 1e-12);
  EXPECT_LT(angle(near[0].n_object_W, diagonal), tol) << near[0].n_object_W.transpose();

  // Over the top face's interior: the face normal.
  placeArm({0, 0.6, 0.05 + gap + half});
  near = world.objectProximities({arm}, 0.002);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_NEAR(near[0].distance, gap, 1e-9);
  EXPECT_LT(angle(near[0].n_object_W, Eigen::Vector3d::UnitZ()), tol) << near[0].n_object_W.transpose();

  // The point query (contact patches) likewise: off the edge diagonal, off the corner
  // (-0.05, 0.55, 0.05) along its diagonal, over a face its normal, inside the face's normal.
  auto n = world.closestObjectPoint({0, 0.55 - gap, 0.05 + gap});
  EXPECT_NEAR(n.distance, gap * std::sqrt(2.0), 1e-12);
  EXPECT_LT(angle(n.n_W, diagonal), tol) << n.n_W.transpose();
  n = world.closestObjectPoint(Eigen::Vector3d(-0.05, 0.55, 0.05) + gap * Eigen::Vector3d(-1, -1, 1));
  EXPECT_LT(angle(n.n_W, Eigen::Vector3d(-1, -1, 1).normalized()), tol) << n.n_W.transpose();
  n = world.closestObjectPoint({0.01, 0.6, 0.05 + gap});
  EXPECT_LT(angle(n.n_W, Eigen::Vector3d::UnitZ()), tol) << n.n_W.transpose();
  n = world.closestObjectPoint({0.01, 0.6, 0.05 - gap});
  EXPECT_NEAR(n.distance, gap, 1e-12);
  EXPECT_LT(angle(n.n_W, Eigen::Vector3d::UnitZ()), tol) << n.n_W.transpose();

  // The bounded query: the same answer where the surface is within its bound (the edge's
  // diagonal point is sqrt(2) mm away), none where it is not, however near the bound.
  const Eigen::Vector3d off_edge(0, 0.55 - gap, 0.05 + gap);
  const auto all = world.closestObjectPoint(off_edge);
  const auto within = world.closestObjectPointWithin(off_edge, 0.002);
  EXPECT_EQ(within.distance, all.distance);
  EXPECT_EQ(within.p_W, all.p_W);
  EXPECT_EQ(within.n_W, all.n_W);
  EXPECT_EQ(world.closestObjectPointWithin(off_edge, 0.0014).distance, INFINITY);
  EXPECT_EQ(world.closestObjectPointWithin({0, 0.6, 0.5}, 0.002).distance, INFINITY);
}

TEST(ArmarCollision, DrawerSceneStartIsFreeAndCollisionsAreNamed) {
  const auto scene = loadScene(sourcePath("scenes/kitchen_drawer_cup.yaml"));
  CollisionWorld world(scene);
  EXPECT_TRUE(world.check(scene->q_start).valid) << world.check(scene->q_start).describe();
  const auto& m = scene->robot->model;
  // Fingers curled far into the palm: a finger-palm collision, not an allowed pair.
  Eigen::VectorXd q = scene->q_start;
  for (const char* f : {"Index_R_J0", "Index_R_J1"}) q[m.joints[m.findJoint(f)].q_index] = 3.0;
  const CollisionReport r = world.check(q);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.kind, CollisionKind::Self) << r.describe();
  // Reaching straight down into the counter top with the hip bent forward.
  q = scene->q_start;
  q[m.joints[m.findJoint("Hip_Pitch")].q_index] = 0.78;
  q[m.joints[m.findJoint("Shoulder_1_R")].q_index] = 0.0;
  const CollisionReport down = world.check(q);
  EXPECT_FALSE(down.valid) << "a bent torso with arms down reaches into the counter";
}

}  // namespace
}  // namespace graspsim

namespace graspsim {
namespace {

// The boolean queries settle most pairs with separating-axis tests (box/box, triangle/box);
// the proximity query runs GJK/EPA on every triangle. Both must agree on contact with the
// object wherever the distance is not within rounding of zero.
TEST(ArmarCollision, FastObjectTestAgreesWithGjkDistance) {
  const auto scene = loadScene(sourcePath("scenes/kitchen_drawer_cup.yaml"));
  CollisionWorld world(scene);
  const auto& m = scene->robot->model;
  const JointGroup& g = scene->groupForHand("right");
  const HandSpec& hand = scene->robot->requireHand("right", "t");
  // Start from configurations whose hand is near the cup: sample around the start, keep those
  // with some hand link within 5 cm of the object.
  std::mt19937_64 rng(5);
  int near = 0, hits = 0;
  for (int trial = 0; trial < 20000 && near < 300; ++trial) {
    Eigen::VectorXd q = scene->q_start;
    for (int k = 0; k < g.size(); ++k) {
      const Joint& j = m.joints[g.joints[k]];
      q[g.q_indices[k]] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    world.setConfiguration(q);
    const Eigen::Vector3d p_WG = framePose(m, world.state(), hand.gcp_frame).translation();
    if ((p_WG - scene->object.X_WO.translation()).norm() > 0.25) continue;  // hand far away
    for (int l : hand.links) {
      const LinkObjectProximity p = world.closestToObject({l});
      if (p.link < 0 || p.distance > 0.05) continue;
      ++near;
      if (std::abs(p.distance) < 1e-6) continue;  // touching: either answer is right
      const bool hit = world.linkHitsObject(l);
      hits += hit;
      EXPECT_EQ(hit, p.distance < 0) << m.links[l].name << " at distance " << p.distance;
    }
  }
  EXPECT_GT(near, 20) << "the sample should bring the hand near the cup";
  RecordProperty("near", near);
  RecordProperty("hits", hits);
}

}  // namespace
}  // namespace graspsim
