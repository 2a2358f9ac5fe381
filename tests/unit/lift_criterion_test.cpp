// The lift criterion (grasp/lift_criterion.h): its wrench set, the finger Jacobians it builds
// from the robot, the grip it reads from the hand description, and a pinch with a known answer.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "collision/collision_world.h"
#include "dynamics/lift_trial.h"
#include "dynamics/simulation.h"
#include "geometry/mesh.h"
#include "grasp/bimanual_evaluation.h"
#include "grasp/grasp_evaluation.h"
#include "grasp/hand_closing.h"
#include "grasp/lift_criterion.h"
#include "plan/plan.h"
#include "robot/kinematics.h"
#include "scene/scene.h"
#include "control/lift_motion.h"
#include "planners/grasp_rrt.h"
#include "grasp_scenes.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::errorOf;
using test::boxBetweenThePads;
using test::cylinderInHand;
using test::sourcePath;

// The criterion plans with the lift test's acceleration and the simulator's gravity; the
// planner cannot include the simulator, so the defaults are kept equal here.
TEST(LiftCriterion, DefaultsAreTheLiftTestsProfile) {
  EXPECT_EQ(LiftCriterionOptions{}.lift_acceleration, LiftTestOptions{}.lift_acceleration);
  EXPECT_EQ(LiftCriterionOptions{}.gravity, SimOptions{}.gravity);
}

// The planner checks its grasps' lifts with the lift test's own command (control/lift_motion.h);
// the planner cannot include the simulator, so the defaults are kept equal here.
TEST(LiftMotion, DefaultsAreTheLiftTests) {
  const LiftMotionOptions m;
  const LiftTestOptions t;
  EXPECT_EQ(m.speed, t.lift_speed);
  EXPECT_EQ(m.acceleration, t.lift_acceleration);
  EXPECT_EQ(m.finish_time, t.lift_finish_time);
  EXPECT_EQ(m.finish_tolerance, t.lift_finish_tolerance);
  EXPECT_EQ(m.time_step, t.sim.time_step);
  EXPECT_EQ(GraspRrtOptions{}.lift_motion_min_rise, t.min_rise_fraction);
}

// ARMAR-III's left arm and hip lift the GCP the full 0.10 m from the start configuration, keeping
// its orientation; from a planned grasp of reference_can (seed 44 of a lift-criterion run, whose
// lift test ended arm_could_not_follow) with five of the ten joints against their limits the
// command stops short, as it did in the lift test (86 mm).
TEST(LiftMotion, ArmAtItsLimitsCannotLift) {
  const auto scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  const RobotModel& model = scene->robot->model;
  const JointGroup& group = scene->robot->groups.at("torso_left_arm");
  const int gcp = scene->robot->requireHand("left", "test").gcp_frame;
  LiftMotionOptions o;
  o.height = 0.10;
  const LiftMotion free = commandLift(model, scene->X_WR, group, {gcp}, scene->q_start, o);
  EXPECT_NEAR(free.commanded_rise, o.height, o.finish_tolerance);
  EXPECT_EQ(free.q.size(), free.qd.size());
  EXPECT_GE(static_cast<long>(free.q.size()), free.profile_steps);
  RobotState end;
  end.q = free.q.back();
  updateKinematics(model, scene->X_WR, end);
  RobotState start;
  start.q = scene->q_start;
  updateKinematics(model, scene->X_WR, start);
  const Eigen::Isometry3d X0 = framePose(model, start, gcp), X1 = framePose(model, end, gcp);
  EXPECT_LT(Eigen::AngleAxisd(X0.linear().transpose() * X1.linear()).angle(), 1e-3) << "orientation held";
  EXPECT_LT((X1.translation() - X0.translation() - Eigen::Vector3d(0, 0, free.commanded_rise)).norm(), 1e-3) << "straight up";

  Eigen::VectorXd q = scene->q_start;
  Eigen::VectorXd g(10);
  g << -0.044641, -0.7854, -0.350872, -1.065907, 0.2417, 1.8893, -2.1461, 1.2156, 0.055031, -0.430408;
  group.scatter(g, q);
  const LiftMotion stuck = commandLift(model, scene->X_WR, group, {gcp}, q, o);
  EXPECT_LT(stuck.commanded_rise, 0.9 * o.height);
  EXPECT_GT(stuck.commanded_rise, 0.05);
  EXPECT_THROW(commandLift(model, scene->X_WR, group, {gcp}, q, LiftMotionOptions{.height = -1}), std::invalid_argument);
}

