#include "robot/robot.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "core/yaml_reader.h"

namespace graspsim {

std::vector<int> HandSpec::fingerQIndices() const {
  std::vector<int> out;
  for (const auto& f : fingers)
    for (const auto& j : f.joints) out.push_back(j.q_index);
  return out;
}

const HandSpec* Robot::findHand(const std::string& name) const {
  for (const auto& h : hands)
    if (h.name == name) return &h;
  return nullptr;
}

const JointGroup& Robot::requireGroup(const std::string& name, const std::string& where) const {
  const auto it = groups.find(name);
  if (it == groups.end()) {
    std::string known;
    for (const auto& [n, g] : groups) known += (known.empty() ? "" : ", ") + n;
    throw Error(where, "unknown group '" + name + "' (known: " + known + ")");
  }
  return it->second;
}

const HandSpec& Robot::requireHand(const std::string& name, const std::string& where) const {
  if (const HandSpec* h = findHand(name)) return *h;
  std::string known;
  for (const auto& h : hands) known += (known.empty() ? "" : ", ") + h.name;
  throw Error(where, "unknown hand '" + name + "' (known: " + known + ")");
}

Eigen::VectorXd groupQueryConfiguration(const Robot& robot, const JointGroup& group, const std::vector<double>& values,
                                        const std::string& where) {
  const RobotModel& m = robot.model;
  if (static_cast<int>(values.size()) != group.size())
    throw Error(where, "group '" + group.name + "' has " + std::to_string(group.size()) + " joints, got " +
                           std::to_string(values.size()) + " values");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    const Joint& j = m.joints[m.q_joints[i]];
    q[i] = std::clamp(0.0, j.lower, j.upper);
  }
  for (int i = 0; i < group.size(); ++i) {
    const Joint& j = m.joints[group.joints[i]];
    if (values[i] < j.lower || values[i] > j.upper)
      throw Error(where, "value " + std::to_string(i + 1) + " (" + std::to_string(values[i]) + ") is outside the limits of " +
                             j.name + " [" + std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
    q[group.q_indices[i]] = values[i];
  }
  return q;
}

int groupGcpFrame(const Robot& robot, const std::string& group, const std::string& where) {
  for (const auto& h : robot.hands)
    for (const auto& g : h.groups)
      if (g == group) return h.gcp_frame;
  throw Error(where, "group '" + group + "' belongs to no hand; name a frame with --frame");
}

std::string defaultHandsPath(const std::string& urdf_path) {
  namespace fs = std::filesystem;
  const fs::path p(urdf_path);
  const fs::path candidate = p.parent_path() / (p.stem().string() + ".hands.yaml");
  std::error_code ec;
  return fs::exists(candidate, ec) ? candidate.string() : std::string();
}

namespace {

int requireLink(const RobotModel& m, const YamlReader& field) {
  const std::string name = field.string();
  const int l = m.findLink(name);
  if (l < 0) field.fail("unknown link '" + name + "'");
  return l;
}

int requireFrameField(const RobotModel& m, const YamlReader& field) {
  const std::string name = field.string();
  const int f = m.findFrame(name);
  if (f < 0) field.fail("unknown frame or link '" + name + "'");
  return f;
}

std::string fmtNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// A grip effort must be a force the joint's motor can give: > 0 and at most the URDF effort
/// limit (a joint without one cannot be checked, so it cannot have a grip). `field` is where the
/// value was written (the joint's own field or the hand's default).
void checkGripEffort(const Joint& joint, double grip, const YamlReader& field) {
  const char* unit = joint.type == JointType::Prismatic ? " N" : " N m";
  if (!(grip > 0.0)) field.fail("must be > 0 (joint " + joint.name + ")");
  if (!(joint.max_effort > 0.0))
    field.fail("joint " + joint.name + " has no effort limit in the URDF (<limit effort=...>) to check the grip against");
  if (grip > joint.max_effort)
    field.fail(fmtNumber(grip) + unit + " exceeds joint " + joint.name + "'s URDF effort limit " + fmtNumber(joint.max_effort) + unit);
}

HandSpec readHand(Robot& robot, const std::string& name, const YamlReader& h) {
  RobotModel& m = robot.model;
  h.allowKeys({"groups", "base_link", "tcp", "gcp", "approach", "static_links", "fingers", "contact_links", "contact_model", "patch_points", "patch_radius",
               "grip_effort", "preshapes"});
  HandSpec hand;
  hand.name = name;
  hand.groups = h["groups"].strings();
  if (hand.groups.empty()) h["groups"].fail("needs at least one planning group");
  for (std::size_t i = 0; i < hand.groups.size(); ++i)
    if (!robot.groups.count(hand.groups[i])) h["groups"].at(i).fail("unknown group '" + hand.groups[i] + "'");
  hand.base_link = requireLink(m, h["base_link"]);
  hand.tcp_frame = requireFrameField(m, h["tcp"]);
  hand.gcp_frame = requireFrameField(m, h["gcp"]);
  hand.approach_G = h.has("approach") ? h["approach"].vector3() : Eigen::Vector3d::UnitZ();
  if (hand.approach_G.norm() < 1e-9) h["approach"].fail("must be a non-zero vector");
  hand.approach_G.normalize();
  if (h.has("static_links"))
    for (std::size_t i = 0; i < h["static_links"].size(); ++i) hand.static_links.push_back(requireLink(m, h["static_links"].at(i)));

  // The hand's grip effort applies to every finger joint without its own (checked per joint below).
  std::optional<double> hand_grip;
  if (h.has("grip_effort")) {
    hand_grip = h["grip_effort"].number();
    if (!(*hand_grip > 0.0)) h["grip_effort"].fail("must be > 0");
  }

  const YamlReader fingers = h["fingers"];
  if (!fingers.isSequence() || fingers.size() == 0) fingers.fail("expected a non-empty list of fingers");
  for (std::size_t i = 0; i < fingers.size(); ++i) {
    const YamlReader f = fingers.at(i);
    f.allowKeys({"name", "joints"});
    Finger finger;
    finger.name = f["name"].string();
    const YamlReader joints = f["joints"];
    if (!joints.isSequence() || joints.size() == 0) joints.fail("expected a non-empty list of joints");
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const YamlReader jf = joints.at(k);
      jf.allowKeys({"joint", "direction", "stop_on_palm", "grip_effort"});
      FingerJoint fj;
      const std::string jn = jf["joint"].string();
      fj.joint = m.findJoint(jn);
      if (fj.joint < 0) jf["joint"].fail("unknown joint '" + jn + "'");
      if (!m.joints[fj.joint].movable()) jf["joint"].fail("joint '" + jn + "' is fixed");
      fj.q_index = m.joints[fj.joint].q_index;
      fj.direction = jf.has("direction") ? jf["direction"].number() : 1.0;
      if (fj.direction != 1.0 && fj.direction != -1.0) jf["direction"].fail("must be 1 or -1");
      fj.stop_on_palm = jf.has("stop_on_palm") ? jf["stop_on_palm"].boolean() : true;
      if (jf.has("grip_effort")) {
        fj.grip_effort = jf["grip_effort"].number();
        checkGripEffort(m.joints[fj.joint], *fj.grip_effort, jf["grip_effort"]);
      } else if (hand_grip) {
        fj.grip_effort = hand_grip;
        checkGripEffort(m.joints[fj.joint], *hand_grip, h["grip_effort"]);
      }
      finger.joints.push_back(fj);
    }
    hand.fingers.push_back(finger);
  }

