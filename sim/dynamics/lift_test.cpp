#include "dynamics/lift_test.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "control/cartesian.h"
#include "control/retime.h"
#include "core/error.h"
#include "core/math.h"
#include "robot/kinematics.h"

namespace graspsim {

namespace {

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// The closed finger values of arm i: its own grasp, else the plan's combined one.
const std::map<std::string, double>& fingerValuesOf(const Plan& plan, std::size_t i) {
  const auto& own = plan.arms[i].grasp.hand_joint_values;
  return own.empty() ? plan.grasp.hand_joint_values : own;
}

/// One finger joint's command.
struct FingerCommand {
  int q = -1;
  double open = 0.0;    ///< preshape value
  double closed = 0.0;  ///< planned closed value (contact)
  double target = 0.0;  ///< closed + squeeze margin
  double effort = 0.0;
  bool limp = false;
};

}  // namespace

LiftVerdict runLiftTest(const Scene& scene, const Plan& plan, const LiftTestOptions& opt, const std::string& where) {
  const auto wall_start = std::chrono::steady_clock::now();
  validatePlanForScene(scene, plan, where);
  const Robot& robot = *scene.robot;
  const RobotModel& model = robot.model;
  const double dt = opt.sim.time_step;
  const Eigen::VectorXd lower = model.lowerLimits(), upper = model.upperLimits();
  auto jointOf = [&](int q) -> const Joint& { return model.joints[model.q_joints[q]]; };
  auto vmaxOf = [&](int q) { return jointOf(q).max_velocity > 0 ? jointOf(q).max_velocity : 1.0; };
  auto effortOf = [&](int q) { return jointOf(q).max_effort > 0 ? jointOf(q).max_effort : 100.0; };

  // --- Set-up: retimed paths, the union of arm joints, finger commands. ---------------------
  Eigen::VectorXd q_cmd = scene.q_start;
  std::vector<const HandSpec*> hands;
  std::vector<JointGroup> groups;
  std::vector<TimedPath> paths;
  std::set<int> arm_set;
  for (const PlanArm& arm : plan.arms) {
    hands.push_back(robot.findHand(arm.hand));
    groups.push_back(makeJointGroup(model, arm.group.empty() ? "plan" : arm.group, arm.joint_names, where));
    const JointGroup& g = groups.back();
    Eigen::VectorXd vmax(g.size()), amax = Eigen::VectorXd::Constant(g.size(), opt.max_acceleration);
    for (int c = 0; c < g.size(); ++c) vmax[c] = vmaxOf(g.q_indices[c]);
    paths.push_back(retimePath(arm.pruned_path, vmax, amax));
    g.scatter(arm.pruned_path.front(), q_cmd);
    arm_set.insert(g.q_indices.begin(), g.q_indices.end());
  }
  const std::vector<int> arm_q(arm_set.begin(), arm_set.end());
  JointGroup arm_group;
  arm_group.name = "lift";
  for (int q : arm_q) {
    arm_group.q_indices.push_back(q);
    arm_group.joints.push_back(model.q_joints[q]);
  }

  std::vector<FingerCommand> fingers;
  std::set<int> hand_links;
  for (std::size_t i = 0; i < hands.size(); ++i) {
    const HandSpec& hand = *hands[i];
    hand_links.insert(hand.links.begin(), hand.links.end());
    // Open values: the start with the preshape applied, as the planner does.
    // The option wins; else the preshape the plan records; else the hand's first.
    std::string wanted = opt.preshape;
    if (wanted.empty() && i < plan.arms.size()) wanted = plan.arms[i].grasp.preshape;
    const Preshape* pre = nullptr;
    for (const Preshape& p : hand.preshapes)
      if (wanted.empty() || p.name == wanted) {
        pre = &p;
        break;
      }
    if (!wanted.empty() && !pre) throw Error("preshape", "hand '" + hand.name + "' has no preshape '" + wanted + "'");
    if (pre)
      for (const auto& [qi, val] : pre->values) q_cmd[qi] = val;
    const auto& values = fingerValuesOf(plan, i);
    for (std::size_t f = 0; f < hand.fingers.size(); ++f)
      for (const FingerJoint& fj : hand.fingers[f].joints) {
        FingerCommand c;
        c.q = fj.q_index;
        c.open = q_cmd[c.q];
        const auto it = values.find(jointOf(c.q).name);
        const double closed = it != values.end() ? it->second : c.open;
        c.closed = std::clamp(closed, lower[c.q], upper[c.q]);
        const Joint& joint = jointOf(c.q);
        const double margin = joint.type == JointType::Prismatic ? opt.squeeze_margin_prismatic : opt.squeeze_margin;
        c.target = std::clamp(closed + margin * fj.direction, lower[c.q], upper[c.q]);
        if (!(joint.max_effort > 0))
          throw Error(model.source, "joint " + joint.name + ": a finger joint needs an effort limit > 0 (<limit effort=...>) "
                                    "for the lift test's grip");
        c.effort = opt.grip_effort > 0 ? std::min(opt.grip_effort, joint.max_effort) : opt.grip_effort_fraction * joint.max_effort;
        if (opt.mutation == HandMutation::Open) c.closed = c.target = c.open;
        if (opt.mutation == HandMutation::OneFinger && static_cast<int>(f) != opt.active_finger) c.limp = true;
        fingers.push_back(c);
      }
  }

  SimOptions so = opt.sim;
  so.q_initial = q_cmd;
  if (opt.lock_unused_joints) {
    so.active_joints = arm_q;
    for (const auto& c : fingers) so.active_joints.push_back(c.q);
  }
  Simulation sim(scene, model, so);

  // --- Helpers: actuation, bookkeeping. -------------------------------------------------------
  LiftVerdict v;
  Eigen::VectorXd qd_cmd = Eigen::VectorXd::Zero(model.nq());
  auto commandArm = [&]() {
    for (int q : arm_q) sim.setJointTarget(q, q_cmd[q], qd_cmd[q], effortOf(q), opt.arm_kp);
  };
  // Fingers at fraction s in [0, 1] of their way between two of their values, moving at rate
  // sdot (1/s).
  // Limp fingers (OneFinger) go limp when the hand closes; during the approach they hold the
  // open preshape like the others. Limp through the approach they swing with the arm's motion:
  // on the spray bottle a limp thumb ended the 1.8 s approach anywhere from J0 = 1.6 rad to
  // J1 = 3.07 rad (curled against its stop, where the index alone pinched the bottle against
  // it), depending on sub-millimetre differences of the arm's path.
  bool closing = false;
  auto commandFingers = [&](double FingerCommand::*from, double FingerCommand::*to, double s, double sdot) {
    for (const auto& c : fingers) {
      if (c.limp && closing) {
        sim.setJointLimp(c.q);
        continue;
      }
      const double a = c.*from, b = c.*to;
      sim.setJointTarget(c.q, a + s * (b - a), sdot * (b - a), c.effort, 0.2);
    }
  };
  double next_record = 0.0;
  std::string phase;
  auto beginPhase = [&](const std::string& name) {
    phase = name;
    v.phases.emplace_back(name, sim.time());
  };
  bool track = true;
  // The object in every hand's base frame after the latest step, once per step (one forward
  // kinematics; the drop check and the hold measurement both read it). A bimanual grasp holds
  // only if the object stays put relative to both hands.
  auto objectInHands = [&]() {
    const RobotState st = sim.robotState();
    const Eigen::Isometry3d X_WO = sim.objectPose();
    std::vector<Eigen::Isometry3d> out;
    for (const HandSpec* h : hands) out.push_back(framePose(model, st, h->base_link).inverse() * X_WO);
    return out;
  };
  std::vector<Eigen::Isometry3d> X_HO_now;
  bool measure_hands = false;  // from the lift on
  auto advance = [&]() {
    const bool ok = sim.step() == SimStatus::Ok;
    if (measure_hands) X_HO_now = objectInHands();
    if (opt.observer) opt.observer(sim, phase);
    if (track) {
      const Eigen::VectorXd q = sim.jointPositions();
      for (int qi : arm_q) v.tracking_error_rad = std::max(v.tracking_error_rad, std::abs(q_cmd[qi] - q[qi]));
    }
    if (opt.record_interval > 0 && sim.time() + 1e-9 >= next_record) {
      LiftFrame f;
      f.t = sim.time();
      f.phase = phase;
      f.q = sim.jointPositions();
      f.X_WO = sim.objectPose();
      for (std::size_t b = 0; b < scene.environment.size(); ++b)
        if (scene.environment[b].dynamic) f.X_W_bodies.push_back(sim.bodyPose(static_cast<int>(b)));
      v.frames.push_back(std::move(f));
      next_record += opt.record_interval;
    }
    return ok;
  };
  auto steps = [&](double duration) { return static_cast<long>(std::ceil(duration / dt - 1e-9)); };

  bool ok = true;
  // --- 1. Approach: track the retimed pruned paths; fingers open. -----------------------------
  beginPhase("approach");
  double t_approach = 0.0;
  for (const auto& p : paths) t_approach = std::max(t_approach, p.duration());
  commandFingers(&FingerCommand::open, &FingerCommand::open, 0.0, 0.0);
  long still_steps = 0;
  auto restWhenStill = [&]() {
    if (!opt.rest_object || sim.objectResting()) return;
    const Eigen::Matrix<double, 6, 1> V = sim.objectVelocity();
    const bool still = V.head<3>().norm() < opt.rest_speed && V.tail<3>().norm() < opt.rest_angular_speed;
    still_steps = still ? still_steps + 1 : 0;
    if (still_steps >= opt.rest_steps) sim.restObject();  // false (and nothing) once it woke
  };
  // Contact-free steps of the approach: fewer solver iterations (lift_test.h).
  const bool reduce_iterations = opt.approach_iterations > 0 && opt.approach_iterations < opt.sim.solver_iterations;
  for (long k = 1; ok && k <= steps(t_approach); ++k) {
    const double t = k * dt;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      Eigen::VectorXd q, qd;
      paths[i].sample(t, q, qd);
      groups[i].scatter(q, q_cmd);
      groups[i].scatter(qd, qd_cmd);
    }
    commandArm();
    ok = advance();
    restWhenStill();
    // The next step's count. 1 mm: about the farthest a link moves in one step, so the full
    // count is back before the first touch.
    if (reduce_iterations)
      sim.setSolverIterations(sim.anyContact(1e-3) ? opt.sim.solver_iterations : opt.approach_iterations);
  }
  sim.setSolverIterations(opt.sim.solver_iterations);
  qd_cmd.setZero();
  commandArm();

