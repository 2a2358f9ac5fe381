// graspsim info SCENE|URDF [--hands FILE] [--json]: what a robot or scene contains, and
// whether the scene's start configuration is collision-free.

#include <iomanip>
#include <iostream>
#include <memory>

#include "cli_util.h"
#include "collision/collision_world.h"
#include "commands.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct InfoOptions {
  std::string input, hands;
  bool json = false;
};

const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "?";
}

const char* shapeName(Shape::Type t) {
  switch (t) {
    case Shape::Type::Box: return "box";
    case Shape::Type::Cylinder: return "cylinder";
    case Shape::Type::Sphere: return "sphere";
    case Shape::Type::Mesh: return "mesh";
  }
  return "?";
}

nlohmann::json robotJson(const Robot& robot) {
  const RobotModel& m = robot.model;
  nlohmann::json j;
  j["robot"] = m.name;
  j["urdf"] = m.source;
  j["hand_description"] = robot.hands_source;
  j["dof"] = m.nq();
  nlohmann::json joints = nlohmann::json::array();
  for (int qi = 0; qi < m.nq(); ++qi) {
    const Joint& jt = m.joints[m.q_joints[qi]];
    joints.push_back({{"name", jt.name}, {"type", jointTypeName(jt.type)}, {"lower", jt.lower}, {"upper", jt.upper},
                      {"max_velocity", jt.max_velocity}, {"parent", m.links[jt.parent_link].name},
                      {"child", m.links[jt.child_link].name}});
  }
  j["joints"] = joints;
  nlohmann::json fixed = nlohmann::json::array();
  for (const auto& jt : m.joints)
    if (!jt.movable()) fixed.push_back(jt.name);
  j["fixed_joints"] = fixed;
  nlohmann::json links = nlohmann::json::array();
  double total_mass = 0.0;
  for (const auto& l : m.links) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const auto& s : l.collision) shapes.push_back(shapeName(s.shape.type));
    links.push_back({{"name", l.name}, {"mass", l.inertial.mass}, {"collision", shapes}});
    total_mass += l.inertial.mass;
  }
  j["links"] = links;
  j["total_mass"] = total_mass;
  nlohmann::json groups = nlohmann::json::object();
  for (const auto& [name, g] : robot.groups) {
    nlohmann::json names = nlohmann::json::array();
    for (int ji : g.joints) names.push_back(m.joints[ji].name);
    groups[name] = names;
  }
  j["groups"] = groups;
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t f = m.links.size(); f < m.frames.size(); ++f)
    frames.push_back({{"name", m.frames[f].name}, {"parent", m.links[m.frames[f].link].name}});
  j["frames"] = frames;
  nlohmann::json hands = nlohmann::json::array();
  for (const auto& h : robot.hands) {
    nlohmann::json fingers = nlohmann::json::array();
    for (const auto& f : h.fingers) {
      nlohmann::json fj = nlohmann::json::array(), grip = nlohmann::json::array();
      for (const auto& k : f.joints) {
        fj.push_back(m.joints[k.joint].name);
        // N m (revolute) or N (prismatic); null where the hand description gives none.
        grip.push_back(k.grip_effort ? nlohmann::json(*k.grip_effort) : nlohmann::json(nullptr));
      }
      fingers.push_back({{"name", f.name}, {"joints", fj}, {"grip_effort", grip}});
    }
    nlohmann::json preshapes = nlohmann::json::array();
    for (const auto& p : h.preshapes) preshapes.push_back(p.name);
    hands.push_back({{"name", h.name}, {"groups", h.groups}, {"tcp", m.frames[h.tcp_frame].name},
                     {"gcp", m.frames[h.gcp_frame].name}, {"approach", toJson(h.approach_G)}, {"fingers", fingers},
                     {"preshapes", preshapes}});
  }
  j["hands"] = hands;
  j["allowed_collision_pairs"] = robot.allowedPairs().size();
  return j;
}

void printText(const nlohmann::json& j) {
  std::cout << "robot " << j["robot"].get<std::string>() << ": " << j["dof"] << " joints, " << j["links"].size()
            << " links, " << std::fixed << std::setprecision(2) << j["total_mass"].get<double>() << " kg\n";
  if (j.contains("scene")) {
    std::cout << "scene " << j["scene"].get<std::string>() << ": " << j["environment"].size() << " bodies, object "
              << j["object"]["name"].get<std::string>() << " (" << j["object"]["triangles"] << " triangles, "
              << j["object"]["mass"].get<double>() << " kg)\n";
    std::cout << "task: hands";
    for (const auto& h : j["task"]["hands"]) std::cout << ' ' << h.get<std::string>();
    std::cout << ", lift " << j["task"]["lift_height"].get<double>() << " m\n";
  }
  std::cout << "groups:\n";
  for (const auto& [name, joints] : j["groups"].items()) {
    std::cout << "  " << name << " (" << joints.size() << "):";
    for (const auto& n : joints) std::cout << ' ' << n.get<std::string>();
    std::cout << '\n';
  }
  std::cout << "hands:\n";
  for (const auto& h : j["hands"]) {
    std::cout << "  " << h["name"].get<std::string>() << ": gcp " << h["gcp"].get<std::string>() << ", tcp "
              << h["tcp"].get<std::string>() << ", " << h["fingers"].size() << " fingers, preshapes";
    for (const auto& p : h["preshapes"]) std::cout << ' ' << p.get<std::string>();
    std::cout << '\n';
  }
  std::cout << "joints:\n";
  for (const auto& jt : j["joints"])
    std::cout << "  " << std::left << std::setw(14) << jt["name"].get<std::string>() << std::right << ' '
              << std::setw(9) << jt["type"].get<std::string>() << "  [" << std::setw(8) << std::setprecision(4)
              << jt["lower"].get<double>() << ", " << std::setw(8) << jt["upper"].get<double>() << "]\n";
  if (j.contains("start")) {
    std::cout << "start configuration: " << (j["start"]["valid"].get<bool>() ? "collision-free" : "INVALID: ")
              << (j["start"]["valid"].get<bool>() ? "" : j["start"]["detail"].get<std::string>()) << '\n';
  }
}

int runInfo(const InfoOptions& o) {
  nlohmann::json j;
  if (looksLikeUrdf(o.input)) {
    const std::string hands = o.hands.empty() ? defaultHandsPath(o.input) : o.hands;
    j = robotJson(*loadRobot(o.input, hands));
  } else {
    const auto scene = loadScene(o.input);
    j = robotJson(*scene->robot);
    j["scene"] = scene->name;
    j["description"] = scene->description;
    nlohmann::json env = nlohmann::json::array();
    for (const auto& b : scene->environment)
      env.push_back({{"name", b.name}, {"shape", shapeName(b.shape.type)}, {"friction", b.friction}, {"dynamic", b.dynamic}});
    j["environment"] = env;
    const auto& obj = scene->object;
    j["object"] = {{"name", obj.name},           {"mesh", obj.mesh_path},       {"triangles", obj.mesh->triangles.size()},
                   {"mass", obj.mass},           {"friction", obj.friction},    {"com", toJson(obj.com_O)},
                   {"position", toJson(Eigen::Vector3d(obj.X_WO.translation()))}};
    j["task"] = {{"hands", scene->task.hands}, {"groups", scene->task.groups}, {"lift_height", scene->task.lift_height},
                 {"support", scene->task.support}};
    nlohmann::json cams = nlohmann::json::array();
    for (const auto& c : scene->cameras) cams.push_back(c.name);
    j["cameras"] = cams;
    CollisionWorld world(scene);
    const CollisionReport rep = world.check(scene->q_start);
    j["start"] = {{"valid", rep.valid}, {"detail", rep.describe()}};
  }
  if (o.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    printText(j);
  }
  return 0;
}

}  // namespace

void addInfoCommand(CLI::App& root, int& exit_code) {
  auto opts = std::make_shared<InfoOptions>();
  CLI::App* sub = root.add_subcommand("info", "Joints, groups, links and hands of a robot or scene, and the collision status of a scene's start");
  sub->add_option("input", opts->input, "A scene (.yaml) or a URDF (.urdf)")->required();
  sub->add_option("--hands", opts->hands, "Hand description for a URDF (default: <urdf stem>.hands.yaml next to it)");
  sub->add_flag("--json", opts->json, "Print JSON");
  sub->callback([opts, &exit_code] { exit_code = runInfo(*opts); });
}

}  // namespace graspsim::cli
