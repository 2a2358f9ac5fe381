#pragma once
// Plan: what a planner returns and other tools read (validate, simulate, render, bench).
// A plain struct with a versioned JSON round trip (format 1). World frame, SI units.
//
// Single-arm plans fill `arms` with one entry; bimanual plans with two ("left", "right") and
// the combined grasp in `grasp`.
//
// One fact, one home. arms[i] is where arm i's hand, group, joints, paths and grasp live. Two
// kinds of copies exist in files, for readers that want a plan's grasp without knowing how many
// arms it has, and every graspsim reader treats them by one rule:
//  - single-arm plans: the top-level hand, group, joint_names, path, pruned_path and grasp are
//    copies of arms[0]'s (readers outside graspsim expect them there). They must agree: planFromJson
//    refuses a file whose copies differ, naming the field, so a tool that edits one copy only
//    is told so instead of being silently ignored; in memory Plan::grasp is the same copy, and
//    checkPlanForScene refuses a plan whose grasp differs from arms[0].grasp.
//  - bimanual plans (planner "bimanual-grasp-rrt"): arms[k].grasp is hand k's own grasp (its
//    contacts, closed finger values and its own ε, ϱ, force closure); `grasp` is the two-handed
//    grasp (hand "both", the union of both hands' contacts and finger values, ε, ϱ and force
//    closure of the union). The union must agree with the arms' grasps: each arm's finger values
//    appear in it unchanged, and its contacts are the arms' contacts in arm order.
// Per-arm facts are read through closedFingerValues() and plannedContacts(), which also read
// older bimanual plans whose arms carry no grasp of their own (then the union is the only copy).
//
// `stats` of a bimanual plan sums both sides' figures (times are thread-seconds: with two threads
// rrt + approach + score can exceed total) plus the pairing figures in stats.extra, and
// `hand_stats` (JSON: stats.hands.<hand>) keeps each side's own figures.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace graspsim {

struct PlanContact {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< on the object surface, world
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  ///< object's outward surface normal, world (unit)
  std::string link;                             ///< the finger link that touches
};

struct PlanGrasp {
  std::string hand;                                 ///< "right", "left", or "both"
  std::string preshape;                             ///< the hand preshape during the approach ("" = the hand's first)
  std::map<std::string, double> hand_joint_values;  ///< closed finger joints (rad)
  std::vector<PlanContact> contacts;
  double epsilon = 0.0;  ///< grasp wrench space ε
  double quality = 0.0;  ///< ϱ = ε / ε′
  bool force_closure = false;
  /// The lift criterion's margin (grasp/lift_criterion.h) when the planner scored by it
  /// (`--criterion lift`); absent from the file otherwise.
  std::optional<double> lift_margin;
};

struct PlanArm {
  std::string hand;
  std::string group;
  std::vector<std::string> joint_names;     ///< the planning group's joints, in path order
  std::vector<Eigen::VectorXd> path;        ///< raw solution, start first
  std::vector<Eigen::VectorXd> pruned_path; ///< after shortcutting
  PlanGrasp grasp;
};

struct PlanStats {
  double total_time_s = 0, rrt_time_s = 0, approach_time_s = 0, score_time_s = 0;
  long nodes = 0, collision_checks = 0, approach_trajectories = 0, grasp_scores = 0, iterations = 0;
  std::vector<std::pair<double, double>> quality_over_time;  ///< (t s, best ϱ so far)
  std::vector<int> approach_sphere_counts;                   ///< nodes filed per ApproachSphere face
  /// Per face, grasp attempts made from its nodes, of them those whose grasp was a candidate
  /// (force closure, or the lift criterion's pass), and of the failures those blocked by an
  /// obstacle (Fig. 4b extended; what the learned approach rule draws by). Empty in plans of
  /// planners without an ApproachSphere.
  std::vector<int> approach_sphere_attempts, approach_sphere_successes, approach_sphere_blocked;
  std::map<std::string, double> extra;                       ///< planner-specific figures
};

/// What the search looked like, for pictures (optional in files: written by `plan --save-search`).
struct PlanSearch {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> tree_edges;      ///< GCP positions at both ends of RRT edges
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> approach_edges;  ///< GCP positions along approach motions
  Eigen::Vector3d sphere_centre = Eigen::Vector3d::Zero();                  ///< ApproachSphere centre (world)
  int sphere_subdivisions = 2;                                              ///< geodesic level (faces: 20 * 4^level)
  bool empty() const { return tree_edges.empty() && approach_edges.empty(); }
};

/// Whether the planner found a grasp within its budget (a time-out is an outcome, not an error).
enum class PlanStatus { kSuccess, kTimeout };
const char* toString(PlanStatus status);  ///< "success", "timeout" (the plan file's words)

struct Plan {
  static constexpr int kFormat = 1;
  PlanStatus status = PlanStatus::kTimeout;
  std::string scene;               ///< scene file
  std::string planner = "grasp-rrt";
  unsigned long long seed = 0;
  std::map<std::string, double> options;  ///< the planner options used (numbers; flags as 0/1)
  std::vector<PlanArm> arms;
  PlanGrasp grasp;  ///< the grasp (single arm: a copy of arms[0].grasp; bimanual: the union)
  PlanStats stats;
  std::map<std::string, PlanStats> hand_stats;  ///< bimanual: each side's own figures, by hand (JSON stats.hands)
  PlanSearch search;

  bool success() const { return status == PlanStatus::kSuccess; }
};

/// The closed finger values of arm `i`, as every reader takes them: the arm's own grasp, else
/// (an older bimanual plan) the plan's combined one.
const std::map<std::string, double>& closedFingerValues(const Plan& plan, std::size_t i);
/// The planned contacts of arm `i`, by the same rule.
const std::vector<PlanContact>& plannedContacts(const Plan& plan, std::size_t i);
/// Every planned contact of the plan: the combined grasp's, else the arms' in arm order.
std::vector<PlanContact> allPlannedContacts(const Plan& plan);

/// Makes `arm` the plan's only arm, its grasp also the plan's (the copy the rule above asks for):
/// how single-arm planners fill a plan.
void setSingleArm(Plan& plan, PlanArm arm);

/// Throws Error naming `where` and the field when the plan's grasp copies disagree (the rule
/// above): a single-arm plan whose `grasp` differs from arms[0].grasp, a bimanual plan whose
/// combined grasp does not hold an arm's finger values or contacts.
void checkGraspCopies(const Plan& plan, const std::string& where);

/// JSON text of a plan (pretty-printed).
std::string planToJson(const Plan& plan);
/// Parses a plan; throws Error naming `where` (a file name) and the field on bad input, also
/// when the copies of a fact disagree (the rule above).
Plan planFromJson(const std::string& text, const std::string& where);
/// File variants.
void savePlan(const Plan& plan, const std::string& path);
Plan loadPlan(const std::string& path);

}  // namespace graspsim
