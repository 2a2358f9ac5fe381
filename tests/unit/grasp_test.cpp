// The pieces of Grasp-RRT: ApproachSphere geometry and selection, the swept-radius edge bound,
// the Jacobian approach, hand closing, path pruning.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "collision/collision_world.h"
#include "grasp/approach.h"
#include "grasp/approach_sphere.h"
#include "grasp/grasp_evaluation.h"
#include "grasp/hand_closing.h"
#include "motion/motion_validator.h"
#include "motion/path_pruning.h"
#include "scene/scene.h"
#include "grasp_scenes.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::sourcePath;

TEST(ApproachSphere, GeodesicFacesCoverTheSphereOnce) {
  const GeodesicSphere s = makeGeodesicSphere(2);
  EXPECT_EQ(s.faces.size(), 320u);
  ApproachSphere sphere(Eigen::Vector3d::Zero(), 1.0, 2);
  for (int f = 0; f < sphere.faceCount(); ++f) EXPECT_EQ(sphere.faceOf(s.centroids[f]), f);
  // The face areas of a geodesic sphere are nearly equal: the sum is the sphere's area.
  double area = 0.0;
  for (const auto& f : s.faces) area += 0.5 * (s.vertices[f[1]] - s.vertices[f[0]]).cross(s.vertices[f[2]] - s.vertices[f[0]]).norm();
  EXPECT_NEAR(area, 4 * M_PI, 0.05 * 4 * M_PI) << "flat faces slightly under-cover the sphere";
}

TEST(ApproachSphere, DrawsFacesUniformlyOnALopsidedTree) {
  // 20 faces get nodes: one face 1000 nodes, the others 50 each. Draws must spread evenly over
  // the faces, not follow the node counts: after 20 * 40 draws every face was drawn 40 times
  // (least-used preferred) -- allow +-2 for the random probes that miss the least used face.
  ApproachSphere sphere(Eigen::Vector3d::Zero(), 10.0, 2);
  const GeodesicSphere& g = sphere.sphere();
  int id = 0;
  for (int f = 0; f < 20; ++f)
    for (int k = 0; k < (f == 0 ? 1000 : 50); ++k) sphere.file(id++, g.centroids[f * 16] * 2.0);
  std::mt19937_64 rng(9);
  std::vector<int> drawn(sphere.faceCount(), 0);
  std::vector<bool> seen(id, false);
  for (int k = 0; k < 20 * 40; ++k) {
    const int node = sphere.draw(rng);
    ASSERT_GE(node, 0);
    EXPECT_FALSE(seen[node]) << "each node is drawn once";
    seen[node] = true;
    ++drawn[sphere.faceOf(g.centroids[(node < 1000 ? 0 : (node - 1000) / 50 + 1) * 16])];
  }
  for (int f = 0; f < 20; ++f) EXPECT_NEAR(drawn[f * 16], 40, 2) << "face " << f * 16;
  // Nodes outside the radius are not filed.
  EXPECT_EQ(sphere.file(id, Eigen::Vector3d(20, 0, 0)), -1);
}

