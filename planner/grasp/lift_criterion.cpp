#include "grasp/lift_criterion.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/error.h"
#include "robot/kinematics.h"

namespace graspsim {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void requireGrip(const Robot& robot, const HandSpec& hand) {
  for (const auto& f : hand.fingers)
    for (const auto& fj : f.joints)
      if (!fj.grip_effort)
        throw Error(robot.hands_source, "hands." + hand.name + ": finger joint " + robot.model.joints[fj.joint].name +
                                            " has no grip_effort (nor has the hand); the lift criterion needs the grip "
                                            "(robots/README.md)");
}

}  // namespace

void validateLiftCriterionOptions(const LiftCriterionOptions& o) {
  const std::string w = "lift criterion";
  if (!(o.friction_margin > 0.0 && o.friction_margin <= 1.0)) throw Error(w, "friction_margin: must be in (0, 1], got " + num(o.friction_margin));
  if (o.cone_sides < 3 || o.cone_sides > 1024) throw Error(w, "cone_sides: must be in [3, 1024], got " + std::to_string(o.cone_sides));
  if (!(o.safety_factor >= 1.0 && std::isfinite(o.safety_factor))) throw Error(w, "safety_factor: must be finite and >= 1, got " + num(o.safety_factor));
  if (!(o.lift_acceleration >= 0.0 && std::isfinite(o.lift_acceleration)))
    throw Error(w, "lift_acceleration: must be finite and >= 0, got " + num(o.lift_acceleration));
  if (!(o.gravity > 0.0 && std::isfinite(o.gravity))) throw Error(w, "gravity: must be finite and > 0, got " + num(o.gravity));
  if (!(o.tilt_deg >= 0.0 && o.tilt_deg < 90.0)) throw Error(w, "tilt_deg: must be in [0, 90), got " + num(o.tilt_deg));
  if (o.tilt_directions < 0 || o.tilt_directions > 360) throw Error(w, "tilt_directions: must be in [0, 360], got " + std::to_string(o.tilt_directions));
  if (!(o.min_margin > 0.0 && std::isfinite(o.min_margin))) throw Error(w, "min_margin: must be finite and > 0, got " + num(o.min_margin));
  if (!(o.max_press_angle > 0.0 && o.max_press_angle <= std::numbers::pi))
    throw Error(w, "max_press_angle: must be in (0, pi] rad, got " + num(o.max_press_angle));
}

std::vector<Wrench> liftWrenchSet(double mass, const Eigen::Vector3d& up_O, const Eigen::Vector3d& x_O, const LiftCriterionOptions& o) {
  validateLiftCriterionOptions(o);
  if (!(mass > 0.0 && std::isfinite(mass))) throw Error("lift criterion", "mass: must be finite and > 0, got " + num(mass));
  if (!(up_O.allFinite() && up_O.norm() > 0.0)) throw Error("lift criterion", "up: must be a finite non-zero vector");
  const Eigen::Vector3d u = up_O.normalized();
  // Horizontal azimuth basis: the reference projected on the horizontal plane (y if it is vertical).
  Eigen::Vector3d h1 = x_O - x_O.dot(u) * u;
  if (!(h1.norm() > 1e-6 * std::max(1.0, x_O.norm()))) h1 = u.unitOrthogonal();
  h1.normalize();
  const Eigen::Vector3d h2 = u.cross(h1);
  // The lifted weight: gravity plus the inertial load of the lift's acceleration, with the margin.
  const double M = mass * (o.gravity + o.lift_acceleration) * o.safety_factor;
  std::vector<Wrench> out;
  auto add = [&](const Eigen::Vector3d& down) {
    Wrench w = Wrench::Zero();
    w.head<3>() = M * down;  // through the centre of mass: no torque about it
    out.push_back(w);
  };
  add(-u);
  const double tilt = o.tilt_deg * std::numbers::pi / 180.0;
  for (int k = 0; k < o.tilt_directions; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / o.tilt_directions;
    add(-std::cos(tilt) * u + std::sin(tilt) * (std::cos(phi) * h1 + std::sin(phi) * h2));
  }
  return out;
}

LiftCriterion::LiftCriterion(const Scene& scene, const LiftCriterionOptions& options)
    : robot_(scene.robot), X_WR_(scene.X_WR), X_OW_(scene.object.X_WO.inverse()), com_O_(scene.object.com_O), options_(options) {
  validateLiftCriterionOptions(options_);
  if (!(scene.object.mass > 0.0)) throw Error(scene.source, "object.mass: the lift criterion needs the object's mass (> 0 kg)");
  for (const auto& name : scene.task.hands)
    if (const HandSpec* h = robot_->findHand(name)) requireGrip(*robot_, *h);
  pyramid_.mu = scene.object.friction * options_.friction_margin;
  pyramid_.sides = options_.cone_sides;
  const Eigen::Matrix3d R_OW = X_OW_.linear();
  wrenches_ = liftWrenchSet(scene.object.mass, R_OW * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), options_);
}

