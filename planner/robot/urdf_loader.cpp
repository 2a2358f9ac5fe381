// URDF -> RobotModel with urdfdom (parsing) and assimp (meshes). urdfdom reports problems
// through console_bridge; we capture its last error so that the one-line message says what
// urdfdom saw instead of printing it.

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include <Eigen/Eigenvalues>
#include <sstream>

#include "core/error.h"
#include "robot/robot_model.h"

namespace graspsim {
namespace fs = std::filesystem;

namespace {

/// Collects console_bridge messages while a URDF is parsed.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

bool finitePose(const urdf::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.rotation.w) && std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) &&
         std::isfinite(p.rotation.z);
}

struct MeshCache {
  std::map<std::pair<std::string, std::string>, std::shared_ptr<const TriangleMesh>> meshes;
};

Shape toShape(const urdf::GeometrySharedPtr& g, const std::string& urdf_path, const std::string& where, MeshCache& cache) {
  if (!g) throw Error(urdf_path, where + ": missing <geometry>");
  auto positive = [&](double v, const std::string& field) {
    if (!std::isfinite(v) || v <= 0.0) throw Error(urdf_path, where + "." + field + ": must be a positive finite number");
  };
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*g);
      positive(b.dim.x, "box.size");
      positive(b.dim.y, "box.size");
      positive(b.dim.z, "box.size");
      return Shape::box({b.dim.x, b.dim.y, b.dim.z});
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      positive(c.radius, "cylinder.radius");
      positive(c.length, "cylinder.length");
      return Shape::cylinder(c.radius, c.length);
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*g);
      positive(s.radius, "sphere.radius");
      return Shape::sphere(s.radius);
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
      const std::string file = resolveMeshPath(m.filename, urdf_path);
      std::ostringstream key;
      key << scale.transpose();
      auto& slot = cache.meshes[{file, key.str()}];
      if (!slot) {
        try {
          slot = std::make_shared<const TriangleMesh>(loadMesh(file, scale));
        } catch (const Error& e) {
          throw Error(urdf_path, where + ".mesh '" + m.filename + "': " + e.what());
        }
      }
      Shape s;
      s.type = Shape::Type::Mesh;
      s.mesh = slot;
      s.convex = true;
      s.source = file;
      return s;
    }
  }
  throw Error(urdf_path, where + ": unsupported geometry type");
}

/// Why a rigid body's inertia tensor is impossible, or "": a real body's principal moments are
/// positive and each is at most the sum of the other two.
std::string inertiaProblem(const Eigen::Matrix3d& I) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d m = eig.eigenvalues();  // ascending
  const double scale = std::max(std::abs(m[2]), 1e-300);
  if (!(m[0] > 0.0)) return "principal moments must be positive (the tensor is not positive definite)";
  if (m[2] > m[0] + m[1] + 1e-9 * scale) return "violates the triangle inequality (a principal moment exceeds the sum of the other two)";
  return "";
}

/// The joints must form a tree: every link is the child of at most one joint and, walking up
/// from any link, the root is reached. urdfdom accepts a loop (a -> b -> a) and leaves it to the
/// caller, whose walk down the tree would never end.
void checkTree(const urdf::ModelInterface& urdf, const std::string& path) {
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  for (const auto& [name, joint] : urdf.joints_) {
    if (!joint) continue;
    if (!urdf.getLink(joint->parent_link_name))
      throw Error(path, "joint '" + name + "': unknown parent link '" + joint->parent_link_name + "'");
    if (!urdf.getLink(joint->child_link_name))
      throw Error(path, "joint '" + name + "': unknown child link '" + joint->child_link_name + "'");
    if (joint->parent_link_name == joint->child_link_name)
      throw Error(path, "joint '" + name + "': link '" + joint->child_link_name + "' is its own parent");
    const auto [it, fresh] = parent_joint.emplace(joint->child_link_name, name);
    if (!fresh)
      throw Error(path, "link '" + joint->child_link_name + "' is the child of two joints ('" + it->second + "' and '" + name +
                            "'): the joints form a loop, not a tree");
  }
  for (const auto& [child, first] : parent_joint) {
    std::string link = child;
    for (std::size_t steps = 0; parent_joint.count(link); ++steps) {
      if (steps > parent_joint.size())
        throw Error(path, "joint '" + first + "' is part of a loop: walking up from link '" + child + "' never reaches the root");
      link = urdf.joints_.at(parent_joint.at(link))->parent_link_name;
    }
  }
}

