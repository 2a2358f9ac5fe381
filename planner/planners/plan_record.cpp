#include "planners/plan_record.h"

namespace graspsim {

PlanGrasp recordGrasp(const RobotModel& m, const HandSpec& hand, const std::string& preshape,
                      const HandClosingResult& closing, const GraspScore& score) {
  PlanGrasp g;
  g.hand = hand.name;
  g.preshape = preshape;
  for (int qi : hand.fingerQIndices()) g.hand_joint_values[m.joints[m.q_joints[qi]].name] = closing.q[qi];
  for (const auto& c : closing.contacts) g.contacts.push_back({c.p_W, c.n_W, m.links[c.link].name});
  g.epsilon = score.epsilon;
  g.quality = score.quality;
  g.force_closure = score.force_closure;
  return g;
}

void recordLiftOptions(const LiftCriterionOptions& l, std::map<std::string, double>& options) {
  options.insert({{"criterion_lift", 1.0}, {"lift_min_margin", l.min_margin}, {"lift_safety_factor", l.safety_factor},
                  {"lift_friction_margin", l.friction_margin}, {"lift_tilt_deg", l.tilt_deg}});
}

std::vector<std::string> jointNames(const RobotModel& m, const JointGroup& group) {
  std::vector<std::string> names;
  for (int j : group.joints) names.push_back(m.joints[j].name);
  return names;
}

}  // namespace graspsim