// The learning draw follows the recorded outcomes: of two faces with plenty of nodes, the one
// whose attempts succeeded is drawn almost always (Beta(21, 1) against Beta(1, 21): the other
// wins a probe pair with probability ~1e-12), a floor of paper draws still reaches the other,
// and a floor of 1 is the paper's rule alone.
TEST(ApproachSphere, LearnedDrawFollowsTheOutcomesAndKeepsAFloor) {
  auto twoFaces = [] {
    ApproachSphere sphere(Eigen::Vector3d::Zero(), 10.0, 2);
    const GeodesicSphere& g = sphere.sphere();
    for (int k = 0; k < 400; ++k) sphere.file(k, g.centroids[k < 200 ? 0 : 100] * 2.0);
    return sphere;
  };
  ApproachSphere sphere = twoFaces();
  const int good = sphere.faceOfNode(0), bad = sphere.faceOfNode(200);
  ASSERT_NE(good, bad);
  for (int k = 0; k < 20; ++k) {
    sphere.record(good, 1.0, true);
    sphere.record(bad, 0.0, false, true);
  }
  EXPECT_EQ(sphere.attemptCounts()[good], 20);
  EXPECT_EQ(sphere.successCounts()[good], 20);
  EXPECT_EQ(sphere.blockedCounts()[bad], 20);
  std::mt19937_64 rng(3);
  int from_good = 0;
  for (int k = 0; k < 100; ++k) from_good += sphere.faceOfNode(sphere.drawLearned(rng, 0.0)) == good;
  EXPECT_EQ(from_good, 100);
  // With a floor of one half, half the draws are the paper's (least used first: the bad face,
  // whose use count is 0, wins those until the counts even out).
  int from_bad = 0;
  for (int k = 0; k < 40; ++k) from_bad += sphere.faceOfNode(sphere.drawLearned(rng, 0.5)) == bad;
  EXPECT_GT(from_bad, 5);
  EXPECT_LT(from_bad, 35);
  // A floor of 1 ignores the outcomes: the paper's least-used rule alternates the two faces
  // however one-sided their records are.
  ApproachSphere fresh = twoFaces();
  for (int k = 0; k < 20; ++k) fresh.record(good, 1.0, true);
  std::vector<int> per_face(fresh.faceCount(), 0);
  for (int k = 0; k < 20; ++k) ++per_face[fresh.faceOfNode(fresh.drawLearned(rng, 1.0))];
  EXPECT_NEAR(per_face[good], 10, 1);
  EXPECT_NEAR(per_face[bad], 10, 1);
}

TEST(MotionValidator, SweptRadiusBoundsEveryLinkMotion) {
  const auto scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  CollisionWorld world(scene);
  const JointGroup& g = scene->groupForHand("left");
  MotionValidator v(world, g, scene->q_start, 0.005);
  const RobotModel& m = scene->robot->model;
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q0(g.size()), dq(g.size());
    for (int k = 0; k < g.size(); ++k) {
      const Joint& j = m.joints[g.joints[k]];
      q0[k] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      dq[k] = std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
    }
    RobotState a, b;
    a.q = v.fullConfiguration(q0);
    b.q = v.fullConfiguration(q0 + dq);
    updateKinematics(m, scene->X_WR, a);
    updateKinematics(m, scene->X_WR, b);
    double moved = 0.0;
    for (std::size_t l = 0; l < m.links.size(); ++l)
      for (const auto& s : m.links[l].collision) {
        // Corners of the shape's bounds: points of the link geometry (or beyond it).
        const Eigen::AlignedBox3d box = s.shape.localBounds();
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d p = s.pose * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
          moved = std::max(moved, (b.X_WL[l] * p - a.X_WL[l] * p).norm());
        }
      }
    EXPECT_LE(moved, v.displacementBound(q0, q0 + dq) + 1e-12);
  }
}

TEST(MotionValidator, LongEdgesKeepEveryStepWithinTheResolution) {
  // Shortcuts while pruning span radians; their edges are bounded piece by piece. Between two
  // consecutive checked configurations no point of the robot may move more than the resolution.
  const auto scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  CollisionWorld world(scene);
  const JointGroup& g = scene->groupForHand("right");
  const double resolution = 0.002;
  MotionValidator v(world, g, scene->q_start, resolution);
  const RobotModel& m = scene->robot->model;
  std::vector<std::pair<int, Eigen::Vector3d>> points;  // link, corner in the link frame
  for (std::size_t l = 0; l < m.links.size(); ++l)
    for (const auto& s : m.links[l].collision) {
      const Eigen::AlignedBox3d box = s.shape.localBounds();
      for (int c = 0; c < 8; ++c)
        points.emplace_back(static_cast<int>(l), s.pose * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
    }
  auto pose = [&](const Eigen::VectorXd& q_group) {
    RobotState s;
    s.q = v.fullConfiguration(q_group);
    updateKinematics(m, scene->X_WR, s);
    return s;
  };
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 12; ++trial) {
    Eigen::VectorXd q0(g.size()), q1(g.size());
    for (int k = 0; k < g.size(); ++k) {
      const Joint& j = m.joints[g.joints[k]];
      q0[k] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      q1[k] = std::clamp(q0[k] + std::uniform_real_distribution<double>(-1.0, 1.0)(rng), j.lower, j.upper);
    }
    const int n = v.edgeChecks(q0, q1);
    double worst = 0.0;
    for (int k = 0; k < n; ++k) {
      const RobotState a = pose(q0 + (q1 - q0) * (static_cast<double>(k) / n));
      for (int sub = 1; sub <= 4; ++sub) {
        const RobotState b = pose(q0 + (q1 - q0) * ((k + sub / 4.0) / n));
        for (const auto& [l, p] : points) worst = std::max(worst, (b.X_WL[l] * p - a.X_WL[l] * p).norm());
      }
    }
    EXPECT_LE(worst, resolution) << "trial " << trial << ": " << n << " checks";
    // And the whole edge's motion is within the stated bound.
    const RobotState a = pose(q0), b = pose(q1);
    for (const auto& [l, p] : points) EXPECT_LE((b.X_WL[l] * p - a.X_WL[l] * p).norm(), v.displacementBound(q0, q1) + 1e-12);
  }
}

