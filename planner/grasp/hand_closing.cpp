#include "grasp/hand_closing.h"

#include <algorithm>

#include "core/error.h"
#include "grasp/contact_patch.h"

namespace graspsim {

namespace {

struct JointState {
  FingerJoint spec;
  std::vector<int> moved_links;  // links this joint moves
  std::vector<int> others;       // hand links of the other fingers
  bool moving = true;
};

/// Whether a finger link may not enter the static hand links: the flag of the finger joint it
/// hangs from (links moved by a joint keep their own joint's rule).
bool stopsOnPalm(const RobotModel& m, const HandSpec& hand, int link) {
  for (const auto& f : hand.fingers)
    for (const auto& fj : f.joints)
      if (m.joints[fj.joint].child_link == link) return fj.stop_on_palm;
  return true;
}

}  // namespace

int requirePreshape(const HandSpec& hand, const std::string& name, const std::string& where) {
  if (name.empty()) return 0;
  for (std::size_t i = 0; i < hand.preshapes.size(); ++i)
    if (hand.preshapes[i].name == name) return static_cast<int>(i);
  throw Error(where, "hand '" + hand.name + "' has no preshape '" + name + "'");
}

void applyPreshape(const HandSpec& hand, int preshape, Eigen::VectorXd& q_full) {
  for (const auto& [qi, v] : hand.preshapes.at(preshape).values) q_full[qi] = v;
}

HandClosingResult closeHand(CollisionWorld& world, const HandSpec& hand, const Eigen::VectorXd& q_full,
                            const HandClosingOptions& options) {
  const RobotModel& m = world.model();
  // Per finger: its links; per joint: the links it moves and the links it must not enter.
  std::vector<std::vector<int>> finger_links(hand.fingers.size());
  for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
    for (const auto& fj : hand.fingers[f].joints) m.appendSubtree(m.joints[fj.joint].child_link, finger_links[f]);
    std::sort(finger_links[f].begin(), finger_links[f].end());
    finger_links[f].erase(std::unique(finger_links[f].begin(), finger_links[f].end()), finger_links[f].end());
  }
  std::vector<std::vector<JointState>> fingers(hand.fingers.size());
  for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
    for (const auto& fj : hand.fingers[f].joints) {
      JointState js;
      js.spec = fj;
      m.appendSubtree(m.joints[fj.joint].child_link, js.moved_links);
      for (std::size_t g = 0; g < hand.fingers.size(); ++g)
        if (g != f) js.others.insert(js.others.end(), finger_links[g].begin(), finger_links[g].end());
      fingers[f].push_back(js);
    }
  }

  const Eigen::VectorXd q_before = world.configuration();
  HandClosingResult out;
  out.q = q_full;
  std::vector<bool> palm_stops(m.links.size(), true);
  for (int l : hand.links) palm_stops[l] = stopsOnPalm(m, hand, l);
  auto blocked = [&](const JointState& js) {
    for (int l : js.moved_links) {
      if (world.linkHitsObject(l) || world.linkHitsEnvironment(l)) return true;
      for (int o : js.others)
        if (world.linksCollide(l, o)) return true;
      if (palm_stops[l])
        for (int sl : hand.static_links)
          if (world.linksCollide(l, sl)) return true;
    }
    return false;
  };

  // Lockstep rounds: each moving joint of each finger takes one step. A step moves only the
  // links below its joint, so only those are updated (CollisionWorld::setJointValue).
  world.setConfiguration(out.q);
  bool any_moving = true;
  while (any_moving) {
    any_moving = false;
    for (auto& finger : fingers) {
      for (auto& js : finger) {
        if (!js.moving) continue;
        const Joint& joint = m.joints[js.spec.joint];
        const double limit = js.spec.direction > 0 ? joint.upper : joint.lower;
        const double from = out.q[js.spec.q_index];
        const double step = joint.type == JointType::Prismatic ? options.prismatic_step : options.step;
        double to = from + js.spec.direction * step;
        const bool at_limit = js.spec.direction > 0 ? to >= limit : to <= limit;
        if (at_limit) to = limit;
        out.q[js.spec.q_index] = to;
        world.setJointValue(js.spec.q_index, to);
        ++out.steps;
        if (blocked(js)) {
          // Bisect between the last free value and the blocked one.
          double free_value = from, hit_value = to;
          for (int k = 0; k < options.refine_iterations; ++k) {
            const double mid = 0.5 * (free_value + hit_value);
            out.q[js.spec.q_index] = mid;
            world.setJointValue(js.spec.q_index, mid);
            ++out.steps;
            (blocked(js) ? hit_value : free_value) = mid;
          }
          out.q[js.spec.q_index] = free_value;
          world.setJointValue(js.spec.q_index, free_value);
          js.moving = false;
        } else if (at_limit) {
          js.moving = false;
        }
        any_moving = any_moving || js.moving;
      }
    }
  }

  // Contacts: the contact links that ended up touching the object, one point each or their
  // patches (the hand's contact model).
  world.setConfiguration(out.q);
  ContactPatchOptions patch;
  patch.distance = options.contact_distance;
  patch.max_points = hand.patch_points;
  for (const auto& p : world.objectProximities(hand.contact_links, options.contact_distance)) {
    std::vector<GraspContactPoint> points;
    if (hand.contact_model == ContactModel::Patch) points = contactPatch(world, p.link, patch);
    if (points.empty()) points.push_back({p.link, p.p_object_W, p.n_object_W, p.distance});
    out.contacts.insert(out.contacts.end(), points.begin(), points.end());
  }
  world.setConfiguration(q_before);
  return out;
}

}  // namespace graspsim
