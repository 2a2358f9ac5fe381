#pragma once
// A planned-looking grasp without the planner, for the lift tests: the hand's GCP is driven by
// damped-least-squares IK to a given pose at the object (approach direction, roll about it,
// GCP position), the path start -> pre-grasp (backed off along the approach) -> grasp is
// collision-checked with the planner's CollisionWorld (hand open), and the fingers are closed
// kinematically, joint by joint in lockstep, until the links they move touch the object (or
// anything else) or reach their limit — the CloseHand procedure of the paper. The result is a
// Plan exactly as the planner would write it (status, scene, joint names, pruned path, closed
// finger values, contacts), so the simulator's plan path is exercised end to end.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>

#include "collision/collision_world.h"
#include "control/cartesian.h"
#include "core/bisection.h"
#include "plan/plan.h"
#include "robot/kinematics.h"
#include "scene/scene.h"

namespace graspsim::test {

/// The straight joint-space segment g0 -> g1 of `group` (the other joints at q_base), checked at
/// points spaced at most `step` apart in the max-norm (rad or m), in bisection order; g0 is
/// assumed valid. A fixed joint-space spacing is all this hand-made path needs (the planners
/// check edges in metres of robot motion, motion/motion_validator.h). Leaves the world at the
/// last point checked.
inline bool jointSpaceEdgeIsFree(CollisionWorld& world, const JointGroup& group, const Eigen::VectorXd& q_base,
                                 const Eigen::VectorXd& g0, const Eigen::VectorXd& g1, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil((g1 - g0).cwiseAbs().maxCoeff() / step)));
  return allValidInBisectionOrder(n, [&](int k) {
    Eigen::VectorXd q = q_base;
    group.scatter(k == n ? g1 : Eigen::VectorXd(g0 + (g1 - g0) * (static_cast<double>(k) / n)), q);
    return world.check(q).valid;
  });
}

struct GraspTarget {
  Eigen::Vector3d approach_W = -Eigen::Vector3d::UnitZ();  ///< the GCP's +z axis in world (unit)
  double roll = 0.0;                                       ///< rad about the approach axis
  /// Alternatively the full GCP orientation in world (used when non-zero; approach = its z).
  Eigen::Matrix3d R_WG = Eigen::Matrix3d::Zero();
  Eigen::Vector3d p_gcp_W = Eigen::Vector3d::Zero();       ///< GCP position at the grasp
  /// Direction of the approach motion (world, unit); zero: the GCP's approach axis.
  Eigen::Vector3d motion_W = Eigen::Vector3d::Zero();
  double standoff = 0.12;   ///< m, pre-grasp: the GCP this far back along -motion from p_gcp_W
  double overshoot = 0.03;  ///< m, how far past p_gcp_W the approach may go before it gives up
  /// GCP positions (world, with the grasp orientation) passed through before the pre-grasp,
  /// for paths that a single straight joint-space edge from the start cannot take.
  std::vector<Eigen::Vector3d> via_W;
  std::string preshape;  ///< hand preshape the fingers start from ("" = the hand's first)
};

/// The scene's start configuration with the hand in a preshape ("" = the hand's first).
inline Eigen::VectorXd startWithPreshape(const Scene& scene, const HandSpec& hand, const std::string& preshape) {
  Eigen::VectorXd q = scene.q_start;
  for (const Preshape& p : hand.preshapes)
    if (preshape.empty() || p.name == preshape) {
      for (const auto& [qi, v] : p.values) q[qi] = v;
      break;
    }
  return q;
}

/// Rotation with z = approach and x = the world x (or y, if nearly parallel) made
/// perpendicular, then turned by `roll` about z.
inline Eigen::Matrix3d approachFrame(const Eigen::Vector3d& approach, double roll) {
  const Eigen::Vector3d z = approach.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z * z.x();
  if (x.norm() < 0.3) x = Eigen::Vector3d::UnitY() - z * z.y();
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return Eigen::AngleAxisd(roll, z).toRotationMatrix() * R;
}

