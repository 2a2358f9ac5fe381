#pragma once
// The grasp-and-lift test: replay a plan on the dynamic robot and see whether the grasp holds
// the object by contact and friction alone (no welds, attach constraints or kinematic objects).
//
// Phases (times in LiftVerdict::phases):
//  1. approach — every arm tracks its plan's pruned path, retimed by retimePath within the
//     joints' velocity limits (model: 1 rad/s) and `max_acceleration` (10 rad/s^2, the model
//     facts); fingers hold the open preshape. Once the object has been still on its support
//     for `rest_steps` steps (< `rest_speed`, < `rest_angular_speed`) it is put to rest
//     (Simulation::restObject) until the first moving bounding box reaches it, which is before
//     any finger touches it: the hand's approach of ~3 s costs no contact work for the object.
//     A creeping object under those bounds would be frozen at most 0.1 mm/s * 3 s = 0.3 mm
//     from where it would have crept, well inside the 2 mm the contact tests care about.
//     In the steps of the approach without any contact point in the world (closer than 1 mm)
//     — the object at rest and out of the world, the planned path collision-free — the solver
//     runs `approach_iterations` (10) instead of 50: the notes' 50 are for contacts (grasp hold
//     slip 3.3 mm at 10, 0.14 mm at 50), and with only the joints' rows the iterations set the
//     tracking, measured 1.2 mrad at 10 against 1.0 at 50 on a drawer replay (the bound is
//     5 mrad, tracking_test.cpp). Any contact (the object on its support before it rests or
//     after it wakes, a link touching anything) gives the step the full 50; from the close on
//     every step has them.
//  2. close    — every finger joint's target moves from its open value to the planned closed
//     value plus a squeeze margin (in its closing direction: `squeeze_margin` rad for a revolute
//     finger joint, `squeeze_margin_prismatic` m for a prismatic one) at the joint's velocity
//     limit. Once a finger stalls on the object its motor saturates and presses with its grip
//     effort — N m for a revolute joint, N for a prismatic one, the unit of the joint's URDF
//     effort limit. The grip effort is the hand description's (`grip_effort` per finger joint or
//     per hand, robots/README.md, where the defaults are argued: ARMAR-III 0.6 N m at the distal
//     and 1.0 N m at the proximal joints, ~10 N at a fingertip; the Panda-like gripper 20 N per
//     pad), the same numbers the planner's lift criterion (grasp/lift_criterion.h) plans with.
//     `grip_effort`, if set, overrides it for every finger joint (sensitivity studies), capped at
//     the joint's URDF effort. A finger joint with neither is an error.
//     LiftVerdict::grip_force_n reports the measured sum of hand -> object normal forces
//     during the hold.
//     The squeeze (`squeeze`): the fingers reach their planned contacts together, at full grip
//     effort, which keeps the object caged; from there on each motor's effort is where a real
//     hand's grasp force controller would put it. SqueezeMode::Balanced (the default): the
//     torques of balancedSqueeze (grasp/grasp_force_lp.h) for the planned contacts — contact
//     forces that cancel on the object, as large as the grip efforts allow — and
//     `squeeze_floor` (3 %) of the grip effort for a joint that carries no planned contact, so
//     that it still closes onto the object without pushing it. A hand whose planned contacts
//     admit no balanced squeeze, and SqueezeMode::Saturated, press with the full grip effort at
//     every joint: ARMAR-III's four fingers then push against one thumb with four times its
//     torque. Measured on 36 lift-criterion plans (kitchen_drawer_cup, reference_can,
//     compare_free, seeds 1-12): the object's displacement while closing (median)
//     9.1 / 11.8 / 14.0 mm saturated, 1.7 / 2.5 / 3.8 mm balanced; held 33 -> 34 of 36. With a
//     10 % floor 2.1 / 3.0 / 4.2 mm, 30 %: 4.2 / 9.6 / 7.1 mm (and 33 held). The Panda-like
//     gripper's two equal pads are balanced either way (panda_table_mug: 0.1 mm, 4 of 8 held
//     in both modes). Bimanual grasps squeeze saturated: their hands press against each other
//     through the object while the arms hold them apart. Balancing the union of both hands'
//     contacts instead moved the wok 1.4 mm instead of 12.9 mm (median) but held fewer: lift-
//     criterion plans, seeds 1-10, sideboard_wok 7 of 10 instead of 10, sideboard_bowl_ketchup
//     6 instead of 5 (its closing pushes of 40-76 mm fell to 0.2-10 mm in 8 of 10).
//  3. settle   — `settle_time` with everything held.
//  4. lift     — the hands' GCPs move up along world z by the scene's lift height with a
//     trapezoidal speed profile (<= `lift_speed` = 0.1 m/s) through the arm Jacobian (damped
//     least squares on the union of the plan's groups, orientation held; position-controlled
//     joints). Both hands together for bimanual plans. The whole command is computed before
//     the lift (commandLift, planner/control/lift_motion.h), the same one with which the planner
//     refuses grasps whose arm cannot lift them (GraspRrtOptions::lift_motion_min_rise). The controller scales its joint
//     velocities down together when one would exceed its limit; near a singular arm pose it then
//     falls behind the profile (a wok grasp: an elbow asked for 6 rad/s, everything slowed to
//     16 %). When the profile's time is up the hands are driven on toward the lift height until
//     the commanded GCPs are within `lift_finish_tolerance` (1 mm) of it or `lift_finish_time`
//     (2 s) has passed; LiftVerdict::lift_overrun_s says how long. Measured on sideboard_wok
//     seeds 1, 4 and 8 (lift criterion): the hands rose 84-87 mm in the profile's time and the
//     verdict was arm_could_not_follow; driven on, they reach 99 mm and all three hold.
//     Grip-load coupling (`load_coupling`, 1): as the lift starts, each finger joint presses
//     with its squeeze effort plus the load's share of its grip, at most the grip. The share is
//     LiftVerdict::load_grip_fraction, the effort fraction at which the planned contacts hold the
//     lift criterion's vertical wrench (the weight and the lift's acceleration, times its safety
//     factor), none when they cannot hold it within the grip. The balanced squeeze's forces cancel on the object and carry
//     none of its weight: with the squeeze alone, objects the criterion predicted to hold slid
//     out of fingers that pressed no harder once the lift loaded them. Humans raise the grip
//     with the load in the same way (Johansson and Westling 1984). Measured by replaying the
//     150 one-hand ARMAR-III plans of a 50-seed lift-criterion run: held 135 -> 140
//     (kitchen_drawer_cup 44 -> 48, compare_free 42 -> 45, reference_can 49 -> 47); twice the
//     share 138, the full grip from the lift start on 134; panda_table_mug 41 of 44 either way.
//     A saturated squeeze is at the grip already (bimanual grasps, the negative tests' hands).
//  5. hold     — `hold_time` (3 s) with the arm still. It ends early when its outcome is
//     settled (`end_hold_when_settled`): checked every `settled_window` (0.5 s), the object
//     moved less than 0.05 mm and turned less than 0.05 deg in every hand over the window, and at
//     that rate the rest of the hold would add at most 0.25 mm and 0.25 deg, far inside the
//     verdict's 2 cm and 10 deg; or the object has already slipped 2 cm (dropped, and nothing
//     later changes that). A static contact solution under constant commands stays static, so
//     a held grasp at rest stays held; LiftVerdict::hold_skipped_s says how much was skipped.
//  6. shake    — optional: the hands oscillate along world x, y, then z.
//
// Verdict: held iff the object rose by >= 90 % of the lift height and, during the hold (and the
// shake), its pose relative to each hand's base link (both, for bimanual plans) moved < 2 cm
// and turned < 10 deg; the move measured at the hand's grasp centre (its GCP at the lift start,
// a point fixed in the object), where the object would slide out of the fingers. Measured at
// the mesh's origin instead (the first version), a bimanual wok's origin 0.2 m from either hand
// made any turn in the hands a slip: the 41 held woks of a 50-seed run moved 9 cm there
// (median) during the lift, 2.7 cm at the grasp. The verdicts of 248 replays (the plans of seeds 1-50 of
// reference_can, compare_free, panda_table_mug, sideboard_wok and sideboard_bowl_ketchup) were
// the same under both but one bowl, which fell within the run-to-run spread of two-arm replays. The verdict explains itself (LiftFailure, classifyLiftOutcome): a
// simulation fault (stopped, a contact deeper than 5 mm, the object thrown out of the still
// hand) before any drop; then pushed while closing, the arm not following, left behind at the
// lift start, slipped during the lift, slipped or turned in the hold. judgeRobustness replays a
// plan under small perturbations (μ ± 20 %, half the time step): held / marginal / dropped.
// Deterministic: the same scene, plan and options give the same verdict and the same final
// object pose (fresh Bullet world per run, no randomness).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/simulation.h"
#include "plan/plan.h"
#include "plan/plan_check.h"  // validatePlanForScene, which runLiftTest calls first
#include "scene/scene.h"

