// Bimanual Grasp-RRT: BiGraspEvaluation (Alg. 5) on hand-made contact sets, the simultaneous
// motion check of two arms, and the planner's contract on the sideboard wok with an iteration
// budget: both arms' paths valid at a finer resolution than planning, free of arm-against-arm
// collisions when moving together and in the final two-handed grasp, each hand with at least
// n_contact contacts, the union force closure; the deterministic mode reproduces a plan.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "collision/collision_world.h"
#include "core/error.h"
#include "grasp/bimanual_evaluation.h"
#include "motion/motion_validator.h"
#include "motion/simultaneous_motion.h"
#include "planners/bimanual_grasp_rrt.h"
#include "scene/scene.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::errorOf;
using test::sourcePath;

std::shared_ptr<const Scene> scene(const char* name) {
  return loadScene(sourcePath(std::string("scenes/") + name + ".yaml"));
}

// ---- BiGraspEvaluation ----------------------------------------------------------------------

/// Contacts on the side of the upright can (a cylinder): `count` points spread over ±spread
/// around the azimuth `centre` and over ±2 cm in height, with the outward cylinder normals.
std::vector<GraspContactPoint> canSideContacts(const Scene& s, double centre, double spread, int count) {
  Eigen::AlignedBox3d box;
  for (const auto& v : s.object.mesh->vertices) box.extend(s.object.X_WO * v);
  const Eigen::Vector3d c = box.center();
  const double r = 0.5 * box.sizes().x();
  std::vector<GraspContactPoint> out;
  for (int i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : -1.0 + 2.0 * i / (count - 1);
    const double a = centre + spread * f;
    const Eigen::Vector3d n(std::cos(a), std::sin(a), 0.0);
    GraspContactPoint p;
    p.n_W = n;
    p.p_W = c + r * n + Eigen::Vector3d(0, 0, 0.02 * (i % 2 ? 1 : -1));
    out.push_back(p);
  }
  return out;
}

TEST(BimanualEvaluation, TwoOppositeHandsAreForceClosureTogetherThoughNeitherAlone) {
  const auto s = scene("reference_can");
  OwsCache cache;
  BiGraspEvaluationOptions o;
  o.min_contacts_per_hand = 5;
  const BiGraspEvaluator e(*s, o, cache);
  // Each hand presses from one side only: every contact force has a component toward the other
  // side (friction cone half-angle atan 0.5 = 27 deg < 90 - 20 deg), so no hand alone can
  // resist a push toward itself.
  const auto left = canSideContacts(*s, std::numbers::pi, 0.35, 5), right = canSideContacts(*s, 0.0, 0.35, 5);
  EXPECT_FALSE(e.score(left).force_closure);
  EXPECT_FALSE(e.score(right).force_closure);
  const BiGraspScore both = e.evaluate(e.scoreHand(left), e.scoreHand(right));
  EXPECT_EQ(both.verdict, BiGraspVerdict::kAccepted);
  EXPECT_TRUE(both.combined.force_closure);
  EXPECT_GT(both.combined.quality, 0.0);
  EXPECT_EQ(both.combined.contacts, 10);
  // The order of the hands does not matter.
  const BiGraspScore swapped = e.evaluate(e.scoreHand(right), e.scoreHand(left));
  EXPECT_NEAR(swapped.combined.epsilon, both.combined.epsilon, 1e-9 * both.combined.epsilon);
}

TEST(BimanualEvaluation, TooFewContactsOnOneHandAreRejectedEvenIfTheUnionHolds) {
  const auto s = scene("reference_can");
  OwsCache cache;
  BiGraspEvaluationOptions o;
  o.min_contacts_per_hand = 5;
  const BiGraspEvaluator e(*s, o, cache);
  const auto left = canSideContacts(*s, std::numbers::pi, 0.35, 4), right = canSideContacts(*s, 0.0, 0.35, 6);
  std::vector<GraspContactPoint> both = left;
  both.insert(both.end(), right.begin(), right.end());
  ASSERT_TRUE(e.score(both).force_closure) << "the union alone would hold";
  EXPECT_EQ(e.evaluate(e.scoreHand(left), e.scoreHand(right)).verdict, BiGraspVerdict::kTooFewContacts);
  EXPECT_EQ(e.evaluate(e.scoreHand(right), e.scoreHand(left)).verdict, BiGraspVerdict::kTooFewContacts);
}

