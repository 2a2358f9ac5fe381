// The Grasp-RRT planner contract: within an iteration budget it succeeds, its path starts at
// the start configuration, every waypoint and edge is valid at a resolution finer than the
// planner's, it ends at the grasp, the grasp is force closure; and the same seed gives the
// same plan.

#include <gtest/gtest.h>

#include <cmath>
#include <stop_token>

#include "collision/collision_world.h"
#include "core/error.h"
#include "motion/motion_validator.h"
#include "planners/grasp_rrt.h"
#include "scene/scene.h"
#include "plan_contract.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::sourcePath;

GraspRrtOptions budget(long iterations) {
  GraspRrtOptions o;
  o.termination.timeout_s = 0.0;  // the iteration budget decides: deterministic
  o.termination.max_iterations = iterations;
  return o;
}

void expectValidPlan(const std::shared_ptr<const Scene>& scene, const Plan& plan) {
  test::expectSingleArmPlanContract(scene, plan);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_EQ(plan.stats.approach_sphere_counts.size(), 320u);
}

TEST(GraspRrtContract, ReferenceCanWithinAnIterationBudget) {
  const auto scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  expectValidPlan(scene, planGraspRrt(scene, budget(3000), 1));
}

TEST(GraspRrtContract, CompareFreeWithinAnIterationBudget) {
  const auto scene = loadScene(sourcePath("scenes/compare_free.yaml"));
  expectValidPlan(scene, planGraspRrt(scene, budget(4000), 2));
}

// The default scene (Table I rows 1-2): the cup 10 mm from the drawer's side wall. Beyond the
// shared contract, every waypoint stays within the joint limits and every contact lies on the
// cup: contacts are the closest points of the object surface, so their distance from it is only
// the rounding of that query (1e-6 m is a thousandth of the 1 mm that would put a finger off).
TEST(GraspRrtContract, KitchenDrawerCupWithinAnIterationBudget) {
  const auto scene = loadScene(sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const Plan plan = planGraspRrt(scene, budget(3000), 4);
  expectValidPlan(scene, plan);
  if (HasFatalFailure()) return;
  const Eigen::VectorXd lo = scene->robot->model.lowerLimits(), hi = scene->robot->model.upperLimits();
  const JointGroup& g = scene->robot->requireGroup(plan.arms[0].group, "t");
  for (const Eigen::VectorXd& q : plan.arms[0].path)
    for (int i = 0; i < g.size(); ++i) {
      EXPECT_GE(q[i], lo[g.q_indices[i]]) << plan.arms[0].joint_names[i];
      EXPECT_LE(q[i], hi[g.q_indices[i]]) << plan.arms[0].joint_names[i];
    }
  CollisionWorld world(scene);
  for (const PlanContact& c : plan.grasp.contacts)
    EXPECT_LT(std::abs(world.closestObjectPoint(c.p).distance), 1e-6) << c.link << " is off the cup";
  const Plan again = planGraspRrt(scene, budget(3000), 4);
  ASSERT_EQ(again.arms.size(), 1u);
  EXPECT_EQ(again.arms[0].path, plan.arms[0].path) << "same seed and iteration budget, same plan";
  EXPECT_EQ(again.grasp.quality, plan.grasp.quality);
}

// Under the lift criterion the planner ends with a grasp the criterion accepts, on the Panda-like
// pinch of the mug (patch contacts, the press rule). The degenerate force LP such a search once
// met (GLPK's dual simplex cycling: the planner hung) is kept as it was met in
// GraspForceLp.DegeneratePinchIsSolvedNotCycled.
TEST(GraspRrtContract, LiftCriterionPlansThePinchOfTheMug) {
  const auto scene = loadScene(sourcePath("scenes/panda_table_mug.yaml"));
  GraspRrtOptions o = budget(6000);
  o.approach_rule = ApproachRule::kPaper;
  o.evaluation.criterion = GraspCriterion::kLift;
  const Plan plan = planGraspRrt(scene, o, 5);
  ASSERT_TRUE(plan.success());
  ASSERT_TRUE(plan.grasp.lift_margin.has_value());
  EXPECT_GE(*plan.grasp.lift_margin, 1.0);
}

TEST(GraspRrtContract, SameSeedSamePlan) {
  const auto scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  const Plan a = planGraspRrt(scene, budget(3000), 7), b = planGraspRrt(scene, budget(3000), 7);
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.arms[0].path.size(), b.arms[0].path.size());
  for (std::size_t i = 0; i < a.arms[0].path.size(); ++i) EXPECT_EQ(a.arms[0].path[i], b.arms[0].path[i]);
  EXPECT_EQ(a.arms[0].pruned_path.size(), b.arms[0].pruned_path.size());
  EXPECT_EQ(a.grasp.quality, b.grasp.quality);
  EXPECT_EQ(a.stats.nodes, b.stats.nodes);
  EXPECT_EQ(a.stats.approach_sphere_counts, b.stats.approach_sphere_counts);
}

