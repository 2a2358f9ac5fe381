#include "dynamics/lift_trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "control/cartesian.h"
#include "control/lift_motion.h"
#include "control/retime.h"
#include "core/arguments.h"
#include "core/error.h"
#include "core/math.h"
#include "grasp/lift_criterion.h"
#include "render/plan_overlays.h"
#include "robot/kinematics.h"

namespace graspsim {

namespace {

std::string fmt(double v) { return messageNumber(v); }

/// One finger joint's command.
struct FingerCommand {
  int q = -1;
  double open = 0.0;    ///< preshape value
  double closed = 0.0;  ///< planned closed value (contact)
  double target = 0.0;  ///< closed + squeeze margin
  double effort = 0.0;   ///< while closing to the contact
  double squeeze = 0.0;  ///< from the squeeze on
  bool limp = false;
};

}  // namespace

namespace {

/// One replay of a plan, phase by phase (lift_trial.h). The constructor does the set-up (retimed
/// paths, the union of arm joints, the finger commands, the simulation); run() reads as the
/// phases and ends with the verdict. Per-step bookkeeping (tracking, the observer, the object in the
/// hands, drop and fault detection) lives in advance(), so that every phase steps the same way.
class LiftTrial {
 public:
  LiftTrial(const Scene& scene, const Plan& plan, const LiftTestOptions& opt, const std::string& where);

  LiftVerdict run() {
    bool ok = approach();
    ok = ok && close();
    ok = ok && settle();
    ok = ok && lift();
    ok = ok && hold();
    if (opt_.shake) ok = ok && shake();
    return verdict();
  }

 private:
  const Joint& jointOf(int q) const { return model_.joints[model_.q_joints[q]]; }
  double vmaxOf(int q) const { return commandVelocityLimit(jointOf(q)); }
  double effortOf(int q) const { return jointOf(q).max_effort > 0 ? jointOf(q).max_effort : 100.0; }
  long steps(double duration) const { return static_cast<long>(std::ceil(duration / dt_ - 1e-9)); }

  void setUpArms(const std::string& where);
  void setUpFingers();
  std::vector<LiftHand> plannedHands(const std::string& where) const;
  GraspForceProblem forceProblem(const LiftCriterion& criterion, const std::vector<LiftHand>& hands) const;
  void balanceSqueeze(const GraspForceProblem& problem);
  /// At the lift start: each finger joint's squeeze plus its share of the load (phase 4).
  void loadTheGrip();

  bool approach();
  bool close();
  bool settle();
  bool lift();
  bool hold();
  bool holdSettled(const std::vector<Eigen::Isometry3d>& X_HO_window, double windows_left) const;
  bool shake();
  LiftVerdict verdict();

  void beginPhase(const std::string& name) {
    phase_ = name;
    v_.phases.emplace_back(name, sim_->time());
  }
  void commandArm() {
    for (int q : arm_q_) sim_->setJointTarget(q, q_cmd_[q], qd_cmd_[q], effortOf(q), opt_.arm_kp);
  }
  /// Fingers at fraction s in [0, 1] of their way between two of their values, moving at rate
  /// sdot (1/s). Limp fingers (OneFinger) go limp when the hand closes; during the approach they
  /// hold the open preshape like the others. Limp through the approach they swing with the arm's
  /// motion: on the spray bottle a limp thumb ended the 1.8 s approach anywhere from J0 = 1.6 rad
  /// to J1 = 3.07 rad (curled against its stop, where the index alone pinched the bottle against
  /// it), depending on sub-millimetre differences of the arm's path.
  void commandFingers(double FingerCommand::*from, double FingerCommand::*to, double s, double sdot) {
    for (const auto& c : fingers_) {
      if (c.limp && closing_) {
        sim_->setJointLimp(c.q);
        continue;
      }
      const double a = c.*from, b = c.*to;
      sim_->setJointTarget(c.q, a + s * (b - a), sdot * (b - a), squeezing_ ? c.squeeze : c.effort, 0.2);
    }
  }
  /// The finger targets move from one set of values to the other so that every joint arrives at
  /// the same time, the slowest at its velocity limit.
  bool ramp(double FingerCommand::*from, double FingerCommand::*to);
  /// The object in every hand's base frame now (one forward kinematics), as the pose of a frame
  /// fixed in the object at that hand's grasp centre (grasp_point_O_), so that its translation
  /// is how far the object's material at the grasp moved in the hand, not a point a lever arm
  /// away: the origin of the wok's mesh lies 0.2 m from either hand, where a 5 deg turn in the
  /// hands reads as 1.7 cm of slip. A bimanual grasp holds only if the object stays put
  /// relative to both hands.
  std::vector<Eigen::Isometry3d> objectInHands() const {
    const RobotState st = sim_->robotState();
    const Eigen::Isometry3d X_WO = sim_->objectPose();
    std::vector<Eigen::Isometry3d> out;
    for (std::size_t i = 0; i < hands_.size(); ++i)
      out.push_back(framePose(model_, st, hands_[i]->base_link).inverse() * X_WO * Eigen::Translation3d(grasp_point_O_[i]));
    return out;
  }
  /// Fixes grasp_point_O_: each hand's GCP now, in the object frame.
  void markGraspPoints() {
    const RobotState st = sim_->robotState();
    const Eigen::Isometry3d X_OW = sim_->objectPose().inverse();
    grasp_point_O_.clear();
    for (const HandSpec* h : hands_) grasp_point_O_.push_back(X_OW * framePose(model_, st, h->gcp_frame).translation());
  }
  /// One simulation step and its bookkeeping.
  bool advance();
  /// Moves the hands' GCPs to their lift-start poses plus `offset` through the Cartesian controller.
  void moveHands(const std::vector<Eigen::Vector3d>& offset, const Eigen::Vector3d& vel);
  /// The object's distance in each hand from its lift-start pose: the lift's largest
  /// (lift_slip_m), and the first time it exceeds max_slip (drop_time_s).
  void checkDrop() {
    const bool lifting = phase_ == "lift";
    for (std::size_t i = 0; i < X_HO_now_.size(); ++i) {
      const double moved = (X_HO_now_[i].translation() - X_HO_lift_[i].translation()).norm();
      if (lifting) v_.lift_slip_m = std::max(v_.lift_slip_m, moved);
      if (!v_.drop_time_s && moved > opt_.max_slip) {
        v_.drop_time_s = sim_->time() - t_lift0_;
        v_.rise_at_drop_m = sim_->objectPose().translation().z() - z_obj_lift0_;
      }
    }
  }
  /// How far (m) and how much (deg) the object moved in a hand from pose `from` to pose `to`.
  static std::pair<double, double> motionInHand(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) {
    return {(to.translation() - from.translation()).norm(),
            Eigen::AngleAxisd(from.linear().transpose() * to.linear()).angle() * 180.0 / M_PI};
  }
  void measureHold() {
    for (std::size_t i = 0; i < X_HO_now_.size(); ++i) {
      const auto [moved, turned] = motionInHand(X_HO_hold_[i], X_HO_now_[i]);
      v_.slip_m = std::max(v_.slip_m, moved);
      v_.rotation_deg = std::max(v_.rotation_deg, turned);
    }
  }