TEST(LiftCriterion, WrenchSetIsTheLiftedWeightAndItsTilts) {
  LiftCriterionOptions o;
  const Eigen::Vector3d up = Eigen::Vector3d(0.2, -0.3, 0.9).normalized();
  const double mass = 0.3;
  const auto set = liftWrenchSet(mass, up, Eigen::Vector3d::UnitX(), o);
  ASSERT_EQ(set.size(), 7u);
  const double M = mass * (9.81 + 0.5) * 1.5;
  EXPECT_LT((set[0].head<3>() + M * up).norm(), 1e-12);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < set.size(); ++k) {
    EXPECT_TRUE(set[k].tail<3>().isZero(0.0)) << k;  // loads through the centre of mass
    EXPECT_NEAR(set[k].head<3>().norm(), M, 1e-12) << k;
    if (k == 0) continue;
    const Eigen::Vector3d f = set[k].head<3>() / M;
    EXPECT_NEAR(std::acos(std::clamp(-f.dot(up), -1.0, 1.0)) * 180 / M_PI, 30.0, 1e-9) << k;
    sum += f + up * std::cos(M_PI / 6);  // horizontal parts
    if (k > 1) {
      // Neighbouring azimuths 60 deg apart: their horizontal parts (length sin 30) at 60 deg.
      const Eigen::Vector3d a = set[k - 1].head<3>() / M + up * std::cos(M_PI / 6), b = f + up * std::cos(M_PI / 6);
      EXPECT_NEAR(a.dot(b), 0.25 * 0.5, 1e-12) << k;
    }
  }
  EXPECT_LT(sum.norm(), 1e-12);  // evenly spread around the vertical
  o.tilt_directions = 0;
  EXPECT_EQ(liftWrenchSet(mass, up, Eigen::Vector3d::UnitX(), o).size(), 1u);
  o.safety_factor = 0.5;
  EXPECT_NE(errorOf([&] { liftWrenchSet(mass, up, Eigen::Vector3d::UnitX(), o); }).find("lift criterion: safety_factor"), std::string::npos);
  EXPECT_NE(errorOf([&] { liftWrenchSet(0.0, up, Eigen::Vector3d::UnitX(), {}); }).find("mass"), std::string::npos);
}

/// The Panda-like gripper closed on the box between its pads (grasp_scenes.h).
struct ClosedPinch {
  std::shared_ptr<Scene> scene;
  HandClosingResult closing;
};
ClosedPinch closedPinch() {
  ClosedPinch p{boxBetweenThePads(), {}};
  CollisionWorld world(p.scene);
  p.closing = closeHand(world, p.scene->robot->hands.front(), p.scene->q_start);
  return p;
}