/// reference_can's left hand and its group (hip pitch, roll, yaw + the left arm) at the start,
/// and a target 8 cm above and 4 cm outside its GCP: free space above the sideboard.
struct LeftHandAboveTheSideboard {
  std::shared_ptr<const Scene> scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  CollisionWorld world{scene};
  const HandSpec& hand = scene->robot->requireHand("left", "t");
  const JointGroup& g = scene->groupForHand("left");
  MotionValidator v{world, g, scene->q_start, 0.005};
  Eigen::Isometry3d X_WT = target();

  Eigen::Isometry3d target() const {
    RobotState s;
    s.q = scene->q_start;
    updateKinematics(scene->robot->model, scene->X_WR, s);
    Eigen::Isometry3d X = framePose(scene->robot->model, s, hand.gcp_frame);
    X.translation() += Eigen::Vector3d(-0.04, 0.0, 0.08);
    return X;
  }
};

TEST(Approach, JacobianStepsReachAFreeSpaceTarget) {
  LeftHandAboveTheSideboard t;
  const auto& [scene, world, hand, g, v, X_WT_up] = std::tie(t.scene, t.world, t.hand, t.g, t.v, t.X_WT);
  // Turned 15 degrees about world z as well.
  Eigen::Isometry3d X_WT = X_WT_up;
  X_WT.linear() = Eigen::AngleAxisd(15 * M_PI / 180, Eigen::Vector3d::UnitZ()) * X_WT.linear();
  const ApproachResult r = approachTarget(v, hand.gcp_frame, g.gather(scene->q_start), X_WT);
  ASSERT_EQ(r.status, ApproachStatus::Reached) << toString(r.status);
  RobotState e;
  e.q = v.fullConfiguration(r.path.back());
  updateKinematics(scene->robot->model, scene->X_WR, e);
  const Eigen::Isometry3d X = framePose(scene->robot->model, e, hand.gcp_frame);
  // Within the stated tolerances, and in steps of at most 10 mm: at least 9 steps for 8.9 cm.
  EXPECT_LT((X.translation() - X_WT.translation()).norm(), 0.0011);
  EXPECT_GE(r.path.size(), 9u);
}