/// Damped-least-squares IK of one frame on a group, from q_full. Returns the full configuration,
/// or nothing if the pose is not reached within 0.1 mm / 0.01 rad.
inline std::optional<Eigen::VectorXd> solveIk(const RobotModel& model, const Eigen::Isometry3d& X_WB, const JointGroup& group, int frame,
                                              const Eigen::Isometry3d& X_target, Eigen::VectorXd q_full) {
  const Eigen::VectorXd lo = group.gather(model.lowerLimits()), hi = group.gather(model.upperLimits());
  RobotState st;
  st.q = q_full;
  for (int it = 0; it < 400; ++it) {
    updateKinematics(model, X_WB, st);
    const Eigen::Isometry3d X = framePose(model, st, frame);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = X_target.translation() - X.translation();
    e.tail<3>() = Eigen::AngleAxisd(X_target.linear() * X.linear().transpose()).angle() *
                  Eigen::AngleAxisd(X_target.linear() * X.linear().transpose()).axis();
    if (e.head<3>().norm() < 1e-4 && e.tail<3>().norm() < 1e-2) return st.q;
    const auto J = frameJacobian(model, st, group, frame);
    Eigen::VectorXd dq = dampedLeastSquares(J, e, 0.02);
    const double m = dq.cwiseAbs().maxCoeff();
    if (m > 0.1) dq *= 0.1 / m;
    const Eigen::VectorXd q = (group.gather(st.q) + dq).cwiseMax(lo).cwiseMin(hi);
    group.scatter(q, st.q);
  }
  return std::nullopt;
}

