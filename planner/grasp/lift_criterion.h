#pragma once
// The lift criterion: does a closed hand hold the object when it is lifted? It asks the grasp
// force LP (grasp_force_lp.h) whether the finger joints, each pressing with at most its grip
// effort from the hand description (robots/README.md, "Grip"; the same numbers the lift test
// drives its finger motors with), can balance every wrench of a lift wrench set with contact
// forces inside the (discounted) friction cones. The result is the lift margin: the largest
// factor by which the whole set could grow and still be held; >= 1 holds every wrench.
//
// Force closure (the paper's criterion, grasp_evaluation.h) asks whether the contacts could
// resist every wrench with unbounded forces; the lift criterion asks whether they resist the
// ones a lift brings with the forces the fingers have. Neither implies the other: a pinch on a
// wall with a thumb hooked over a rim is not force closure but holds a cup, and a force-closure
// grasp whose fingers cannot press hard enough along the right directions drops it.
//
// The wrench set (SI, object frame O, torques about the centre of mass; the object at its pose
// in the scene, where the grasp is planned), 1 + tilt_directions wrenches:
// - the weight during the lift: F = -M u, M = m (g + a_lift) * safety_factor, u the world's up
//   direction in O, a_lift the lift test's acceleration (LiftTestOptions::lift_acceleration,
//   0.5 m/s^2; the planner cannot include the simulator, so a test checks the two defaults agree);
// - the same load tilted by tilt_deg (30 deg) from -u toward tilt_directions (6) azimuths, 60 deg
//   apart, the first toward the object's x axis projected on the horizontal plane (any
//   horizontal direction if x is vertical). They stand for the hand's orientation not being held
//   exactly while the arm lifts and carries, and for horizontal accelerations: a 30 deg tilt of
//   the load is what a horizontal acceleration of g tan 30 deg = 5.7 m/s^2 does, four times the
//   lift test's shake peak of 1.3 m/s^2. Six azimuths leave no horizontal direction more than 30 deg from the
//   nearest, so no grasp passes that only holds against one side.
// - safety_factor 1.5: humans lift with a grip 1.2-1.4 times the one at which the object would
//   slip (Johansson and Westling 1984); the planning mu is already discounted (friction_margin
//   0.8), so 1.5 covers what else the model leaves out: the contact points moving as the squeeze
//   settles, the dynamic peaks of the lift controller beyond a_lift, and part of the finger
//   links' own weight on their motors. Only part: ARMAR-III's finger links weigh 0.5 kg each,
//   which can take up to ~0.14 N m of a distal joint's 0.6 N m and ~0.4 N m of a proximal
//   joint's 1.0 N m, depending on the finger's pose (not modelled; see grasp_force_lp.h).
//
// The press rule, for hands whose contacts are patches (flat pads, contact_model: patch): a
// contact on a finger link enters the LP only where the finger's closing motion at the contact
// (every joint of its chain closing at unit rate) lies within max_press_angle (60 deg) of the
// inward normal. The LP prices a contact's normal force by the joint torque J^T f it costs; a
// contact the finger closes past sideways (a pad's side or tip face resting on a rim or hooked
// under a handle, a link's flank) costs next to none, so the LP had it press as hard as it
// liked, with the friction that brings. Its force would come from the finger's structure pushed
// sideways, which only the arm could do, and the lift test's arm holds its position instead:
// in the simulator those contacts carried nothing. Measured by rescoring planned mug grasps
// whose lift tests are known (with contact_patch.h's tangent rule): of 112, without the rule 40
// accepted and 37 held; with it (45 or 60 deg alike) 35 accepted, all held. Of a later 252
// (the first set and the plans of this rule's own runs): 123 accepted, 118 held (96 %); letting
// a pad's tip hooked under the handle count as well (the lift pressing into it, within the
// friction angle of vertical) accepted 129, 120 held (93 %): the mug turned off such hooks.
// Palm contacts (no finger joint) are not concerned: the fingers' squeeze presses the object
// into the palm, and the lift lifts it.
// Point-contact hands are not either: their one contact per link is the link's closest point,
// and their fingers wrap, so the others' squeeze presses the object against a link's flank. The
// rule measured wrong there: on sideboard_wok it gave 6 of 6 planned grasps that held in the lift
// test a margin below 1 (0 for four of them), and the held rate of seeds 1-10 fell 10 -> 7.
// The lift test's balanced squeeze uses every planned contact (lift_trial.cpp).
//
// Measured (tools/plan-and-verify, 10 s time-out, the hand description's grips; the drawer in its
// first version, before the counter moved back): planned and held in the lift test, force closure
// -> lift criterion: compare_free seeds 1-30 21/30 -> 26/30, reference_can 21/30 -> 29/30 (median
// planning time 0.1 -> 0.4 s: more grasps are scored before one passes); compare_obstacle seeds
// 1-10 5/10 -> 3/10 (fewer grasps pass within the time-out; all three held); kitchen_drawer_cup
// seeds 1-10 0/10 either way. Of the 60 force-closure grasps on compare_free and reference_can, 42
// held; 10 had a lift margin >= 1 and 9 of those held, 17 of the 18 that dropped had a margin < 1
// (median margin of the held ones 0.36, of the dropped 0.04): the criterion is conservative, and
// what it accepts holds.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <numbers>
#include <vector>