/// The inertia-weighted approach reaches the same free-space target as the plain rule, with the
/// hip (which carries the torso and the other arm) moving well under half of what the plain rule
/// moves it: the step of least kinetic energy favours the light joints. (Not nothing: the
/// shoulder, which lifts the hand here, carries the whole arm, so the hip weighs only about ten
/// times as much; measured 0.034 against 0.091 rad.)
TEST(Approach, InertiaWeightedStepsReachTheTargetWithLittleHipMotion) {
  LeftHandAboveTheSideboard t;
  const auto& [scene, world, hand, g, v, X_WT] = std::tie(t.scene, t.world, t.hand, t.g, t.v, t.X_WT);
  ASSERT_EQ(scene->robot->model.joints[g.joints[0]].name, "Hip_Pitch");
  double hip_motion[2];
  for (bool weighted : {false, true}) {
    ApproachOptions o;
    o.inertia_weighted = weighted;
    const ApproachResult r = approachTarget(v, hand.gcp_frame, g.gather(scene->q_start), X_WT, o);
    ASSERT_EQ(r.status, ApproachStatus::Reached) << toString(r.status) << (weighted ? " weighted" : " plain");
    hip_motion[weighted] = (r.path.back().head<3>() - g.gather(scene->q_start).head<3>()).norm();
  }
  EXPECT_GT(hip_motion[0], 0.01);  // the plain rule uses the hip (rad)
  EXPECT_LT(hip_motion[1], 0.5 * hip_motion[0]);
}

/// A joint at its limit whose motion the target asks for: the authors' rule ends the approach
/// at once; with clamping the joint stays at its limit and the other six reach the target.
TEST(Approach, ClampingAtAJointLimitStillReachesTheTarget) {
  const auto scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  CollisionWorld world(scene);
  const HandSpec& hand = scene->robot->requireHand("left", "t");
  const JointGroup& g = scene->groupForHand("left");
  const RobotModel& m = scene->robot->model;
  const int j = m.findJoint("Underarm_L");
  ASSERT_GE(j, 0);
  const int k = m.joints[j].q_index;
  Eigen::VectorXd q0 = scene->q_start;
  q0[k] = m.upperLimits()[k];
  ASSERT_TRUE(world.check(q0).valid);
  MotionValidator v(world, g, q0, 0.005);
  // Target: the GCP pose with that joint 0.15 rad beyond its limit.
  RobotState s;
  s.q = q0;
  s.q[k] += 0.15;
  updateKinematics(m, scene->X_WR, s);
  const Eigen::Isometry3d X_WT = framePose(m, s, hand.gcp_frame);
  ApproachOptions authors;
  authors.clamp_joint_limits = false;
  EXPECT_EQ(approachTarget(v, hand.gcp_frame, g.gather(q0), X_WT, authors).status, ApproachStatus::JointLimit);
  const ApproachResult r = approachTarget(v, hand.gcp_frame, g.gather(q0), X_WT);
  ASSERT_EQ(r.status, ApproachStatus::Reached) << toString(r.status);
  const Eigen::VectorXd lower = g.gather(m.lowerLimits()), upper = g.gather(m.upperLimits());
  for (const auto& q : r.path) {
    EXPECT_TRUE((q.array() >= lower.array()).all() && (q.array() <= upper.array()).all());
  }
  // The first step wanted to push the joint outward: it was held exactly at its limit.
  EXPECT_DOUBLE_EQ(v.fullConfiguration(r.path.front())[k], m.upperLimits()[k]);
}

TEST(HandClosing, WrapsACylinderWithContactsFacingTheFingers) {
  const auto scene = test::cylinderInHand();
  CollisionWorld world(scene);
  ASSERT_TRUE(world.check(scene->q_start).valid);
  const HandSpec& hand = scene->robot->requireHand("left", "t");
  const HandClosingResult r = closeHand(world, hand, scene->q_start);
  EXPECT_GE(r.contacts.size(), 5u);
  EXPECT_EQ(world.configuration(), scene->q_start) << "closing leaves the world as it found it";
  EXPECT_NE(r.q, scene->q_start);
  const Eigen::Vector3d axis = scene->object.X_WO.linear().col(2), centre = scene->object.X_WO.translation();
  for (const auto& c : r.contacts) {
    // On the surface (radius 25 mm, tessellation sag < 0.06 mm), normal radial and outward, and
    // the finger on the outer side of the contact.
    const Eigen::Vector3d radial = (c.p_W - centre) - axis * axis.dot(c.p_W - centre);
    EXPECT_NEAR(radial.norm(), 0.025, 2e-4);
    EXPECT_GT(c.n_W.dot(radial.normalized()), 0.99);
    EXPECT_GE(c.distance, 0.0) << "closing never penetrates";
    EXPECT_LE(c.distance, HandClosingOptions().contact_distance);
  }
  // The closed hand does not penetrate the object, the fingers or the palm.
  EXPECT_TRUE(world.check(r.q).valid) << world.check(r.q).describe();
  // And the grasp is force closure with the can's friction.
  OwsCache cache;
  const GraspEvaluator eval(*scene, {}, cache);
  EXPECT_TRUE(eval.score(r.contacts).force_closure);
}

