#include "motion/motion_validator.h"

#include <cmath>
#include <functional>

#include "core/error.h"

namespace graspsim {

Eigen::VectorXd sweptRadii(const RobotModel& model, const JointGroup& group) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(group.size());
  // Largest distance of a link's geometry from its own origin.
  auto extent = [&](const Link& l) {
    double e = 0.0;
    for (const auto& s : l.collision) {
      const Eigen::AlignedBox3d b = s.shape.localBounds();
      e = std::max(e, s.pose.translation().norm() + 0.5 * b.sizes().norm() + b.center().norm());
    }
    return e;
  };
  for (int i = 0; i < group.size(); ++i) {
    const Joint& j = model.joints[group.joints[i]];
    // Walk the subtree below the joint, accumulating the chain length to each link origin.
    std::function<void(int, double)> walk = [&](int link, double chain) {
      r[i] = std::max(r[i], chain + extent(model.links[link]));
      for (int cj : model.links[link].child_joints) {
        const Joint& c = model.joints[cj];
        walk(c.child_link, chain + c.X_PJ.translation().norm());
      }
    };
    walk(j.child_link, 0.0);
  }
  return r;
}

MotionValidator::MotionValidator(CollisionWorld& world, const JointGroup& group, double resolution_m)
    : world_(world), group_(group), resolution_(resolution_m), radii_(sweptRadii(world.model(), group)),
      base_(world.configuration()) {
  if (!(resolution_m > 0.0)) throw Error("edge resolution", "must be positive");
}

Eigen::VectorXd MotionValidator::fullConfiguration(const Eigen::VectorXd& q_group) const {
  Eigen::VectorXd q = base_;
  group_.scatter(q_group, q);
  return q;
}

bool MotionValidator::isValid(const Eigen::VectorXd& q_group) { return world_.check(fullConfiguration(q_group)).valid; }

double MotionValidator::displacementBound(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const {
  return radii_.dot((q1 - q0).cwiseAbs());
}

int MotionValidator::edgeChecks(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const {
  return std::max(1, static_cast<int>(std::ceil(displacementBound(q0, q1) / resolution_)));
}

bool MotionValidator::isEdgeValid(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  const int n = edgeChecks(q0, q1);
  if (!isValid(q1)) return false;
  // Midpoints level by level: a collision somewhere along the edge is usually found early.
  std::vector<std::pair<int, int>> intervals{{0, n}}, next;
  while (!intervals.empty()) {
    next.clear();
    for (const auto& [a, b] : intervals) {
      if (b - a < 2) continue;
      const int mid = (a + b) / 2;
      if (!isValid(q0 + (q1 - q0) * (static_cast<double>(mid) / n))) return false;
      next.emplace_back(a, mid);
      next.emplace_back(mid, b);
    }
    intervals.swap(next);
  }
  return true;
}

}  // namespace graspsim
