#include "render/plan_overlays.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "grasp/approach_sphere.h"
#include "robot/kinematics.h"

namespace graspsim::render {
namespace {

constexpr Overlay kAllOverlays[] = {Overlay::Tree, Overlay::Approach, Overlay::Path, Overlay::Cones, Overlay::Sphere};

// A cone with its apex at the origin opening along +z: height h, base radius r, closed base.
std::shared_ptr<const TriangleMesh> coneMesh(double h, double r, int segments) {
  auto m = std::make_shared<TriangleMesh>();
  m->vertices.emplace_back(0, 0, 0);  // apex
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * M_PI * k / segments;
    m->vertices.emplace_back(r * std::cos(a), r * std::sin(a), h);
  }
  const int centre = static_cast<int>(m->vertices.size());
  m->vertices.emplace_back(0, 0, h);
  for (int k = 0; k < segments; ++k) {
    const int a = 1 + k, b = 1 + (k + 1) % segments;
    m->triangles.emplace_back(0, b, a);       // mantle, outward
    m->triangles.emplace_back(centre, a, b);  // base, facing +z
  }
  return m;
}

// A rotation taking +z onto the unit vector n.
Eigen::Matrix3d rotationZTo(const Eigen::Vector3d& n) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
}

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> polyline(const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segs;
  for (std::size_t i = 1; i < points.size(); ++i) segs.emplace_back(points[i - 1], points[i]);
  return segs;
}

std::string armWhere(const std::string& where, std::size_t i) { return where + ": arms[" + std::to_string(i) + "]"; }

}  // namespace

Overlay overlayFromName(const std::string& name, const std::string& where) {
  for (Overlay o : kAllOverlays)
    if (name == overlayName(o)) return o;
  throw Error(where, "unknown overlay '" + name + "' (expected tree, approach, path, cones or sphere)");
}

const char* overlayName(Overlay o) {
  switch (o) {
    case Overlay::Tree: return "tree";
    case Overlay::Approach: return "approach";
    case Overlay::Path: return "path";
    case Overlay::Cones: return "cones";
    case Overlay::Sphere: return "sphere";
  }
  return "?";
}