TEST(BimanualEvaluation, SingleHandForceClosureAndMinimumQuality) {
  const auto s = scene("reference_can");
  OwsCache cache;
  BiGraspEvaluationOptions o;
  o.min_contacts_per_hand = 5;
  o.single_hand_force_closure = true;
  const BiGraspEvaluator strict(*s, o, cache);
  const auto left = canSideContacts(*s, std::numbers::pi, 0.35, 5), right = canSideContacts(*s, 0.0, 0.35, 5);
  EXPECT_EQ(strict.evaluate(strict.scoreHand(left), strict.scoreHand(right)).verdict,
            BiGraspVerdict::kHandNotForceClosure);
  // Hands that wrap around the can (contacts over ±100 deg) hold on their own.
  const auto wrap_left = canSideContacts(*s, std::numbers::pi, 1.75, 7), wrap_right = canSideContacts(*s, 0.0, 1.75, 7);
  ASSERT_TRUE(strict.score(wrap_left).force_closure);
  ASSERT_TRUE(strict.score(wrap_right).force_closure);
  const BiGraspScore ok = strict.evaluate(strict.scoreHand(wrap_left), strict.scoreHand(wrap_right));
  EXPECT_EQ(ok.verdict, BiGraspVerdict::kAccepted);
  // ϱ_min above what the pair reaches.
  o.single_hand_force_closure = false;
  o.min_quality = 2.0 * ok.combined.quality;
  const BiGraspEvaluator demanding(*s, o, cache);
  EXPECT_EQ(demanding.evaluate(demanding.scoreHand(wrap_left), demanding.scoreHand(wrap_right)).verdict,
            BiGraspVerdict::kLowQuality);
}

// ---- Simultaneous motion --------------------------------------------------------------------

TEST(SimultaneousMotion, UniformTimingMeetsTheVelocityLimitsAndEndsTogether) {
  const auto s = scene("sideboard_wok");
  const JointGroup& l = s->groupForHand("left");
  const JointGroup& r = s->groupForHand("right");
  const Eigen::VectorXd ql = l.gather(s->q_start), qr = r.gather(s->q_start);
  Eigen::VectorXd dl = Eigen::VectorXd::Zero(l.size()), dr = Eigen::VectorXd::Zero(r.size());
  dl[0] = -0.3;
  dr[1] = 0.1;
  const std::vector<ArmMotion> arms{{&l, {ql, ql + dl, ql + 2 * dl}}, {&r, {qr, qr + dr}}};
  const SimultaneousTiming t = simultaneousTiming(s->robot->model, arms);
  const double v = s->robot->model.joints[l.joints[0]].max_velocity;
  ASSERT_GT(v, 0.0);
  EXPECT_NEAR(t.duration, 0.6 / v, 1e-12);  // the longer path at the joint's limit
  EXPECT_NEAR(t.times[0].back(), t.duration, 1e-12);
  EXPECT_NEAR(t.times[1].back(), t.duration, 1e-12);  // the shorter one slowed down to arrive together
  const Eigen::VectorXd mid = sampleTimedPath(arms[1].path, t.times[1], 0.5 * t.duration);
  EXPECT_NEAR((mid - (qr + 0.5 * dr)).norm(), 0.0, 1e-12);
}

TEST(SimultaneousMotion, FindsArmsThatMeetThoughEachAloneIsFree) {
  // Random arm configurations (fixed seed) until both arms are fine alone, each with the other
  // at the start, but hit each other when both are there.
  const auto s = scene("sideboard_wok");
  const JointGroup& l = s->groupForHand("left");
  const JointGroup& r = s->groupForHand("right");
  CollisionWorld world(s);
  const Eigen::VectorXd lo = s->robot->model.lowerLimits(), hi = s->robot->model.upperLimits();
  std::mt19937_64 rng(3);
  auto sample = [&](const JointGroup& g) {
    Eigen::VectorXd q(g.size());
    for (int i = 0; i < g.size(); ++i)
      q[i] = std::uniform_real_distribution<double>(lo[g.q_indices[i]], hi[g.q_indices[i]])(rng);
    return q;
  };
  for (int attempt = 0; attempt < 20000; ++attempt) {
    const Eigen::VectorXd ql = sample(l), qr = sample(r);
    Eigen::VectorXd a = s->q_start, b = s->q_start, both = s->q_start;
    l.scatter(ql, a);
    r.scatter(qr, b);
    l.scatter(ql, both);
    r.scatter(qr, both);
    if (!world.check(a).valid || !world.check(b).valid) continue;
    const CollisionReport r_both = world.check(both);
    if (r_both.valid || r_both.kind != CollisionKind::Self) continue;
    // Found: each arm alone is valid at its end, together they collide.
    const std::vector<ArmMotion> arms{{&l, {ql}}, {&r, {qr}}};
    const SimultaneousCheck c = checkSimultaneousMotion(world, s->q_start, arms, 0.01);
    EXPECT_FALSE(c.valid);
    EXPECT_EQ(c.report.kind, CollisionKind::Self);
    // And the same configurations one after the other (each arm's path back to its start) are fine.
    const std::vector<ArmMotion> apart{{&l, {ql}}, {&r, {r.gather(s->q_start)}}};
    EXPECT_TRUE(checkSimultaneousMotion(world, s->q_start, apart, 0.01).valid);
    return;
  }
  FAIL() << "no colliding pair of arm configurations found";
}

