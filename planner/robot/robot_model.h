#pragma once
// RobotModel: the immutable kinematic tree of a robot (links, joints, limits, inertias,
// geometry, named frames), loaded from a URDF. Per-query scratch (joint values, link poses) is
// RobotState (kinematics.h), so one model can be shared across threads.
//
// Every link is also a frame (same name); named frames from the hand description are extra
// frames fixed to a link. Indices are resolved once at load time.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "geometry/shape.h"

namespace graspsim {

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

struct Inertial {
  double mass = 0.0;                                       ///< kg
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();  ///< inertial frame in the link frame (origin = CoM)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       ///< kg m^2, about the CoM, in the inertial frame
};

struct Link {
  std::string name;
  int parent_joint = -1;           ///< -1 for the root link
  std::vector<int> child_joints;
  std::vector<PlacedShape> collision;  ///< poses in the link frame
  std::vector<PlacedShape> visual;     ///< poses in the link frame
  Inertial inertial;
  bool has_inertial = false;
};

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link frame (URDF origin)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< unit axis in the joint frame
  double lower = 0.0, upper = 0.0;  ///< rad or m (continuous: -inf, inf)
  double max_velocity = 0.0;        ///< rad/s or m/s (0: not given)
  double max_effort = 0.0;          ///< N m or N (0: not given)
  int q_index = -1;                 ///< index into the configuration vector; -1 for fixed joints
  int axis_index = -1;              ///< k if axis = ±e_k, else -1 (set by RobotModel::finalize)

  bool movable() const { return type != JointType::Fixed; }
};

/// A frame rigidly attached to a link.
struct Frame {
  std::string name;
  int link = -1;
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
};

class RobotModel {
 public:
  std::string name;
  std::string source;        ///< the URDF file
  std::vector<Link> links;   ///< topological order: a parent before its children; links[0] is the root
  std::vector<Joint> joints; ///< in discovery order; a joint's parent link precedes its child link
  std::vector<int> q_joints; ///< q index -> joint index
  std::vector<Frame> frames; ///< frames[i] for i < links.size() is link i itself; named frames follow

  int nq() const { return static_cast<int>(q_joints.size()); }
  /// Index of a link / joint / frame by name, or -1.
  int findLink(const std::string& n) const;
  int findJoint(const std::string& n) const;
  int findFrame(const std::string& n) const;
  /// Adds a named frame (throws Error if the name is taken or the link unknown).
  int addFrame(const std::string& frame_name, int link, const Eigen::Isometry3d& X_LF, const std::string& where);
  /// True if joint j lies on the path from the root to link l.
  bool isAncestorJoint(int j, int l) const { return ancestor_[l][j]; }
  /// Appends link l and every link below it (depth first, a parent before its children).
  void appendSubtree(int l, std::vector<int>& out) const {
    out.push_back(l);
    for (int j : links[l].child_joints) appendSubtree(joints[j].child_link, out);
  }
  /// Names of the movable joints in q order.
  std::vector<std::string> jointNames() const;
  /// Lower and upper limits in q order.
  Eigen::VectorXd lowerLimits() const;
  Eigen::VectorXd upperLimits() const;
  /// The box that samplers draw configurations from: the joint limits, except that a continuous
  /// joint (limits -inf, inf, which no distribution can draw from) gets one turn centred on its
  /// value in q_ref, [q_ref - pi, q_ref + pi].
  Eigen::VectorXd samplingLower(const Eigen::VectorXd& q_ref) const;
  Eigen::VectorXd samplingUpper(const Eigen::VectorXd& q_ref) const;
  /// Call after links/joints are filled: builds the name maps and ancestor table.
  void finalize();

 private:
  std::map<std::string, int> link_index_, joint_index_, frame_index_;
  std::vector<std::vector<bool>> ancestor_;  // [link][joint]
};

/// Loads a URDF with urdfdom; meshes with assimp (paths resolved as robots/README.md says).
/// Throws graspsim::Error naming the file and the element on any problem.
RobotModel loadUrdf(const std::string& path);

/// Resolves a URDF mesh reference: package://NAME/rest via GRASPSIM_PACKAGE_PATH and the
/// repository's robots/ folder, file:// stripped, relative paths against the URDF's folder.
std::string resolveMeshPath(const std::string& reference, const std::string& urdf_path);

}  // namespace graspsim
