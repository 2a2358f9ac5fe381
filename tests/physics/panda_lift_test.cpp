// The lift test on the second robot (issue 9): the Panda-like arm's parallel-jaw gripper, whose
// fingers are prismatic joints (effort in N, margins in m) with flat pads (soft-finger contacts,
// simulation.h), replays a Grasp-RRT plan of the mug with the same code as ARMAR-III's hands.
//
// Plan: tests/physics/data/panda_table_mug.seed4.plan.json, written by
//   graspsim plan scenes/panda_table_mug.yaml --seed 4 --iterations 20000 --timeout 0 --out FILE
// (a top-down pinch of the mug's body near the rim; the planner's iteration budget, not the
// clock, makes it reproducible).

#include <gtest/gtest.h>

#include "dynamics/lift_trial.h"
#include "physics_util.h"

namespace graspsim {
namespace {

struct PandaFixture {
  std::shared_ptr<const Scene> scene;
  Plan plan;
};

const PandaFixture& mugPinch() {
  static const PandaFixture f{loadScene(test::sourcePath("scenes/panda_table_mug.yaml")),
                              loadPlan(test::sourcePath("tests/physics/data/panda_table_mug.seed4.plan.json"))};
  return f;
}

// The 0.25 kg mug at μ = 0.6 needs 2 μ F > m (g + a_lift) = 2.6 N, F > 2.2 N per pad. The hand
// description gives each pad 20 N (robots/README.md): 9x the need. Measured: held, rise 0.099 m,
// slip < 0.1 mm, < 0.1 deg, 36.2 N of normal force in all (31.6 N with the earlier 17.5 N).
TEST(PandaLiftTest, PlannedPinchOfMugHolds) {
  const PandaFixture& f = mugPinch();
  const LiftVerdict v = runLiftTest(*f.scene, f.plan);
  RecordProperty("verdict", verdictToJson(v));
  EXPECT_EQ(v.status, SimStatus::Ok);
  EXPECT_TRUE(v.held) << v.reason;
  EXPECT_GE(v.rise_m, 0.9 * f.scene->task.lift_height);
  EXPECT_LT(v.slip_m, 0.02);
  EXPECT_LT(v.rotation_deg, 10.0);
  EXPECT_FALSE(v.drop_time_s.has_value());
  // The pads press with most of their 20 N each (an N m grip read as N would give 0.6 N).
  EXPECT_GT(v.grip_force_n, 20.0);
  EXPECT_GE(v.hand_contacts, 2);
  EXPECT_LT(v.max_penetration_m, 0.002);
  // The arm follows the retimed path (the URDF's 2.175 / 2.61 rad/s limits): the approach takes
  // time, and the close starts only after it.
  ASSERT_GE(v.phases.size(), 2u);
  EXPECT_EQ(v.phases[1].first, "close");
  EXPECT_GT(v.phases[1].second, 0.2);
  EXPECT_LT(v.tracking_error_rad, 0.01);
}

// The gripper stays open: nothing lifts the mug.
TEST(PandaLiftTest, OpenGripperDrops) {
  const PandaFixture& f = mugPinch();
  LiftTestOptions o;
  o.hold_time = 1.0;  // a dropped object never rose; no need for the full hold
  o.mutation = HandMutation::Open;
  const LiftVerdict v = runLiftTest(*f.scene, f.plan, o);
  EXPECT_FALSE(v.held);
  EXPECT_LT(v.rise_m, 0.02);
  EXPECT_EQ(v.status, SimStatus::Ok);
}

// Below the Coulomb threshold: 1 N per pad gives at most 2 * 0.6 * 1 N = 1.2 N of friction
// against the 2.45 N weight, so the mug must slide out however the pads sit.
TEST(PandaLiftTest, GripBelowFrictionThresholdDrops) {
  const PandaFixture& f = mugPinch();
  LiftTestOptions o;
  o.hold_time = 1.0;
  o.grip_effort = 1.0;  // N: the fingers are prismatic
  const LiftVerdict v = runLiftTest(*f.scene, f.plan, o);
  EXPECT_FALSE(v.held);
  EXPECT_LT(v.rise_m, 0.05);
}

// 20x heavier (5 kg, 49 N against 2 x 0.6 x 20 N = 24 N of friction at most): stays on the table.
TEST(PandaLiftTest, TwentyTimesHeavierDrops) {
  const PandaFixture& f = mugPinch();
  Scene heavy = *f.scene;
  heavy.object.mass *= 20.0;
  LiftTestOptions o;
  o.hold_time = 1.0;
  const LiftVerdict v = runLiftTest(heavy, f.plan, o);
  EXPECT_FALSE(v.held) << v.reason;
  EXPECT_LT(v.rise_m, 0.05);
  EXPECT_NE(v.failure, LiftFailure::SimulationFault) << v.reason;
}

// mu = 0.05: 2 x 0.05 x 20 N = 2 N of friction against the 2.6 N of weight and lift.
TEST(PandaLiftTest, NearlyFrictionlessDrops) {
  const PandaFixture& f = mugPinch();
  Scene slick = *f.scene;
  slick.object.friction = 0.05;
  LiftTestOptions o;
  o.hold_time = 1.0;
  const LiftVerdict v = runLiftTest(slick, f.plan, o);
  EXPECT_FALSE(v.held) << v.reason;
  EXPECT_NE(v.failure, LiftFailure::SimulationFault) << v.reason;
}

}  // namespace
}  // namespace graspsim
