#include "plan/plan.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"

namespace graspsim {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess: return "success";
    case PlanStatus::kTimeout: return "timeout";
  }
  return "?";
}

using nlohmann::json;

namespace {

json vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json pathJson(const std::vector<Eigen::VectorXd>& path) {
  json a = json::array();
  for (const auto& q : path) a.push_back(vec(q));
  return a;
}

json graspJson(const PlanGrasp& g) {
  json contacts = json::array();
  for (const auto& c : g.contacts)
    contacts.push_back({{"p", vec(c.p)}, {"n", vec(c.n)}, {"link", c.link}});
  json out = {{"hand", g.hand}, {"preshape", g.preshape}, {"hand_joint_values", g.hand_joint_values}, {"contacts", contacts},
              {"epsilon", g.epsilon}, {"quality", g.quality}, {"force_closure", g.force_closure}};
  if (g.lift_margin) out["lift_margin"] = *g.lift_margin;
  return out;
}

json armJson(const PlanArm& a) {
  return {{"hand", a.hand}, {"group", a.group}, {"joint_names", a.joint_names}, {"path", pathJson(a.path)},
          {"pruned_path", pathJson(a.pruned_path)}, {"grasp", graspJson(a.grasp)}};
}

/// Field access that names the field on failure.
struct Reader {
  const json& j;
  std::string where, path;