// Two pads of 20 N (the hand description's grip) pinch a 0.25 kg box at mu = 0.6 x 0.8: the
// vertical wrench is held by friction alone, so its margin is 2 mu F / W, W = m (g + a) 1.5,
// up to the 8-sided pyramid's azimuth (an inscribed pyramid carries between cos(pi/8) and 1
// of mu along a given tangent). The grip is what the hand description says: doubling it doubles
// every margin, exactly (the LP is homogeneous).
TEST(LiftCriterion, PadPinchMarginFollowsTheGrip) {
  auto [scene, r] = closedPinch();
  const HandSpec& hand = scene->robot->hands.front();
  ASSERT_EQ(r.contacts.size(), 2u * hand.patch_points);
  const Eigen::Vector3d jaw = scene->object.X_WO.linear().col(1);
  ASSERT_LT(std::abs(jaw.z()), 1e-6) << "the jaw axis is horizontal, so the weight is tangential to both pads";

  ASSERT_TRUE(hand.fingers[0].joints[0].grip_effort);
  const double F = *hand.fingers[0].joints[0].grip_effort;
  EXPECT_EQ(F, 20.0);
  const LiftCriterion crit(*scene);
  const LiftScore s = crit.score(hand, r.q, r.contacts);
  const double mu = 0.6 * 0.8, W = 0.25 * (9.81 + 0.5) * 1.5;
  EXPECT_EQ(s.joints, 2);
  EXPECT_EQ(s.palm_contacts, 0);
  ASSERT_EQ(s.margins.size(), 7u);
  EXPECT_LE(s.margins[0], 2 * mu * F / W * (1 + 1e-6));
  EXPECT_GE(s.margins[0], 2 * mu * F / W * std::cos(M_PI / 8) * (1 - 1e-6));
  EXPECT_LE(s.margin, s.margins[0]);
  EXPECT_TRUE(s.accepted);  // ~5x the weight: 20 N is far more than the box needs

  auto robot = std::make_shared<Robot>(*scene->robot);
  for (auto& f : robot->hands.front().fingers) f.joints[0].grip_effort = 2 * F;
  scene->robot = robot;
  const LiftCriterion doubled(*scene);
  const LiftScore s2 = doubled.score(robot->hands.front(), r.q, r.contacts);
  for (std::size_t k = 0; k < s.margins.size(); ++k) EXPECT_NEAR(s2.margins[k], 2 * s.margins[k], 1e-6 * s2.margins[k]) << k;
}

// The press rule: a pad contact counts where the finger's closing presses into the object. The
// pinch of the box, plus one contact of the first pad's link on the box's top or under its
// bottom (the world's up or down, tilted 10 deg toward that pad: 80 deg from the pad's closing
// motion), as a pad's tip resting on a rim or hooked under a handle: left out either way, the
// margins are the pinch's. Without the rule the LP prices such a contact's normal force by the
// little joint torque it costs: under the bottom it pushes the box up for almost nothing.
TEST(LiftCriterion, PadSideContactsAreLeftOut) {
  const auto [scene, r] = closedPinch();
  const HandSpec& hand = scene->robot->hands.front();
  ASSERT_EQ(r.contacts.size(), 2u * hand.patch_points);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  ASSERT_GT(std::abs(scene->object.X_WO.linear().col(2).dot(up)), 0.999) << "the fingers point down";
  const Eigen::Vector3d n0 = r.contacts.front().n_W;  // out of the box toward the first pad
  const double tilt = std::tan(10 * M_PI / 180);
  auto withSide = [&](double vertical) {
    std::vector<GraspContactPoint> contacts = r.contacts;
    GraspContactPoint side = r.contacts.front();
    side.p_W = scene->object.X_WO.translation() + n0 * 0.015 + up * (vertical * 0.015);
    side.n_W = (vertical * up + tilt * n0).normalized();
    contacts.push_back(side);
    return contacts;
  };
  const LiftCriterion crit(*scene);
  const LiftScore pinch = crit.score(hand, r.q, r.contacts);
  ASSERT_TRUE(pinch.accepted);
  for (double vertical : {+1.0, -1.0}) {
    const LiftScore s = crit.score(hand, r.q, withSide(vertical));
    EXPECT_EQ(s.side_contacts, 1) << vertical;
    EXPECT_EQ(s.contacts, pinch.contacts);
    ASSERT_EQ(s.margins.size(), pinch.margins.size());
    for (std::size_t k = 0; k < pinch.margins.size(); ++k) EXPECT_NEAR(s.margins[k], pinch.margins[k], 1e-9 * pinch.margins[k]) << k;
  }

  LiftCriterionOptions every;
  every.max_press_angle = M_PI;
  const LiftScore hook = LiftCriterion(*scene, every).score(hand, r.q, withSide(-1.0));
  EXPECT_EQ(hook.side_contacts, 0);
  // Measured: the vertical wrench's margin 4.97 -> 15.6, the smallest 4.22 -> 8.20.
  EXPECT_GT(hook.margins[0], 2.5 * pinch.margins[0]) << "the hook pushes the box up for almost nothing";
  EXPECT_GT(hook.margin, 1.5 * pinch.margin);
  every.max_press_angle = 0.0;
  EXPECT_NE(errorOf([&] { LiftCriterion(*scene, every); }).find("lift criterion: max_press_angle"), std::string::npos);
}