Eigen::Vector4d materialColour(const urdf::MaterialSharedPtr& m) {
  if (!m) return {0.7, 0.7, 0.7, 1.0};
  return {m->color.r, m->color.g, m->color.b, m->color.a};
}

}  // namespace

std::string resolveMeshPath(const std::string& reference, const std::string& urdf_path) {
  const fs::path urdf_dir = fs::absolute(fs::path(urdf_path)).parent_path();
  const std::string pkg = "package://", file = "file://";
  if (reference.rfind(file, 0) == 0) return reference.substr(file.size());
  if (reference.rfind(pkg, 0) == 0) {
    const std::string rest = reference.substr(pkg.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string tail = slash == std::string::npos ? "" : rest.substr(slash + 1);
    std::vector<fs::path> roots;
    if (const char* env = std::getenv("GRASPSIM_PACKAGE_PATH")) {
      std::stringstream ss(env);
      for (std::string dir; std::getline(ss, dir, ':');)
        if (!dir.empty()) roots.emplace_back(dir);
    }
    // Then the folders above the URDF: a package folder NAME next to or above it.
    for (fs::path d = urdf_dir; !d.empty(); d = d.parent_path()) {
      if (d.filename() == name) roots.push_back(d.parent_path());
      roots.push_back(d);
      if (d == d.parent_path()) break;
    }
    for (const auto& root : roots) {
      const fs::path candidate = root / name / tail;
      std::error_code ec;
      if (fs::exists(candidate, ec)) return candidate.string();
    }
    return (urdf_dir / name / tail).string();  // reported as missing by the mesh loader
  }
  const fs::path p(reference);
  return p.is_absolute() ? p.string() : (urdf_dir / p).lexically_normal().string();
}

RobotModel loadUrdf(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path, "is a directory, not a URDF file");
  if (!fs::exists(path, ec)) throw Error(path, "cannot open URDF file: not found");
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot open URDF file");
  std::stringstream buffer;
  buffer << in.rdbuf();

  urdf::ModelInterfaceSharedPtr urdf;
  std::string parse_error;
  {
    // console_bridge's handler is process-global; serialise parses that swap it.
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    urdf = urdf::parseURDF(buffer.str());
    console_bridge::restorePreviousOutputHandler();
    parse_error = handler.first_error;
  }
  if (!urdf) throw Error(path, "malformed URDF" + (parse_error.empty() ? std::string() : " (" + parse_error + ")"));
  if (!urdf->getRoot()) throw Error(path, "URDF has no root link");
  checkTree(*urdf, path);

  RobotModel model;
  model.name = urdf->getName();
  model.source = path;
  MeshCache cache;

  // Depth-first from the root: a parent link precedes its children, and each joint is added
  // together with its child link, so q follows the kinematic tree branch by branch.
  struct Pending {
    urdf::LinkConstSharedPtr link;
    urdf::JointConstSharedPtr joint;  // null for the root
    int parent_link;
  };
  std::vector<Pending> stack{{urdf->getRoot(), nullptr, -1}};
  std::set<std::string> reached;
  while (!stack.empty()) {
    const Pending item = stack.back();
    stack.pop_back();
    const auto& ulink = item.link;
    if (!ulink) throw Error(path, "joint '" + item.joint->name + "': unknown child link '" + item.joint->child_link_name + "'");
    // checkTree rules this out; kept so that a tree walk can never run forever.
    if (!reached.insert(ulink->name).second)
      throw Error(path, "joint '" + item.joint->name + "' closes a loop: link '" + ulink->name + "' is reached twice");
    const int li = static_cast<int>(model.links.size());
    Link link;
    link.name = ulink->name;
    if (item.joint) {
      const auto& uj = item.joint;
      const std::string wj = "joint '" + uj->name + "'";
      Joint j;
      j.name = uj->name;
      j.parent_link = item.parent_link;
      j.child_link = li;
      if (!finitePose(uj->parent_to_joint_origin_transform)) throw Error(path, wj + ".origin: not finite");
      j.X_PJ = toIsometry(uj->parent_to_joint_origin_transform);
      switch (uj->type) {
        case urdf::Joint::FIXED: j.type = JointType::Fixed; break;
        case urdf::Joint::REVOLUTE: j.type = JointType::Revolute; break;
        case urdf::Joint::CONTINUOUS: j.type = JointType::Continuous; break;
        case urdf::Joint::PRISMATIC: j.type = JointType::Prismatic; break;
        default: throw Error(path, wj + ".type: only fixed, revolute, continuous and prismatic joints are supported");
      }
      if (j.movable()) {
        const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
        if (!axis.allFinite() || axis.norm() < 1e-9) throw Error(path, wj + ".axis: must be a finite non-zero vector");
        j.axis = axis.normalized();
        if (j.type == JointType::Continuous) {
          j.lower = -INFINITY;
          j.upper = INFINITY;
        } else {
          if (!uj->limits) throw Error(path, wj + ".limit: missing");
          j.lower = uj->limits->lower;
          j.upper = uj->limits->upper;
          if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.lower > j.upper)
            throw Error(path, wj + ".limit: need finite lower <= upper");
        }
        if (uj->limits) {
          // 0 would read as "not given" and a negative bound means nothing; the simulator and
          // the retiming divide by these.
          if (!std::isfinite(uj->limits->velocity) || uj->limits->velocity <= 0.0)
            throw Error(path, wj + ".limit.velocity: must be a positive finite number");
          if (!std::isfinite(uj->limits->effort) || uj->limits->effort <= 0.0)
            throw Error(path, wj + ".limit.effort: must be a positive finite number");
          j.max_velocity = uj->limits->velocity;
          j.max_effort = uj->limits->effort;
        }
      }
      model.joints.push_back(j);
      link.parent_joint = static_cast<int>(model.joints.size()) - 1;
      model.links[item.parent_link].child_joints.push_back(link.parent_joint);
    }
    const std::string where = "link '" + ulink->name + "'";
    if (ulink->inertial) {
      const auto& in = *ulink->inertial;
      if (!finitePose(in.origin)) throw Error(path, where + ".inertial.origin: not finite");
      // A massless link has no <inertial>; a zero mass written out is a mistake the simulator
      // would only find later.
      if (!std::isfinite(in.mass) || in.mass <= 0.0)
        throw Error(path, where + ".inertial.mass: must be a positive finite number (omit <inertial> for a massless link)");
      link.has_inertial = true;
      link.inertial.mass = in.mass;
      link.inertial.X_LI = toIsometry(in.origin);
      link.inertial.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      if (!link.inertial.inertia.allFinite()) throw Error(path, where + ".inertial.inertia: not finite");
      if (const std::string why = inertiaProblem(link.inertial.inertia); !why.empty())
        throw Error(path, where + ".inertial.inertia: " + why);
    }
    for (std::size_t i = 0; i < ulink->collision_array.size(); ++i) {
      const auto& c = ulink->collision_array[i];
      const std::string w = where + ".collision[" + std::to_string(i) + "]";
      if (!finitePose(c->origin)) throw Error(path, w + ".origin: not finite");
      link.collision.push_back({toShape(c->geometry, path, w, cache), toIsometry(c->origin), {0.7, 0.7, 0.7, 1.0}});
    }
    for (std::size_t i = 0; i < ulink->visual_array.size(); ++i) {
      const auto& v = ulink->visual_array[i];
      const std::string w = where + ".visual[" + std::to_string(i) + "]";
      if (!finitePose(v->origin)) throw Error(path, w + ".origin: not finite");
      link.visual.push_back({toShape(v->geometry, path, w, cache), toIsometry(v->origin), materialColour(v->material)});
    }
    model.links.push_back(std::move(link));
    // Children in reverse so that the stack yields them in order.
    for (auto it = ulink->child_joints.rbegin(); it != ulink->child_joints.rend(); ++it)
      stack.push_back({urdf->getLink((*it)->child_link_name), *it, li});
  }
  model.finalize();
  return model;
}

}  // namespace graspsim