  Reader child(const std::string& key) const {
    const std::string p = path.empty() ? key : path + "." + key;
    if (!j.is_object() || !j.contains(key)) throw Error(where, p + ": missing");
    return {j.at(key), where, p};
  }
  Reader at(std::size_t i) const {
    if (!j.is_array() || i >= j.size()) throw Error(where, path + "[" + std::to_string(i) + "]: missing");
    return {j.at(i), where, path + "[" + std::to_string(i) + "]"};
  }
  bool has(const std::string& key) const { return j.is_object() && j.contains(key); }
  [[noreturn]] void fail(const std::string& what) const { throw Error(where, path.empty() ? what : path + ": " + what); }
  double number() const {
    if (!j.is_number()) fail("expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail("must be finite");
    return v;
  }
  /// A seed: a non-negative integer that fits 64 bits, read as an integer (a double would round
  /// seeds above 2^53).
  unsigned long long seed() const {
    if (j.is_number_unsigned()) return j.get<unsigned long long>();
    if (j.is_number_integer()) fail("must not be negative");
    if (j.is_number_float()) {
      const double v = j.get<double>();
      if (std::isfinite(v) && v >= 0 && v == std::floor(v) && v < 9007199254740992.0) return static_cast<unsigned long long>(v);
    }
    fail("expected a non-negative integer");
  }
  /// A count: a non-negative integer up to `max` (converting a double beyond the target type is
  /// undefined, so the range is checked first).
  long count(double max = 9007199254740992.0) const {
    const double v = number();
    if (v < 0 || v != std::floor(v) || v > max) fail("expected a non-negative integer count");
    return static_cast<long>(v);
  }
  std::string string() const {
    if (!j.is_string()) fail("expected a string");
    return j.get<std::string>();
  }
  bool boolean() const {
    if (!j.is_boolean()) fail("expected true or false");
    return j.get<bool>();
  }
  std::size_t size() const {
    if (!j.is_array()) fail("expected a list");
    return j.size();
  }
  Eigen::VectorXd vector() const {
    Eigen::VectorXd v(size());
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = at(static_cast<std::size_t>(i)).number();
    return v;
  }
  Eigen::Vector3d vector3() const {
    const Eigen::VectorXd v = vector();
    if (v.size() != 3) fail("expected 3 numbers");
    return v;
  }
  std::vector<Eigen::VectorXd> path_(std::size_t width) const {
    std::vector<Eigen::VectorXd> out;
    for (std::size_t i = 0; i < size(); ++i) {
      out.push_back(at(i).vector());
      if (static_cast<std::size_t>(out.back().size()) != width)
        at(i).fail("expected " + std::to_string(width) + " joint values");
    }
    return out;
  }
};

PlanGrasp readGrasp(const Reader& r) {
  PlanGrasp g;
  g.hand = r.child("hand").string();
  if (r.has("preshape")) g.preshape = r.child("preshape").string();
  const Reader values = r.child("hand_joint_values");
  if (!values.j.is_object()) values.fail("expected an object of joint values");
  for (const auto& [name, v] : values.j.items()) g.hand_joint_values[name] = values.child(name).number();
  const Reader contacts = r.child("contacts");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Reader c = contacts.at(i);
    g.contacts.push_back({c.child("p").vector3(), c.child("n").vector3(), c.child("link").string()});
  }
  g.epsilon = r.child("epsilon").number();
  g.quality = r.child("quality").number();
  g.force_closure = r.child("force_closure").boolean();
  if (r.has("lift_margin")) g.lift_margin = r.child("lift_margin").number();
  return g;
}

PlanArm readArm(const Reader& r) {
  PlanArm a;
  a.hand = r.child("hand").string();
  if (r.has("group")) a.group = r.child("group").string();
  const Reader names = r.child("joint_names");
  for (std::size_t i = 0; i < names.size(); ++i) a.joint_names.push_back(names.at(i).string());
  a.path = r.child("path").path_(a.joint_names.size());
  a.pruned_path = r.child("pruned_path").path_(a.joint_names.size());
  a.grasp = readGrasp(r.child("grasp"));
  return a;
}

json statsJson(const PlanStats& s) {
  json qot = json::array();
  for (const auto& [t, q] : s.quality_over_time) qot.push_back({t, q});
  return {{"total_time_s", s.total_time_s},     {"rrt_time_s", s.rrt_time_s},
          {"approach_time_s", s.approach_time_s}, {"score_time_s", s.score_time_s},
          {"nodes", s.nodes},                   {"collision_checks", s.collision_checks},
          {"approach_trajectories", s.approach_trajectories}, {"grasp_scores", s.grasp_scores},
          {"iterations", s.iterations},         {"quality_over_time", qot},
          {"approach_sphere_counts", s.approach_sphere_counts}, {"approach_sphere_attempts", s.approach_sphere_attempts},
          {"approach_sphere_successes", s.approach_sphere_successes}, {"approach_sphere_blocked", s.approach_sphere_blocked},
          {"extra", s.extra}};
}

PlanStats readStats(const Reader& s) {
  PlanStats st;
  auto num = [&](const char* k, double& out) {
    if (s.has(k)) out = s.child(k).number();
  };
  auto count = [&](const char* k, long& out) {
    if (s.has(k)) out = s.child(k).count();
  };
  num("total_time_s", st.total_time_s);
  num("rrt_time_s", st.rrt_time_s);
  num("approach_time_s", st.approach_time_s);
  num("score_time_s", st.score_time_s);
  count("nodes", st.nodes);
  count("collision_checks", st.collision_checks);
  count("approach_trajectories", st.approach_trajectories);
  count("grasp_scores", st.grasp_scores);
  count("iterations", st.iterations);
  if (s.has("quality_over_time")) {
    const Reader q = s.child("quality_over_time");
    for (std::size_t i = 0; i < q.size(); ++i) st.quality_over_time.emplace_back(q.at(i).at(0).number(), q.at(i).at(1).number());
  }
  auto counts = [&](const char* k, std::vector<int>& out) {
    if (!s.has(k)) return;
    const Reader c = s.child(k);
    for (std::size_t i = 0; i < c.size(); ++i) out.push_back(static_cast<int>(c.at(i).count(2147483647.0)));
  };
  counts("approach_sphere_counts", st.approach_sphere_counts);
  counts("approach_sphere_attempts", st.approach_sphere_attempts);
  counts("approach_sphere_successes", st.approach_sphere_successes);
  counts("approach_sphere_blocked", st.approach_sphere_blocked);
  if (s.has("extra")) {
    const Reader e = s.child("extra");
    if (!e.j.is_object()) e.fail("expected an object of numbers");
    for (const auto& [k, v] : e.j.items()) st.extra[k] = e.child(k).number();
  }
  return st;
}

}  // namespace

const std::map<std::string, double>& closedFingerValues(const Plan& plan, std::size_t i) {
  const auto& own = plan.arms[i].grasp.hand_joint_values;
  return own.empty() ? plan.grasp.hand_joint_values : own;
}

const std::vector<PlanContact>& plannedContacts(const Plan& plan, std::size_t i) {
  const auto& own = plan.arms[i].grasp.contacts;
  return own.empty() ? plan.grasp.contacts : own;
}