#include "grasp/grasp_force_lp.h"
#include "grasp/hand_closing.h"
#include "scene/scene.h"

namespace graspsim {

struct LiftCriterionOptions {
  double friction_margin = 0.8;     ///< planning mu = scene mu times this, in (0, 1]
  int cone_sides = 8;               ///< pyramid edges m (inscribed: conservative)
  double safety_factor = 1.5;       ///< on the lifted weight, >= 1 (see the header comment)
  double lift_acceleration = 0.5;   ///< m/s^2, the lift test's (LiftTestOptions::lift_acceleration)
  double gravity = 9.81;            ///< m/s^2 (SimOptions::gravity)
  double tilt_deg = 30.0;           ///< tilt of the extra wrenches from the vertical, [0, 90)
  int tilt_directions = 6;          ///< azimuths of the tilted wrenches (0: only the vertical one)
  TorqueBound torque_bound = TorqueBound::kClosingOnly;
  double min_margin = 1.0;          ///< a grasp is accepted iff its lift margin >= this
  /// rad (60 deg): a pad contact whose inward normal is farther than this from the way its
  /// finger closes is a side contact and left out (the press rule, header comment); pi keeps
  /// every contact.
  double max_press_angle = std::numbers::pi / 3;
};

/// Throws Error("lift criterion", "<field>: ...") for an option out of range.
void validateLiftCriterionOptions(const LiftCriterionOptions& options);

/// The wrench set of the header comment: external loads on an object of `mass` [kg], frame O,
/// with `up_O` the world's up direction in O (unit) and `x_O` the azimuth reference (projected on
/// the plane normal to up_O; any vector not parallel to up_O).
std::vector<Wrench> liftWrenchSet(double mass, const Eigen::Vector3d& up_O, const Eigen::Vector3d& x_O,
                                  const LiftCriterionOptions& options);

struct LiftScore {
  double margin = 0.0;           ///< min over the wrench set (0: some wrench cannot be held at any grip)
  int worst = -1;                ///< the wrench with the smallest margin (0 = the vertical one)
  std::vector<double> margins;   ///< per wrench
  int contacts = 0;              ///< in the LP
  int side_contacts = 0;         ///< left out by the press rule
  int joints = 0;                ///< finger joints that carry at least one contact
  int palm_contacts = 0;         ///< contacts on links no finger joint moves (no torque limit)
  bool accepted = false;         ///< margin >= min_margin
};

/// One hand's part of a grasp: its contacts (world frame, made by its links) at its full
/// closed configuration (in a bimanual grasp each arm's own: the arms were planned apart).
struct LiftHand {
  const HandSpec* hand = nullptr;
  Eigen::VectorXd q;
  std::vector<GraspContactPoint> contacts;
};

class LiftCriterion {
 public:
  /// Throws Error naming the scene or the hand description when the object has no mass > 0 or a
  /// finger joint of a task hand has no grip_effort.
  LiftCriterion(const Scene& scene, const LiftCriterionOptions& options = {});

  /// The LP of one or two hands' contacts (a bimanual grasp: the union, each finger within its
  /// own limits). Each contact's link decides its finger chain: the joints of its hand's fingers
  /// that move the link (none for a palm link: no torque limit).
  GraspForceProblem problem(const std::vector<LiftHand>& hands) const;
  LiftScore score(const std::vector<LiftHand>& hands) const;
  /// One hand.
  LiftScore score(const HandSpec& hand, const Eigen::VectorXd& q_full, const std::vector<GraspContactPoint>& contacts) const {
    return score({LiftHand{&hand, q_full, contacts}});
  }

  const std::vector<Wrench>& wrenches() const { return wrenches_; }
  const LiftCriterionOptions& options() const { return options_; }

 private:
  std::shared_ptr<const Robot> robot_;
  Eigen::Isometry3d X_WR_, X_OW_;
  Eigen::Vector3d com_O_;
  FrictionPyramid pyramid_;  ///< the planning mu
  LiftCriterionOptions options_;
  std::vector<Wrench> wrenches_;
};

}  // namespace graspsim
