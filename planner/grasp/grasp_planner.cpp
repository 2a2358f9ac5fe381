#include "grasp/grasp_planner.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "collision/collision_world.h"
#include "core/arguments.h"
#include "core/error.h"
#include "core/text_file.h"
#include "core/math.h"
#include "geometry/mesh.h"

namespace graspsim {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

/// The free hand at one GCP pose: moves the floating links there and tests them.
class FreeHand {
 public:
  FreeHand(CollisionWorld& world, const HandSpec& hand, const Eigen::VectorXd& q_full) : world_(world) {
    const RobotModel& m = world.model();
    links_ = handSubtreeLinks(m, hand);
    for (int l : links_)
      if (!m.links[l].collision.empty()) geometric_.push_back(l);
    RobotState s;
    s.q = q_full;
    updateKinematics(m, world.scene().X_WR, s);
    X_GW0_ = framePose(m, s, hand.gcp_frame).inverse();
    world_.clearFloatingLinks();
    world_.setConfiguration(q_full);
  }
  ~FreeHand() { world_.clearFloatingLinks(); }

  /// Puts the GCP at X_WG; true if any hand link touches the object or an obstacle. The world
  /// stays at q_full (closeHand restores it), so the approach always tests the open hand.
  bool collidesAt(const Eigen::Isometry3d& X_WG) {
    world_.setFloatingLinks(links_, X_WG * X_GW0_);
    for (int l : geometric_)
      if (world_.linkHitsObject(l) || world_.linkHitsEnvironment(l)) return true;
    return false;
  }