  const Scene& scene_;
  const Plan& plan_;
  const LiftTestOptions& opt_;
  const RobotModel& model_;
  const double dt_;
  Eigen::VectorXd lower_, upper_;

  std::vector<const HandSpec*> hands_;
  std::vector<JointGroup> groups_;
  std::vector<TimedPath> paths_;
  std::vector<int> arm_q_;
  JointGroup arm_group_;
  std::vector<FingerCommand> fingers_;
  std::set<int> hand_links_;
  Eigen::VectorXd q_cmd_, qd_cmd_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<CartesianController> ctl_;

  LiftVerdict v_;
  std::string phase_;
  bool closing_ = false;
  bool squeezing_ = false;
  bool track_ = true;
  bool measure_hands_ = false;  ///< from the lift on
  Eigen::Isometry3d X_WO_close_ = Eigen::Isometry3d::Identity();  ///< the object when the hand starts closing
  bool measure_closing_ = false;
  std::vector<Eigen::Isometry3d> X_HO_now_, X_HO_lift_, X_HO_hold_;
  std::vector<Eigen::Vector3d> grasp_point_O_;  ///< per hand, set at the lift start (objectInHands)
  std::vector<Eigen::Isometry3d> X_start_;  ///< the GCPs at the lift start
  double t_lift0_ = 0.0, z_obj_lift0_ = 0.0;
};

LiftTrial::LiftTrial(const Scene& scene, const Plan& plan, const LiftTestOptions& opt, const std::string& where)
    : scene_(scene), plan_(plan), opt_(opt), model_(scene.robot->model), dt_(opt.sim.time_step) {
  if (opt.grip_effort && !(std::isfinite(*opt.grip_effort) && *opt.grip_effort > 0.0))
    throw Error("grip_effort", "must be a finite number > 0, got " + fmt(*opt.grip_effort));
  validatePlanForScene(scene, plan, where);
  lower_ = model_.lowerLimits();
  upper_ = model_.upperLimits();
  q_cmd_ = scene.q_start;
  qd_cmd_ = Eigen::VectorXd::Zero(model_.nq());
  setUpArms(where);
  setUpFingers();
  v_.squeeze = toString(opt.squeeze);
  if (!(opt.squeeze_floor >= 0.0 && opt.squeeze_floor <= 1.0))
    throw Error("squeeze_floor", "must be in [0, 1], got " + fmt(opt.squeeze_floor));
  if (!(opt.load_coupling >= 0.0 && opt.load_coupling <= 10.0))
    throw Error("load_coupling", "must be in [0, 10], got " + fmt(opt.load_coupling));
  {
    // The lift criterion's margin of the planned contacts, whatever criterion planned them: the
    // prediction the replay then tests (LiftVerdict::planned_lift_margin), by the planner's own
    // rules. The squeeze balances every planned contact, pad side contacts too (the press rule
    // leaves those out of the prediction): they are where the fingers will touch.
    const std::vector<LiftHand> hands = plannedHands(where);
    const LiftCriterion planners(scene_);
    const GraspForceProblem planned = forceProblem(planners, hands);
    v_.planned_lift_margin = solveGraspForces(planned, planners.wrenches()).margin;
    // The vertical wrench alone (the weight and the lift's acceleration, times the safety
    // factor): the effort fraction at which the planned contacts hold it is the load's share of
    // the grip (LiftTestOptions::load_coupling); none when they cannot hold it within the grip.
    const double vertical = solveGraspForces(planned, {planners.wrenches().front()}).margin;
    v_.load_grip_fraction = vertical >= 1.0 ? 1.0 / vertical : 0.0;
    if (opt.squeeze == SqueezeMode::Balanced) {
      LiftCriterionOptions every_contact;
      every_contact.max_press_angle = std::numbers::pi;
      balanceSqueeze(forceProblem(LiftCriterion(scene_, every_contact), hands));
    }
  }
  SimOptions so = opt.sim;
  so.q_initial = q_cmd_;
  if (opt.lock_unused_joints) {
    so.active_joints = arm_q_;
    for (const auto& c : fingers_) so.active_joints.push_back(c.q);
  }
  sim_ = std::make_unique<Simulation>(scene, model_, so);
  // Until the lift starts (and for a replay that stops before it) the rise is measured from
  // where the object began.
  z_obj_lift0_ = sim_->objectPose().translation().z();
  for (const PlanArm& arm : plan.arms) v_.planned_contacts += static_cast<int>(arm.grasp.contacts.size());
  if (v_.planned_contacts == 0) v_.planned_contacts = static_cast<int>(plan.grasp.contacts.size());
}

void LiftTrial::setUpArms(const std::string& where) {
  std::set<int> arm_set;
  for (const PlanArm& arm : plan_.arms) {
    hands_.push_back(scene_.robot->findHand(arm.hand));
    groups_.push_back(makeJointGroup(model_, arm.group.empty() ? "plan" : arm.group, arm.joint_names, where));
    const JointGroup& g = groups_.back();
    paths_.push_back(retimePath(arm.pruned_path, liftVelocityLimits(model_, g),
                                Eigen::VectorXd::Constant(g.size(), opt_.max_acceleration)));
    g.scatter(arm.pruned_path.front(), q_cmd_);
    arm_set.insert(g.q_indices.begin(), g.q_indices.end());
  }
  arm_q_.assign(arm_set.begin(), arm_set.end());
  arm_group_.name = "lift";
  for (int q : arm_q_) {
    arm_group_.q_indices.push_back(q);
    arm_group_.joints.push_back(model_.q_joints[q]);
  }
}

void LiftTrial::setUpFingers() {
  for (std::size_t i = 0; i < hands_.size(); ++i) {
    const HandSpec& hand = *hands_[i];
    hand_links_.insert(hand.links.begin(), hand.links.end());
    // Open values: the start with the preshape applied, as the planner does.
    // The option wins; else the preshape the plan records; else the hand's first.
    std::string wanted = opt_.preshape;
    if (wanted.empty() && i < plan_.arms.size()) wanted = plan_.arms[i].grasp.preshape;
    const Preshape* pre = nullptr;
    for (const Preshape& p : hand.preshapes)
      if (wanted.empty() || p.name == wanted) {
        pre = &p;
        break;
      }
    if (!wanted.empty() && !pre) throw Error("preshape", "hand '" + hand.name + "' has no preshape '" + wanted + "'");
    if (pre)
      for (const auto& [qi, val] : pre->values) q_cmd_[qi] = val;
    const auto& values = closedFingerValues(plan_, i);
    for (std::size_t f = 0; f < hand.fingers.size(); ++f)
      for (const FingerJoint& fj : hand.fingers[f].joints) {
        FingerCommand c;
        c.q = fj.q_index;
        c.open = q_cmd_[c.q];
        const auto it = values.find(jointOf(c.q).name);
        const double closed = it != values.end() ? it->second : c.open;
        c.closed = std::clamp(closed, lower_[c.q], upper_[c.q]);
        const Joint& joint = jointOf(c.q);
        const double margin = joint.type == JointType::Prismatic ? opt_.squeeze_margin_prismatic : opt_.squeeze_margin;
        c.target = std::clamp(closed + margin * fj.direction, lower_[c.q], upper_[c.q]);
        // The grip: the hand description's (one grip model for the planner and the simulator),
        // or the option's override, which the motor cannot exceed.
        if (opt_.grip_effort) {
          if (!(joint.max_effort > 0))
            throw Error(model_.source, "joint " + joint.name + ": a finger joint needs an effort limit > 0 (<limit effort=...>) "
                                       "for the lift test's grip");
          c.effort = std::min(*opt_.grip_effort, joint.max_effort);
        } else if (fj.grip_effort) {
          c.effort = *fj.grip_effort;
        } else {
          throw Error(scene_.robot->hands_source, "hands." + hand.name + ": finger joint " + joint.name +
                                                      " has no grip_effort (nor has the hand); the lift test needs the grip (robots/README.md)");
        }
        if (opt_.mutation == HandMutation::Open) c.closed = c.target = c.open;
        if (opt_.mutation == HandMutation::OneFinger && static_cast<int>(f) != opt_.active_finger) c.limp = true;
        c.squeeze = c.effort;
        fingers_.push_back(c);
      }
  }
}

// The planned contacts of every hand at the planned grasp configuration, as the lift criterion
// takes them (grasp/lift_criterion.h).
std::vector<LiftHand> LiftTrial::plannedHands(const std::string& where) const {
  const Eigen::VectorXd q_grasp = render::planConfiguration(scene_, plan_, render::PlanState::Grasp, where);
  std::vector<LiftHand> hands;
  for (std::size_t i = 0; i < hands_.size(); ++i) {
    LiftHand& hand = hands.emplace_back(LiftHand{hands_[i], q_grasp, {}});
    for (const PlanContact& pc : plannedContacts(plan_, i)) {
      GraspContactPoint c;
      c.link = model_.findLink(pc.link);  // -1 (no finger chain: a palm) if the plan names none
      c.p_W = pc.p;
      c.n_W = pc.n;
      hand.contacts.push_back(c);
    }
  }
  return hands;
}

// The criterion's grasp force problem of those hands, within the efforts this replay closes
// with (the hand description's grip, or the override).
GraspForceProblem LiftTrial::forceProblem(const LiftCriterion& criterion, const std::vector<LiftHand>& hands) const {
  GraspForceProblem problem = criterion.problem(hands);
  for (ForceJoint& j : problem.joints)
    for (const FingerCommand& c : fingers_)
      if (jointOf(c.q).name == j.name) j.max_effort = c.effort;
  return problem;
}

// The balanced squeeze (lift_trial.h, phase 2). One hand only: the hands of a bimanual grasp
// press against each other through the object and the position-controlled arms hold them apart,
// so neither hand pushes the object away; balancing the union of both hands' contacts measured
// worse (lift_trial.h). The hand mutations of the negative tests keep the full grip: they ask
// whether a broken grasp can hold at all.
void LiftTrial::balanceSqueeze(const GraspForceProblem& problem) {
  if (opt_.mutation != HandMutation::None) return;
  if (hands_.size() > 1) {
    v_.squeeze = "saturated (bimanual)";
    return;
  }
  const SqueezeResult squeeze = balancedSqueeze(problem);
  if (!squeeze.found) {
    v_.squeeze = "saturated (no balanced squeeze for the planned contacts)";
    return;
  }
  std::map<std::string, double> torque;
  for (std::size_t j = 0; j < problem.joints.size(); ++j) torque[problem.joints[j].name] = squeeze.torques[j];
  for (FingerCommand& c : fingers_) {
    const auto it = torque.find(jointOf(c.q).name);
    c.squeeze = std::max(it != torque.end() ? it->second : 0.0, opt_.squeeze_floor * c.effort);
  }
}

// Grip-load coupling (lift_trial.h, phase 4): the squeeze balances the hand's forces among
// themselves and carries nothing; the lift puts the weight on the fingers, so each joint gets
// on top the effort fraction at which the planned contacts hold the lift's vertical wrench. A
// saturated squeeze is at the grip already.
void LiftTrial::loadTheGrip() {
  if (!(opt_.load_coupling > 0.0)) return;
  const double added = opt_.load_coupling * v_.load_grip_fraction;
  for (FingerCommand& c : fingers_) c.squeeze = std::min(c.effort, c.squeeze + added * c.effort);
  commandFingers(&FingerCommand::closed, &FingerCommand::target, 1.0, 0.0);
}

bool LiftTrial::advance() {
  const bool ok = sim_->step() == SimStatus::Ok;
  if (measure_hands_) X_HO_now_ = objectInHands();
  if (opt_.observer) opt_.observer(*sim_, phase_);
  if (track_) {
    const Eigen::VectorXd q = sim_->jointPositions();
    double e = 0.0;
    for (int qi : arm_q_) e = std::max(e, std::abs(q_cmd_[qi] - q[qi]));
    v_.tracking_error_rad = std::max(v_.tracking_error_rad, e);
    if (phase_ == "lift") v_.lift_tracking_error_rad = std::max(v_.lift_tracking_error_rad, e);
  }
  if (measure_closing_)
    v_.closing_displacement_m =
        std::max(v_.closing_displacement_m, (sim_->objectPose().translation() - X_WO_close_.translation()).norm());
  // In the hold the hand stands still and the object has come through the lift in it. Gravity
  // alone can then pull it out no faster than sqrt(2 g max_slip) (free fall over the slip that
  // counts as a drop: 0.63 m/s at 2 cm); twice that while it is still within max_slip of where
  // the lift found it is an impulse the contacts made up, a simulation fault rather than a drop.
  // Not in the lift: there a squeezed slippery object can really shoot out of the fingers.
  if (phase_ == "hold" && !v_.thrown_s && !v_.drop_time_s) {
    const double bound = 2.0 * std::sqrt(2.0 * 9.81 * opt_.max_slip);
    bool in_hand = true;
    for (std::size_t i = 0; i < X_HO_now_.size(); ++i)
      in_hand = in_hand && (X_HO_now_[i].translation() - X_HO_lift_[i].translation()).norm() <= opt_.max_slip;
    if (in_hand && sim_->objectVelocity().head<3>().norm() > bound) v_.thrown_s = sim_->time();
  }
  return ok;
}

// 1. Approach: track the retimed pruned paths; fingers open.
bool LiftTrial::approach() {
  beginPhase("approach");
  double t_approach = 0.0;
  for (const auto& p : paths_) t_approach = std::max(t_approach, p.duration());
  commandFingers(&FingerCommand::open, &FingerCommand::open, 0.0, 0.0);
  long still_steps = 0;
  auto restWhenStill = [&]() {
    if (!opt_.rest_object || sim_->objectResting()) return;
    const Eigen::Matrix<double, 6, 1> V = sim_->objectVelocity();
    const bool still = V.head<3>().norm() < opt_.rest_speed && V.tail<3>().norm() < opt_.rest_angular_speed;
    still_steps = still ? still_steps + 1 : 0;
    if (still_steps >= opt_.rest_steps) sim_->restObject();  // false (and nothing) once it woke
  };
  // Contact-free steps of the approach: fewer solver iterations (lift_trial.h).
  const bool reduce_iterations = opt_.approach_iterations > 0 && opt_.approach_iterations < opt_.sim.solver_iterations;
  bool ok = true;
  for (long k = 1; ok && k <= steps(t_approach); ++k) {
    const double t = k * dt_;
    for (std::size_t i = 0; i < paths_.size(); ++i) {
      Eigen::VectorXd q, qd;
      paths_[i].sample(t, q, qd);
      groups_[i].scatter(q, q_cmd_);
      groups_[i].scatter(qd, qd_cmd_);
    }
    commandArm();
    ok = advance();
    restWhenStill();
    // The next step's count. 1 mm: about the farthest a link moves in one step, so the full
    // count is back before the first touch.
    if (reduce_iterations)
      sim_->setSolverIterations(sim_->anyContact(1e-3) ? opt_.sim.solver_iterations : opt_.approach_iterations);
  }
  sim_->setSolverIterations(opt_.sim.solver_iterations);
  qd_cmd_.setZero();
  commandArm();
  return ok;
}

bool LiftTrial::ramp(double FingerCommand::*from, double FingerCommand::*to) {
  double t = 0.0;
  for (const auto& c : fingers_)
    if (!c.limp) t = std::max(t, std::abs(c.*to - c.*from) / vmaxOf(c.q));
  bool ok = true;
  for (long k = 1; ok && t > 0 && k <= steps(t); ++k) {
    const double s = std::min(1.0, k * dt_ / t);
    commandFingers(from, to, s, s < 1.0 ? 1.0 / t : 0.0);
    ok = advance();
  }
  commandFingers(from, to, 1.0, 0.0);
  return ok;
}

// 2. Close: to the planned closed values, every joint arriving at the same time (the contacts
//    form together, as planned, instead of the first finger pushing the object away), at the
//    full grip effort; then on by the squeeze margin, where the stalled motors saturate at their
//    squeeze efforts (balanced or the full grip, lift_trial.h).
bool LiftTrial::close() {
  beginPhase("close");
  closing_ = true;
  track_ = false;  // the arm holds still; contact forces on the hand are not tracking error
  X_WO_close_ = sim_->objectPose();
  measure_closing_ = true;
  if (!ramp(&FingerCommand::open, &FingerCommand::closed)) return false;
  squeezing_ = true;
  return ramp(&FingerCommand::closed, &FingerCommand::target);
}

// 3. Settle.
bool LiftTrial::settle() {
  beginPhase("settle");
  bool ok = true;
  for (long k = 1; ok && k <= steps(opt_.settle_time); ++k) ok = advance();
  measure_closing_ = false;
  for (const auto& c : sim_->objectContacts())
    if (c.link >= 0 && hand_links_.count(c.link)) ++v_.hand_contacts;
  return ok;
}

void LiftTrial::moveHands(const std::vector<Eigen::Vector3d>& offset, const Eigen::Vector3d& vel) {
  std::vector<Eigen::Isometry3d> X_des = X_start_;
  std::vector<Eigen::Vector3d> v_ff(X_start_.size(), vel);
  for (std::size_t i = 0; i < X_des.size(); ++i) X_des[i].translation() += offset[i];
  const Eigen::VectorXd qd = ctl_->step(X_des, v_ff, dt_);
  q_cmd_ = ctl_->command();
  qd_cmd_.setZero();
  arm_group_.scatter(qd, qd_cmd_);
  commandArm();
}

// 4. Lift: GCPs up along world z through damped least squares on the arm joints.
bool LiftTrial::lift() {
  beginPhase("lift");
  loadTheGrip();
  measure_hands_ = true;
  markGraspPoints();
  X_HO_now_ = objectInHands();
  track_ = true;
  std::vector<int> gcps;
  for (const HandSpec* h : hands_) gcps.push_back(h->gcp_frame);
  // The whole command is known before the lift starts (control/lift_motion.h): the same one the
  // planner checks its grasps' lifts with.
  LiftMotionOptions lo;
  lo.height = scene_.task.lift_height;
  lo.speed = opt_.lift_speed;
  lo.acceleration = opt_.lift_acceleration;
  lo.time_step = dt_;
  lo.finish_time = opt_.lift_finish_time;
  lo.finish_tolerance = opt_.lift_finish_tolerance;
  const LiftMotion motion = commandLift(model_, scene_.X_WR, arm_group_, gcps, q_cmd_, lo);
  X_start_ = motion.start_poses;
  z_obj_lift0_ = sim_->objectPose().translation().z();
  X_HO_lift_ = X_HO_now_;
  t_lift0_ = sim_->time();
  v_.lift_duration_s = motion.profile_duration;
  bool ok = true;
  double t_profile_end = sim_->time();
  for (std::size_t k = 0; ok && k < motion.q.size(); ++k) {
    q_cmd_ = motion.q[k];
    qd_cmd_.setZero();
    arm_group_.scatter(motion.qd[k], qd_cmd_);
    commandArm();
    ok = advance();
    checkDrop();
    if (static_cast<long>(k) + 1 <= motion.profile_steps) t_profile_end = sim_->time();
  }
  // The controller where the lift left it, for the shake.
  ctl_ = std::make_unique<CartesianController>(model_, scene_.X_WR, arm_group_, gcps, liftVelocityLimits(model_, arm_group_), q_cmd_);
  v_.lift_overrun_s = sim_->time() - t_profile_end;
  qd_cmd_.setZero();
  commandArm();
  // How far the hands themselves rose (the lowest of them): an arm that cannot carry the load
  // lags behind its command however well the grasp holds.
  // The commanded rise tells a controller that could not find the motion (joint limits, a
  // near-singular arm) from an arm that could not carry out its command.
  v_.hand_rise_m = v_.hand_rise_commanded_m = INFINITY;
  const std::vector<Eigen::Isometry3d> X_end = ctl_->framePoses();
  for (std::size_t i = 0; i < hands_.size(); ++i) {
    const double z0 = X_start_[i].translation().z();
    v_.hand_rise_m = std::min(v_.hand_rise_m, sim_->framePose(hands_[i]->gcp_frame).translation().z() - z0);
    v_.hand_rise_commanded_m = std::min(v_.hand_rise_commanded_m, X_end[i].translation().z() - z0);
  }
  return ok;
}

// 5. Hold: slip and rotation relative to the hand.
bool LiftTrial::hold() {
  beginPhase("hold");
  track_ = false;
  X_HO_hold_ = X_HO_now_;
  double grip_sum = 0.0;
  long grip_n = 0;
  bool ok = true;
  const long n = steps(opt_.hold_time);
  const bool may_end = opt_.end_hold_when_settled && !opt_.shake;
  const long window = std::max(1L, steps(opt_.settled_window));
  std::vector<Eigen::Isometry3d> X_HO_window = X_HO_now_;
  for (long k = 1; ok && k <= n; ++k) {
    ok = advance();
    checkDrop();
    measureHold();
    double f = 0.0;
    for (const auto& c : sim_->objectContacts())
      if (c.link >= 0 && hand_links_.count(c.link)) f += c.normal_force;
    grip_sum += f;
    ++grip_n;
    if (may_end && k % window == 0 && k < n) {
      if (holdSettled(X_HO_window, static_cast<double>(n - k) / static_cast<double>(window))) {
        v_.hold_skipped_s = static_cast<double>(n - k) * dt_;
        break;
      }
      X_HO_window = X_HO_now_;
    }
  }
  v_.grip_force_n = grip_n > 0 ? grip_sum / grip_n : 0.0;
  return ok;
}

// Phase 5's early end: dropped already (slipped by max_slip in the hold), or still in every hand
// over the last window and, creeping on at the window's bound for `windows_left` more windows,
// still within half of the verdict's slip and rotation bounds.
bool LiftTrial::holdSettled(const std::vector<Eigen::Isometry3d>& X_HO_window, double windows_left) const {
  if (v_.slip_m >= opt_.max_slip) return true;
  for (std::size_t i = 0; i < X_HO_now_.size(); ++i) {
    const auto [moved, turned] = motionInHand(X_HO_window[i], X_HO_now_[i]);
    if (moved >= opt_.settled_motion || turned >= opt_.settled_turn_deg) return false;
  }
  return v_.slip_m + windows_left * opt_.settled_motion < 0.5 * opt_.max_slip &&
         v_.rotation_deg + windows_left * opt_.settled_turn_deg < 0.5 * opt_.max_rotation_deg;
}

// 6. Shake: the hands oscillate along world x, y, then z.
bool LiftTrial::shake() {
  beginPhase("shake");
  const double period = 1.0 / opt_.shake_frequency;
  const double w = 2.0 * M_PI * opt_.shake_frequency;
  std::vector<Eigen::Vector3d> top(X_start_.size(), Eigen::Vector3d(0, 0, scene_.task.lift_height));
  bool ok = true;
  for (int axis = 0; ok && axis < 3; ++axis)
    for (long k = 1; ok && k <= steps(opt_.shake_cycles * period); ++k) {
      const double t = k * dt_;
      std::vector<Eigen::Vector3d> offset = top;
      for (auto& o : offset) o[axis] += opt_.shake_amplitude * std::sin(w * t);
      Eigen::Vector3d vel = Eigen::Vector3d::Zero();
      vel[axis] = opt_.shake_amplitude * w * std::cos(w * t);
      moveHands(offset, vel);
      ok = advance();
      checkDrop();
      measureHold();
    }
  return ok;
}

LiftVerdict LiftTrial::verdict() {
  LiftVerdict& v = v_;
  const double lift = scene_.task.lift_height;
  v.status = sim_->status();
  v.final_object_pose = sim_->objectPose();
  v.rise_m = v.final_object_pose.translation().z() - z_obj_lift0_;
  v.max_penetration_m = sim_->stats().max_penetration;
  v.sim_time_s = sim_->time();
  v.object_rest_s = static_cast<double>(sim_->stats().object_resting_steps) * dt_;
  const bool ok = sim_->status() == SimStatus::Ok;
  const bool rose = v.rise_m >= opt_.min_rise_fraction * lift;
  const bool still = v.slip_m < opt_.max_slip && v.rotation_deg < opt_.max_rotation_deg;
  v.held = ok && rose && still;
  classifyLiftOutcome(v, opt_, lift);
  return v;
}

}  // namespace

void classifyLiftOutcome(LiftVerdict& v, const LiftTestOptions& opt, double lift) {
  const std::string phase_now = v.phases.empty() ? "" : v.phases.back().first;
  // The phase running at time t (s of simulated time).
  auto phaseAt = [&](double t) {
    std::string name;
    for (const auto& [n, t0] : v.phases)
      if (t0 <= t + 1e-12) name = n;
    return name;
  };
  if (v.status != SimStatus::Ok) {
    v.failure = LiftFailure::SimulationFault;
    v.failed_phase = phase_now;
    v.reason = std::string("simulation fault: ") + toString(v.status) + " in the " + phase_now;
  } else if (v.max_penetration_m > opt.max_penetration) {
    v.failure = LiftFailure::SimulationFault;
    v.reason = "simulation fault: a contact penetrated " + fmt(v.max_penetration_m * 1e3) + " mm (bound " +
               fmt(opt.max_penetration * 1e3) + " mm)";
  } else if (v.thrown_s) {
    v.failure = LiftFailure::SimulationFault;
    v.failed_phase = phaseAt(*v.thrown_s);
    v.reason = "simulation fault: the object was thrown out of the hand in the " + v.failed_phase + " at t = " + fmt(*v.thrown_s) + " s";
  } else if (v.held) {
    v.failure = LiftFailure::None;
    v.reason = v.lift_slip_m > opt.max_slip ? "held, after moving " + fmt(v.lift_slip_m) + " m in the hand during the lift" : "held";
  } else if (v.closing_displacement_m > opt.max_slip) {
    v.failure = LiftFailure::PushedWhileClosing;
    v.failed_phase = "close";
    v.reason = "pushed " + fmt(v.closing_displacement_m) + " m while the hand closed";
  } else if (v.hand_rise_m < opt.min_rise_fraction * lift) {
    v.failure = LiftFailure::ArmCouldNotFollow;
    v.failed_phase = "lift";
    v.reason = "the hand rose only " + fmt(v.hand_rise_m) + " m of " + fmt(lift) + " m (commanded " +
               fmt(v.hand_rise_commanded_m) + " m, lift tracking error " + fmt(v.lift_tracking_error_rad) + " rad)";
  } else if (v.drop_time_s && *v.drop_time_s <= v.lift_duration_s) {
    // Left behind: the hand slid past the object before it had risen a tenth of the lift.
    const bool behind = v.rise_at_drop_m < 0.1 * lift;
    v.failure = behind ? LiftFailure::LeftBehind : LiftFailure::SlippedDuringLift;
    v.failed_phase = "lift";
    v.reason = std::string(behind ? "left behind at the lift start (it slid " : "slipped during the lift (it slid ") +
               fmt(opt.max_slip) + " m in the hand after rising " + fmt(v.rise_at_drop_m) + " m); object rose " + fmt(v.rise_m) +
               " m of " + fmt(lift) + " m";
  } else if (v.rise_m < opt.min_rise_fraction * lift) {
    v.failure = LiftFailure::SlippedDuringLift;
    v.failed_phase = "lift";
    v.reason = "object rose " + fmt(v.rise_m) + " m of " + fmt(lift) + " m";
  } else {
    const bool turned = v.slip_m < opt.max_slip;
    v.failure = turned ? LiftFailure::TurnedInHold : LiftFailure::SlippedInHold;
    v.failed_phase = phase_now;
    v.reason = "object moved " + fmt(v.slip_m) + " m / turned " + fmt(v.rotation_deg) + " deg in the hand during the " + phase_now;
  }
}

const char* toString(LiftFailure f) {
  switch (f) {
    case LiftFailure::None: return "none";
    case LiftFailure::SimulationFault: return "simulation_fault";
    case LiftFailure::PushedWhileClosing: return "pushed_while_closing";
    case LiftFailure::ArmCouldNotFollow: return "arm_could_not_follow";
    case LiftFailure::LeftBehind: return "left_behind";
    case LiftFailure::SlippedDuringLift: return "slipped_during_lift";
    case LiftFailure::SlippedInHold: return "slipped_in_hold";
    case LiftFailure::TurnedInHold: return "turned_in_hold";
  }
  return "?";
}

void checkLiftTestArguments(const LiftTestOptions& o) {
  // NaN fails the comparison too: a grip must be a finite positive number.
  if (o.grip_effort && !(std::isfinite(*o.grip_effort) && *o.grip_effort > 0.0))
    throw Error("--grip-effort", "must be a finite number > 0");
  requireSeconds("--hold", o.hold_time, kMaxSimulatedSeconds);
  // Bullet's contacts need a step well below the fingers' contact time scale; 10 ms is where
  // the finger contacts of the test scenes stop resolving, 10 us makes a replay take hours.
  if (!(o.sim.time_step >= 1e-5 && o.sim.time_step <= 1e-2)) throw Error("--dt", "must be within [1e-5, 0.01] s");
  if (!(o.load_coupling >= 0.0 && o.load_coupling <= 10.0)) throw Error("--load-coupling", "must be within [0, 10]");
}

LiftVerdict runLiftTest(const Scene& scene, const Plan& plan, const LiftTestOptions& opt, const std::string& where) {
  const auto wall_start = std::chrono::steady_clock::now();
  LiftVerdict v = LiftTrial(scene, plan, opt, where).run();
  v.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return v;
}

const char* toString(SqueezeMode mode) {
  switch (mode) {
    case SqueezeMode::Balanced: return "balanced";
    case SqueezeMode::Saturated: return "saturated";
  }
  return "?";
}

SqueezeMode squeezeModeFromName(const std::string& name, const std::string& where) {
  for (SqueezeMode m : {SqueezeMode::Balanced, SqueezeMode::Saturated})
    if (name == toString(m)) return m;
  throw Error(where, "unknown squeeze '" + name + "' (expected balanced or saturated)");
}

const char* toString(Robustness r) {
  switch (r) {
    case Robustness::Held: return "held";
    case Robustness::Marginal: return "marginal";
    case Robustness::Dropped: return "dropped";
  }
  return "?";
}

RobustnessVerdict judgeRobustness(const Scene& scene, const Plan& plan, const LiftTestOptions& options, const std::string& where) {
  RobustnessVerdict out;
  out.variants.emplace_back("nominal", runLiftTest(scene, plan, options, where));
  LiftTestOptions quiet = options;  // the observer (a recorder, say) is the nominal replay's
  quiet.observer = nullptr;
  for (const double f : {0.8, 1.2}) {
    Scene s = scene;
    s.object.friction *= f;
    out.variants.emplace_back(f < 1 ? "mu x0.8" : "mu x1.2", runLiftTest(s, plan, quiet, where));
  }
  LiftTestOptions fine = quiet;
  fine.sim.time_step *= 0.5;
  out.variants.emplace_back("dt / 2", runLiftTest(scene, plan, fine, where));
  int held = 0;
  for (const auto& [name, v] : out.variants) held += v.held ? 1 : 0;
  out.robustness = held == static_cast<int>(out.variants.size()) ? Robustness::Held
                   : held == 0                                   ? Robustness::Dropped
                                                                 : Robustness::Marginal;
  return out;
}

std::string robustnessToJson(const RobustnessVerdict& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(verdictToJson(r.variants.front().second));
  nlohmann::ordered_json out;
  out["verdict"] = toString(r.robustness);
  for (const auto& [name, v] : r.variants)
    out["variants"].push_back({{"variant", name}, {"held", v.held}, {"failure", toString(v.failure)}, {"reason", v.reason}});
  j["robustness"] = out;
  return j.dump(1);
}

std::string verdictToJson(const LiftVerdict& v) {
  const auto orNull = [](const std::optional<double>& x) { return x ? nlohmann::ordered_json(*x) : nlohmann::ordered_json(nullptr); };
  nlohmann::ordered_json j;
  j["held"] = v.held;
  j["rise_m"] = v.rise_m;
  j["slip_m"] = v.slip_m;
  j["rotation_deg"] = v.rotation_deg;
  j["drop_time_s"] = orNull(v.drop_time_s);
  j["max_penetration_m"] = v.max_penetration_m;
  j["tracking_error_rad"] = v.tracking_error_rad;
  j["sim_time_s"] = v.sim_time_s;
  j["wall_time_s"] = v.wall_time_s;
  j["object_rest_s"] = v.object_rest_s;
  j["reason"] = v.reason;
  j["status"] = toString(v.status);
  j["grip_force_n"] = v.grip_force_n;
  j["hand_contacts"] = v.hand_contacts;
  j["failure"] = toString(v.failure);
  j["failed_phase"] = v.failed_phase;
  j["planned_contacts"] = v.planned_contacts;
  j["closing_displacement_m"] = v.closing_displacement_m;
  j["lift_overrun_s"] = v.lift_overrun_s;
  j["hold_skipped_s"] = v.hold_skipped_s;
  j["squeeze"] = v.squeeze;
  j["planned_lift_margin"] = orNull(v.planned_lift_margin);
  j["hand_rise_m"] = v.hand_rise_m;
  j["hand_rise_commanded_m"] = v.hand_rise_commanded_m;
  j["lift_tracking_error_rad"] = v.lift_tracking_error_rad;
  j["rise_at_drop_m"] = v.rise_at_drop_m;
  j["lift_slip_m"] = v.lift_slip_m;
  j["load_grip_fraction"] = v.load_grip_fraction;
  j["thrown_s"] = orNull(v.thrown_s);
  nlohmann::ordered_json phases = nlohmann::ordered_json::object();
  for (const auto& [name, t] : v.phases) phases[name] = t;
  j["phases_s"] = phases;
  const Eigen::Isometry3d& X = v.final_object_pose;
  const Eigen::Vector4d q = quaternionWxyz(X.linear());
  j["final_object_pose"] = {{"position", {X.translation().x(), X.translation().y(), X.translation().z()}},
                            {"quaternion_wxyz", {q[0], q[1], q[2], q[3]}}};
  return j.dump(1);
}

}  // namespace graspsim