  if (h.has("contact_links")) {
    for (std::size_t i = 0; i < h["contact_links"].size(); ++i) hand.contact_links.push_back(requireLink(m, h["contact_links"].at(i)));
  } else {
    for (const auto& f : hand.fingers)
      for (const auto& j : f.joints) hand.contact_links.push_back(m.joints[j.joint].child_link);
  }

  if (h.has("contact_model")) {
    const std::string model = h["contact_model"].string();
    if (model == "point") hand.contact_model = ContactModel::Point;
    else if (model == "patch") hand.contact_model = ContactModel::Patch;
    else h["contact_model"].fail("expected point or patch, got '" + model + "'");
  }
  if (h.has("patch_points")) {
    hand.patch_points = h["patch_points"].integer();
    if (hand.patch_points < 1 || hand.patch_points > 16) h["patch_points"].fail("expected 1-16");
  }
  if (h.has("patch_radius")) {
    hand.patch_radius = h["patch_radius"].number();
    // A pad patch wider than 5 cm is no finger contact; 0 is a point contact.
    if (!(hand.patch_radius >= 0.0 && hand.patch_radius <= 0.05)) h["patch_radius"].fail("expected a radius in [0, 0.05] m");
  }

  const YamlReader preshapes = h["preshapes"];
  for (const auto& pname : preshapes.keys()) {
    Preshape p;
    p.name = pname;
    const YamlReader values = preshapes[pname];
    for (const auto& jn : values.keys()) {
      const int j = m.findJoint(jn);
      if (j < 0 || !m.joints[j].movable()) values[jn].fail("unknown or fixed joint '" + jn + "'");
      const double v = values[jn].number();
      if (v < m.joints[j].lower || v > m.joints[j].upper) values[jn].fail("value outside the joint limits");
      p.values.emplace_back(m.joints[j].q_index, v);
    }
    hand.preshapes.push_back(p);
  }
  if (hand.preshapes.empty()) preshapes.fail("needs at least one preshape");