std::vector<Overlay> parseOverlayList(const std::string& list, const std::string& where) {
  std::vector<Overlay> out;
  std::size_t start = 0;
  while (start <= list.size() && !list.empty()) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const Overlay o = overlayFromName(item, where);
    if (std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

PlanState planStateFromName(const std::string& name, const std::string& where) {
  if (name == "start") return PlanState::Start;
  if (name == "grasp") return PlanState::Grasp;
  throw Error(where, "unknown state '" + name + "' (expected start or grasp)");
}

Eigen::VectorXd planConfiguration(const Scene& scene, const Plan& plan, PlanState state, const std::string& where) {
  Eigen::VectorXd q = scene.q_start;
  if (state == PlanState::Start) return q;
  const RobotModel& model = scene.robot->model;
  if (plan.arms.empty()) throw Error(where, "arms: the plan has no arm, so there is no grasp state");
  // Each arm at the end of its path.
  for (std::size_t i = 0; i < plan.arms.size(); ++i) {
    const PlanArm& arm = plan.arms[i];
    const std::string w = armWhere(where, i);
    const auto& path = arm.pruned_path.empty() ? arm.path : arm.pruned_path;
    if (path.empty()) throw Error(w, "path and pruned_path are empty: no grasp configuration");
    const JointGroup group = makeJointGroup(model, arm.group, arm.joint_names, w + ".joint_names");
    if (path.back().size() != group.size())
      throw Error(w, "path configurations have " + std::to_string(path.back().size()) + " values for " +
                         std::to_string(group.size()) + " joints");
    group.scatter(path.back(), q);
  }
  // The closed fingers.
  auto applyFingers = [&](const PlanGrasp& g, const std::string& w) {
    for (const auto& [name, value] : g.hand_joint_values) {
      const int j = model.findJoint(name);
      if (j < 0 || model.joints[j].q_index < 0)
        throw Error(w + ".hand_joint_values", "'" + name + "' is not a movable joint of robot '" + model.name + "'");
      q[model.joints[j].q_index] = value;
    }
  };
  for (std::size_t i = 0; i < plan.arms.size(); ++i) applyFingers(plan.arms[i].grasp, armWhere(where, i) + ".grasp");
  applyFingers(plan.grasp, where + ": grasp");
  return q;
}

std::vector<Eigen::Vector3d> gcpTrace(const Scene& scene, const PlanArm& arm, const std::vector<Eigen::VectorXd>& path,
                                      double step_rad, const std::string& where) {
  const RobotModel& model = scene.robot->model;
  const HandSpec& hand = scene.robot->requireHand(arm.hand, where + ".hand");
  const JointGroup group = makeJointGroup(model, arm.group, arm.joint_names, where + ".joint_names");
  RobotState state;
  state.q = scene.q_start;
  std::vector<Eigen::Vector3d> points;
  auto gcpAt = [&](const Eigen::VectorXd& q_group) {
    group.scatter(q_group, state.q);
    updateKinematics(model, scene.X_WR, state);
    points.push_back(framePose(model, state, hand.gcp_frame).translation());
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != group.size())
      throw Error(where, "path configuration " + std::to_string(i) + " has " + std::to_string(path[i].size()) +
                             " values for " + std::to_string(group.size()) + " joints");
    if (i == 0) {
      gcpAt(path[0]);
      continue;
    }
    // Linear interpolation in C-space, as the planner's local paths are.
    const Eigen::VectorXd d = path[i] - path[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / std::max(step_rad, 1e-6))));
    for (int k = 1; k <= n; ++k) gcpAt(path[i - 1] + d * (static_cast<double>(k) / n));
  }
  return points;
}

std::vector<Solid> frictionCones(const std::vector<PlanContact>& contacts, double mu, double height_m,
                                 const Eigen::Vector4d& rgba) {
  std::vector<Solid> out;
  if (contacts.empty()) return out;
  Shape cone;
  cone.type = Shape::Type::Mesh;
  cone.mesh = coneMesh(height_m, height_m * std::max(mu, 0.0), 24);  // radius / height = tan(atan(mu))
  cone.convex = true;
  cone.source = "friction cone";
  for (const PlanContact& c : contacts) {
    if (c.n.norm() < 1e-12) continue;
    Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
    X_WS.linear() = rotationZTo(c.n.normalized());  // opens along +n: points into the object along -n
    X_WS.translation() = c.p;
    out.push_back({cone, X_WS, rgba});
  }
  return out;
}

ColouredTriangles approachSphereFaces(const Eigen::Vector3d& centre_W, double radius, int subdivisions,
                                      const std::vector<int>& counts, double max_alpha, const std::string& where) {
  const GeodesicSphere sphere = makeGeodesicSphere(subdivisions);
  if (counts.size() != sphere.faces.size())
    throw Error(where, "approach_sphere_counts has " + std::to_string(counts.size()) + " entries, the sphere of " +
                           std::to_string(subdivisions) + " subdivisions has " + std::to_string(sphere.faces.size()) +
                           " faces");
  const int most = std::max(1, *std::max_element(counts.begin(), counts.end()));
  const Eigen::Vector3d empty_rgb(0.80, 0.84, 0.92), full_rgb(0.85, 0.02, 0.02);
  ColouredTriangles out;
  for (std::size_t f = 0; f < sphere.faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) out.vertices.push_back(centre_W + radius * sphere.vertices[sphere.faces[f][k]]);
    const double t = std::clamp(static_cast<double>(counts[f]) / most, 0.0, 1.0);
    const Eigen::Vector3d rgb = (1.0 - t) * empty_rgb + t * full_rgb;
    const double alpha = counts[f] > 0 ? max_alpha * (0.55 + 0.45 * t) : 0.4 * max_alpha;
    out.colours.emplace_back(rgb.x(), rgb.y(), rgb.z(), std::min(alpha, 0.999));
  }
  return out;
}