  // --- 2. Close: the finger targets move from the preshape to the planned closed values so that
  //    every joint arrives at the same time (the contacts form together, as planned, instead
  //    of the first finger pushing the object away), the slowest at its velocity limit; then on
  //    by the squeeze margin, where the stalled motors saturate at the grip torque. ------------
  beginPhase("close");
  closing = true;
  track = false;  // the arm holds still; contact forces on the hand are not tracking error
  auto ramp = [&](double FingerCommand::*from, double FingerCommand::*to) {
    double t = 0.0;
    for (const auto& c : fingers)
      if (!c.limp) t = std::max(t, std::abs(c.*to - c.*from) / vmaxOf(c.q));
    for (long k = 1; ok && t > 0 && k <= steps(t); ++k) {
      const double s = std::min(1.0, k * dt / t);
      commandFingers(from, to, s, s < 1.0 ? 1.0 / t : 0.0);
      ok = advance();
    }
    commandFingers(from, to, 1.0, 0.0);
  };
  ramp(&FingerCommand::open, &FingerCommand::closed);
  ramp(&FingerCommand::closed, &FingerCommand::target);

  // --- 3. Settle. ---------------------------------------------------------------------------
  beginPhase("settle");
  for (long k = 1; ok && k <= steps(opt.settle_time); ++k) ok = advance();
  for (const auto& c : sim.objectContacts())
    if (c.link >= 0 && hand_links.count(c.link)) ++v.hand_contacts;

