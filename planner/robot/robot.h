#pragma once
// Robot = the URDF model plus what the hand description adds (robots/README.md): planning
// groups, named frames, hands (TCP, GCP, approach direction, fingers, preshapes) and the link
// pairs that are never checked for self-collision. Immutable after loading; share it freely.

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot_model.h"

namespace graspsim {

struct FingerJoint {
  int joint = -1;            ///< joint index
  int q_index = -1;          ///< index in the full configuration
  double direction = 1.0;    ///< +1 closes toward the upper limit, -1 toward the lower
  bool stop_on_palm = true;  ///< contact with a static hand link stops this joint
  /// What the joint's motor presses with once its finger stalls on the object (N m for a
  /// revolute joint, N for a prismatic one): the joint's `grip_effort`, else its hand's; nullopt
  /// if the hand description gives neither. 0 < grip_effort <= the URDF effort limit. One grip
  /// model for the lift test (sim/dynamics/lift_trial.h) and the lift criterion
  /// (grasp/lift_criterion.h), so that the planner predicts with the forces the simulator applies.
  std::optional<double> grip_effort;
};

struct Finger {
  std::string name;
  std::vector<FingerJoint> joints;
};

struct Preshape {
  std::string name;
  std::vector<std::pair<int, double>> values;  ///< (q index, value)
};

/// How a touching finger link becomes grasp contacts. Point: one frictional point contact per
/// link (its closest point to the object; the authors' model, right for curved finger links).
/// Patch: up to patch_points well-spread points of the link's surface that lie within the
/// contact distance of the object where its face lies against it, each pressing along the
/// face's normal (grasp/contact_patch.h; a flat pad against a surface touches along a line or an
/// area; two single points, one per pad, could never resist the torque about the line
/// between them, so a pinch grasp needs its patches).
enum class ContactModel { Point, Patch };

struct HandSpec {
  std::string name;                 ///< e.g. "right"
  std::vector<std::string> groups;  ///< planning groups; groups[0] is the default
  int base_link = -1;
  int tcp_frame = -1;
  int gcp_frame = -1;
  Eigen::Vector3d approach_G = Eigen::Vector3d::UnitZ();  ///< approach direction in the GCP frame (unit)
  std::vector<int> static_links;   ///< hand links that never move when grasping
  std::vector<Finger> fingers;
  std::vector<int> contact_links;  ///< finger links whose object contacts count
  ContactModel contact_model = ContactModel::Point;
  int patch_points = 4;            ///< most contacts per link with ContactModel::Patch
  /// m, ContactModel::Patch: the radius a of the patch over which a pad presses (a soft-finger
  /// contact: it resists a twist about the normal of up to (2/3) mu a times its normal force).
  /// The simulator's pads and the lift criterion's contacts both use it (robots/README.md).
  double patch_radius = 0.005;
  std::vector<Preshape> preshapes; ///< preshapes[0] is the default
  std::vector<int> links;          ///< every link of the hand: the static ones and all below a finger joint

  /// The q indices of all finger joints.
  std::vector<int> fingerQIndices() const;
};

class Robot {
 public:
  RobotModel model;
  std::map<std::string, JointGroup> groups;
  std::vector<HandSpec> hands;
  std::string hands_source;  ///< the hand description file

  const HandSpec* findHand(const std::string& name) const;
  /// Throws Error naming `where` if there is no such group / hand.
  const JointGroup& requireGroup(const std::string& name, const std::string& where) const;
  const HandSpec& requireHand(const std::string& name, const std::string& where) const;
  /// True if the self-collision check skips the pair (allowed pairs and parent/child links).
  bool isAllowedPair(int link_a, int link_b) const { return allowed_.count(ordered(link_a, link_b)) > 0; }
  void allowPair(int a, int b) { allowed_.insert(ordered(a, b)); }
  const std::set<std::pair<int, int>>& allowedPairs() const { return allowed_; }

 private:
  static std::pair<int, int> ordered(int a, int b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); }
  std::set<std::pair<int, int>> allowed_;
};

/// Why `group` cannot move `hand` ("" if it can): a joint of the group that is not between the
/// robot's root and the hand's base link (another arm's joint, a finger joint).
std::string groupMovesHand(const Robot& robot, const JointGroup& group, const HandSpec& hand);

/// The configuration of a query about one group alone (`graspsim kinematics`): the group's joints
/// at `values`, every other joint at 0 clamped into its limits. Throws Error naming `where` when
/// the number of values is not the group's or a value lies outside its joint's limits.
Eigen::VectorXd groupQueryConfiguration(const Robot& robot, const JointGroup& group, const std::vector<double>& values,
                                        const std::string& where);

/// The GCP frame of the (first) hand that owns the planning group `group`; throws Error naming
/// `where` if the group belongs to no hand.
int groupGcpFrame(const Robot& robot, const std::string& group, const std::string& where);

/// Loads the URDF and the hand description. Throws Error naming the file and field.
std::shared_ptr<const Robot> loadRobot(const std::string& urdf_path, const std::string& hands_path);

/// The hand description that belongs to a URDF when none is given: "<stem>.hands.yaml" next to it,
/// or "" if there is none.
std::string defaultHandsPath(const std::string& urdf_path);

}  // namespace graspsim
