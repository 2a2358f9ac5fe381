// The grasp-and-lift test: a planned grasp holds by contact and friction alone; broken
// versions of it (hand left open, one finger with the others limp, an object 20x heavier than
// the grip can carry) drop; the same plan gives the same verdict and final pose; bad plans are
// rejected with the file and field named.
//
// Plans: tests/physics/data/compare_free.plan.json was written by the Grasp-RRT planner
// (`graspsim plan scenes/compare_free.yaml --seed 1`, raw path replaced by the pruned one),
// kitchen_drawer_cup.seed104.plan.json too (provenance next to it), and kitchen_drawer_cup.plan.json,
// a drawer grasp planned under the lift criterion that holds ($GRASPSIM_DRAWER_CUP_PLAN replays
// another).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "dynamics/lift_frames.h"
#include "dynamics/lift_trial.h"
#include "physics_util.h"

namespace graspsim {
namespace {

struct Fixture {
  std::shared_ptr<const Scene> scene;
  Plan plan;
};

const Fixture& sprayBottle() {
  static const Fixture f{loadScene(test::sourcePath("scenes/compare_free.yaml")),
                         loadPlan(test::sourcePath("tests/physics/data/compare_free.plan.json"))};
  return f;
}

/// The unmodified replay with every finger motor saturated at its grip (SqueezeMode::Saturated,
/// the figures below were measured so), run once and shared by the tests that look at it.
const LiftVerdict& heldRun() {
  static const LiftVerdict v = [] {
    LiftTestOptions o;
    o.squeeze = SqueezeMode::Saturated;
    return runLiftTest(*sprayBottle().scene, sprayBottle().plan, o);
  }();
  return v;
}

/// Negative cases need no 3 s hold: a dropped object never rose.
LiftTestOptions shortHold() {
  LiftTestOptions o;
  o.hold_time = 1.0;
  return o;
}

// The planned grasp of the 0.3 kg spray bottle (5 contacts, thumb against four fingers). The
// grip, the hand description's (0.6 N m distal, 1.0 N m proximal joints, robots/README.md),
// gives ~105 N of normal force in total (measured), against the 2.9 N weight and μ = 0.6 — an
// order of magnitude of reserve, so the thresholds (90 % rise, < 2 cm slip, < 10 deg
// turn) are met with room: measured rise 0.098 m, slip 2.0 mm, 1.4 deg (with the earlier 0.5 N m
// on every joint: 56 N, rise 0.100 m, slip 1.5 mm, 0.8 deg; the slip moves by a few mm with any
// change of the contact geometry or the grip).
TEST(LiftTest, PlannedGraspHolds) {
  const LiftVerdict& v = heldRun();
  RecordProperty("verdict", verdictToJson(v));
  EXPECT_EQ(v.status, SimStatus::Ok);
  EXPECT_TRUE(v.held) << v.reason;
  EXPECT_GE(v.rise_m, 0.9 * sprayBottle().scene->task.lift_height);
  EXPECT_LT(v.slip_m, 0.02);
  EXPECT_LT(v.rotation_deg, 10.0);
  EXPECT_FALSE(v.drop_time_s.has_value());
  EXPECT_GT(v.grip_force_n, 0.3 * 9.81);  // the fingers carry the weight, not the table
  EXPECT_GE(v.hand_contacts, 3);
  // Contacts are resolved, not buried: 2 mm would be a deep, visible interpenetration.
  EXPECT_LT(v.max_penetration_m, 0.002);
  // Joint tracking during approach and lift (the tracking suite argues the bound).
  EXPECT_LT(v.tracking_error_rad, 0.005);
  EXPECT_EQ(v.failure, LiftFailure::None);
  EXPECT_EQ(v.failed_phase, "");
  // The fingers close together onto the planned contacts, and the squeeze then moves the 0.3 kg
  // bottle by 21.7 mm (measured; 12.9 mm at the former 0.5 N m per joint) until the finger
  // forces balance: under half the bottle's 50 mm depth, so the fingers stay on the faces the
  // planner scored. The hands rise the whole lift.
  EXPECT_LT(v.closing_displacement_m, 0.025);
  EXPECT_NEAR(v.hand_rise_m, sprayBottle().scene->task.lift_height, 0.005);
  EXPECT_GT(v.planned_contacts, 0);
  const std::vector<std::string> phases = {"approach", "close", "settle", "lift", "hold"};
  ASSERT_EQ(v.phases.size(), phases.size());
  for (std::size_t i = 0; i < phases.size(); ++i) EXPECT_EQ(v.phases[i].first, phases[i]);
}

// The same bottle with the default, balanced squeeze (lift_trial.h): the closing fingers move it
// 1.4 mm instead of 21.7 mm, with a quarter of the saturated grip (26.5 N against 105 N, measured;
// 16 N of friction at mu = 0.6 against the 2.9 N weight). It holds; early in the lift the bottle
// settles upward in the hand by about 1 cm (rise 0.111 m for the hand's 0.100 m), where the
// 13 real contact points balance rather than the 5 planned ones, and then stays (hold slip 2.4 mm).
TEST(LiftTest, PlannedGraspHoldsWithTheBalancedSqueeze) {
  LiftTestOptions o;
  o.hold_time = 1.0;
  const LiftVerdict v = runLiftTest(*sprayBottle().scene, sprayBottle().plan, o);
  EXPECT_EQ(v.squeeze, "balanced");
  EXPECT_TRUE(v.held) << v.reason;
  EXPECT_LT(v.closing_displacement_m, 0.004);
  EXPECT_LT(v.slip_m, 0.02);
  EXPECT_GT(v.grip_force_n, 0.3 * 9.81);
  EXPECT_LT(v.max_penetration_m, 0.002);
}

// Determinism: a fresh world, the same plan, the same final object pose to the last bit.
TEST(LiftTest, SamePlanSameVerdictAndPose) {
  LiftTestOptions o;
  o.squeeze = SqueezeMode::Saturated;  // heldRun's
  const LiftVerdict again = runLiftTest(*sprayBottle().scene, sprayBottle().plan, o);
  EXPECT_EQ(again.held, heldRun().held);
  EXPECT_EQ(again.final_object_pose.matrix(), heldRun().final_object_pose.matrix());
  EXPECT_EQ(again.slip_m, heldRun().slip_m);
}

// The recorder sees the replay through the observer: a frame every interval of simulated time
// from the first step to the last, phases in the trial's order, the last frame's object where
// the verdict leaves it (the final pose is taken after the last step, so within one interval of
// motion: the object is still in the hold), and an observer set before it still called each step.
TEST(LiftTest, RecorderTakesFramesThroughTheObserver) {
  LiftTestOptions o = shortHold();
  o.squeeze = SqueezeMode::Saturated;
  long steps = 0;
  o.observer = [&](const Simulation&, const std::string&) { ++steps; };
  LiftFrameRecorder recorder(*sprayBottle().scene, 0.1);
  recorder.attach(o);
  const LiftVerdict v = runLiftTest(*sprayBottle().scene, sprayBottle().plan, o);
  const auto& frames = recorder.frames();
  EXPECT_NEAR(static_cast<double>(steps), v.sim_time_s / o.sim.time_step, 1.0);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(std::ceil(v.sim_time_s / 0.1 - 1e-6)));
  for (std::size_t i = 1; i < frames.size(); ++i) EXPECT_NEAR(frames[i].t - frames[i - 1].t, 0.1, o.sim.time_step + 1e-9);
  EXPECT_EQ(frames.front().phase, "approach");
  EXPECT_EQ(frames.back().phase, "hold");
  EXPECT_LT((frames.back().X_WO.translation() - v.final_object_pose.translation()).norm(), 1e-3);
  EXPECT_EQ(frames.back().q.size(), sprayBottle().scene->robot->model.nq());
  EXPECT_THROW(LiftFrameRecorder(*sprayBottle().scene, 0.0), Error);
}

// The hand never closes: the object stays on the table (rise ~0 against 0.1 m).
TEST(LiftTest, OpenHandDrops) {
  LiftTestOptions o = shortHold();
  o.mutation = HandMutation::Open;
  const LiftVerdict v = runLiftTest(*sprayBottle().scene, sprayBottle().plan, o);
  EXPECT_FALSE(v.held);
  EXPECT_LT(v.rise_m, 0.02);
  EXPECT_TRUE(v.drop_time_s.has_value());
  EXPECT_EQ(v.failure, LiftFailure::LeftBehind) << v.reason;
  EXPECT_EQ(v.failed_phase, "lift");
}

// μ = 0.05 (robot links 1.0, the product rule: 0.05 at every hand contact) makes friction cones of
// 2.9 deg half-angle. The planned contact normals are far from opposed within that (the thumb's
// leans 18 deg upward, the fingers' 19-63 deg off its line), so the squeeze itself drives the
// bottle out of the hand, like a wet bar of soap: measured, it is shot 0.75 m away while the
// hand closes.
TEST(LiftTest, NearlyFrictionlessDrops) {
  Scene slick = *sprayBottle().scene;
  slick.object.friction = 0.05;
  const LiftVerdict v = runLiftTest(slick, sprayBottle().plan, shortHold());
  EXPECT_FALSE(v.held) << v.reason;
  EXPECT_LT(v.rise_m, 0.05);
  EXPECT_EQ(v.failure, LiftFailure::PushedWhileClosing) << v.reason;
}

// Robustness: the Panda-like pinch of the mug (seed 4) holds in every perturbed replay; the
// spray bottle's five-finger grasp at 0.5 N m per finger joint (the former grip rule, half the
// hand description's proximal grip) is marginal — at 0.8 μ (0.48) the closing fingers push the
// bottle 25 mm before the grasp forms and it slips 42 mm in the hold (measured). The nominal
// variant is the plain lift test's replay.
TEST(LiftTest, RobustnessTellsRobustFromMarginalGrasps) {
  LiftTestOptions o;
  o.hold_time = 1.0;
  const auto mug_scene = loadScene(test::sourcePath("scenes/panda_table_mug.yaml"));
  const Plan mug = loadPlan(test::sourcePath("tests/physics/data/panda_table_mug.seed4.plan.json"));
  const RobustnessVerdict robust = judgeRobustness(*mug_scene, mug, o);
  ASSERT_EQ(robust.variants.size(), 4u);
  for (const auto& [name, v] : robust.variants) EXPECT_TRUE(v.held) << name << ": " << v.reason;
  EXPECT_EQ(robust.robustness, Robustness::Held);

  o.grip_effort = 0.5;
  o.squeeze = SqueezeMode::Saturated;  // the push that makes it marginal is the saturated squeeze's
  const RobustnessVerdict bottle = judgeRobustness(*sprayBottle().scene, sprayBottle().plan, o);
  ASSERT_EQ(bottle.variants.size(), 4u);
  EXPECT_EQ(bottle.variants[0].first, "nominal");
  EXPECT_EQ(bottle.variants[0].second.final_object_pose.matrix(),
            runLiftTest(*sprayBottle().scene, sprayBottle().plan, o).final_object_pose.matrix());
  EXPECT_TRUE(bottle.variants[0].second.held);
  EXPECT_EQ(bottle.variants[1].first, "mu x0.8");
  EXPECT_FALSE(bottle.variants[1].second.held);
  EXPECT_EQ(bottle.variants[1].second.failure, LiftFailure::PushedWhileClosing) << bottle.variants[1].second.reason;
  EXPECT_EQ(bottle.robustness, Robustness::Marginal);
}

// The verdict's explanation, from the measured figures alone: each failure is told apart by the
// first rule that applies (lift_trial.h), faults before drops.
TEST(LiftVerdictClassification, EachFailureByItsFirstRule) {
  const LiftTestOptions o;
  const double lift = 0.1;
  auto base = [] {
    LiftVerdict v;
    v.phases = {{"approach", 0.0}, {"close", 2.0}, {"settle", 3.0}, {"lift", 3.5}, {"hold", 4.7}};
    v.hand_rise_m = 0.1;
    v.lift_duration_s = 1.2;
    return v;
  };
  auto failure = [&](LiftVerdict v) {
    classifyLiftOutcome(v, o, lift);
    return v.failure;
  };
  LiftVerdict held = base();
  held.held = true;
  held.rise_m = 0.1;
  EXPECT_EQ(failure(held), LiftFailure::None);
  // Held after moving in the hand during the lift (a bimanual wok squeezed up between the
  // hands): still held, and the reason says how far it moved.
  LiftVerdict moved = held;
  moved.drop_time_s = 0.3;
  moved.lift_slip_m = 0.05;
  classifyLiftOutcome(moved, o, lift);
  EXPECT_EQ(moved.failure, LiftFailure::None);
  EXPECT_NE(moved.reason.find("moving 0.05 m in the hand during the lift"), std::string::npos) << moved.reason;
  LiftVerdict deep = held;
  deep.max_penetration_m = 0.014;  // reference_can seed 15 (measured)
  EXPECT_EQ(failure(deep), LiftFailure::SimulationFault) << "a fault even when the object stayed";
  LiftVerdict exploded = base();
  exploded.status = SimStatus::Exploded;
  EXPECT_EQ(failure(exploded), LiftFailure::SimulationFault);
  LiftVerdict thrown = base();
  thrown.thrown_s = 5.3;
  classifyLiftOutcome(thrown, o, lift);
  EXPECT_EQ(thrown.failure, LiftFailure::SimulationFault);
  EXPECT_EQ(thrown.failed_phase, "hold");
  LiftVerdict pushed = base();
  pushed.closing_displacement_m = 0.03;
  EXPECT_EQ(failure(pushed), LiftFailure::PushedWhileClosing);
  LiftVerdict arm = base();
  arm.hand_rise_m = 0.03;
  EXPECT_EQ(failure(arm), LiftFailure::ArmCouldNotFollow);
  LiftVerdict behind = base();
  behind.drop_time_s = 0.2;
  behind.rise_at_drop_m = 0.002;
  EXPECT_EQ(failure(behind), LiftFailure::LeftBehind);
  LiftVerdict slid = behind;
  slid.rise_at_drop_m = 0.03;
  EXPECT_EQ(failure(slid), LiftFailure::SlippedDuringLift);
  LiftVerdict hold_slip = base();
  hold_slip.rise_m = 0.1;
  hold_slip.drop_time_s = 2.0;  // after the 1.2 s lift
  hold_slip.slip_m = 0.03;
  EXPECT_EQ(failure(hold_slip), LiftFailure::SlippedInHold);
  LiftVerdict turned = base();
  turned.rise_m = 0.1;
  turned.rotation_deg = 15.0;
  EXPECT_EQ(failure(turned), LiftFailure::TurnedInHold);
}

// One finger closes, the others are limp from the close on (no motor: the stack notes found
// that a finger held stiffly open can pinch the object against it). The thumb alone, and the
// middle finger alone. Not the index alone: it pushes the bottle onto the thumb, which lies at
// its open joint stop (J0 = J1 = 0, the preshape), and a stop opposes like a stiff finger —
// measured: index 3.6 N, thumb 3.2 N, 2 * 0.6 * 3.4 N = 4.1 N of friction against the 3.1 N of
// weight and lift, held. That case passed before only while the limp fingers swung through the
// approach and the thumb happened to end away from the bottle (lift_trial.cpp).
TEST(LiftTest, OneFingerDrops) {
  for (int finger : {0, 2}) {
    LiftTestOptions o = shortHold();
    o.mutation = HandMutation::OneFinger;
    o.active_finger = finger;
    const LiftVerdict v = runLiftTest(*sprayBottle().scene, sprayBottle().plan, o);
    EXPECT_FALSE(v.held) << "finger " << finger << ": " << v.reason;
    EXPECT_LT(v.rise_m, 0.05) << "finger " << finger;
    EXPECT_EQ(v.status, SimStatus::Ok) << "finger " << finger;
  }
}

// 20 x heavier (6 kg, 59 N): the squeeze (105 N in all on the light bottle) would give at most
// 2 * 0.6 * ~52 N = 63 N of friction if it all pressed on two opposing sides, no reserve over the
// weight, and the thumb-against-fingers contacts are not all opposed; measured: the bottle stays
// down (rise -3 mm; with the earlier 0.5 N m grip too).
TEST(LiftTest, TwentyTimesHeavierDrops) {
  Scene heavy = *sprayBottle().scene;
  heavy.object.mass *= 20.0;
  const LiftVerdict v = runLiftTest(heavy, sprayBottle().plan, shortHold());
  EXPECT_FALSE(v.held) << v.reason;
  EXPECT_LT(v.rise_m, 0.05);
}

/// Replays a kitchen_drawer_cup plan of tests/physics/data (short hold) and expects the cup to
/// stay in the drawer without the fingers sinking into it.
LiftVerdict expectDrawerCupStays(const std::string& plan_file) {
  const auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const Plan plan = loadPlan(test::sourcePath("tests/physics/data/" + plan_file));
  const LiftVerdict v = runLiftTest(*scene, plan, shortHold());
  EXPECT_EQ(v.status, SimStatus::Ok);
  EXPECT_FALSE(v.held) << v.reason;
  EXPECT_LT(v.rise_m, 0.02);
  EXPECT_LT(v.max_penetration_m, 0.003);
  return v;
}

// kitchen_drawer_cup, end to end in the real scene (hollow cup in the drawer, counter above):
// a hook of three fingers over the rim with no opposing thumb (the fixture's CloseHand left the
// thumb in the air) is not a grasp — nothing squeezes the 3 mm wall, so the cup must stay in
// the drawer. Data: tests/physics/data/kitchen_drawer_cup.no_thumb.plan.json (grasp_fixture.h).
TEST(LiftTest, DrawerCupHookWithoutThumbDrops) { expectDrawerCupStays("kitchen_drawer_cup.no_thumb.plan.json"); }

// kitchen_drawer_cup, a real Grasp-RRT plan (seed 104, provenance and contact forces in
// tests/physics/data/kitchen_drawer_cup.seed104.plan.md): three fingertips inside the cup on its
// inner wall just below the rim and the pinky on the rim, no contact outside. The inner-wall
// normals lie within 150 deg of each other, so no two contacts below the rim oppose; the squeeze
// slides the fingers onto the rim's top face and presses the cup into the drawer (measured ~100 N
// on the rim top against ~30 N on the wall). Lifted, nothing balances the wall contacts' push and
// the cup must stay in the drawer: the simulator must not hold a grasp that is force closure only
// in the planner's old model of the rim edge (face normals; since the closest-point contact
// normal the planner rejects it too).
TEST(LiftTest, DrawerCupRimGraspDrops) {
  const LiftVerdict v = expectDrawerCupStays("kitchen_drawer_cup.seed104.plan.json");
  EXPECT_LT(v.tracking_error_rad, 0.005);
  // The object rested during most of the approach (lift_trial.h) and woke before the hand arrived.
  EXPECT_GT(v.object_rest_s, 1.0);
  EXPECT_GE(v.hand_contacts, 3);
}

// kitchen_drawer_cup: a planned grasp that holds. tests/physics/data/kitchen_drawer_cup.plan.json
// is Grasp-RRT's plan for seed 1 under the lift criterion (provenance in
// kitchen_drawer_cup.plan.md): thumb on the cup's outer +x wall and rim, four fingers on the
// -x/+y side, lift margin 2.9. $GRASPSIM_DRAWER_CUP_PLAN replays another plan instead. It holds
// (and in all four robustness variants: measured), and the hand left open leaves the cup.
TEST(LiftTest, DrawerCupPlannedGraspHolds) {
  std::string path = test::sourcePath("tests/physics/data/kitchen_drawer_cup.plan.json");
  if (const char* env = std::getenv("GRASPSIM_DRAWER_CUP_PLAN")) path = env;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no kitchen_drawer_cup plan at " << path;
  const auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const Plan plan = loadPlan(path);
  const LiftVerdict v = runLiftTest(*scene, plan, {}, path);
  EXPECT_TRUE(v.held) << v.reason;
  LiftTestOptions open = shortHold();
  open.mutation = HandMutation::Open;
  EXPECT_FALSE(runLiftTest(*scene, plan, open, path).held);
  // The balanced squeeze (lift_trial.h) keeps the cup where the planner scored it.
  EXPECT_EQ(v.squeeze, "balanced");
  EXPECT_LT(v.closing_displacement_m, 0.004);
  // The cup made 20x heavier (4 kg, 39 N): the balanced squeeze presses with ~74 N in all
  // (measured, grip_force_n), so friction can carry at most 0.6 * 74 N = 44 N, and only if every
  // contact pressed horizontally and opposed; they do not, and no contact is under the rim.
  Scene heavy = *scene;
  heavy.object.mass *= 20.0;
  const LiftVerdict hv = runLiftTest(heavy, plan, shortHold(), path);
  EXPECT_FALSE(hv.held) << hv.reason;
  EXPECT_NE(hv.failure, LiftFailure::SimulationFault) << hv.reason;
  // mu = 0.05: friction cones of 2.9 deg half-angle cannot hold the cup's 2 N with 74 N of squeeze
  // (at most 0.05 * 74 N = 3.7 N if all of it were opposed and horizontal, which it is not).
  Scene slick = *scene;
  slick.object.friction = 0.05;
  const LiftVerdict sv = runLiftTest(slick, plan, shortHold(), path);
  EXPECT_FALSE(sv.held) << sv.reason;
  EXPECT_NE(sv.failure, LiftFailure::SimulationFault) << sv.reason;
  // One finger with the others limp is no negative case here: the limp fingers are pushed onto
  // their open stops, which then oppose the active finger like a jaw, and the cup held with the
  // thumb, index, middle or ring finger alone (only the pinky alone dropped it).
}

// Grip-load coupling (lift_trial.h, phase 4) on a lift-criterion plan of the drawer (seed 43,
// provenance in tests/physics/data/kitchen_drawer_cup.seed43.lift.plan.md): its planned contacts
// hold the lift's vertical wrench at 32 % of the grip. The balanced squeeze's forces cancel on
// the cup and carry none of its weight, so a lift whose fingers press no harder than the squeeze
// lets the cup slide out (measured: slipped during the lift, 0 N in the hold, and the same in
// all four --robustness variants). With the load's share of the grip added from the lift start
// it is held (and in all four variants), the cup within 5 mm of where it was in the hand.
TEST(LiftTest, TheLoadJoinsTheSqueezeAtTheLift) {
  const std::string path = test::sourcePath("tests/physics/data/kitchen_drawer_cup.seed43.lift.plan.json");
  const auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const Plan plan = loadPlan(path);
  LiftTestOptions squeeze_only;
  squeeze_only.load_coupling = 0.0;
  const LiftVerdict alone = runLiftTest(*scene, plan, squeeze_only, path);
  EXPECT_FALSE(alone.held) << alone.reason;
  EXPECT_EQ(alone.failure, LiftFailure::SlippedDuringLift) << alone.reason;
  const LiftVerdict loaded = runLiftTest(*scene, plan, LiftTestOptions{}, path);
  EXPECT_TRUE(loaded.held) << loaded.reason;
  EXPECT_NEAR(loaded.load_grip_fraction, 0.32, 0.01);
  EXPECT_LT(loaded.slip_m, 0.005);
  EXPECT_EQ(loaded.load_grip_fraction, alone.load_grip_fraction);  // a prediction, not a measurement
}

// The balanced squeeze against the saturated one on the same drawer plan: every motor at its
// full grip pushes the cup toward the thumb (four fingers against one), measured 9.9 mm; the
// balanced torques 1.8 mm. Both hold.
TEST(LiftTest, BalancedSqueezePushesTheCupLessThanSaturatedMotors) {
  const std::string path = test::sourcePath("tests/physics/data/kitchen_drawer_cup.plan.json");
  const auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const Plan plan = loadPlan(path);
  LiftTestOptions saturated = shortHold();
  saturated.squeeze = SqueezeMode::Saturated;
  const LiftVerdict b = runLiftTest(*scene, plan, shortHold(), path);
  const LiftVerdict s = runLiftTest(*scene, plan, saturated, path);
  EXPECT_EQ(s.squeeze, "saturated");
  EXPECT_TRUE(b.held) << b.reason;
  EXPECT_TRUE(s.held) << s.reason;
  EXPECT_LT(b.closing_displacement_m, 0.5 * s.closing_displacement_m);
  // Less grip, not none: the balanced torques saturate at least one joint of every pressing chain.
  EXPECT_GT(b.grip_force_n, 0.3 * s.grip_force_n);
}

// Bad input: one Error naming the plan file and the field.
TEST(LiftTest, RejectsPlansThatDoNotFitTheScene) {
  const Fixture& f = sprayBottle();
  auto message = [&](const Plan& p) {
    try {
      validatePlanForScene(*f.scene, p, "p.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(f.plan), "");

  Plan other = f.plan;
  other.scene = "scenes/kitchen_drawer_cup.yaml";
  EXPECT_NE(message(other).find("p.json: scene: the plan is for 'scenes/kitchen_drawer_cup.yaml'"), std::string::npos)
      << message(other);

  Plan unknown = f.plan;
  unknown.arms[0].joint_names[3] = "Shoulder_9_R";
  EXPECT_NE(message(unknown).find("arms[0].joint_names"), std::string::npos) << message(unknown);
  EXPECT_NE(message(unknown).find("Shoulder_9_R"), std::string::npos) << message(unknown);

  Plan narrow = f.plan;
  narrow.arms[0].pruned_path[1] = narrow.arms[0].pruned_path[1].head(9).eval();
  EXPECT_NE(message(narrow).find("arms[0].pruned_path[1]: expected 10 values"), std::string::npos) << message(narrow);

  Plan elsewhere = f.plan;
  elsewhere.arms[0].pruned_path[0][4] += 0.3;
  EXPECT_NE(message(elsewhere).find("does not start at the scene's start configuration"), std::string::npos) << message(elsewhere);

  Plan finger = f.plan;
  finger.arms[0].grasp.hand_joint_values["Elbow_R"] = 0.1;
  EXPECT_NE(message(finger).find("'Elbow_R' is not a finger joint"), std::string::npos) << message(finger);

  Plan timeout = f.plan;
  timeout.status = PlanStatus::kTimeout;
  EXPECT_NE(message(timeout).find("status"), std::string::npos);
}

}  // namespace
}  // namespace graspsim