/// Builds the plan, or nothing (with the reason in *why) if the target is unreachable, a
/// configuration or motion collides, or fewer than `min_fingers` fingers (thumb included) touch.
inline std::optional<Plan> makeGraspPlan(const std::shared_ptr<const Scene>& scene, const std::string& hand_name,
                                         const GraspTarget& target, std::string* why = nullptr, int min_fingers = 3,
                                         bool require_thumb = true) {
  auto fail = [&](const std::string& w) -> std::optional<Plan> {
    if (why) *why = w;
    return std::nullopt;
  };
  const Robot& robot = *scene->robot;
  const RobotModel& model = robot.model;
  const HandSpec& hand = robot.requireHand(hand_name, "grasp fixture");
  const JointGroup& group = scene->groupForHand(hand_name);

  // 1. Pre-grasp by IK, collision-free and reachable from the start in a straight line.
  const bool given = target.R_WG.squaredNorm() > 0;
  const Eigen::Vector3d z_G = given ? Eigen::Vector3d(target.R_WG.col(2)) : target.approach_W.normalized();
  const Eigen::Vector3d a = target.motion_W.norm() > 0 ? target.motion_W.normalized() : z_G;
  Eigen::Isometry3d X_P = Eigen::Isometry3d::Identity();
  X_P.linear() = given ? target.R_WG : approachFrame(z_G, target.roll);
  X_P.translation() = target.p_gcp_W - target.standoff * a;
  const Eigen::VectorXd q_start = startWithPreshape(*scene, hand, target.preshape);
  CollisionWorld world(scene);
  std::vector<Eigen::VectorXd> path = {group.gather(q_start)};
  Eigen::VectorXd q_prev = q_start;
  std::vector<Eigen::Isometry3d> stops;
  for (const Eigen::Vector3d& p : target.via_W) {
    Eigen::Isometry3d X = X_P;
    X.translation() = p;
    stops.push_back(X);
  }
  stops.push_back(X_P);
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const std::string name = i + 1 == stops.size() ? "pre-grasp" : "via point " + std::to_string(i);
    const auto q = solveIk(model, scene->X_WR, group, hand.gcp_frame, stops[i], q_prev);
    if (!q) return fail(name + " unreachable");
    if (!world.check(*q).valid) return fail(name + " collides: " + world.check(*q).describe());
    if (!jointSpaceEdgeIsFree(world, group, q_prev, group.gather(q_prev), group.gather(*q), 0.01))
      return fail("edge to " + name + " collides: " + world.check(world.configuration()).describe());
    path.push_back(group.gather(*q));
    q_prev = *q;
  }
  const std::optional<Eigen::VectorXd> q_pre = q_prev;
  const Eigen::VectorXd g1 = group.gather(*q_pre);

  // 2. Approach: the GCP moves along the approach direction in 2 mm steps (IK, warm-started)
  //    until the next step would touch anything (the paper's approach movement) or it is
  //    `overshoot` past the target point; the grasp is the last free configuration.
  std::vector<Eigen::VectorXd> approach;
  Eigen::VectorXd q_cur = *q_pre;
  for (double d = 0.002; d <= target.standoff + target.overshoot; d += 0.002) {
    Eigen::Isometry3d X = X_P;
    X.translation() += d * a;
    const auto q_next = solveIk(model, scene->X_WR, group, hand.gcp_frame, X, q_cur);
    if (!q_next || !world.check(*q_next).valid) break;
    if (!jointSpaceEdgeIsFree(world, group, q_cur, group.gather(q_cur), group.gather(*q_next), 0.002)) break;
    q_cur = *q_next;
    approach.push_back(group.gather(q_cur));
  }
  if (approach.empty()) return fail("no approach step is free");
  const Eigen::VectorXd q_grasp = q_cur;
  const Eigen::VectorXd g2 = group.gather(q_grasp);
  // Prune the approach to one straight edge if that edge is free too.
  if (jointSpaceEdgeIsFree(world, group, *q_pre, g1, g2, 0.002))
    path.push_back(g2);
  else
    path.insert(path.end(), approach.begin(), approach.end());

  // 3. Close the hand: every finger joint steps toward its closing direction until a link it
  //    moves touches something (then it is refined back to the last free value) or its limit.
  Eigen::VectorXd q = q_grasp;
  struct Moving {
    int q_index, joint;
    double direction;
    std::vector<int> links;
    bool done = false;
  };
  std::vector<Moving> moving;
  for (const Finger& f : hand.fingers)
    for (const FingerJoint& fj : f.joints) {
      Moving m{fj.q_index, fj.joint, fj.direction, {}};
      for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
        if (model.isAncestorJoint(fj.joint, l) && !model.links[l].collision.empty()) m.links.push_back(l);
      moving.push_back(m);
    }
  const Eigen::VectorXd lo = model.lowerLimits(), hi = model.upperLimits();
  auto touches = [&](const Moving& m) {
    for (int l : m.links)
      if (world.linkHitsObject(l) || world.linkHitsEnvironment(l)) return true;
    return false;
  };
  const double step = 0.02;
  for (int round = 0; round < 400; ++round) {
    bool any = false;
    for (Moving& m : moving) {
      if (m.done) continue;
      const double before = q[m.q_index];
      const double next = std::clamp(before + step * m.direction, lo[m.q_index], hi[m.q_index]);
      q[m.q_index] = next;
      world.setConfiguration(q);
      if (touches(m)) {
        // Bisection back to within step / 32 of the contact, on the free side.
        double free = before, hit = next;
        for (int k = 0; k < 5; ++k) {
          q[m.q_index] = 0.5 * (free + hit);
          world.setConfiguration(q);
          (touches(m) ? hit : free) = q[m.q_index];
        }
        q[m.q_index] = free;
        m.done = true;
      } else if (next == before) {
        m.done = true;  // at its limit
      }
      any = any || !m.done;
    }
    if (!any) break;
  }
  world.setConfiguration(q);

  // 4. Contacts: finger links within 2 mm of the object, per finger.
  const auto near = world.objectProximities(hand.contact_links, 0.002);
  std::set<std::string> touching;
  for (const Finger& f : hand.fingers)
    for (const auto& c : near)
      for (const FingerJoint& fj : f.joints)
        if (model.isAncestorJoint(fj.joint, c.link)) touching.insert(f.name);
  if (static_cast<int>(touching.size()) < min_fingers || (require_thumb && !touching.count("thumb")))
    return fail("only " + std::to_string(touching.size()) + " fingers touch" + (touching.count("thumb") ? "" : " (no thumb)"));

  // 5. The plan.
  Plan plan;
  plan.status = PlanStatus::kSuccess;
  plan.scene = scene->source;
  plan.planner = "test-fixture";
  PlanArm arm;
  arm.hand = hand_name;
  arm.group = group.name;
  arm.joint_names.clear();
  for (int j : group.joints) arm.joint_names.push_back(model.joints[j].name);
  arm.path = path;
  arm.pruned_path = arm.path;
  arm.grasp.hand = hand_name;
  for (const Moving& m : moving) arm.grasp.hand_joint_values[model.joints[m.joint].name] = q[m.q_index];
  for (const auto& c : near) arm.grasp.contacts.push_back({c.p_object_W, c.n_object_W, model.links[c.link].name});
  arm.grasp.force_closure = true;  // not evaluated here; the simulator is the judge
  plan.arms = {arm};
  plan.grasp = arm.grasp;
  return plan;
}

}  // namespace graspsim::test