  // All hand links: the static ones, and everything a finger joint moves.
  for (int l : hand.static_links) hand.links.push_back(l);
  for (const auto& f : hand.fingers)
    for (const auto& j : f.joints) m.appendSubtree(m.joints[j.joint].child_link, hand.links);
  std::sort(hand.links.begin(), hand.links.end());
  hand.links.erase(std::unique(hand.links.begin(), hand.links.end()), hand.links.end());
  return hand;
}

/// True if `link` is `ancestor` or lies below it in the kinematic tree.
bool isBelow(const RobotModel& m, int link, int ancestor) {
  for (int l = link; l >= 0; l = m.links[l].parent_joint < 0 ? -1 : m.joints[m.links[l].parent_joint].parent_link)
    if (l == ancestor) return true;
  return false;
}

/// The hand description must agree with the robot's structure, or a plan for one hand would
/// move another: fingers are joints below the hand's base link, each in one finger only;
/// preshapes set only the hand's own finger joints; a hand's planning groups hold only joints
/// that carry the hand (between the root and its base link), so no finger and no other arm.
void checkHandStructure(const Robot& robot, const HandSpec& hand, const YamlReader& h) {
  const RobotModel& m = robot.model;
  const std::string& base = m.links[hand.base_link].name;
  std::map<int, std::string> finger_of;  // joint -> finger
  for (std::size_t i = 0; i < hand.fingers.size(); ++i)
    for (std::size_t k = 0; k < hand.fingers[i].joints.size(); ++k) {
      const int j = hand.fingers[i].joints[k].joint;
      const YamlReader field = h["fingers"].at(i)["joints"].at(k)["joint"];
      if (!isBelow(m, m.joints[j].parent_link, hand.base_link))
        field.fail("joint '" + m.joints[j].name + "' is not below the hand's base link '" + base + "'");
      const auto [it, fresh] = finger_of.emplace(j, hand.fingers[i].name);
      if (!fresh) field.fail("joint '" + m.joints[j].name + "' is already in finger '" + it->second + "'");
    }
  for (const auto& p : hand.preshapes)
    for (const auto& [q, v] : p.values)
      if (!finger_of.count(m.q_joints[q]))
        h["preshapes"][p.name][m.joints[m.q_joints[q]].name].fail("not a finger joint of hand '" + hand.name + "'");
  for (std::size_t g = 0; g < hand.groups.size(); ++g) {
    const std::string problem = groupMovesHand(robot, robot.groups.at(hand.groups[g]), hand);
    if (!problem.empty()) h["groups"].at(g).fail(problem);
  }
}

}  // namespace

