#pragma once
// Simulation: a Bullet btMultiBodyDynamicsWorld built from a Scene — the robot as a fixed-base
// btMultiBody from the same RobotModel the planner uses, the environment as static bodies (or
// free ones where the scene says `dynamic`), and the target object as a free rigid body. It
// owns the Bullet world; nothing else sees a Bullet type.
//
// World frame W = the scene's world (z up, SI units). Joint values use the model's q order.
//
// Modelling decisions (argued here once; the numbers are SimOptions defaults):
//  * Fixed time step 1 ms with 50 sequential-impulse iterations. The stack notes measured
//    finger grasps with this combination: hold slip 0.1-0.35 mm where 1/240 s gave 1.4-2.7 mm,
//    and 100 iterations at 1/240 s were not better. 1 kHz also resolves the fingers' 0.5 kg
//    links against 60-120 N m arm motors without stiffness trouble. No substeps.
//    Cost: the solver's rows are most of a replay. Bullet's joint motors and joint limits are
//    constraints between the multibody and itself, so each of their rows makes six passes over
//    the multibody's velocities per iteration (a dot product and two updates, for body A and
//    again for B) and one articulated-body pass in its setup. The simulator's JointMotor
//    (joint_motor.h), JointLimit (joint_limit.h) and MotorRowSolver (motor_row_solver.h) solve
//    the same rows with one pass, and take their responses to unit impulses from one inverse
//    joint-space inertia per step (joint_space_inertia.h). Object hulls with many vertices find
//    GJK's support points by walking their edges (hull_shape.h). Each part is tested against
//    the Bullet code it replaces (tests/physics/bullet_parts_test.cpp). Seed-104 drawer replay:
//    5.5x -> 9.8x real time (bench_sim median of 3, idle), the final cup pose within 1 mm; the
//    spray bottle's 3.9x -> 7.4x.
//    2 ms steps would halve the cost and kept the lift tests' verdicts (spray bottle held,
//    open, one finger, 20x heavier; wok held), with twice the tracking error (2 mrad) and
//    ~1.5x the hold slip: not taken, the notes' 1 ms stays.
//  * Double-precision Bullet (PkgConfig::BULLET64), damping 0 on the multibody (Bullet's
//    default is 0.04), no deactivation (canSleep false, DISABLE_DEACTIVATION on every free
//    body), restitution 0. Bullet's own sleeping is not used: its islands join the object with
//    any moving link whose compound's bounding box overlaps it (the hip link carries the head
//    and the locked arm: its box reaches the drawer), and the static robot base wakes it too.
//    restObject() is the explicit, geometric version (below). No process-wide Bullet global is changed: two Simulations in one
//    process do not influence each other.
//  * Links joined by fixed joints are merged into one rigid multibody link (masses, centres and
//    inertias combined, then diagonalised); movable joints outside `SimOptions::active_joints`
//    are locked the same way at their initial value. Every movable link must end up with mass
//    > 0 and inertia > 0 (a massless btMultiBody link silently does not move).
//  * One fixed-base btMultiBody per chain of free joints hanging from the locked base
//    (`SimOptions::split_chains`): a bimanual task with the hip locked has two, the arms with
//    their hands. With the base fixed their joint-space inertia is block-diagonal, so apart
//    they move as they do together, but each solver row (a contact, a motor) then reads and
//    updates the velocities of its own arm only: bench_sim's wok replay 2.6x -> 3.5x real time
//    (median of 3), the same verdicts (the notes have the figures). The runs are not identical: Bullet sweeps the
//    joints' rows in an order that depends on the islands, and 50 sweeps leave an
//    order-dependent residual of ~0.4 mrad (tests/physics/basic_physics_test.cpp). Robot
//    colliders never collide with each other (self-collision is off, below), across chains too.
//  * Joint limits are btMultiBodyJointLimitConstraints; actuators are btMultiBodyJointMotors,
//    whose bound is an impulse per step: maxImpulse = effort * dt (recomputed from the effort
//    in N m or N, so the effort means the same at any dt). A joint with effort 0 is limp.
//  * Friction: Bullet multiplies the two coefficients of a contact. Robot links get
//    `robot_friction` = 1, so a hand-object contact has exactly the object's scene μ (the
//    planner's μ); object-environment contacts get μ_object · μ_body.
//  * Soft-finger contacts for patch hands (hand description `contact_model: patch`, flat pads):
//    Bullet resolves a pad against a rim, an edge or a curved wall as one or two points, and
//    two point contacts cannot resist a torque about the line between them (the object swings
//    about it like a pendulum, undamped). A real pad touches over a small patch; for a disc of
//    radius a under uniform pressure the friction torque about the normal is at most
//    (2/3) μ a N. The contact links of such hands get Bullet's spinning friction (2/3) a; Bullet
//    combines spinning friction as s_A μ_B + s_B μ_A, and every other body has s = 0, so a pad
//    contact gets (2/3) a μ_object and nothing else changes. a = the hand's `patch_radius` = 5 mm,
//    a quarter of a 20 mm pad's width. Measured on panda_table_mug, seeds 1-20 planned, grip
//    17.5 N: 3 of 20 held with a = 0, 13 with 2.5 mm, 14 with 5 mm, 15 with 10 mm. Point-contact
//    hands (ARMAR-III's fingers) and all other links keep s = 0: Bullet's point contacts.
//  * The target object's collision shape is a compound of convex pieces of its sim_mesh
//    (convex_decomposition.h) so that hollow objects stay hollow; its mass is the scene's,
//    its inertia that of the mesh solid at uniform density, about the scene's centre of mass.
//  * Robot self-collision is off: the planner guarantees a collision-free path, the hand's
//    allowed pairs overlap by construction, and finger-finger contact would make a closing
//    hand jam rather than grasp.
//  * Numerical trouble (a non-finite value or a body faster than `max_speed`) stops the
//    simulation and becomes SimStatus, never an exception.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "dynamics/convex_decomposition.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "scene/scene.h"