std::vector<PlanContact> allPlannedContacts(const Plan& plan) {
  if (!plan.grasp.contacts.empty()) return plan.grasp.contacts;
  std::vector<PlanContact> out;
  for (const PlanArm& arm : plan.arms) out.insert(out.end(), arm.grasp.contacts.begin(), arm.grasp.contacts.end());
  return out;
}

namespace {

bool sameContact(const PlanContact& a, const PlanContact& b) { return a.p == b.p && a.n == b.n && a.link == b.link; }

/// The first field in which two grasps differ (".contacts[2]", ".epsilon"), "" when they agree.
std::string graspDifference(const PlanGrasp& a, const PlanGrasp& b) {
  if (a.hand != b.hand) return ".hand";
  if (a.preshape != b.preshape) return ".preshape";
  for (const auto& [name, v] : a.hand_joint_values)
    if (auto it = b.hand_joint_values.find(name); it == b.hand_joint_values.end() || it->second != v)
      return ".hand_joint_values." + name;
  for (const auto& [name, v] : b.hand_joint_values)
    if (!a.hand_joint_values.count(name)) return ".hand_joint_values." + name;
  if (a.contacts.size() != b.contacts.size()) return ".contacts";
  for (std::size_t i = 0; i < a.contacts.size(); ++i)
    if (!sameContact(a.contacts[i], b.contacts[i])) return ".contacts[" + std::to_string(i) + "]";
  if (a.epsilon != b.epsilon) return ".epsilon";
  if (a.quality != b.quality) return ".quality";
  if (a.force_closure != b.force_closure) return ".force_closure";
  if (a.lift_margin != b.lift_margin) return ".lift_margin";
  return "";
}

}  // namespace

void setSingleArm(Plan& plan, PlanArm arm) {
  plan.grasp = arm.grasp;
  plan.arms = {std::move(arm)};
}

void checkGraspCopies(const Plan& plan, const std::string& where) {
  if (plan.arms.size() == 1) {
    const std::string d = graspDifference(plan.grasp, plan.arms[0].grasp);
    if (!d.empty())
      throw Error(where, "grasp" + d + ": differs from arms[0].grasp" + d +
                             "; a single-arm plan's grasp is arms[0]'s, and its two copies must agree");
    return;
  }
  std::vector<PlanContact> arm_contacts;
  for (std::size_t k = 0; k < plan.arms.size(); ++k) {
    const PlanGrasp& own = plan.arms[k].grasp;
    const std::string field = "arms[" + std::to_string(k) + "].grasp";
    for (const auto& [name, v] : own.hand_joint_values)
      if (auto it = plan.grasp.hand_joint_values.find(name); it == plan.grasp.hand_joint_values.end() || it->second != v)
        throw Error(where, "grasp.hand_joint_values." + name + ": differs from " + field + ".hand_joint_values." + name +
                               "; the combined grasp holds each hand's finger values unchanged");
    arm_contacts.insert(arm_contacts.end(), own.contacts.begin(), own.contacts.end());
  }
  // An older plan may keep its contacts in one place only; where both have them they agree.
  if (plan.grasp.contacts.empty() || arm_contacts.empty()) return;
  const bool same = arm_contacts.size() == plan.grasp.contacts.size() &&
                    std::equal(arm_contacts.begin(), arm_contacts.end(), plan.grasp.contacts.begin(), sameContact);
  if (!same)
    throw Error(where, "grasp.contacts: differs from the arms' grasp contacts; the combined grasp holds the arms' "
                       "contacts in arm order");
}

std::string planToJson(const Plan& plan) {
  json j;
  j["format"] = Plan::kFormat;
  j["status"] = toString(plan.status);
  j["scene"] = plan.scene;
  j["planner"] = plan.planner;
  j["seed"] = plan.seed;
  j["options"] = plan.options;
  if (plan.arms.size() == 1) {
    const PlanArm& a = plan.arms.front();
    j["hand"] = a.hand;
    j["group"] = a.group;
    j["joint_names"] = a.joint_names;
    j["path"] = pathJson(a.path);
    j["pruned_path"] = pathJson(a.pruned_path);
  }
  json arms = json::array();
  for (const auto& a : plan.arms) arms.push_back(armJson(a));
  j["arms"] = arms;
  j["grasp"] = graspJson(plan.grasp);
  j["stats"] = statsJson(plan.stats);
  if (!plan.hand_stats.empty()) {
    json hands = json::object();
    for (const auto& [hand, s] : plan.hand_stats) hands[hand] = statsJson(s);
    j["stats"]["hands"] = hands;
  }
  if (!plan.search.empty()) {
    auto edges = [](const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& list) {
      json a = json::array();
      for (const auto& [p0, p1] : list) a.push_back({p0.x(), p0.y(), p0.z(), p1.x(), p1.y(), p1.z()});
      return a;
    };
    j["search"] = {{"tree_edges", edges(plan.search.tree_edges)},
                   {"approach_edges", edges(plan.search.approach_edges)},
                   {"approach_sphere", {{"centre", vec(plan.search.sphere_centre)}, {"subdivisions", plan.search.sphere_subdivisions}}}};
  }
  return j.dump(1);
}

