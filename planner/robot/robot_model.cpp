#include "robot/robot_model.h"

#include <cmath>

#include "core/error.h"

namespace graspsim {

int RobotModel::findLink(const std::string& n) const {
  const auto it = link_index_.find(n);
  return it == link_index_.end() ? -1 : it->second;
}
int RobotModel::findJoint(const std::string& n) const {
  const auto it = joint_index_.find(n);
  return it == joint_index_.end() ? -1 : it->second;
}
int RobotModel::findFrame(const std::string& n) const {
  const auto it = frame_index_.find(n);
  return it == frame_index_.end() ? -1 : it->second;
}

int RobotModel::addFrame(const std::string& frame_name, int link, const Eigen::Isometry3d& X_LF,
                         const std::string& where) {
  if (frame_index_.count(frame_name)) throw Error(where, "frame name '" + frame_name + "' is already a link or frame");
  if (link < 0 || link >= static_cast<int>(links.size())) throw Error(where, "frame '" + frame_name + "' has no valid parent link");
  frames.push_back({frame_name, link, X_LF});
  frame_index_[frame_name] = static_cast<int>(frames.size()) - 1;
  return static_cast<int>(frames.size()) - 1;
}

std::vector<std::string> RobotModel::jointNames() const {
  std::vector<std::string> out;
  for (int j : q_joints) out.push_back(joints[j].name);
  return out;
}

Eigen::VectorXd RobotModel::lowerLimits() const {
  Eigen::VectorXd v(nq());
  for (int i = 0; i < nq(); ++i) v[i] = joints[q_joints[i]].lower;
  return v;
}

Eigen::VectorXd RobotModel::samplingLower(const Eigen::VectorXd& q_ref) const {
  Eigen::VectorXd v = lowerLimits();
  for (int i = 0; i < nq(); ++i)
    if (joints[q_joints[i]].type == JointType::Continuous) v[i] = q_ref[i] - M_PI;
  return v;
}

Eigen::VectorXd RobotModel::samplingUpper(const Eigen::VectorXd& q_ref) const {
  Eigen::VectorXd v = upperLimits();
  for (int i = 0; i < nq(); ++i)
    if (joints[q_joints[i]].type == JointType::Continuous) v[i] = q_ref[i] + M_PI;
  return v;
}

Eigen::VectorXd RobotModel::upperLimits() const {
  Eigen::VectorXd v(nq());
  for (int i = 0; i < nq(); ++i) v[i] = joints[q_joints[i]].upper;
  return v;
}

void RobotModel::finalize() {
  link_index_.clear();
  joint_index_.clear();
  frame_index_.clear();
  for (int i = 0; i < static_cast<int>(links.size()); ++i) link_index_[links[i].name] = i;
  for (int i = 0; i < static_cast<int>(joints.size()); ++i) joint_index_[joints[i].name] = i;
  frames.clear();
  for (int i = 0; i < static_cast<int>(links.size()); ++i) {
    frames.push_back({links[i].name, i, Eigen::Isometry3d::Identity()});
    frame_index_[links[i].name] = i;
  }
  q_joints.clear();
  for (Joint& j : joints) {
    j.axis_index = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(j.axis[k]) == 1.0 && j.axis[(k + 1) % 3] == 0.0 && j.axis[(k + 2) % 3] == 0.0) j.axis_index = k;
  }
  for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
    if (joints[j].movable()) {
      joints[j].q_index = static_cast<int>(q_joints.size());
      q_joints.push_back(j);
    } else {
      joints[j].q_index = -1;
    }
  }
  ancestor_.assign(links.size(), std::vector<bool>(joints.size(), false));
  for (int l = 0; l < static_cast<int>(links.size()); ++l) {
    for (int cur = l; links[cur].parent_joint >= 0; cur = joints[links[cur].parent_joint].parent_link) {
      ancestor_[l][links[cur].parent_joint] = true;
    }
  }
}

}  // namespace graspsim
