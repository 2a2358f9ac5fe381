#pragma once
// Helpers for the physics-validation suites: small robots and scenes built in code (so each
// test carries its own world), and the repository's scenes.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "robot/robot.h"
#include "scene/scene.h"

namespace graspsim::test {

inline std::string sourcePath(const std::string& relative) { return std::string(GRASPSIM_SOURCE_DIR) + "/" + relative; }

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

/// Builds a RobotModel link by link: a fixed root "base" first, then children.
class ModelBuilder {
 public:
  ModelBuilder() {
    Link root;
    root.name = "base";
    model_.links.push_back(root);
    model_.name = "test_robot";
    model_.source = "test_robot.urdf";
  }

  /// A child link on a joint; the link frame is the joint frame. The link gets a box collider of
  /// `box` (full size) at `X_LS` (zero size: no geometry), and a solid-box inertia of `mass`.
  int add(const std::string& name, int parent, JointType type, const Eigen::Isometry3d& X_PJ, const Eigen::Vector3d& axis,
          double lower, double upper, double effort, double mass, const Eigen::Vector3d& box,
          const Eigen::Isometry3d& X_LS = Eigen::Isometry3d::Identity()) {
    Joint j;
    j.name = name;
    j.type = type;
    j.parent_link = parent;
    j.child_link = static_cast<int>(model_.links.size());
    j.X_PJ = X_PJ;
    j.axis = axis.normalized();
    j.lower = lower;
    j.upper = upper;
    j.max_effort = effort;
    j.max_velocity = 1.0;
    Link l;
    l.name = name;
    l.parent_joint = static_cast<int>(model_.joints.size());
    l.inertial.mass = mass;
    l.inertial.X_LI = X_LS;
    const Eigen::Vector3d s2 = box.cwiseProduct(box);
    l.inertial.inertia = (mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal();
    l.has_inertial = true;
    if (box.minCoeff() > 0) {
      PlacedShape ps;
      ps.shape = Shape::box(box);
      ps.pose = X_LS;
      l.collision.push_back(ps);
    }
    model_.links[parent].child_joints.push_back(l.parent_joint);
    model_.joints.push_back(j);
    model_.links.push_back(l);
    return j.child_link;
  }

  std::shared_ptr<Robot> build() {
    model_.finalize();
    auto robot = std::make_shared<Robot>();
    robot->model = model_;
    return robot;
  }

 private:
  RobotModel model_;
};

/// A scene with the given robot at the world origin, a box-shaped target object (full size
/// `size`, mass, μ) at X_WO with its frame at the box centre, and static bodies.
inline std::shared_ptr<Scene> makeScene(std::shared_ptr<const Robot> robot, const Eigen::Vector3d& size, const Eigen::Isometry3d& X_WO,
                                        double mass, double friction, std::vector<Body> environment = {}) {
  auto scene = std::make_shared<Scene>();
  scene->name = "test_scene";
  scene->source = "test_scene.yaml";
  scene->robot = robot;
  scene->q_start = Eigen::VectorXd::Zero(robot->model.nq());
  scene->environment = std::move(environment);
  auto mesh = std::make_shared<TriangleMesh>(Shape::box(size).toMesh());
  scene->object.name = "box";
  scene->object.mesh = mesh;
  scene->object.sim_mesh = mesh;
  scene->object.X_WO = X_WO;
  scene->object.mass = mass;
  scene->object.friction = friction;
  scene->object.com_O = mesh->solidCentroid();
  return scene;
}

inline Body staticBox(const std::string& name, const Eigen::Vector3d& size, const Eigen::Isometry3d& X_WB, double friction) {
  Body b;
  b.name = name;
  b.shape = Shape::box(size);
  b.X_WB = X_WB;
  b.friction = friction;
  return b;
}

}  // namespace graspsim::test