/// Two flat pads on two parallel faces: one point per pad can never be force closure (no
/// torque about the line between the points); the patches, spread over the pads' overlap with
/// the faces, are.
TEST(HandClosing, PadPatchesMakeAPinchForceClosure) {
  for (ContactModel model : {ContactModel::Point, ContactModel::Patch}) {
    const auto scene = test::boxBetweenThePads(model);
    CollisionWorld world(scene);
    ASSERT_TRUE(world.check(scene->q_start).valid) << world.check(scene->q_start).describe();
    const HandSpec& hand = scene->robot->hands.front();
    const HandClosingResult r = closeHand(world, hand, scene->q_start);
    // Both pads stop 20 mm from the GCP (the box's half-width), within the bisection's 0.06 mm.
    for (const auto& f : hand.fingers) EXPECT_NEAR(r.q[f.joints[0].q_index], 0.02, 1e-4);
    OwsCache cache;
    const GraspEvaluator eval(*scene, {}, cache);
    const GraspScore g = eval.score(r.contacts);
    if (model == ContactModel::Point) {
      EXPECT_EQ(r.contacts.size(), 2u);
      EXPECT_FALSE(g.force_closure);
    } else {
      EXPECT_EQ(r.contacts.size(), 2u * hand.patch_points);
      EXPECT_TRUE(g.force_closure);
      const Eigen::Vector3d jaw = scene->object.X_WO.linear().col(1);
      for (const auto& c : r.contacts) {
        EXPECT_NEAR(std::abs(c.n_W.dot(jaw)), 1.0, 1e-9) << "on the faces the pads press";
        EXPECT_NEAR(std::abs(jaw.dot(c.p_W - scene->object.X_WO.translation())), 0.02, 1e-9);
      }
    }
  }
}

/// A flat pad on a round bar touches along a line: its contacts press along the pad's own
/// normal (the jaw axis), and only where the bar is tangent to the pad within the tangent angle
/// (contact_patch.h), not wherever the bar comes within the contact distance. On a 30 mm can
/// wall the tangent strip is 2 x 30 sin 30 deg = 30 mm wide: the pad keeps its full patch. On a
/// 3 mm bar it is 3 mm wide, about the sampling grid's spacing: where no sample falls in it the
/// pad touches with an edge, one contact with the bar's normal there (the old rule gave such a
/// pad up to patch_points contacts reaching 2 mm off the line, where the bar's surface is turned
/// acos(1 - 2/3) = 71 deg from the pad).
TEST(HandClosing, PadContactsPressAlongThePadWhereTheSurfaceIsTangent) {
  for (double radius : {0.003, 0.03}) {
    const auto scene = test::barBetweenThePads(radius);
    CollisionWorld world(scene);
    const HandSpec& hand = scene->robot->hands.front();
    const HandClosingResult r = closeHand(world, hand, scene->q_start);
    ASSERT_FALSE(r.contacts.empty()) << radius;
    const Eigen::Vector3d jaw = scene->object.X_WO.linear().col(0);  // the hand's y
    const Eigen::Vector3d axis = scene->object.X_WO.linear().col(2);
    const Eigen::Vector3d centre = scene->object.X_WO.translation();
    std::map<int, std::vector<GraspContactPoint>> per_link;
    for (const auto& c : r.contacts) per_link[c.link].push_back(c);
    EXPECT_EQ(per_link.size(), 2u) << radius;
    for (const auto& [link, contacts] : per_link) {
      if (radius > 0.01) {
        EXPECT_EQ(static_cast<int>(contacts.size()), hand.patch_points) << "the can wall: a full patch";
      }
      for (const auto& c : contacts) {
        EXPECT_LE(c.distance, HandClosingOptions().contact_distance);
        Eigen::Vector3d radial = c.p_W - centre;
        radial -= radial.dot(axis) * axis;
        radial.normalize();
        if (contacts.size() == 1 && std::abs(c.n_W.dot(jaw)) < 1.0 - 1e-9) {
          // An edge contact: the bar's own normal (its mesh's facets, 64 around, turn it up to
          // 2.8 deg from the radial direction).
          EXPECT_GT(c.n_W.dot(radial), std::cos(2.9 * M_PI / 180)) << radius;
          continue;
        }
        EXPECT_NEAR(std::abs(c.n_W.dot(jaw)), 1.0, 1e-9) << radius << ": the pad pushes along its normal";
        const double turned = std::acos(std::clamp(radial.dot(c.n_W), -1.0, 1.0)) * 180 / M_PI;
        EXPECT_LE(turned, 30.0 + 2.9) << radius << ": contact where the surface faces the pad";
      }
    }
  }
}