// ---- The planner ----------------------------------------------------------------------------

BimanualGraspRrtOptions budget(long iterations_per_side, bool deterministic) {
  BimanualGraspRrtOptions o;
  o.termination.timeout_s = 0.0;  // the iteration budget decides
  o.termination.max_iterations = iterations_per_side;
  o.deterministic = deterministic;
  return o;
}

void expectValidBimanualPlan(const std::shared_ptr<const Scene>& s, const Plan& plan) {
  ASSERT_TRUE(plan.success());
  ASSERT_EQ(plan.arms.size(), 2u);
  EXPECT_EQ(plan.arms[0].hand, s->task.hands[0]);
  EXPECT_EQ(plan.arms[1].hand, s->task.hands[1]);
  CollisionWorld world(s);
  Eigen::VectorXd q_open = s->q_start;
  std::vector<ArmMotion> arms;
  for (const PlanArm& arm : plan.arms) {
    const HandSpec& hand = s->robot->requireHand(arm.hand, "t");
    applyPreshape(hand, 0, q_open);
    const JointGroup& g = s->robot->requireGroup(arm.group, "t");
    ASSERT_GE(arm.pruned_path.size(), 2u);
    EXPECT_LT((arm.pruned_path.front() - g.gather(s->q_start)).norm(), 1e-12);
    EXPECT_LT((arm.pruned_path.back() - arm.path.back()).norm(), 1e-12) << arm.hand << " ends at its grasp";
    EXPECT_GE(arm.grasp.contacts.size(), hand.fingers.size()) << arm.hand << ": n_contact = the number of fingers";
    arms.push_back({&g, arm.pruned_path});
  }
  // Each arm alone (the other at the start) at 2 mm, as validate does.
  for (const ArmMotion& a : arms) {
    MotionValidator fine(world, *a.group, q_open, 0.002);
    for (std::size_t i = 0; i < a.path.size(); ++i) {
      EXPECT_TRUE(fine.isValid(a.path[i])) << a.group->name << " waypoint " << i;
      if (i > 0) {
        EXPECT_TRUE(fine.isEdgeValid(a.path[i - 1], a.path[i])) << a.group->name << " edge " << i;
      }
    }
  }
  // Both together at 2 mm, and the final two-handed grasp with both hands closed.
  const SimultaneousCheck together = checkSimultaneousMotion(world, q_open, arms, 0.002);
  EXPECT_TRUE(together.valid) << "at t = " << together.t << ": " << together.report.describe();
  Eigen::VectorXd q_grasp = q_open;
  for (std::size_t k = 0; k < 2; ++k) arms[k].group->scatter(arms[k].path.back(), q_grasp);
  const RobotModel& m = s->robot->model;
  for (const auto& [name, value] : plan.grasp.hand_joint_values) {
    const int j = m.findJoint(name);
    ASSERT_GE(j, 0) << name;
    q_grasp[m.joints[j].q_index] = value;
  }
  CheckFilter filter;
  filter.object = false;
  const CollisionReport closed = world.check(q_grasp, filter);
  EXPECT_TRUE(closed.valid) << closed.describe();
  // The union is force closure.
  EXPECT_EQ(plan.grasp.hand, "both");
  EXPECT_TRUE(plan.grasp.force_closure);
  EXPECT_GT(plan.grasp.quality, 0.0);
  EXPECT_EQ(plan.grasp.contacts.size(), plan.arms[0].grasp.contacts.size() + plan.arms[1].grasp.contacts.size());
  EXPECT_EQ(plan.hand_stats.size(), 2u);
}