namespace graspsim {

/// Deliberately broken grasps, for the negative physics tests.
enum class HandMutation {
  None,       ///< the plan as it is
  Open,       ///< fingers stay at their open values
  OneFinger,  ///< only finger `LiftTestOptions::active_finger` closes; the others hold the open
              ///< preshape through the approach and are limp (no motor) from the close on
};

/// How the finger motors press once the fingers have reached their planned contacts (phase 2).
enum class SqueezeMode {
  Balanced,   ///< balancedSqueeze's torques for the planned contacts of a one-hand grasp (the
              ///< default); bimanual grasps squeeze saturated (phase 2)
  Saturated,  ///< every finger joint at its full grip effort
};
const char* toString(SqueezeMode mode);  ///< "balanced", "saturated"
/// The mode named by toString; throws Error(where, ...) for another name.
SqueezeMode squeezeModeFromName(const std::string& name, const std::string& where);

struct LiftTestOptions {
  SimOptions sim;
  bool lock_unused_joints = true;   ///< joints outside the plan's groups and hands are locked
  double max_acceleration = 10.0;   ///< rad/s^2 (or m/s^2) for retiming; the URDF has none
  double arm_kp = 0.2;              ///< motor position gain (fraction of the error per step)
  /// Set: this effort for every finger joint instead of the hand description's grip (N m
  /// revolute, N prismatic; > 0), capped at the joint's URDF effort. For sensitivity studies.
  std::optional<double> grip_effort;
  SqueezeMode squeeze = SqueezeMode::Balanced;
  /// Balanced: the effort of a finger joint that carries no planned contact (and the least of
  /// any), as a fraction of its grip effort, in [0, 1].
  double squeeze_floor = 0.03;
  /// From the lift start each finger joint presses with its squeeze effort plus this times
  /// LiftVerdict::load_grip_fraction of its grip, at most its grip (phase 4); 0: the squeeze
  /// alone, as before the lift.
  double load_coupling = 1.0;
  double squeeze_margin = 0.3;             ///< rad past the planned closed value (revolute fingers)
  /// m past the planned closed value (prismatic fingers): 1 cm asks the motor for
  /// kp * 0.01 m / dt = 2 m/s, ten times the fingers' speed, so it stays saturated at the grip
  /// effort while the object settles between the pads.
  double squeeze_margin_prismatic = 0.01;
  double settle_time = 0.5;         ///< s
  double lift_speed = 0.1;          ///< m/s, the issue's upper bound
  double lift_acceleration = 0.5;   ///< m/s^2
  double lift_finish_time = 2.0;    ///< s the hands may take beyond the lift profile (phase 4)
  double lift_finish_tolerance = 1e-3;  ///< m below the lift height at which the lift is finished
  double hold_time = 3.0;           ///< s
  /// End the hold once its outcome is settled (phase 5): the object has stayed within
  /// `settled_motion` and `settled_turn_deg` of its pose in every hand over a whole
  /// `settled_window`, and creeping on at that rate for the rest of the hold would keep it under
  /// half of max_slip and max_rotation_deg; or it has already slipped by max_slip (dropped).
  /// Never with `shake`. False: the full hold_time, always.
  bool end_hold_when_settled = true;
  double settled_window = 0.5;       ///< s
  double settled_motion = 5e-5;      ///< m per window (0.1 mm/s)
  double settled_turn_deg = 0.05;    ///< deg per window
  bool shake = false;
  double shake_amplitude = 0.015;   ///< m
  double shake_frequency = 1.5;     ///< Hz (peak speed 0.14 m/s, peak acceleration 1.3 m/s^2)
  int shake_cycles = 2;             ///< per axis
  /// The hand preshape (the fingers' open values during the approach): "" = the one the plan
  /// records (grasp.preshape), else the hand's first preshape, the planner's default.
  std::string preshape;
  HandMutation mutation = HandMutation::None;
  int active_finger = 0;            ///< index into the hand's fingers, for OneFinger
  bool rest_object = true;          ///< put the still object to rest during the approach (above)
  double rest_speed = 1e-4;         ///< m/s of the object's centre of mass
  double rest_angular_speed = 1e-3; ///< rad/s
  int rest_steps = 100;             ///< consecutive still steps before it is put to rest
  /// Solver iterations in approach steps without any contact (the full
  /// SimOptions::solver_iterations otherwise; 0: always the full count). See the phase list.
  int approach_iterations = 10;
  /// Called after every step with the simulation and the phase name (diagnostics; frames for
  /// rendering: LiftFrameRecorder, dynamics/lift_frames.h).
  std::function<void(const Simulation&, const std::string&)> observer;
  // Verdict thresholds (the file comment says what each decides).
  double min_rise_fraction = 0.9;
  double max_slip = 0.02;           ///< m
  double max_rotation_deg = 10.0;
  /// m: a contact this deep is a simulation fault. The finger links are 10-20 mm thick and the
  /// contacts of a sound replay stay below 1 mm, so 5 mm means the solver let a finger sink
  /// through half its thickness.
  double max_penetration = 0.005;
};

/// Why a replay did not hold, by the phase that failed (classifyLiftOutcome says how each is told
/// apart). A simulation fault is not a drop: the verdict says the simulator failed, not the grasp.
enum class LiftFailure {
  None,                ///< held
  SimulationFault,     ///< the simulation stopped (non-finite, exploded), a contact penetrated
                       ///< deeper than `max_penetration`, or the object left a hand faster than
                       ///< gravity and the hand's motion can make it (thrown)
  PushedWhileClosing,  ///< the closing fingers moved the object more than `max_slip`
  ArmCouldNotFollow,   ///< the hands themselves rose less than min_rise_fraction of the lift
  LeftBehind,          ///< the hand slid off before the object had risen a tenth of the lift
  SlippedDuringLift,   ///< the object rose with the hand, then slipped before the lift ended
  SlippedInHold,       ///< moved >= max_slip relative to a hand in the hold (or shake)
  TurnedInHold,        ///< turned >= max_rotation_deg relative to a hand in the hold (or shake)
};

/// "none", "simulation_fault", "pushed_while_closing", "arm_could_not_follow", "left_behind",
/// "slipped_during_lift", "slipped_in_hold", "turned_in_hold".
const char* toString(LiftFailure failure);

struct LiftVerdict {
  bool held = false;
  LiftFailure failure = LiftFailure::None;
  std::string failed_phase;   ///< the phase in which it failed ("" when held)
  std::string reason;         ///< "held", or why not ("object rose 0.001 m of 0.100 m", ...)
  SimStatus status = SimStatus::Ok;  ///< how the simulation ended (JSON: toString)
  double rise_m = 0.0;        ///< object rise from the lift start to the end
  double slip_m = 0.0;        ///< max displacement at a hand's grasp centre relative to the hand during hold (+ shake), over the hands
  double rotation_deg = 0.0;  ///< max rotation relative to a hand during hold (+ shake), over the hands
  /// s after the lift start when the object was first more than max_slip from its lift-start
  /// pose in a hand (lift or hold); null if it never was. A held verdict can have one: the object
  /// moved that far in the hand during the lift and was held from there (lift_slip_m).
  std::optional<double> drop_time_s;
  /// m, the farthest the object moved in a hand during the lift (from its pose there at the lift
  /// start, the largest over the hands); slip_m is the same for the hold.
  double lift_slip_m = 0.0;
  /// The effort fraction of the grip at which the planned contacts hold the lift's vertical
  /// wrench (1 / its lift margin), 0 when they cannot hold it within the grip: the load's share
  /// that the lift adds to the squeeze (LiftTestOptions::load_coupling).
  double load_grip_fraction = 0.0;
  double max_penetration_m = 0.0;
  double tracking_error_rad = 0.0;    ///< max |commanded - measured| of the arm joints, approach and lift
  double grip_force_n = 0.0;          ///< mean sum of hand -> object normal forces during the hold
  int hand_contacts = 0;              ///< hand-object contact points after settling
  int planned_contacts = 0;           ///< the contacts the planner scored (all hands)
  double closing_displacement_m = 0;  ///< largest object displacement from the close start to the settle end
  /// The squeeze the replay used: "balanced", "saturated", or "saturated (...)" when a hand's
  /// planned contacts admit no balanced squeeze.
  std::string squeeze;
  /// The lift criterion's margin (grasp/lift_criterion.h) of the planned contacts at this
  /// replay's grip, computed whatever criterion planned the grasp: the prediction the replay
  /// tests (>= 1: predicted to hold).
  std::optional<double> planned_lift_margin;
  double hand_rise_m = 0.0;           ///< rise of the lowest hand's GCP over the lift (measured)
  double hand_rise_commanded_m = 0.0; ///< the same at the commanded configuration
  double lift_tracking_error_rad = 0; ///< max |commanded - measured| of the arm joints during the lift
  double lift_duration_s = 0.0;       ///< the lift profile's length
  double lift_overrun_s = 0.0;        ///< time the hands took beyond the profile to reach the height (phase 4)
  double hold_skipped_s = 0.0;        ///< hold time not simulated because the outcome was settled (phase 5)
  double rise_at_drop_m = 0.0;        ///< object rise when the slip first exceeded max_slip
  std::optional<double> thrown_s;     ///< simulated time at which the object was thrown (a fault)
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double object_rest_s = 0.0;         ///< simulated time the object spent at rest (approach, rest_object)
  std::vector<std::pair<std::string, double>> phases;  ///< phase name -> start time (s)
  Eigen::Isometry3d final_object_pose = Eigen::Isometry3d::Identity();
};

/// Checks the options a user sets (`graspsim simulate`, the Python bindings' simulate()): the grip
/// effort a finite number > 0, the hold time within [0, kMaxSimulatedSeconds], the time step
/// within [1e-5, 0.01] s, the load coupling within [0, 10]. Throws Error naming the option as the command line spells it.
void checkLiftTestArguments(const LiftTestOptions& options);

/// Runs the lift test (validates first, so it throws Error on bad input like the above).
LiftVerdict runLiftTest(const Scene& scene, const Plan& plan, const LiftTestOptions& options = {},
                        const std::string& where = "plan");

/// A grasp whose verdict flips under small perturbations is marginal: the same replay with the
/// object's friction at 0.8 and 1.2 times the scene's (the spread of μ measurements of one pair
/// of materials) and with half the time step.
enum class Robustness { Held, Marginal, Dropped };
const char* toString(Robustness r);  ///< "held", "marginal", "dropped"

struct RobustnessVerdict {
  Robustness robustness = Robustness::Dropped;  ///< held: every variant held; dropped: none did
  std::vector<std::pair<std::string, LiftVerdict>> variants;  ///< "nominal", "mu x0.8", "mu x1.2", "dt / 2"
};

/// Runs the lift test on the nominal scene and options and on each perturbation.
RobustnessVerdict judgeRobustness(const Scene& scene, const Plan& plan, const LiftTestOptions& options = {},
                                  const std::string& where = "plan");

/// The nominal variant's verdict (verdictToJson) with a "robustness" object: the answer and each
/// variant's held, failure and reason.
std::string robustnessToJson(const RobustnessVerdict& r);

/// Sets v.failure, v.failed_phase and v.reason from the measured figures of a finished replay
/// (v.held, status, penetration, thrown, closing displacement, hand rise, drop time, rise, slip,
/// rotation), in that order of precedence; `lift` is the scene's lift height.
void classifyLiftOutcome(LiftVerdict& v, const LiftTestOptions& options, double lift);

/// The verdict as a JSON object (the keys first; drop_time_s is null when nothing dropped).
std::string verdictToJson(const LiftVerdict& verdict);

}  // namespace graspsim