  // --- 4. Lift: GCPs up along world z through damped least squares on the arm joints. --------
  beginPhase("lift");
  measure_hands = true;
  X_HO_now = objectInHands();
  track = true;
  std::vector<int> gcps;
  for (const HandSpec* h : hands) gcps.push_back(h->gcp_frame);
  Eigen::VectorXd vmax_arm(arm_group.size());
  for (int c = 0; c < arm_group.size(); ++c) vmax_arm[c] = vmaxOf(arm_group.q_indices[c]);
  CartesianController ctl(model, scene.X_WR, arm_group, gcps, vmax_arm, q_cmd);
  const std::vector<Eigen::Isometry3d> X_start = ctl.framePoses();
  const double lift = scene.task.lift_height;
  // The lift height as a one-dimensional rest-to-rest path: the same trapezoid as the approach.
  const TimedPath profile = retimePath({Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, lift)},
                                       Eigen::VectorXd::Constant(1, opt.lift_speed),
                                       Eigen::VectorXd::Constant(1, opt.lift_acceleration));
  const double z_obj_start = sim.objectPose().translation().z();
  const std::vector<Eigen::Isometry3d> X_HO_lift = X_HO_now;
  const double t_lift0 = sim.time();
  auto checkDrop = [&]() {
    if (v.drop_time_s) return;
    for (std::size_t i = 0; i < X_HO_now.size() && !v.drop_time_s; ++i)
      if ((X_HO_now[i].translation() - X_HO_lift[i].translation()).norm() > opt.max_slip) v.drop_time_s = sim.time() - t_lift0;
  };
  auto moveHands = [&](const std::vector<Eigen::Vector3d>& offset, const Eigen::Vector3d& vel) {
    std::vector<Eigen::Isometry3d> X_des = X_start;
    std::vector<Eigen::Vector3d> v_ff(X_start.size(), vel);
    for (std::size_t i = 0; i < X_des.size(); ++i) X_des[i].translation() += offset[i];
    const Eigen::VectorXd qd = ctl.step(X_des, v_ff, dt);
    q_cmd = ctl.command();
    qd_cmd.setZero();
    arm_group.scatter(qd, qd_cmd);
    commandArm();
  };
  Eigen::VectorXd s(1), sdot(1);
  for (long k = 1; ok && k <= steps(profile.duration()); ++k) {
    profile.sample(k * dt, s, sdot);
    moveHands(std::vector<Eigen::Vector3d>(X_start.size(), Eigen::Vector3d(0, 0, s[0])), Eigen::Vector3d(0, 0, sdot[0]));
    ok = advance();
    checkDrop();
  }
  qd_cmd.setZero();
  commandArm();

  // --- 5. Hold (and 6. shake): slip and rotation relative to the hand. -----------------------
  beginPhase("hold");
  track = false;
  const std::vector<Eigen::Isometry3d> X_HO_hold = X_HO_now;
  double grip_sum = 0.0;
  long grip_n = 0;
  auto measureHold = [&]() {
    for (std::size_t i = 0; i < X_HO_now.size(); ++i) {
      v.slip_m = std::max(v.slip_m, (X_HO_now[i].translation() - X_HO_hold[i].translation()).norm());
      const double angle = Eigen::AngleAxisd(X_HO_hold[i].linear().transpose() * X_HO_now[i].linear()).angle();
      v.rotation_deg = std::max(v.rotation_deg, angle * 180.0 / M_PI);
    }
  };
  for (long k = 1; ok && k <= steps(opt.hold_time); ++k) {
    ok = advance();
    checkDrop();
    measureHold();
    double f = 0.0;
    for (const auto& c : sim.objectContacts())
      if (c.link >= 0 && hand_links.count(c.link)) f += c.normal_force;
    grip_sum += f;
    ++grip_n;
  }
  v.grip_force_n = grip_n > 0 ? grip_sum / grip_n : 0.0;
  if (opt.shake) {
    beginPhase("shake");
    const double period = 1.0 / opt.shake_frequency;
    const double w = 2.0 * M_PI * opt.shake_frequency;
    std::vector<Eigen::Vector3d> top(X_start.size(), Eigen::Vector3d(0, 0, lift));
    for (int axis = 0; ok && axis < 3; ++axis)
      for (long k = 1; ok && k <= steps(opt.shake_cycles * period); ++k) {
        const double t = k * dt;
        std::vector<Eigen::Vector3d> offset = top;
        for (auto& o : offset) o[axis] += opt.shake_amplitude * std::sin(w * t);
        Eigen::Vector3d vel = Eigen::Vector3d::Zero();
        vel[axis] = opt.shake_amplitude * w * std::cos(w * t);
        moveHands(offset, vel);
        ok = advance();
        checkDrop();
        measureHold();
      }
  }

  // --- Verdict. -------------------------------------------------------------------------------
  v.status = toString(sim.status());
  v.final_object_pose = sim.objectPose();
  v.rise_m = v.final_object_pose.translation().z() - z_obj_start;
  v.max_penetration_m = sim.stats().max_penetration;
  v.sim_time_s = sim.time();
  v.object_rest_s = static_cast<double>(sim.stats().object_resting_steps) * dt;
  const bool rose = v.rise_m >= opt.min_rise_fraction * lift;
  const bool still = v.slip_m < opt.max_slip && v.rotation_deg < opt.max_rotation_deg;
  v.held = ok && rose && still;
  if (!ok)
    v.reason = std::string("simulation stopped: ") + v.status;
  else if (!rose)
    v.reason = "object rose " + fmt(v.rise_m) + " m of " + fmt(lift) + " m";
  else if (!still)
    v.reason = "object moved " + fmt(v.slip_m) + " m / turned " + fmt(v.rotation_deg) + " deg in the hand";
  else
    v.reason = "held";
  v.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return v;
}

