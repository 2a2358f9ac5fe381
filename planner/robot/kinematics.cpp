#include "robot/kinematics.h"

#include <cmath>

#include "core/error.h"
#include "core/math.h"

namespace graspsim {

JointGroup makeJointGroup(const RobotModel& model, const std::string& name, const std::vector<std::string>& joint_names,
                          const std::string& where) {
  JointGroup g;
  g.name = name;
  if (joint_names.empty()) throw Error(where, "group '" + name + "' has no joints");
  for (const auto& jn : joint_names) {
    const int j = model.findJoint(jn);
    if (j < 0) throw Error(where, "group '" + name + "': unknown joint '" + jn + "'");
    if (!model.joints[j].movable()) throw Error(where, "group '" + name + "': joint '" + jn + "' is fixed");
    for (int existing : g.joints)
      if (existing == j) throw Error(where, "group '" + name + "': joint '" + jn + "' listed twice");
    g.joints.push_back(j);
    g.q_indices.push_back(model.joints[j].q_index);
  }
  return g;
}

Eigen::Isometry3d jointTransform(const Joint& j, const Eigen::VectorXd& q) {
  Eigen::Isometry3d X_PC = j.X_PJ;
  if (j.type == JointType::Revolute || j.type == JointType::Continuous) {
    const double angle = q[j.q_index];
    // About a coordinate axis (nearly every URDF joint) the rotation mixes two columns of the
    // joint frame: 12 products instead of building R and a 3x3 product.
    if (const int k = j.axis_index; k >= 0) {
      double s, c;
      ::sincos(j.axis[k] * angle, &s, &c);  // one call for both (glibc); cos is even in the axis sign
      const int u = (k + 1) % 3, v = (k + 2) % 3;
      const Eigen::Vector3d cu = X_PC.linear().col(u), cv = X_PC.linear().col(v);
      X_PC.linear().col(u) = c * cu + s * cv;
      X_PC.linear().col(v) = c * cv - s * cu;
    } else {
      X_PC.linear() = X_PC.linear() * rotationAbout(j.axis, angle);
    }
  } else if (j.type == JointType::Prismatic) {
    X_PC.translation() += X_PC.linear() * (j.axis * q[j.q_index]);
  }
  return X_PC;
}

void updateKinematics(const RobotModel& model, const Eigen::Isometry3d& X_WB, RobotState& state) {
  state.X_WL.resize(model.links.size());
  state.X_WL[0] = X_WB;
  for (std::size_t l = 1; l < model.links.size(); ++l) {
    const Joint& j = model.joints[model.links[l].parent_joint];
    state.X_WL[l] = state.X_WL[j.parent_link] * jointTransform(j, state.q);
  }
}

Eigen::Isometry3d framePose(const RobotModel& model, const RobotState& state, int frame) {
  const Frame& f = model.frames[frame];
  return state.X_WL[f.link] * f.X_LF;
}

Eigen::Isometry3d framePoseAt(const RobotModel& model, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q, int frame) {
  const Frame& f = model.frames[frame];
  // The joints from the frame's link up to the root, then composed root first.
  thread_local std::vector<int> chain;
  chain.clear();
  for (int l = f.link; l != 0; l = model.joints[model.links[l].parent_joint].parent_link)
    chain.push_back(model.links[l].parent_joint);
  Eigen::Isometry3d X = X_WB;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) X = X * jointTransform(model.joints[*it], q);
  return X * f.X_LF;
}

Eigen::VectorXd jointInertiaDiagonal(const RobotModel& model, const RobotState& state, const JointGroup& group) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(group.size());
  std::vector<int> moved;
  for (int c = 0; c < group.size(); ++c) {
    const Joint& j = model.joints[group.joints[c]];
    const Eigen::Isometry3d X_WJ = state.X_WL[j.parent_link] * j.X_PJ;
    const Eigen::Vector3d a_W = X_WJ.linear() * j.axis;
    moved.clear();
    model.appendSubtree(j.child_link, moved);
    for (int l : moved) {
      const Link& link = model.links[l];
      if (!link.has_inertial) continue;
      const double mass = link.inertial.mass;
      if (j.type == JointType::Prismatic) {
        m[c] += mass;
        continue;
      }
      const Eigen::Matrix3d R_WI = state.X_WL[l].linear() * link.inertial.X_LI.linear();
      const Eigen::Vector3d a_I = R_WI.transpose() * a_W;
      const Eigen::Vector3d r = state.X_WL[l] * link.inertial.X_LI.translation() - X_WJ.translation();
      m[c] += a_I.dot(link.inertial.inertia * a_I) + mass * a_W.cross(r).squaredNorm();
    }
  }
  return m;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(const RobotModel& model, const RobotState& state,
                                                       const JointGroup& group, int frame) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, group.size());
  const int link = model.frames[frame].link;
  const Eigen::Vector3d p_WF = framePose(model, state, frame).translation();
  for (int c = 0; c < group.size(); ++c) {
    const int ji = group.joints[c];
    if (!model.isAncestorJoint(ji, link)) continue;
    const Joint& j = model.joints[ji];
    // The joint frame in world: the child link's frame before the joint motion is applied.
    const Eigen::Isometry3d X_WJ = state.X_WL[j.parent_link] * j.X_PJ;
    const Eigen::Vector3d a_W = X_WJ.linear() * j.axis;
    if (j.type == JointType::Prismatic) {
      J.block<3, 1>(0, c) = a_W;
    } else {
      J.block<3, 1>(0, c) = a_W.cross(p_WF - X_WJ.translation());
      J.block<3, 1>(3, c) = a_W;
    }
  }
  return J;
}

int requireFrame(const RobotModel& model, const std::string& name, const std::string& where) {
  const int f = model.findFrame(name);
  if (f < 0) throw Error(where, "unknown link or frame '" + name + "'");
  return f;
}

}  // namespace graspsim