GraspForceProblem LiftCriterion::problem(const std::vector<LiftHand>& hands) const {
  const RobotModel& model = robot_->model;
  const Eigen::Matrix3d R_OW = X_OW_.linear();
  GraspForceProblem pr;
  pr.com = com_O_;
  pr.pyramid = pyramid_;
  pr.bound = options_.torque_bound;
  const double press_cos = std::cos(options_.max_press_angle);
  // Problem joint index of each finger joint, made when a contact first needs it.
  std::vector<int> index(model.joints.size(), -1);
  for (const LiftHand& lh : hands) {
    if (!lh.hand) throw Error("lift criterion", "hand: null");
    const HandSpec& hand = *lh.hand;
    requireGrip(*robot_, hand);
    if (lh.q.size() != model.nq())
      throw Error("lift criterion", "hand " + hand.name + ": q has " + std::to_string(lh.q.size()) + " values, the robot " +
                                        std::to_string(model.nq()));
    RobotState st;
    st.q = lh.q;
    updateKinematics(model, X_WR_, st);
    for (const GraspContactPoint& c : lh.contacts) {
      ForceContact fc;
      fc.contact.p = X_OW_ * c.p_W;
      fc.contact.n = R_OW * c.n_W;
      // A pad presses over a patch (the simulator's soft-finger contact, simulation.h): it also
      // resists a twist about the normal, up to (2/3) mu a per newton.
      const bool soft = hand.contact_model == ContactModel::Patch;
      if (soft) fc.torsion = 2.0 / 3.0 * pyramid_.mu * hand.patch_radius;
      for (const auto& finger : hand.fingers)
        for (const auto& fj : finger.joints) {
          if (c.link < 0 || !model.isAncestorJoint(fj.joint, c.link)) continue;
          const Joint& j = model.joints[fj.joint];
          if (index[fj.joint] < 0) {
            index[fj.joint] = static_cast<int>(pr.joints.size());
            pr.joints.push_back({j.name, fj.direction, *fj.grip_effort});
          }
          // The column at the object's surface point, which closeHand leaves within the contact
          // distance (2 mm) of the link: a lever-arm error of at most 2 mm in 40-100 mm.
          // The joint frame in world: the child link's frame before the joint's own motion.
          const Eigen::Isometry3d X_WJ = st.X_WL[j.parent_link] * j.X_PJ;
          const Eigen::Vector3d a_W = X_WJ.linear() * j.axis;
          const Eigen::Vector3d col_W = j.type == JointType::Prismatic ? a_W : Eigen::Vector3d(a_W.cross(c.p_W - X_WJ.translation()));
          fc.jacobian.emplace_back(index[fj.joint], R_OW * col_W);
          if (soft) fc.angular_jacobian.emplace_back(index[fj.joint], j.type == JointType::Prismatic ? Eigen::Vector3d::Zero() : Eigen::Vector3d(R_OW * a_W));
        }
      // A pad's contact counts only where its finger's closing presses into the object (the
      // press rule, header comment; patch hands only): the motion of the contact point when every
      // joint of its chain closes at unit rate, sum_j d_j J_cj, within max_press_angle of the
      // inward normal -n.
      if (soft && !fc.jacobian.empty() && options_.max_press_angle < std::numbers::pi) {
        Eigen::Vector3d closing = Eigen::Vector3d::Zero();
        for (const auto& [pj, col] : fc.jacobian) closing += pr.joints[pj].direction * col;
        if (!(closing.norm() > 0.0) || -fc.contact.n.dot(closing.normalized()) < press_cos) continue;
      }
      pr.contacts.push_back(std::move(fc));
    }
  }
  return pr;
}

LiftScore LiftCriterion::score(const std::vector<LiftHand>& hands) const {
  const GraspForceProblem pr = problem(hands);
  const GraspForceResult r = solveGraspForces(pr, wrenches_);
  LiftScore s;
  s.margin = r.margin;
  s.worst = r.worst;
  s.margins = r.margins;
  s.contacts = static_cast<int>(pr.contacts.size());
  for (const LiftHand& lh : hands) s.side_contacts += static_cast<int>(lh.contacts.size());
  s.side_contacts -= s.contacts;
  s.joints = static_cast<int>(pr.joints.size());
  for (const auto& fc : pr.contacts) s.palm_contacts += fc.jacobian.empty() ? 1 : 0;
  s.accepted = s.margin >= options_.min_margin;
  return s;
}

}  // namespace graspsim
