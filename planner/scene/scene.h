#pragma once
// Scene: the single source of truth for geometry. The planner's collision world, the
// simulator's dynamics world and the renderer are all built from it. Format: scenes/README.md.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "geometry/shape.h"
#include "robot/robot.h"

namespace graspsim {

/// A body of the environment: static for the planner; `dynamic` ones are free bodies in the simulator.
struct Body {
  std::string name;
  Shape shape;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  double friction = 0.5;
  bool dynamic = false;
  double mass = 0.0;  ///< kg, only for dynamic bodies
};

struct TargetObject {
  std::string name;
  std::shared_ptr<const TriangleMesh> mesh;      ///< what the planner sees (object frame)
  std::shared_ptr<const TriangleMesh> sim_mesh;  ///< what the simulator uses (defaults to mesh)
  std::string mesh_path, sim_mesh_path;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  double mass = 0.0;      ///< kg
  double friction = 0.5;  ///< Coulomb coefficient of the object surface
  Eigen::Vector3d com_O = Eigen::Vector3d::Zero();  ///< centre of mass, object frame
};

struct Camera {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::UnitY();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_deg = 45.0;  ///< vertical field of view
  int width = 640, height = 480;
};

struct Task {
  std::vector<std::string> hands;               ///< one hand or two (bimanual)
  std::map<std::string, std::string> groups;    ///< hand -> planning group
  double lift_height = 0.1;                     ///< m
  std::string support;                          ///< body the object rests on ("" if not stated)
};

struct Scene {
  std::string name, description;
  std::string source;  ///< the scene file
  std::shared_ptr<const Robot> robot;
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  ///< robot root in world
  Eigen::VectorXd q_start;                                  ///< full start configuration
  std::vector<Body> environment;
  TargetObject object;
  Task task;
  std::vector<Camera> cameras;

  /// Planning group of a task hand (the task's choice, else the hand's default).
  const JointGroup& groupForHand(const std::string& hand) const;
  const Camera* findCamera(const std::string& name) const;
  int findBody(const std::string& name) const;
};

/// The scene's start configuration with `group`'s joints set to `values` (a check of one group's
/// configuration: `graspsim check --group G --q ...`). Throws Error naming `where` when the
/// number of values is not the group's.
Eigen::VectorXd startWithGroupValues(const Scene& scene, const JointGroup& group, const std::vector<double>& values,
                                     const std::string& where);

/// Loads a scene file (and the robot it names). Throws Error naming the file and field.
std::shared_ptr<const Scene> loadScene(const std::string& path);

}  // namespace graspsim