// The learned approach rule keeps the planner's contract: within a budget it plans (the same
// plan for the same seed), and its record adds up: every recorded attempt is an approach or a
// node set aside because every way to the object was blocked.
TEST(GraspRrtContract, LearnedApproachKeepsTheContractAndItsRecordAddsUp) {
  const auto scene = loadScene(sourcePath("scenes/compare_obstacle.yaml"));
  GraspRrtOptions o = budget(20000);
  o.approach_rule = ApproachRule::kLearned;
  const Plan a = planGraspRrt(scene, o, 3), b = planGraspRrt(scene, o, 3);
  expectValidPlan(scene, a);
  ASSERT_EQ(a.arms[0].path.size(), b.arms[0].path.size());
  for (std::size_t i = 0; i < a.arms[0].path.size(); ++i) EXPECT_EQ(a.arms[0].path[i], b.arms[0].path[i]);
  EXPECT_EQ(a.stats.approach_sphere_attempts, b.stats.approach_sphere_attempts);
  long attempts = 0, successes = 0, blocked = 0;
  for (std::size_t f = 0; f < a.stats.approach_sphere_attempts.size(); ++f) {
    attempts += a.stats.approach_sphere_attempts[f];
    successes += a.stats.approach_sphere_successes[f];
    blocked += a.stats.approach_sphere_blocked[f];
    EXPECT_LE(a.stats.approach_sphere_successes[f] + a.stats.approach_sphere_blocked[f], a.stats.approach_sphere_attempts[f]);
  }
  const auto extra = [&](const char* k) { return a.stats.extra.count(k) ? a.stats.extra.at(k) : 0.0; };
  EXPECT_EQ(attempts, a.stats.approach_trajectories + static_cast<long>(extra("approach_blocked_at_start")));
  EXPECT_GE(successes, 1);  // the accepted grasp's face
  EXPECT_GE(blocked, static_cast<long>(extra("approach_blocked_at_start")));
  EXPECT_GT(extra("approach_blocked_at_start"), 0.0) << "the board blocks some straight ways";
  EXPECT_THROW(approachRuleFromName("magic", "--approach"), Error);
  EXPECT_EQ(approachRuleFromName(toString(ApproachRule::kLearned), "x"), ApproachRule::kLearned);
}

// One termination for every planner: its checks name the fields, and an external stop ends a
// search as a time-out would (a "timeout" plan, not an error).
TEST(Termination, ChecksNameTheFieldsAndAStopEndsTheSearch) {
  Termination t;
  t.timeout_s = 0.0;
  EXPECT_NE(test::errorOf([&] { t.validate(); }).find("termination: give a time-out or an iteration budget"), std::string::npos);
  t.timeout_s = NAN;
  EXPECT_NE(test::errorOf([&] { t.validate(); }).find("termination.timeout_s: must be a finite number of seconds"),
            std::string::npos);
  t.timeout_s = 1.0;
  t.max_iterations = -1;
  EXPECT_NE(test::errorOf([&] { t.validate(); }).find("termination.max_iterations: must be >= 0"), std::string::npos);

  const TerminationClock clock(Termination{0.0, 100, {}});
  EXPECT_FALSE(clock.exhausted(99));
  EXPECT_TRUE(clock.exhausted(100));
  EXPECT_EQ(clock.remaining(40).max_iterations, 60);
  EXPECT_LE(clock.remaining(40).timeout_s, 0.0) << "no time-out stays none";

  const auto scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  std::stop_source stop;
  GraspRrtOptions o = budget(3000);
  o.termination.stop = stop.get_token();
  stop.request_stop();
  const Plan plan = planGraspRrt(scene, o, 1);
  EXPECT_EQ(plan.status, PlanStatus::kTimeout);
  EXPECT_EQ(plan.stats.iterations, 0);
}

}  // namespace
}  // namespace graspsim