namespace graspsim {

struct SimOptions {
  double time_step = 1e-3;       ///< s, fixed (see the file comment)
  int solver_iterations = 50;    ///< sequential-impulse iterations per step (setSolverIterations)
  double gravity = 9.81;         ///< m/s^2, along -z of the world
  double robot_friction = 1.0;   ///< μ of every robot link (product rule: contact μ = μ_other)
  double hull_margin = 5e-4;     ///< m, Bullet margin of object hulls (the hulls are shrunk by it first)
  /// m, restObject(): the object returns to the world when a moving shape's bounding box comes
  /// this close to its own. Bullet makes contact points from 2 cm on (its contact breaking
  /// threshold), so the object is back before any contact with it could form; a shape would
  /// have to move 2 cm in one 1 ms step (20 m/s) to arrive unseen.
  double rest_wake_distance = 0.02;
  double max_speed = 50.0;            ///< m/s of a free body; faster means the simulation blew up
  double max_angular_speed = 1000.0;  ///< rad/s (or m/s for prismatic joints) of a joint or a body's spin; a limp
                                      ///< finger whipping against its limit reaches ~60 rad/s, a blow-up 1e4+
  /// Movable joints (q indices) the multibody keeps free; the others are locked at their
  /// initial value. Empty: all movable joints are free.
  std::vector<int> active_joints;
  /// One btMultiBody per chain of free joints hanging from the locked base (both arms of a
  /// bimanual task with the hip locked: two), instead of one for the whole robot. The same
  /// dynamics (see the file comment), at about half the solver cost of a two-arm replay.
  bool split_chains = true;
  /// Initial configuration (model.nq() values); empty: the scene's q_start.
  Eigen::VectorXd q_initial;
  ConvexDecompositionOptions decomposition;
};

/// Outcome of the simulation so far.
enum class SimStatus {
  Ok,
  NonFinite,  ///< a joint value or a body pose became NaN or infinite
  Exploded,   ///< a body or joint moved faster than SimOptions::max_speed / max_angular_speed
};

/// "ok", "non-finite state", "exploded".
const char* toString(SimStatus status);

/// A contact touching the target object, as Bullet resolved it in the last step.
struct ObjectContact {
  int link = -1;        ///< robot link index (the first link of a merged group), or -1
  std::string body;     ///< environment body name, "" for robot links
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< on the object surface, world
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();  ///< object's outward normal, world (unit)
  double depth = 0.0;   ///< m, penetration (> 0) or gap (< 0)
  double normal_force = 0.0;  ///< N, impulse of the last step / dt
};

/// Joint positions and velocities and free-body states: enough to restart a simulation.
struct SimState {
  double time = 0.0;
  Eigen::VectorXd q, qdot;                      ///< full configuration (locked joints included)
  std::vector<Eigen::Isometry3d> X_W_free;      ///< object first, then the dynamic bodies
  std::vector<Eigen::Matrix<double, 6, 1>> V_W_free;  ///< [v; w] of each free body, world
};

/// Counters and running extremes, for verdicts and benchmarks.
struct SimStats {
  long steps = 0;
  double max_penetration = 0.0;  ///< m, deepest contact of any pair seen in any step
  int object_pieces = 0;         ///< convex pieces of the object's compound shape
  int multibody_links = 0;       ///< links of the btMultiBodies after merging and locking
  int multibodies = 0;           ///< btMultiBodies of the robot (SimOptions::split_chains)
  long object_resting_steps = 0; ///< steps the object spent at rest (restObject)
};

class Simulation {
 public:
  /// Builds the world. `model` must be the scene's robot model (scene.robot->model); both are
  /// read during construction only. Throws Error for input the simulator cannot model (a
  /// movable link without mass, an object mesh without volume, a size mismatch).
  Simulation(const Scene& scene, const RobotModel& model, const SimOptions& options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Actuates joint q_index: a motor drives it toward position q (rad or m) at velocity qdot,
  /// with at most `max_effort` (N m or N; the impulse bound is max_effort * dt). kp is the
  /// fraction of the position error corrected per step (Bullet's motor, see file comment).
  /// Locked joints ignore this; effort 0 makes the joint limp. Stays in force until changed.
  void setJointTarget(int q_index, double q, double qdot, double max_effort, double kp = 0.2);
  /// Limp joint: no motor at all (only its limits act).
  void setJointLimp(int q_index);

  /// One fixed step: apply the joint targets, step Bullet, check for bad values, record
  /// statistics. Returns the status; once it is not Ok further calls do nothing.
  SimStatus step();
  SimStatus status() const;
  /// Simulated time since construction (s).
  double time() const;
  double timeStep() const;

  /// Measured joint positions / velocities, full q order (locked joints at their fixed values).
  Eigen::VectorXd jointPositions() const;
  Eigen::VectorXd jointVelocities() const;
  /// True if the joint is free in the multibody (not locked).
  bool isActive(int q_index) const;
  /// Link poses of the measured configuration (forward kinematics of the model at
  /// jointPositions(); the multibody uses reduced coordinates, so this is where Bullet has them).
  RobotState robotState() const;
  /// World pose of a model frame (link or named frame, e.g. a GCP) at the measured configuration.
  Eigen::Isometry3d framePose(int frame) const;
  /// Pose of the target object frame (the frame of Scene::object.X_WO) in world.
  Eigen::Isometry3d objectPose() const;
  /// Linear and angular velocity of the object's centre of mass, world.
  Eigen::Matrix<double, 6, 1> objectVelocity() const;
  /// Pose of a dynamic environment body by its scene index (throws Error if it is not dynamic).
  Eigen::Isometry3d bodyPose(int body_index) const;
  /// Contacts of the object with anything, after the last step.
  std::vector<ObjectContact> objectContacts() const;

  /// Puts the target object to rest: its velocities become zero and it leaves the Bullet world,
  /// so it keeps its pose and costs nothing (a cup on a drawer bottom is ~40 contact points and
  /// as many convex-piece tests in every step). It comes back for good, with fresh contacts,
  /// as soon as the bounding box of a moving robot shape (one collision shape of a link, not
  /// the link's whole compound) or of a dynamic body comes within `rest_wake_distance` of its
  /// own. For an object lying still on its support before anything reaches it (the lift test's
  /// approach); the caller decides that it is still. Returns true if the object is at rest
  /// after the call: false once it has woken (it never rests again) or while something is near.
  /// While at rest objectContacts() is empty.
  bool restObject();
  /// True while the object is at rest (restObject, not yet woken).
  bool objectResting() const;
  /// True if any pair of bodies has a contact point closer than `within` (m; Bullet also keeps
  /// points up to 2 cm apart, which touch nothing yet), after the last step. False means the
  /// solver has only the joints' rows (motors, limits).
  bool anyContact(double within = 0.0) const;
  /// Sequential-impulse iterations from the next step on (SimOptions::solver_iterations at first).
  void setSolverIterations(int iterations);

  /// Sets the configuration of the free joints and zeroes all joint velocities (teleport; meant
  /// for set-up, before contacts form).
  void setConfiguration(const Eigen::VectorXd& q_full);
  /// Snapshot and restore. Restoring drops Bullet's contact caches, so a restored run matches an
  /// uninterrupted one only approximately (warm-starting differs), not bit for bit.
  SimState saveState() const;
  void restoreState(const SimState& state);

  const SimStats& stats() const;
  /// Self-check of the multibody against the model: the largest distance (m) between a
  /// multibody link's centre of mass as Bullet places it and where the model's forward
  /// kinematics at jointPositions() puts it. ~1e-15 when the conversion is right.
  double kinematicsMismatch() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim
