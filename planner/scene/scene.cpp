#include "scene/scene.h"

#include <filesystem>
#include <set>

#include "core/error.h"
#include "core/yaml_reader.h"

namespace graspsim {
namespace fs = std::filesystem;

const JointGroup& Scene::groupForHand(const std::string& hand) const {
  const HandSpec& h = robot->requireHand(hand, source);
  const auto it = task.groups.find(hand);
  return robot->requireGroup(it != task.groups.end() ? it->second : h.groups.front(), source);
}

const Camera* Scene::findCamera(const std::string& n) const {
  for (const auto& c : cameras)
    if (c.name == n) return &c;
  return nullptr;
}

int Scene::findBody(const std::string& n) const {
  for (std::size_t i = 0; i < environment.size(); ++i)
    if (environment[i].name == n) return static_cast<int>(i);
  return -1;
}

namespace {

std::string relativeTo(const std::string& scene_file, const std::string& p) {
  const fs::path path(p);
  if (path.is_absolute()) return p;
  return (fs::path(scene_file).parent_path() / path).lexically_normal().string();
}

std::shared_ptr<const TriangleMesh> readMesh(const YamlReader& field, const Eigen::Vector3d& scale, std::string& resolved) {
  resolved = relativeTo(field.file(), field.string());
  try {
    return std::make_shared<const TriangleMesh>(loadMesh(resolved, scale));
  } catch (const Error& e) {
    field.fail(e.what());
  }
}

Eigen::Vector3d readScale(const YamlReader& parent) {
  if (!parent.has("scale")) return Eigen::Vector3d::Ones();
  const YamlReader s = parent["scale"];
  if (s.isScalar()) return Eigen::Vector3d::Constant(s.positiveNumber());
  const Eigen::Vector3d v = s.vector3();
  if ((v.array() <= 0.0).any()) s.fail("must be positive");
  return v;
}

Shape readShape(const YamlReader& s) {
  if (!s.isMap() || s.keys().empty()) s.fail("expected one of box, cylinder, sphere, mesh");
  s.allowKeys({"box", "cylinder", "sphere", "mesh", "scale", "convex"});
  if (s.has("box")) {
    const Eigen::Vector3d size = s["box"].vector3();
    if ((size.array() <= 0.0).any()) s["box"].fail("extents must be positive");
    return Shape::box(size);
  }
  if (s.has("cylinder")) {
    const YamlReader c = s["cylinder"];
    c.allowKeys({"radius", "length"});
    return Shape::cylinder(c["radius"].positiveNumber(), c["length"].positiveNumber());
  }
  if (s.has("sphere")) return Shape::sphere(s["sphere"].positiveNumber());
  if (s.has("mesh")) {
    Shape shape;
    shape.type = Shape::Type::Mesh;
    shape.mesh = readMesh(s["mesh"], readScale(s), shape.source);
    shape.convex = s.has("convex") ? s["convex"].boolean() : false;
    return shape;
  }
  s.fail("expected one of box, cylinder, sphere, mesh");
}

Camera readCamera(const std::string& name, const YamlReader& c) {
  c.allowKeys({"position", "target", "up", "fov_deg", "width", "height"});
  Camera cam;
  cam.name = name;
  cam.position = c["position"].vector3();
  cam.target = c["target"].vector3();
  if (c.has("up")) cam.up = c["up"].vector3();
  if ((cam.target - cam.position).norm() < 1e-6) c["target"].fail("camera target coincides with its position");
  if (cam.up.cross(cam.target - cam.position).norm() < 1e-9) c["up"].fail("up vector is parallel to the view direction");
  if (c.has("fov_deg")) {
    cam.fov_deg = c["fov_deg"].number();
    if (cam.fov_deg <= 1.0 || cam.fov_deg >= 179.0) c["fov_deg"].fail("must lie in (1, 179) degrees");
  }
  if (c.has("width")) cam.width = c["width"].integer();
  if (c.has("height")) cam.height = c["height"].integer();
  if (cam.width < 16 || cam.height < 16 || cam.width > 8192 || cam.height > 8192) c.fail("width and height must lie in [16, 8192]");
  return cam;
}

/// robot.unchecked_pairs: [{links: [...], with: [...]}, ...] — every link of `links` with every
/// link of `with` is left out of the self-collision check, on top of the hand description's
/// allowed pairs (a scene's own collision sets, e.g. a reproduction of another setup's).
std::shared_ptr<const Robot> withUncheckedPairs(const Robot& robot, const YamlReader& list) {
  auto out = std::make_shared<Robot>(robot);
  const RobotModel& m = out->model;
  auto links = [&](const YamlReader& names) {
    if (!names.isSequence() || names.size() == 0) names.fail("expected a list of link names");
    std::vector<int> ids;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string n = names.at(i).string();
      const int l = m.findLink(n);
      if (l < 0) names.at(i).fail("unknown link '" + n + "'");
      ids.push_back(l);
    }
    return ids;
  };
  if (!list.isSequence()) list.fail("expected a list of {links, with}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlReader e = list.at(i);
    e.allowKeys({"links", "with"});
    for (int a : links(e["links"]))
      for (int b : links(e["with"]))
        if (a != b) out->allowPair(a, b);
  }
  return out;
}

}  // namespace