Overlays planOverlays(const Scene& scene, const Plan& plan, const std::vector<Overlay>& which, const std::string& where,
                      const OverlayStyle& style) {
  Overlays out;
  for (Overlay o : which) {
    switch (o) {
      case Overlay::Tree: {
        if (plan.search.tree_edges.empty())
          throw Error(where, "search.tree_edges is empty: the plan has no search record for --overlay tree (plan with --save-search)");
        out.lines.push_back({plan.search.tree_edges, style.tree_rgba, style.tree_width_px});
        break;
      }
      case Overlay::Approach: {
        if (plan.search.approach_edges.empty())
          throw Error(where, "search.approach_edges is empty: the plan has no search record for --overlay approach (plan with --save-search)");
        out.lines.push_back({plan.search.approach_edges, style.approach_rgba, style.approach_width_px});
        break;
      }
      case Overlay::Path: {
        if (plan.arms.empty()) throw Error(where, "arms: the plan has no arm, nothing to draw for --overlay path");
        for (std::size_t i = 0; i < plan.arms.size(); ++i) {
          const PlanArm& arm = plan.arms[i];
          const std::string w = armWhere(where, i);
          if (arm.path.empty() && arm.pruned_path.empty())
            throw Error(w, "path and pruned_path are empty: nothing to draw for --overlay path");
          if (!arm.path.empty())
            out.lines.push_back({polyline(gcpTrace(scene, arm, arm.path, style.path_step_rad, w + ".path")), style.path_rgba,
                                 style.path_width_px});
          if (!arm.pruned_path.empty())
            out.lines.push_back({polyline(gcpTrace(scene, arm, arm.pruned_path, style.path_step_rad, w + ".pruned_path")),
                                 style.pruned_rgba, style.path_width_px});
        }
        break;
      }
      case Overlay::Cones: {
        const std::vector<PlanContact> contacts = allPlannedContacts(plan);
        if (contacts.empty()) throw Error(where, "grasp.contacts is empty: nothing to draw for --overlay cones");
        const auto cones = frictionCones(contacts, scene.object.friction, style.cone_height_m, style.cone_rgba);
        out.solids.insert(out.solids.end(), cones.begin(), cones.end());
        break;
      }
      case Overlay::Sphere: {
        const auto& counts = plan.stats.approach_sphere_counts;
        if (counts.empty()) throw Error(where, "stats.approach_sphere_counts is empty: nothing to draw for --overlay sphere");
        // The level: the recorded one, else the one whose face count matches.
        int level = plan.search.sphere_subdivisions;
        for (int s = 0; s <= 6; ++s)
          if (counts.size() == static_cast<std::size_t>(20) << (2 * s)) level = s;
        // The centre: the recorded one, else the object's centre of mass (where the planner puts it).
        const bool recorded = !plan.search.empty() || plan.search.sphere_centre.norm() > 0;
        const Eigen::Vector3d centre = recorded ? plan.search.sphere_centre : Eigen::Vector3d(scene.object.X_WO * scene.object.com_O);
        double radius = style.sphere_radius_m;
        if (radius <= 0) {
          double r = 0.05;
          if (scene.object.mesh && !scene.object.mesh->empty()) {
            const Eigen::AlignedBox3d b = scene.object.mesh->bounds();
            r = 0.5 * b.diagonal().norm();
          }
          radius = 1.6 * r;
        }
        out.patches.push_back(approachSphereFaces(centre, radius, level, counts, style.sphere_alpha, where + ": stats.approach_sphere_counts"));
        break;
      }
    }
  }
  return out;
}

}  // namespace graspsim::render