std::string verdictToJson(const LiftVerdict& v, bool include_frames) {
  nlohmann::ordered_json j;
  j["held"] = v.held;
  j["rise_m"] = v.rise_m;
  j["slip_m"] = v.slip_m;
  j["rotation_deg"] = v.rotation_deg;
  j["drop_time_s"] = v.drop_time_s ? nlohmann::ordered_json(*v.drop_time_s) : nlohmann::ordered_json(nullptr);
  j["max_penetration_m"] = v.max_penetration_m;
  j["tracking_error_rad"] = v.tracking_error_rad;
  j["sim_time_s"] = v.sim_time_s;
  j["wall_time_s"] = v.wall_time_s;
  j["object_rest_s"] = v.object_rest_s;
  j["reason"] = v.reason;
  j["status"] = v.status;
  j["grip_force_n"] = v.grip_force_n;
  j["hand_contacts"] = v.hand_contacts;
  nlohmann::ordered_json phases = nlohmann::ordered_json::object();
  for (const auto& [name, t] : v.phases) phases[name] = t;
  j["phases_s"] = phases;
  const Eigen::Isometry3d& X = v.final_object_pose;
  const Eigen::Vector4d q = quaternionWxyz(X.linear());
  j["final_object_pose"] = {{"position", {X.translation().x(), X.translation().y(), X.translation().z()}},
                            {"quaternion_wxyz", {q[0], q[1], q[2], q[3]}}};
  if (include_frames) {
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();
    for (const auto& f : v.frames) {
      const Eigen::Vector4d fq = quaternionWxyz(f.X_WO.linear());
      frames.push_back({{"t", f.t},
                        {"phase", f.phase},
                        {"q", std::vector<double>(f.q.data(), f.q.data() + f.q.size())},
                        {"object", {f.X_WO.translation().x(), f.X_WO.translation().y(), f.X_WO.translation().z(), fq[0], fq[1], fq[2], fq[3]}}});
    }
    j["frames"] = frames;
  }
  return j.dump(1);
}

}  // namespace graspsim