// The torque map: each contact's Jacobian column for joint j is how fast the contact point,
// fixed to its link, moves per unit joint velocity (a central difference of the forward
// kinematics, error ~ (1e-6 rad)^2 x 0.1 m), and only the joints of the finger that carries the
// link appear (a distal link: J0 and J1; a proximal link: J0). The grip is the hand's.
TEST(LiftCriterion, FingerJacobiansMatchFiniteDifferences) {
  const auto scene = cylinderInHand();
  const RobotModel& m = scene->robot->model;
  const HandSpec& hand = scene->robot->requireHand("left", "t");
  CollisionWorld world(scene);
  const HandClosingResult r = closeHand(world, hand, scene->q_start);
  ASSERT_GE(r.contacts.size(), 5u);
  const LiftCriterion crit(*scene);
  const GraspForceProblem pr = crit.problem({LiftHand{&hand, r.q, r.contacts}});
  ASSERT_EQ(pr.contacts.size(), r.contacts.size());
  const Eigen::Isometry3d X_OW = scene->object.X_WO.inverse();
  RobotState st;
  st.q = r.q;
  updateKinematics(m, scene->X_WR, st);
  for (std::size_t c = 0; c < r.contacts.size(); ++c) {
    const int link = r.contacts[c].link;
    const Eigen::Vector3d p_L = st.X_WL[link].inverse() * r.contacts[c].p_W;
    int expected_joints = 0;
    for (const auto& f : hand.fingers)
      for (const auto& fj : f.joints) expected_joints += m.isAncestorJoint(fj.joint, link) ? 1 : 0;
    EXPECT_EQ(static_cast<int>(pr.contacts[c].jacobian.size()), expected_joints) << m.links[link].name;
    EXPECT_GE(expected_joints, 1);
    for (const auto& [j, col_O] : pr.contacts[c].jacobian) {
      const int ji = m.findJoint(pr.joints[j].name);
      ASSERT_GE(ji, 0);
      EXPECT_TRUE(m.isAncestorJoint(ji, link));
      const double h = 1e-6;
      RobotState a = st, b = st;
      a.q[m.joints[ji].q_index] += h;
      b.q[m.joints[ji].q_index] -= h;
      updateKinematics(m, scene->X_WR, a);
      updateKinematics(m, scene->X_WR, b);
      const Eigen::Vector3d fd_W = (a.X_WL[link] * p_L - b.X_WL[link] * p_L) / (2 * h);
      EXPECT_LT((X_OW.linear() * fd_W - col_O).norm(), 1e-7) << m.links[link].name << " / " << pr.joints[j].name;
      // Closing (+) moves the finger into the object where it touches: pressing is closing.
      EXPECT_GT(pr.joints[j].direction * col_O.dot(-pr.contacts[c].contact.n.normalized()), -1e-3 * col_O.norm());
    }
  }
  for (const auto& j : pr.joints) {
    const bool proximal = j.name.find("_J0") != std::string::npos;
    EXPECT_EQ(j.max_effort, proximal ? 1.0 : 0.6) << j.name;
  }
  // A full wrap of a 0.35 kg can with ten contacts: it holds the lift set.
  const LiftScore s = crit.score(hand, r.q, r.contacts);
  EXPECT_GT(s.margin, 1.0);
}

