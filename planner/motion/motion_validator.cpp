#include "motion/motion_validator.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/bisection.h"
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

MotionValidator::MotionValidator(CollisionWorld& world, const JointGroup& group, const Eigen::VectorXd& base,
                                 double resolution_m)
    : world_(world), group_(group), resolution_(resolution_m), radii_(sweptRadii(world.model(), group)),
      base_(base), subset_(world.subsetForGroup(group)) {
  if (!(resolution_m > 0.0)) throw Error("edge resolution", "must be positive");
  if (base.size() != world.model().nq())
    throw Error("motion validator", "the base configuration has " + std::to_string(base.size()) + " values, the robot " +
                                        std::to_string(world.model().nq()) + " joints");
  const RobotModel& m = world.model();
  corners_.resize(m.links.size());
  for (std::size_t l = 0; l < m.links.size(); ++l)
    for (const auto& s : m.links[l].collision) {
      const Eigen::AlignedBox3d box = s.shape.localBounds();
      for (int c = 0; c < 8; ++c) corners_[l].push_back(s.pose * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
    }
  moved_links_.resize(group.size());
  below_.resize(group.size());
  for (int k = 0; k < group.size(); ++k) {
    for (std::size_t l = 0; l < m.links.size(); ++l)
      if (!corners_[l].empty() && m.isAncestorJoint(group.joints[k], static_cast<int>(l))) moved_links_[k].push_back(static_cast<int>(l));
    swept_links_.insert(swept_links_.end(), moved_links_[k].begin(), moved_links_[k].end());
    for (int j = 0; j < group.size(); ++j)
      if (j != k && m.isAncestorJoint(group.joints[k], m.joints[group.joints[j]].child_link)) below_[k].push_back(j);
  }
  growth_ = radii_;
  for (int k = 0; k < group.size(); ++k)
    if (m.joints[group.joints[k]].type == JointType::Prismatic) growth_[k] = 1.0;
  std::sort(swept_links_.begin(), swept_links_.end());
  swept_links_.erase(std::unique(swept_links_.begin(), swept_links_.end()), swept_links_.end());
  world_corners_.resize(m.links.size());
  for (int l : swept_links_) world_corners_[l].resize(corners_[l].size());
}

Eigen::VectorXd MotionValidator::fullConfiguration(const Eigen::VectorXd& q_group) const {
  Eigen::VectorXd q = base_;
  group_.scatter(q_group, q);
  return q;
}

bool MotionValidator::isValid(const Eigen::VectorXd& q_group) { return world_.check(fullConfiguration(q_group), subset_).valid; }

double MotionValidator::pieceBound(const Eigen::VectorXd& q0, const Eigen::VectorXd& dq) const {
  const RobotModel& m = world_.model();
  state_.q = fullConfiguration(q0);
  updateKinematics(m, world_.scene().X_WR, state_);
  for (int l : swept_links_)
    for (std::size_t c = 0; c < corners_[l].size(); ++c) world_corners_[l][c] = state_.X_WL[l] * corners_[l][c];
  double bound = 0.0;
  for (int k = 0; k < group_.size(); ++k) {
    if (dq[k] == 0.0) continue;
    const Joint& j = m.joints[group_.joints[k]];
    if (j.type == JointType::Prismatic) {
      bound += dq[k];
      continue;
    }
    // rho_k(q0): farthest shape corner from the joint axis.
    const Eigen::Isometry3d X_WJ = state_.X_WL[j.parent_link] * j.X_PJ;
    const Eigen::Vector3d o = X_WJ.translation(), a = X_WJ.linear() * j.axis;
    double rho = 0.0;
    for (int l : moved_links_[k])
      for (const auto& c : world_corners_[l]) rho = std::max(rho, (c - o).cross(a).squaredNorm());
    rho = std::sqrt(rho);
    // Growth of rho while the joints below move.
    for (int b : below_[k]) rho += growth_[b] * dq[b];
    bound += rho * dq[k];
  }
  return bound;
}

int MotionValidator::pieceCount(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const {
  // The cross terms of the whole edge, Q = sum_k |dq_k| sum_{j below k} R_j |dq_j|, shrink to Q/m
  // over m pieces, and a piece costs one forward kinematics, a few checks' worth: m = sqrt(Q / (c r))
  // minimises checks + c m.
  const RobotModel& m = world_.model();
  const Eigen::VectorXd dq = (q1 - q0).cwiseAbs();
  double cross = 0.0;
  for (int k = 0; k < group_.size(); ++k) {
    if (m.joints[group_.joints[k]].type == JointType::Prismatic) continue;
    for (int b : below_[k]) cross += dq[k] * dq[b] * growth_[b];
  }
  const double pieces = std::ceil(std::sqrt(cross / (kPieceCost * resolution_)));
  return static_cast<int>(std::clamp(pieces, 1.0, 1000.0));
}

MotionValidator::PieceBounds MotionValidator::boundPieces(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const {
  PieceBounds b;
  b.pieces = pieceCount(q0, q1);
  const Eigen::VectorXd dq = (q1 - q0).cwiseAbs() / b.pieces;
  for (int p = 0; p < b.pieces; ++p) {
    const double piece = pieceBound(q0 + (q1 - q0) * (static_cast<double>(p) / b.pieces), dq);
    b.sum += piece;
    b.worst = std::max(b.worst, piece);
  }
  return b;
}

double MotionValidator::displacementBound(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const {
  return boundPieces(q0, q1).sum;
}

int MotionValidator::edgeChecks(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const {
  // Evenly spaced checks, as many per piece as its worst piece needs.
  const PieceBounds b = boundPieces(q0, q1);
  return b.pieces * std::max(1, static_cast<int>(std::ceil(b.worst / resolution_)));
}

bool MotionValidator::isEdgeValid(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  const int n = edgeChecks(q0, q1);
  return allValidInBisectionOrder(
      n, [&](int k) { return isValid(k == n ? q1 : Eigen::VectorXd(q0 + (q1 - q0) * (static_cast<double>(k) / n))); });
}

}  // namespace graspsim