Plan planFromJson(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    // Not only syntax: a number too large for a double (1e400) is nlohmann's out_of_range.
    throw Error(where, std::string("malformed JSON: ") + e.what());
  }
  const Reader r{j, where, ""};
  if (!j.is_object()) r.fail("expected a JSON object");
  const double format = r.child("format").number();
  if (format != Plan::kFormat) r.child("format").fail("unsupported plan format");
  Plan p;
  const std::string status = r.child("status").string();
  if (status != toString(PlanStatus::kSuccess) && status != toString(PlanStatus::kTimeout))
    r.child("status").fail("expected success or timeout");
  p.status = status == toString(PlanStatus::kSuccess) ? PlanStatus::kSuccess : PlanStatus::kTimeout;
  p.scene = r.child("scene").string();
  if (r.has("planner")) p.planner = r.child("planner").string();
  p.seed = r.child("seed").seed();
  if (r.has("options"))
    for (const auto& [k, v] : r.child("options").j.items()) p.options[k] = r.child("options").child(k).number();
  const Reader arms = r.child("arms");
  for (std::size_t i = 0; i < arms.size(); ++i) p.arms.push_back(readArm(arms.at(i)));
  p.grasp = readGrasp(r.child("grasp"));
  // A single-arm plan's top-level fields are copies of arms[0]'s (plan.h): the copies agree,
  // or the file is refused, so that an edit of one copy is never silently ignored.
  if (p.arms.size() == 1) {
    const json& arm = j.at("arms").at(0);
    for (const char* key : {"hand", "group", "joint_names", "path", "pruned_path"})
      if (j.contains(key) && (!arm.contains(key) || j.at(key) != arm.at(key)))
        r.child(key).fail(std::string("differs from arms[0].") + key +
                          "; a single-arm plan's top-level fields are copies of arms[0]'s, and the copies must agree");
  }
  checkGraspCopies(p, where);
  if (r.has("stats")) {
    const Reader s = r.child("stats");
    p.stats = readStats(s);
    if (s.has("hands")) {
      const Reader hands = s.child("hands");
      if (!hands.j.is_object()) hands.fail("expected an object of per-hand statistics");
      for (const auto& [hand, v] : hands.j.items()) p.hand_stats[hand] = readStats(hands.child(hand));
    }
  }
  if (r.has("search")) {
    const Reader s = r.child("search");
    auto edges = [&](const char* key, std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& out) {
      if (!s.has(key)) return;
      const Reader list = s.child(key);
      for (std::size_t i = 0; i < list.size(); ++i) {
        const Eigen::VectorXd e = list.at(i).vector();
        if (e.size() != 6) list.at(i).fail("expected 6 numbers");
        out.emplace_back(e.head<3>(), e.tail<3>());
      }
    };
    edges("tree_edges", p.search.tree_edges);
    edges("approach_edges", p.search.approach_edges);
    if (s.has("approach_sphere")) {
      p.search.sphere_centre = s.child("approach_sphere").child("centre").vector3();
      const Reader sub = s.child("approach_sphere").child("subdivisions");
      const double level = sub.number();
      // The sphere has 20 * 4^level faces: a level beyond a few would only cost memory.
      if (level != std::floor(level) || level < 0 || level > 6) sub.fail("expected an integer in [0, 6]");
      p.search.sphere_subdivisions = static_cast<int>(level);
    }
  }
  return p;
}

void savePlan(const Plan& plan, const std::string& path) { writeTextFile(path, planToJson(plan) + "\n"); }

Plan loadPlan(const std::string& path) { return planFromJson(readTextFile(path, "plan file"), path); }

}  // namespace graspsim