// The criterion in the evaluator: kForceClosure scores the same with or without the hand's
// configuration (the paper's behaviour, unchanged); kLift adds the margin and accepts by it.
// The same pad pinch is force closure at any mass, but a 25 kg box is 100x the one that held
// with a margin of ~5: the lift criterion rejects it, force closure does not.
TEST(LiftCriterion, EvaluatorAcceptsByTheMarginUnderTheLiftCriterion) {
  const auto [scene, r] = closedPinch();
  const HandSpec& hand = scene->robot->hands.front();
  OwsCache cache;
  const GraspEvaluator fc(*scene, {}, cache);
  const GraspScore a = fc.score(r.contacts), b = fc.score(hand, r.q, r.contacts);
  EXPECT_TRUE(a.accepted && a.force_closure && a.candidate);
  EXPECT_EQ(a.epsilon, b.epsilon);
  EXPECT_EQ(a.quality, b.quality);
  EXPECT_EQ(a.accepted, b.accepted);
  EXPECT_FALSE(b.lift_margin);
  EXPECT_EQ(fc.liftCriterion(), nullptr);

  GraspEvaluationOptions lift;
  lift.criterion = GraspCriterion::kLift;
  const GraspEvaluator le(*scene, lift, cache);
  EXPECT_NE(errorOf([&] { le.score(r.contacts); }).find("criterion lift"), std::string::npos);
  const GraspScore l = le.score(hand, r.q, r.contacts);
  ASSERT_TRUE(l.lift_margin);
  EXPECT_EQ(*l.lift_margin, LiftCriterion(*scene).score(hand, r.q, r.contacts).margin);
  EXPECT_TRUE(l.accepted && l.candidate);
  EXPECT_EQ(l.epsilon, a.epsilon);  // still computed, for the record

  Scene heavy = *scene;
  heavy.object.mass = 25.0;
  EXPECT_TRUE(GraspEvaluator(heavy, {}, cache).score(r.contacts).accepted);
  const GraspScore h = GraspEvaluator(heavy, lift, cache).score(hand, r.q, r.contacts);
  ASSERT_TRUE(h.lift_margin);
  EXPECT_NEAR(*h.lift_margin, *l.lift_margin / 100.0, 1e-6 * *l.lift_margin);
  EXPECT_FALSE(h.accepted);
  EXPECT_FALSE(h.candidate);
  EXPECT_EQ(parseGraspCriterion("lift", "x"), GraspCriterion::kLift);
  EXPECT_NE(errorOf([] { parseGraspCriterion("slip", "--criterion"); }).find("--criterion: expected force-closure or lift"),
            std::string::npos);
}

/// One arm of a recorded plan as the criterion sees it: the scene's start with the arm at the
/// end of its path and the fingers closed, its contacts.
LiftHand liftHandOf(const Scene& scene, const Plan& plan, std::size_t arm_index) {
  const RobotModel& m = scene.robot->model;
  const PlanArm& arm = plan.arms[arm_index];
  LiftHand h;
  h.hand = &scene.robot->requireHand(arm.hand, "plan");
  h.q = scene.q_start;
  for (std::size_t c = 0; c < arm.joint_names.size(); ++c) h.q[m.joints[m.findJoint(arm.joint_names[c])].q_index] = arm.pruned_path.back()[c];
  for (const auto& [name, v] : arm.grasp.hand_joint_values) h.q[m.joints[m.findJoint(name)].q_index] = v;
  for (const auto& c : arm.grasp.contacts) {
    GraspContactPoint g;
    g.link = m.findLink(c.link);
    g.p_W = c.p;
    g.n_W = c.n;
    h.contacts.push_back(g);
  }
  return h;
}