 private:
  CollisionWorld& world_;
  std::vector<int> links_, geometric_;
  Eigen::Isometry3d X_GW0_;
};

Eigen::Vector3d vec3(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) throw Error(where, "expected 3 numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

}  // namespace

std::vector<int> handSubtreeLinks(const RobotModel& model, const HandSpec& hand) {
  std::vector<int> out;
  model.appendSubtree(hand.base_link, out);
  return out;
}

void GraspPlannerOptions::validate() const {
  if (count < 1) throw Error("count", "must be at least 1");
  if (max_trials < 0) throw Error("max_trials", "must be >= 0 (0: 200 per grasp wanted)");
  requireSeconds("timeout_s", timeout_s, kMaxPlanningSeconds);
  if (!(evaluation.min_quality >= 0.0)) throw Error("evaluation.min_quality", "must be >= 0");
}

GraspSet planGrasps(std::shared_ptr<const Scene> scene, const GraspPlannerOptions& o, std::uint64_t seed) {
  const auto t0 = Clock::now();
  o.validate();
  const HandSpec& hand = scene->robot->requireHand(o.hand.empty() ? scene->task.hands.front() : o.hand, "hand");
  const int preshape = requirePreshape(hand, o.preshape, "preshape");
  const RobotModel& m = scene->robot->model;
  CollisionWorld world(scene);
  const GraspEvaluator evaluator(*scene, o.evaluation, sharedOwsCache());
  Eigen::VectorXd q0 = scene->q_start;
  applyPreshape(hand, preshape, q0);
  FreeHand free_hand(world, hand, q0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> roll_dist(0.0, 2.0 * M_PI);

  GraspSet out;
  out.scene = scene->source;
  out.object = scene->object.name;
  out.hand = hand.name;
  out.preshape = hand.preshapes[preshape].name;
  out.min_quality = o.evaluation.min_quality;
  const long max_trials = o.max_trials > 0 ? o.max_trials : 200L * o.count;
  const Eigen::Isometry3d& X_WO = scene->object.X_WO;
  std::vector<SurfacePoint> samples;
  std::size_t next = 0;
  while (static_cast<int>(out.grasps.size()) < o.count && out.trials < max_trials) {
    if (o.timeout_s > 0.0 && std::chrono::duration<double>(Clock::now() - t0).count() >= o.timeout_s) break;
    ++out.trials;
    if (next == samples.size()) {
      samples = sampleSurfaceUniform(*scene->object.mesh, 64, rng);
      next = 0;
    }
    const SurfacePoint sp = samples[next++];
    const Eigen::Vector3d p_W = X_WO * sp.p, n_W = X_WO.linear() * sp.n;
    // Orientation: approach axis against the normal, a random roll about it.
    const Eigen::Vector3d a_W = -n_W;
    Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
    X_WG.linear() = rotationAbout(a_W, roll_dist(rng)) *
                    Eigen::Quaterniond::FromTwoVectors(hand.approach_G, a_W).toRotationMatrix();
    auto at = [&](double s) {
      X_WG.translation() = p_W + n_W * s;
      return X_WG;
    };
    // Forward from the standoff until the hand touches something.
    double s_free = o.standoff;
    if (free_hand.collidesAt(at(s_free))) continue;
    double s_hit = NAN;
    for (double s = s_free - o.approach_step; s >= -o.overshoot; s -= o.approach_step) {
      if (free_hand.collidesAt(at(s))) {
        s_hit = s;
        break;
      }
      s_free = s;
    }
    if (std::isnan(s_hit)) continue;  // passed through (a hole in the model) without touching
    for (int k = 0; k < o.refine_iterations; ++k) {
      const double mid = 0.5 * (s_free + s_hit);
      (free_hand.collidesAt(at(mid)) ? s_hit : s_free) = mid;
    }
    const Eigen::Isometry3d X_WG_grasp = at(s_free);
    free_hand.collidesAt(X_WG_grasp);  // leave the hand at the free pose for closing
    const HandClosingResult closing = closeHand(world, hand, q0, o.closing);
    const GraspScore score = evaluator.score(closing.contacts);
    if (!score.accepted) continue;
    PlannedGrasp g;
    g.X_OG = X_WO.inverse() * X_WG_grasp;
    for (int qi : hand.fingerQIndices()) g.finger_values[m.joints[m.q_joints[qi]].name] = closing.q[qi];
    g.contacts = score.contacts;
    g.epsilon = score.epsilon;
    g.quality = score.quality;
    out.grasps.push_back(g);
  }
  out.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

std::string graspSetToJson(const GraspSet& set) {
  json grasps = json::array();
  for (const auto& g : set.grasps) {
    const Eigen::Vector4d q = quaternionWxyz(g.X_OG.linear());
    const Eigen::Vector3d& t = g.X_OG.translation();
    grasps.push_back({{"gcp_pose_object", {{"xyz", {t.x(), t.y(), t.z()}}, {"quat_wxyz", {q[0], q[1], q[2], q[3]}}}},
                      {"finger_values", g.finger_values},
                      {"contacts", g.contacts},
                      {"epsilon", g.epsilon},
                      {"quality", g.quality}});
  }
  const json j{{"format", 1},          {"scene", set.scene},       {"object", set.object},
               {"hand", set.hand},     {"preshape", set.preshape}, {"min_quality", set.min_quality},
               {"trials", set.trials}, {"time_s", set.time_s},     {"grasps", grasps}};
  return j.dump(2) + "\n";
}

GraspSet graspSetFromJson(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const std::exception& e) {
    throw Error(where, std::string("not JSON: ") + e.what());
  }
  GraspSet set;
  try {
    if (!j.is_object()) throw Error(where, "expected a JSON object");
    if (j.value("format", 0) != 1) throw Error(where + ": format", "expected 1");
    for (const char* key : {"hand", "grasps"})
      if (!j.contains(key)) throw Error(where + ": " + key, "missing");
    set.scene = j.value("scene", "");
    set.object = j.value("object", "");
    set.hand = j.at("hand").get<std::string>();
    set.preshape = j.value("preshape", "");
    set.min_quality = j.value("min_quality", 0.0);
    set.trials = j.value("trials", 0L);
    set.time_s = j.value("time_s", 0.0);
    if (!j.at("grasps").is_array()) throw Error(where + ": grasps", "expected an array");
    for (std::size_t i = 0; i < j.at("grasps").size(); ++i) {
      const json& g = j.at("grasps")[i];
      const std::string at = where + ": grasps[" + std::to_string(i) + "]";
      if (!g.contains("gcp_pose_object")) throw Error(at + ".gcp_pose_object", "missing");
      const json& pose = g.at("gcp_pose_object");
      if (!pose.contains("xyz") || !pose.contains("quat_wxyz"))
        throw Error(at + ".gcp_pose_object", "needs xyz and quat_wxyz");
      PlannedGrasp pg;
      pg.X_OG.translation() = vec3(pose.at("xyz"), at + ".gcp_pose_object.xyz");
      const json& qj = pose.at("quat_wxyz");
      if (!qj.is_array() || qj.size() != 4) throw Error(at + ".gcp_pose_object.quat_wxyz", "expected 4 numbers");
      Eigen::Quaterniond q(qj[0].get<double>(), qj[1].get<double>(), qj[2].get<double>(), qj[3].get<double>());
      if (!(q.norm() > 0.5 && q.norm() < 1.5)) throw Error(at + ".gcp_pose_object.quat_wxyz", "not a unit quaternion");
      pg.X_OG.linear() = q.normalized().toRotationMatrix();
      if (g.contains("finger_values")) pg.finger_values = g.at("finger_values").get<std::map<std::string, double>>();
      pg.contacts = g.value("contacts", 0);
      pg.epsilon = g.value("epsilon", 0.0);
      pg.quality = g.value("quality", 0.0);
      set.grasps.push_back(pg);
    }
  } catch (const json::exception& e) {
    throw Error(where, std::string("bad grasp set: ") + e.what());
  }
  return set;
}

void saveGraspSet(const GraspSet& set, const std::string& path) {
  writeTextFile(path, graspSetToJson(set));
}

GraspSet loadGraspSet(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw Error(path, "cannot open");
  std::stringstream ss;
  ss << f.rdbuf();
  return graspSetFromJson(ss.str(), path);
}

}  // namespace graspsim