std::string groupMovesHand(const Robot& robot, const JointGroup& group, const HandSpec& hand) {
  const RobotModel& m = robot.model;
  for (int q : group.q_indices) {
    const int j = m.q_joints[q];
    if (!m.isAncestorJoint(j, hand.base_link))
      return "group '" + group.name + "': joint '" + m.joints[j].name + "' does not carry hand '" + hand.name +
             "' (only joints between the robot's root and the hand's base link may)";
  }
  return "";
}

std::shared_ptr<const Robot> loadRobot(const std::string& urdf_path, const std::string& hands_path) {
  auto robot = std::make_shared<Robot>();
  robot->model = loadUrdf(urdf_path);
  robot->hands_source = hands_path;
  RobotModel& m = robot->model;

  // Parent/child links never count as self-collision.
  for (const auto& j : m.joints) robot->allowPair(j.parent_link, j.child_link);
  if (hands_path.empty()) return robot;

  const YamlReader root = YamlReader::load(hands_path);
  root.allowKeys({"format", "robot", "groups", "frames", "hands", "allowed_collisions"});
  if (root.has("format") && root["format"].integer() != 1) root["format"].fail("unsupported format (expected 1)");

  if (root.has("groups")) {
    const YamlReader groups = root["groups"];
    for (const auto& gname : groups.keys()) {
      robot->groups[gname] = makeJointGroup(m, gname, groups[gname].strings(), groups[gname].where());
    }
  }
  if (root.has("frames")) {
    const YamlReader frames = root["frames"];
    for (const auto& fname : frames.keys()) {
      const YamlReader f = frames[fname];
      f.allowKeys({"parent", "xyz", "rpy", "quaternion_wxyz"});
      const int parent = requireLink(m, f["parent"]);
      m.addFrame(fname, parent, f.pose(), f.where());
    }
  }
  if (root.has("hands")) {
    const YamlReader hands = root["hands"];
    for (const auto& hname : hands.keys()) {
      robot->hands.push_back(readHand(*robot, hname, hands[hname]));
      checkHandStructure(*robot, robot->hands.back(), hands[hname]);
    }
    // One joint, one finger: a joint claimed by two hands would be closed by both.
    std::map<int, std::string> hand_of;
    for (const auto& h : robot->hands)
      for (const auto& f : h.fingers)
        for (const auto& fj : f.joints) {
          const auto [it, fresh] = hand_of.emplace(fj.joint, h.name);
          if (!fresh && it->second != h.name)
            hands[h.name]["fingers"].fail("joint '" + m.joints[fj.joint].name + "' is also a finger joint of hand '" + it->second + "'");
        }
    // A finger link that the palm does not stop may overlap the palm: the same rule for
    // closing and for every later check.
    for (const auto& h : robot->hands)
      for (const auto& f : h.fingers)
        for (const auto& fj : f.joints)
          if (!fj.stop_on_palm)
            for (int sl : h.static_links) robot->allowPair(m.joints[fj.joint].child_link, sl);
  }
  if (root.has("allowed_collisions")) {
    const YamlReader pairs = root["allowed_collisions"];
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const YamlReader p = pairs.at(i);
      if (!p.isSequence() || p.size() != 2) p.fail("expected a pair [link_a, link_b]");
      robot->allowPair(requireLink(m, p.at(0)), requireLink(m, p.at(1)));
    }
  }
  return robot;
}

}  // namespace graspsim