// Two hands: the LP over the union of their contacts, each finger within its own grip. On the
// bimanual wok plan (held in the lift test, tests/physics/bimanual_lift_test.cpp): every joint of
// the problem belongs to the hand whose contact needs it; scaling every grip scales the margin
// (the LP is homogeneous), weakening one hand alone lowers it by less; the bimanual evaluator
// under the lift criterion reports the same margin and accepts the pair.
TEST(LiftCriterion, BimanualUnionKeepsEachFingerInItsOwnLimits) {
  const auto scene = loadScene(sourcePath("scenes/sideboard_wok.yaml"));
  const Plan plan = loadPlan(sourcePath("tests/physics/data/sideboard_wok.bimanual.plan.json"));
  ASSERT_EQ(plan.arms.size(), 2u);
  const std::vector<LiftHand> hands{liftHandOf(*scene, plan, 0), liftHandOf(*scene, plan, 1)};
  const LiftCriterion crit(*scene);
  const GraspForceProblem pr = crit.problem(hands);
  std::size_t c = 0;
  for (const LiftHand& h : hands)
    for (std::size_t k = 0; k < h.contacts.size(); ++k, ++c)
      for (const auto& [j, col] : pr.contacts[c].jacobian) {
        bool own = false;
        for (const auto& f : h.hand->fingers)
          for (const auto& fj : f.joints) own = own || scene->robot->model.joints[fj.joint].name == pr.joints[j].name;
        EXPECT_TRUE(own) << pr.joints[j].name << " carries a contact of hand " << h.hand->name;
      }
  const double m = crit.score(hands).margin;
  EXPECT_GT(m, 1.0);  // held in the lift test

  auto weaker = [&](bool left, bool right) {
    auto robot = std::make_shared<Robot>(*scene->robot);
    for (auto& h : robot->hands)
      if ((h.name == hands[0].hand->name && left) || (h.name == hands[1].hand->name && right))
        for (auto& f : h.fingers)
          for (auto& fj : f.joints) *fj.grip_effort *= 0.5;
    Scene s = *scene;
    s.robot = robot;
    std::vector<LiftHand> hs = hands;
    for (auto& h : hs) h.hand = robot->findHand(h.hand->name);
    return LiftCriterion(s).score(hs).margin;
  };
  EXPECT_NEAR(weaker(true, true), 0.5 * m, 1e-6 * m);
  const double one = weaker(false, true);
  EXPECT_LT(one, m * (1 - 1e-6));
  EXPECT_GT(one, 0.5 * m * (1 + 1e-6));

  OwsCache cache;
  BiGraspEvaluationOptions bo;
  bo.min_contacts_per_hand = 1;
  bo.criterion = GraspCriterion::kLift;
  const BiGraspEvaluator be(*scene, bo, cache);
  const BiGraspScore bs = be.evaluate(be.scoreHand(*hands[0].hand, hands[0].q, hands[0].contacts),
                                      be.scoreHand(*hands[1].hand, hands[1].q, hands[1].contacts));
  EXPECT_EQ(bs.verdict, BiGraspVerdict::kAccepted);
  ASSERT_TRUE(bs.combined.lift_margin);
  EXPECT_EQ(*bs.combined.lift_margin, m);
  // Without the hands' configurations the lift criterion cannot judge.
  EXPECT_NE(errorOf([&] { be.evaluate(be.scoreHand(hands[0].contacts), be.scoreHand(hands[1].contacts)); }).find("criterion lift"),
            std::string::npos);
}

TEST(LiftCriterion, NeedsMassAndGrip) {
  auto scene = std::make_shared<Scene>(*loadScene(sourcePath("scenes/reference_can.yaml")));
  EXPECT_NO_THROW(LiftCriterion{*scene});
  Scene massless = *scene;
  massless.object.mass = 0.0;
  EXPECT_NE(errorOf([&] { LiftCriterion{massless}; }).find("reference_can.yaml: object.mass"), std::string::npos);
  auto robot = std::make_shared<Robot>(*scene->robot);
  for (auto& h : robot->hands) h.fingers[1].joints[1].grip_effort.reset();
  scene->robot = robot;
  const std::string e = errorOf([&] { LiftCriterion{*scene}; });
  EXPECT_NE(e.find("armar3.hands.yaml: hands."), std::string::npos) << e;
  EXPECT_NE(e.find("_J1 has no grip_effort"), std::string::npos) << e;
}

}  // namespace
}  // namespace graspsim
