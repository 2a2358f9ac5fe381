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
//     effort limit. The rule: grip effort = `grip_effort_fraction` (1/4) of the finger joint's
//     URDF effort (or `grip_effort`, if set, capped at it). ARMAR-III's finger joints (2 N m)
//     press with 0.5 N m: divided by the lever arm to the contact (0.02-0.06 m) ~8-25 N per
//     joint; the spray bottle's five-finger grasp measured 56 N in all against a 2.9 N weight at
//     μ = 0.6. The Panda-like's prismatic fingers (70 N, the real gripper's rated continuous
//     force) press with 17.5 N each: a pinch holds while 2 μ F > m (g + a_lift), for the 0.25 kg
//     mug at μ = 0.6 F > 2.2 N, so 17.5 N is 8x that — the reserve an off-centre pinch needs,
//     whose weight also twists the object about the pads (torsional friction, simulation.h).
//     LiftVerdict::grip_force_n reports the measured sum of hand -> object normal forces
//     during the hold.
//  3. settle   — `settle_time` with everything held.
//  4. lift     — the hands' GCPs move up along world z by the scene's lift height with a
//     trapezoidal speed profile (<= `lift_speed` = 0.1 m/s) through the arm Jacobian (damped
//     least squares on the union of the plan's groups, orientation held; position-controlled
//     joints). Both hands together for bimanual plans.
//  5. hold     — `hold_time` (3 s) with the arm still.
//  6. shake    — optional: the hands oscillate along world x, y, then z.
//
// Verdict (issue 7): held iff the object rose by >= 90 % of the lift height and, during the
// hold (and the shake), its pose relative to each hand's base link (both, for bimanual plans)
// moved < 2 cm and turned < 10 deg. Deterministic: the same scene, plan and options give the same verdict and
// the same final object pose (fresh Bullet world per run, no randomness).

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

struct LiftTestOptions {
  SimOptions sim;
  bool lock_unused_joints = true;   ///< joints outside the plan's groups and hands are locked
  double max_acceleration = 10.0;   ///< rad/s^2 (or m/s^2) for retiming; the URDF has none
  double arm_kp = 0.2;              ///< motor position gain (fraction of the error per step)
  /// Finger motor effort as a fraction of each finger joint's URDF effort limit (the rule above).
  double grip_effort_fraction = 0.25;
  /// > 0: this effort for every finger joint instead (N m revolute, N prismatic), capped at the
  /// joint's URDF effort.
  double grip_effort = 0.0;
  double squeeze_margin = 0.3;             ///< rad past the planned closed value (revolute fingers)
  /// m past the planned closed value (prismatic fingers): 1 cm asks the motor for
  /// kp * 0.01 m / dt = 2 m/s, ten times the fingers' speed, so it stays saturated at the grip
  /// effort while the object settles between the pads.
  double squeeze_margin_prismatic = 0.01;
  double settle_time = 0.5;         ///< s
  double lift_speed = 0.1;          ///< m/s, the issue's upper bound
  double lift_acceleration = 0.5;   ///< m/s^2
  double hold_time = 3.0;           ///< s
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
  double record_interval = 0.0;     ///< s between recorded frames (0: none)
  /// Called after every step with the simulation and the phase name (diagnostics, rendering).
  std::function<void(const Simulation&, const std::string&)> observer;
  // Verdict thresholds (issue 7).
  double min_rise_fraction = 0.9;
  double max_slip = 0.02;           ///< m
  double max_rotation_deg = 10.0;
};

/// A recorded instant, for rendering a replay.
struct LiftFrame {
  double t = 0.0;
  std::string phase;
  Eigen::VectorXd q;                ///< full measured configuration
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> X_W_bodies;  ///< dynamic environment bodies, scene order
};

struct LiftVerdict {
  bool held = false;
  std::string reason;         ///< "held", or why not ("object rose 0.001 m of 0.100 m", ...)
  std::string status = "ok";  ///< SimStatus of the run
  double rise_m = 0.0;        ///< object rise from the lift start to the end
  double slip_m = 0.0;        ///< max displacement relative to a hand during hold (+ shake), over the hands
  double rotation_deg = 0.0;  ///< max rotation relative to a hand during hold (+ shake), over the hands
  std::optional<double> drop_time_s;  ///< s after the lift start when the slip first exceeded max_slip
  double max_penetration_m = 0.0;
  double tracking_error_rad = 0.0;    ///< max |commanded - measured| of the arm joints, approach and lift
  double grip_force_n = 0.0;          ///< mean sum of hand -> object normal forces during the hold
  int hand_contacts = 0;              ///< hand-object contact points after settling
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double object_rest_s = 0.0;         ///< simulated time the object spent at rest (approach, rest_object)
  std::vector<std::pair<std::string, double>> phases;  ///< phase name -> start time (s)
  Eigen::Isometry3d final_object_pose = Eigen::Isometry3d::Identity();
  std::vector<LiftFrame> frames;
};

/// Runs the lift test (validates first, so it throws Error on bad input like the above).
LiftVerdict runLiftTest(const Scene& scene, const Plan& plan, const LiftTestOptions& options = {},
                        const std::string& where = "plan");

/// The verdict as a JSON object (the keys first; drop_time_s is null when nothing dropped).
std::string verdictToJson(const LiftVerdict& verdict, bool include_frames = false);

}  // namespace graspsim