/// A pad that touches a curved surface with its edge presses along the surface's normal there,
/// not its own (contact_patch.h): the 30 mm bar moved 11 mm past the fingertips meets the pads'
/// tip edges where its surface is turned asin(11 / 30) = 21.5 deg from the jaw axis, within the
/// tangent angle (30 deg) but beyond the flat angle (15 deg). Along the pads' own normals the
/// squeeze would look like a pinch straight across the bar; it is a wedge that pushes the bar
/// out past the tips.
TEST(HandClosing, PadEdgeOnACurvedSurfacePressesAlongTheSurfaceNormal) {
  const double radius = 0.03, past_tips = 0.011;
  auto scene = test::barBetweenThePads(radius);
  const HandSpec& hand = scene->robot->hands.front();
  RobotState s;
  s.q = scene->q_start;
  updateKinematics(scene->robot->model, scene->X_WR, s);
  const Eigen::Isometry3d X_WT = framePose(scene->robot->model, s, hand.tcp_frame);  // at the fingertips
  const Eigen::Vector3d along_fingers = X_WT.linear().col(2);
  scene->object.X_WO.translation() = X_WT.translation() + past_tips * along_fingers;
  CollisionWorld world(scene);
  const HandClosingResult r = closeHand(world, hand, scene->q_start);
  std::map<int, int> per_link;
  const Eigen::Vector3d jaw = scene->object.X_WO.linear().col(0);  // the hand's y
  const Eigen::Vector3d axis = scene->object.X_WO.linear().col(2);
  const Eigen::Vector3d centre = scene->object.X_WO.translation();
  const double expected_deg = std::asin(past_tips / radius) * 180 / M_PI;
  for (const auto& c : r.contacts) {
    ++per_link[c.link];
    Eigen::Vector3d radial = c.p_W - centre;
    radial -= radial.dot(axis) * axis;
    radial.normalize();
    // The bar's mesh (64 facets around) turns its normal up to 2.8 deg from the radial direction.
    EXPECT_GT(c.n_W.dot(radial), std::cos(2.9 * M_PI / 180)) << "the bar's own normal";
    const double from_jaw = std::acos(std::clamp(std::abs(c.n_W.dot(jaw)), 0.0, 1.0)) * 180 / M_PI;
    EXPECT_NEAR(from_jaw, expected_deg, 3.0);
    // Out of the bar, toward the palm: the pad's push (along -n) drives the bar past the tips.
    EXPECT_LT(c.n_W.dot(along_fingers), -0.3) << "a wedge that opens past the tips";
  }
  EXPECT_EQ(per_link.size(), 2u) << "both pads touch";
  for (const auto& [link, n] : per_link) EXPECT_GT(n, 1) << "a patch along the tip edge, not one point";
}

