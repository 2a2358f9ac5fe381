// The lift test with two arms: a bimanual plan (plan.arms = left and right, each with its
// joints, pruned path and closed finger values) is replayed with both arms, both hands close,
// and both GCPs rise together along world z. Data: tests/physics/data/sideboard_wok.bimanual.plan.json,
// written by make_bimanual_plan (both hands on the wok's loop handles, from above and outside).

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "dynamics/lift_trial.h"
#include "physics_util.h"

namespace graspsim {
namespace {

struct Fixture {
  std::shared_ptr<const Scene> scene;
  Plan plan;
};

const Fixture& wok() {
  static const Fixture f{loadScene(test::sourcePath("scenes/sideboard_wok.yaml")),
                         loadPlan(test::sourcePath("tests/physics/data/sideboard_wok.bimanual.plan.json"))};
  return f;
}

/// What the observer saw at the phase boundaries: the measured configuration when the close
/// begins, both GCPs when the lift begins and at the end, and the mean normal force each hand
/// puts on the object during the hold.
struct Observed {
  Eigen::VectorXd q_close;
  std::map<std::string, Eigen::Vector3d> gcp_lift_start, gcp_hold_start, gcp_end;
  std::map<std::string, double> hold_force;
  long hold_steps = 0;
};

struct Replay {
  LiftVerdict verdict;
  Observed seen;
};

Replay replay(const LiftTestOptions& base = {}) {
  const Fixture& f = wok();
  const Robot& robot = *f.scene->robot;
  Replay run;
  std::string last_phase;
  LiftTestOptions o = base;
  o.observer = [&](const Simulation& sim, const std::string& phase) {
    if (phase != last_phase) {
      if (phase == "close") run.seen.q_close = sim.jointPositions();
      if (phase == "lift")
        for (const auto& arm : f.plan.arms)
          run.seen.gcp_lift_start[arm.hand] = sim.framePose(robot.findHand(arm.hand)->gcp_frame).translation();
      if (phase == "hold")
        for (const auto& arm : f.plan.arms)
          run.seen.gcp_hold_start[arm.hand] = sim.framePose(robot.findHand(arm.hand)->gcp_frame).translation();
      last_phase = phase;
    }
    if (phase == "hold") {
      for (const auto& arm : f.plan.arms) {
        const HandSpec& hand = *robot.findHand(arm.hand);
        double force = 0.0;
        for (const auto& c : sim.objectContacts())
          if (std::find(hand.links.begin(), hand.links.end(), c.link) != hand.links.end()) force += c.normal_force;
        run.seen.hold_force[arm.hand] += force;
        run.seen.gcp_end[arm.hand] = sim.framePose(hand.gcp_frame).translation();
      }
      ++run.seen.hold_steps;
    }
  };
  run.verdict = runLiftTest(*f.scene, f.plan, o);
  for (auto& [hand, force] : run.seen.hold_force) force /= std::max(1L, run.seen.hold_steps);
  return run;
}

// ctest runs every test in a process of its own, so the unmodified replay (~6 s of CPU) is
// run once, by one test, whose parts check one thing each.
const Replay& heldRun() {
  static const Replay r = replay();
  return r;
}

// Both arms follow their own pruned paths at the same time: when the close begins each arm is
// at its planned grasp configuration. 5 mrad is the tracking suite's bound (3 mm at the hand).
void checkBothArmsReachTheirGrasps() {
  const Fixture& f = wok();
  const Replay& r = heldRun();
  ASSERT_EQ(f.plan.arms.size(), 2u);
  ASSERT_EQ(r.seen.q_close.size(), f.scene->robot->model.nq());
  for (const PlanArm& arm : f.plan.arms) {
    const JointGroup g = makeJointGroup(f.scene->robot->model, arm.group, arm.joint_names, "plan");
    const Eigen::VectorXd err = g.gather(r.seen.q_close) - arm.pruned_path.back();
    EXPECT_LT(err.cwiseAbs().maxCoeff(), 0.005) << arm.hand;
    // The arm did move: its grasp is far from the start (the check above is not trivial).
    EXPECT_GT((arm.pruned_path.back() - arm.pruned_path.front()).cwiseAbs().maxCoeff(), 0.3) << arm.hand;
  }
  EXPECT_LT(r.verdict.tracking_error_rad, 0.005);  // over the union of both arms' joints
}

// The wok (1.2 kg, 11.8 N) is carried by both hands: each presses on it with more than the
// weight's share a single hand would need at μ = 0.5 (11.8 N / (2 hands * 2 * 0.5) = 5.9 N)
// — a hand left open or barely touching would contribute ~0.
void checkBothHandsCloseAndCarry() {
  const Replay& r = heldRun();
  ASSERT_EQ(r.seen.hold_force.size(), 2u);
  for (const auto& [hand, force] : r.seen.hold_force) EXPECT_GT(force, 5.9) << hand;
}

// Both GCPs rise together by the lift height (0.1 m): vertically within the Cartesian tracking
// bound of the tracking suite (5 mm). Sideways 1 cm: this hand-made grasp puts the left wrist
// near its limits, where the lift's reference itself bends — run kinematically, the commanded
// left GCP ends 8.7 mm off to the side and 4.4 mm high with Wrist_1_L and Wrist_2_L clamped at
// their limits, and the measured one follows it (8.4 mm, 3.4 mm); the right hand rises straight
// within 2 mm. (A planner's plan with the wrists clear of their limits rises straight.)
void checkBothHandsRiseTogether() {
  const Replay& r = heldRun();
  const double h = wok().scene->task.lift_height;
  ASSERT_EQ(r.seen.gcp_end.size(), 2u);
  for (const auto& [hand, p_end] : r.seen.gcp_end) {
    const Eigen::Vector3d d = p_end - r.seen.gcp_lift_start.at(hand);
    testing::Test::RecordProperty(hand + "_gcp_rise_m", std::to_string(d.z()));
    testing::Test::RecordProperty(hand + "_gcp_sideways_m", std::to_string(d.head<2>().norm()));
    EXPECT_NEAR(d.z(), h, 0.005) << hand;
    EXPECT_LT(d.head<2>().norm(), 0.01) << hand;
    // Still at the end of the hold what they were at its start: the arms hold the wok still.
    EXPECT_LT((p_end - r.seen.gcp_hold_start.at(hand)).norm(), 0.002) << hand;
  }
}

// The verdict, by the rule (rise >= 90 %, hold slip < 2 cm and turn < 10 deg relative to
// each hand). Measured: rise 0.104 m (the squeeze lifts the wok 4 mm off the sideboard before the
// lift), hold slip 0.4 mm, 0.2 deg. During the lift the wok shifts by ~3 cm relative to the left
// hand (drop_time_s records it; the bent left reference above pulls the hands apart), and then
// holds still.
void checkVerdict() {
  const LiftVerdict& v = heldRun().verdict;
  testing::Test::RecordProperty("verdict", verdictToJson(v));
  EXPECT_EQ(v.status, SimStatus::Ok);
  EXPECT_TRUE(v.held) << v.reason;
  EXPECT_GE(v.rise_m, 0.9 * wok().scene->task.lift_height);
  EXPECT_LT(v.slip_m, 0.02);
  EXPECT_LT(v.rotation_deg, 10.0);
  EXPECT_LT(v.max_penetration_m, 0.002);
}

TEST(BimanualLiftTest, WokHeldWithBothArmsAndHands) {
  {
    SCOPED_TRACE("verdict");
    checkVerdict();
  }
  {
    SCOPED_TRACE("both arms reach their grasps");
    checkBothArmsReachTheirGrasps();
  }
  {
    SCOPED_TRACE("both hands close and carry");
    checkBothHandsCloseAndCarry();
  }
  {
    SCOPED_TRACE("both hands rise together");
    checkBothHandsRiseTogether();
  }
}

// Both hands left open: the wok stays on the sideboard.
TEST(BimanualLiftTest, OpenHandsDrop) {
  LiftTestOptions o;
  o.mutation = HandMutation::Open;
  o.hold_time = 0.5;
  const LiftVerdict v = replay(o).verdict;
  EXPECT_FALSE(v.held);
  EXPECT_LT(v.rise_m, 0.02);
}

}  // namespace
}  // namespace graspsim