TEST(BimanualGraspRrtContract, SideboardWokDeterministicWithinAnIterationBudget) {
  const auto s = scene("sideboard_wok");
  expectValidBimanualPlan(s, planBimanualGraspRrt(s, budget(6000, true), 1));
}

TEST(BimanualGraspRrtContract, DeterministicModeReproducesThePlan) {
  const auto s = scene("sideboard_wok");
  const Plan a = planBimanualGraspRrt(s, budget(6000, true), 1), b = planBimanualGraspRrt(s, budget(6000, true), 1);
  ASSERT_EQ(a.status, b.status);
  ASSERT_TRUE(a.success());
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(a.arms[k].path.size(), b.arms[k].path.size());
    for (std::size_t i = 0; i < a.arms[k].path.size(); ++i) EXPECT_EQ(a.arms[k].path[i], b.arms[k].path[i]);
    ASSERT_EQ(a.arms[k].pruned_path.size(), b.arms[k].pruned_path.size());
    for (std::size_t i = 0; i < a.arms[k].pruned_path.size(); ++i)
      EXPECT_EQ(a.arms[k].pruned_path[i], b.arms[k].pruned_path[i]);
  }
  EXPECT_EQ(a.grasp.quality, b.grasp.quality);
  EXPECT_EQ(a.stats.nodes, b.stats.nodes);
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  // The plan file keeps both arms and each side's figures.
  const Plan c = planFromJson(planToJson(a), "plan.json");
  ASSERT_EQ(c.arms.size(), 2u);
  EXPECT_EQ(c.arms[1].hand, a.arms[1].hand);
  EXPECT_EQ(c.arms[1].pruned_path.size(), a.arms[1].pruned_path.size());
  EXPECT_EQ(c.grasp.contacts.size(), a.grasp.contacts.size());
  ASSERT_EQ(c.hand_stats.size(), 2u);
  for (const auto& [hand, st] : a.hand_stats) {
    ASSERT_TRUE(c.hand_stats.count(hand)) << hand;
    EXPECT_EQ(c.hand_stats.at(hand).nodes, st.nodes);
    EXPECT_EQ(c.hand_stats.at(hand).extra, st.extra);
  }
  EXPECT_EQ(c.stats.extra.at("pairs_evaluated"), a.stats.extra.at("pairs_evaluated"));
}

TEST(BimanualGraspRrtContract, TwoThreadsFindAValidPlan) {
  const auto s = scene("sideboard_wok");
  expectValidBimanualPlan(s, planBimanualGraspRrt(s, budget(6000, false), 2));
}

TEST(BimanualGraspRrtContract, ABudgetTooSmallEndsInATimeoutPlan) {
  const auto s = scene("sideboard_wok");
  for (const bool deterministic : {true, false}) {
    const Plan p = planBimanualGraspRrt(s, budget(20, deterministic), 1);
    EXPECT_EQ(p.status, PlanStatus::kTimeout);
    ASSERT_EQ(p.arms.size(), 2u);
    EXPECT_TRUE(p.arms[0].pruned_path.empty());
    EXPECT_EQ(p.stats.iterations, 40);
  }
}

TEST(BimanualGraspRrtOptions, BadInputNamesTheField) {
  const auto s = scene("sideboard_wok");
  BimanualGraspRrtOptions o = budget(10, true);
  o.hands = {"left", "left"};
  EXPECT_NE(errorOf([&] { planBimanualGraspRrt(s, o, 1); }).find("hands: "), std::string::npos);
  o.hands = {"left", "middle"};
  EXPECT_NE(errorOf([&] { planBimanualGraspRrt(s, o, 1); }).find("hands: unknown hand 'middle'"), std::string::npos);
  const auto single = scene("reference_can");
  EXPECT_NE(errorOf([&] { planBimanualGraspRrt(single, budget(10, true), 1); }).find("task.hands"), std::string::npos);
  BimanualGraspRrtOptions unbounded;
  unbounded.termination.timeout_s = 0.0;
  EXPECT_NE(errorOf([&] { planBimanualGraspRrt(s, unbounded, 1); }).find("termination: give a time-out or an iteration budget"),
            std::string::npos);
}

}  // namespace
}  // namespace graspsim