Eigen::VectorXd startWithGroupValues(const Scene& scene, const JointGroup& group, const std::vector<double>& values,
                                     const std::string& where) {
  if (static_cast<int>(values.size()) != group.size())
    throw Error(where, "group '" + group.name + "' has " + std::to_string(group.size()) + " joints, got " +
                           std::to_string(values.size()) + " values");
  Eigen::VectorXd q = scene.q_start;
  group.scatter(Eigen::Map<const Eigen::VectorXd>(values.data(), group.size()), q);
  return q;
}

std::shared_ptr<const Scene> loadScene(const std::string& path) {
  const YamlReader root = YamlReader::load(path);
  root.allowKeys({"format", "name", "description", "robot", "environment", "object", "task", "cameras"});
  if (root["format"].integer() != 1) root["format"].fail("unsupported format (expected 1)");
  auto scene = std::make_shared<Scene>();
  scene->source = path;
  scene->name = root["name"].string();
  if (root.has("description")) scene->description = root["description"].string();

  // Robot, base and start configuration.
  const YamlReader r = root["robot"];
  r.allowKeys({"urdf", "hands", "base_pose", "start", "unchecked_pairs"});
  const std::string urdf = relativeTo(path, r["urdf"].string());
  const std::string hands = relativeTo(path, r["hands"].string());
  scene->robot = loadRobot(urdf, hands);  // its errors name the robot files themselves
  if (r.has("unchecked_pairs")) scene->robot = withUncheckedPairs(*scene->robot, r["unchecked_pairs"]);
  const RobotModel& model = scene->robot->model;
  if (r.has("base_pose")) {
    r["base_pose"].allowKeys({"xyz", "rpy", "quaternion_wxyz"});
    scene->X_WR = r["base_pose"].pose();
  }
  scene->q_start = Eigen::VectorXd::Zero(model.nq());
  if (r.has("start")) {
    const YamlReader start = r["start"];
    for (const auto& jn : start.keys()) {
      const int j = model.findJoint(jn);
      if (j < 0) start[jn].fail("unknown joint '" + jn + "'");
      if (!model.joints[j].movable()) start[jn].fail("joint '" + jn + "' is fixed");
      scene->q_start[model.joints[j].q_index] = start[jn].number();
    }
  }
  for (int i = 0; i < model.nq(); ++i) {
    const Joint& j = model.joints[model.q_joints[i]];
    if (scene->q_start[i] < j.lower || scene->q_start[i] > j.upper) {
      throw Error(path, "robot.start." + j.name + ": value " + std::to_string(scene->q_start[i]) +
                            " outside the joint limits [" + std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
    }
  }

  // Environment bodies.
  std::set<std::string> names;
  if (root.has("environment")) {
    const YamlReader env = root["environment"];
    if (!env.isSequence()) env.fail("expected a list of bodies");
    for (std::size_t i = 0; i < env.size(); ++i) {
      const YamlReader b = env.at(i);
      b.allowKeys({"name", "shape", "pose", "friction", "dynamic"});
      Body body;
      body.name = b["name"].string();
      if (!names.insert(body.name).second) b["name"].fail("duplicate body name '" + body.name + "'");
      body.shape = readShape(b["shape"]);
      if (b.has("pose")) {
        b["pose"].allowKeys({"xyz", "rpy", "quaternion_wxyz"});
        body.X_WB = b["pose"].pose();
      }
      if (b.has("friction")) {
        body.friction = b["friction"].number();
        if (body.friction < 0.0) b["friction"].fail("must be >= 0");
      }
      if (b.has("dynamic")) {
        b["dynamic"].allowKeys({"mass"});
        body.dynamic = true;
        body.mass = b["dynamic"]["mass"].positiveNumber();
      }
      scene->environment.push_back(std::move(body));
    }
  }

  // Target object.
  const YamlReader o = root["object"];
  o.allowKeys({"name", "mesh", "sim_mesh", "scale", "pose", "mass", "friction", "com"});
  TargetObject& obj = scene->object;
  obj.name = o["name"].string();
  if (!names.insert(obj.name).second) o["name"].fail("the object's name is also a body's name");
  const Eigen::Vector3d scale = readScale(o);
  obj.mesh = readMesh(o["mesh"], scale, obj.mesh_path);
  if (o.has("sim_mesh")) {
    obj.sim_mesh = readMesh(o["sim_mesh"], scale, obj.sim_mesh_path);
  } else {
    obj.sim_mesh = obj.mesh;
    obj.sim_mesh_path = obj.mesh_path;
  }
  if (o.has("pose")) {
    o["pose"].allowKeys({"xyz", "rpy", "quaternion_wxyz"});
    obj.X_WO = o["pose"].pose();
  }
  obj.mass = o["mass"].positiveNumber();
  obj.friction = o["friction"].number();
  if (obj.friction < 0.0) o["friction"].fail("must be >= 0");
  obj.com_O = o.has("com") ? o["com"].vector3() : obj.sim_mesh->solidCentroid();
  if (o.has("com")) {
    // The centre of mass of a solid lies inside its convex hull, so inside its bounding box; a
    // margin of a tenth of the box's size absorbs a hand-measured value.
    const Eigen::AlignedBox3d box = obj.sim_mesh->bounds();
    const double margin = 0.1 * box.diagonal().norm();
    if (((obj.com_O - box.min()).array() < -margin).any() || ((obj.com_O - box.max()).array() > margin).any())
      o["com"].fail("lies outside the object's mesh (a centre of mass lies within the object's extent)");
  }

  // Task.
  const YamlReader t = root["task"];
  t.allowKeys({"hands", "groups", "lift_height", "support"});
  scene->task.hands = t["hands"].strings();
  if (scene->task.hands.empty() || scene->task.hands.size() > 2) t["hands"].fail("expected one or two hands");
  for (std::size_t i = 0; i < scene->task.hands.size(); ++i) {
    if (!scene->robot->findHand(scene->task.hands[i]))
      t["hands"].at(i).fail("the robot has no hand '" + scene->task.hands[i] + "'");
    if (i > 0 && scene->task.hands[i] == scene->task.hands[0])
      t["hands"].at(i).fail("hand '" + scene->task.hands[i] + "' is listed twice (a two-hand task needs two different hands)");
  }
  if (t.has("groups")) {
    const YamlReader g = t["groups"];
    for (const auto& hand : g.keys()) {
      const std::string group = g[hand].string();
      if (!scene->robot->findHand(hand)) g[hand].fail("unknown hand '" + hand + "'");
      if (!scene->robot->groups.count(group)) g[hand].fail("unknown group '" + group + "'");
      const std::string problem =
          groupMovesHand(*scene->robot, scene->robot->groups.at(group), *scene->robot->findHand(hand));
      if (!problem.empty()) g[hand].fail(problem);
      scene->task.groups[hand] = group;
    }
  }
  scene->task.lift_height = t["lift_height"].number();
  // The verdict compares the rise with a fraction of the lift height: at 0 any noise decides it.
  // Capped so that the lift stays a lift, not a trajectory through the room.
  if (scene->task.lift_height <= 0.0 || scene->task.lift_height > 1.0)
    t["lift_height"].fail("must lie in (0, 1] m");
  if (t.has("support")) {
    scene->task.support = t["support"].string();
    if (scene->findBody(scene->task.support) < 0) t["support"].fail("no body named '" + scene->task.support + "'");
  }

  // Cameras.
  if (root.has("cameras")) {
    const YamlReader cams = root["cameras"];
    for (const auto& cname : cams.keys()) scene->cameras.push_back(readCamera(cname, cams[cname]));
  }
  return scene;
}

}  // namespace graspsim