TEST(PathPruning, KeepsEndsAndOnlyValidEdges) {
  // A 2D path around a square obstacle [0.4, 0.6]^2: pruning may cut corners but never across it.
  auto blocked = [](const Eigen::VectorXd& p) { return p.x() > 0.4 && p.x() < 0.6 && p.y() > 0.4 && p.y() < 0.6; };
  auto edge_valid = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    for (int k = 0; k <= 100; ++k)
      if (blocked(a + (b - a) * (k / 100.0))) return false;
    return true;
  };
  std::vector<Eigen::VectorXd> path;
  for (int k = 0; k <= 20; ++k) path.push_back(Eigen::Vector2d(0.05 * k, 0.3));
  for (int k = 1; k <= 20; ++k) path.push_back(Eigen::Vector2d(1.0, 0.3 + 0.035 * k));
  for (int k = 1; k <= 20; ++k) path.push_back(Eigen::Vector2d(1.0 - 0.05 * k, 1.0));
  std::mt19937_64 rng(1);
  const auto pruned = prunePath(path, edge_valid, rng);
  EXPECT_TRUE(pruned.front().isApprox(path.front()));
  EXPECT_TRUE(pruned.back().isApprox(path.back()));
  EXPECT_LT(pruned.size(), path.size());
  EXPECT_LE(pathLength(pruned), pathLength(path));
  for (std::size_t i = 1; i < pruned.size(); ++i) EXPECT_TRUE(edge_valid(pruned[i - 1], pruned[i]));
}

TEST(PathPruning, VerifiedPruningPassesTheFineCheckOrFallsBackToTheInput) {
  // The coarse check misses a thin wall at x = 0.5 (it samples only the ends); the fine one sees
  // it. Shortcuts across the wall must be replaced by the input's own points.
  auto crosses_wall = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return (a.x() - 0.5) * (b.x() - 0.5) < 0.0 && std::max(a.y(), b.y()) < 0.8;
  };
  auto coarse = [](const Eigen::VectorXd&, const Eigen::VectorXd&) { return true; };
  auto fine = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return !crosses_wall(a, b); };
  std::vector<Eigen::VectorXd> path;  // up the left side, over the wall's top, down the right
  for (int k = 0; k <= 9; ++k) path.push_back(Eigen::Vector2d(0.1, 0.1 * k));
  for (int k = 1; k <= 8; ++k) path.push_back(Eigen::Vector2d(0.1 + 0.1 * k, 0.9));
  for (int k = 1; k <= 9; ++k) path.push_back(Eigen::Vector2d(0.9, 0.9 - 0.1 * k));
  std::mt19937_64 rng(2);
  const auto pruned = prunePathVerified(path, coarse, fine, rng);
  ASSERT_TRUE(pruned.has_value());
  EXPECT_TRUE(pruned->front().isApprox(path.front()));
  EXPECT_TRUE(pruned->back().isApprox(path.back()));
  for (std::size_t i = 1; i < pruned->size(); ++i) EXPECT_TRUE(fine((*pruned)[i - 1], (*pruned)[i])) << i;
  // An input edge that fails the fine check: no path.
  std::vector<Eigen::VectorXd> bad{Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.1)};
  std::mt19937_64 rng2(2);
  EXPECT_FALSE(prunePathVerified(bad, coarse, fine, rng2).has_value());
}

TEST(PathPruning, NeverChecksAnInvalidShortcutTwice) {
  // A zigzag whose every shortcut but the neighbours' crosses a wall: the random tries keep
  // drawing the same few pairs, and each must be checked once at most.
  std::vector<Eigen::VectorXd> path;
  for (int k = 0; k <= 12; ++k) path.push_back(Eigen::Vector2d(0.1 * k, k % 2 ? 0.5 : 0.0));
  std::map<std::pair<double, double>, int> calls;  // keyed by the end points' x
  auto edge_valid = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    ++calls[{a.x(), b.x()}];
    return std::abs(b.x() - a.x()) < 0.15;
  };
  std::mt19937_64 rng(3);
  const auto pruned = prunePath(path, edge_valid, rng);
  EXPECT_EQ(pruned.size(), path.size());
  for (const auto& [ends, count] : calls) EXPECT_EQ(count, 1) << ends.first << " -> " << ends.second;
}

}  // namespace
}  // namespace graspsim
