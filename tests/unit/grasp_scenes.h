#pragma once
// Grasp scenes built in code for the unit tests (grasp_test.cpp, lift_criterion_test.cpp): an
// object placed in an open hand at the scene's start, so that closing the hand makes a known grasp.

#include <Eigen/Geometry>
#include <memory>

#include "geometry/mesh.h"
#include "geometry/shape.h"
#include "grasp/hand_closing.h"
#include "robot/kinematics.h"
#include "scene/scene.h"
#include "test_util.h"

namespace graspsim::test {

/// A cylinder (r 25 mm) placed in the open left hand at the start configuration, axis along
/// the finger-joint axes, 20 mm beyond the GCP toward the fingertips.
inline std::shared_ptr<Scene> cylinderInHand() {
  auto scene = std::make_shared<Scene>(*loadScene(sourcePath("scenes/reference_can.yaml")));
  const HandSpec& hand = scene->robot->requireHand("left", "t");
  RobotState s;
  s.q = scene->q_start;
  updateKinematics(scene->robot->model, scene->X_WR, s);
  const Eigen::Isometry3d X_WH = framePose(scene->robot->model, s, hand.base_link);
  const Eigen::Isometry3d X_WG = framePose(scene->robot->model, s, hand.gcp_frame);
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R.col(2) = X_WH.linear().col(1);
  R.col(0) = X_WH.linear().col(0);
  R.col(1) = R.col(2).cross(R.col(0));
  X_WO.linear() = R;
  X_WO.translation() = X_WG.translation() + X_WH.linear().col(2) * 0.02;
  scene->object.mesh = std::make_shared<TriangleMesh>(Shape::cylinder(0.025, 0.2).toMesh(48));
  scene->object.sim_mesh = scene->object.mesh;
  scene->object.com_O = Eigen::Vector3d::Zero();
  scene->object.X_WO = X_WO;
  scene->environment.clear();
  return scene;
}

/// The Panda-like gripper open at its start configuration with a 40 x 30 x 30 mm box centred
/// on its GCP, 40 mm across the jaws (which open to 80 mm).
inline std::shared_ptr<Scene> boxBetweenThePads(ContactModel model = ContactModel::Patch) {
  auto scene = std::make_shared<Scene>(*loadScene(sourcePath("scenes/panda_table_mug.yaml")));
  auto robot = std::make_shared<Robot>(*scene->robot);
  robot->hands.front().contact_model = model;
  scene->robot = robot;
  const HandSpec& hand = robot->hands.front();
  Eigen::VectorXd q = scene->q_start;
  applyPreshape(hand, 0, q);
  scene->q_start = q;
  RobotState s;
  s.q = q;
  updateKinematics(robot->model, scene->X_WR, s);
  const Eigen::Isometry3d X_WH = framePose(robot->model, s, hand.base_link);
  scene->object.mesh = std::make_shared<TriangleMesh>(Shape::box({0.03, 0.04, 0.03}).toMesh());
  scene->object.sim_mesh = scene->object.mesh;
  scene->object.com_O = Eigen::Vector3d::Zero();
  scene->object.X_WO = X_WH;  // box axes = hand axes: its 40 mm side along the jaw axis (hand y)
  scene->object.X_WO.translation() = framePose(robot->model, s, hand.gcp_frame).translation();
  scene->environment.clear();
  return scene;
}

/// The same gripper closing on a round bar of `radius` (a mug handle's 3 mm, or a can's 30 mm)
/// through its GCP, the bar's axis along the hand's x (across the pads, which then touch it
/// along a line).
inline std::shared_ptr<Scene> barBetweenThePads(double radius) {
  auto scene = boxBetweenThePads();
  const Eigen::Isometry3d X_WH = scene->object.X_WO;
  Eigen::Matrix3d R;  // the bar's z (its axis) along the hand's x
  R.col(2) = X_WH.linear().col(0);
  R.col(0) = X_WH.linear().col(1);
  R.col(1) = R.col(2).cross(R.col(0));
  scene->object.X_WO.linear() = R;
  scene->object.mesh = std::make_shared<TriangleMesh>(Shape::cylinder(radius, 0.06).toMesh(64));
  scene->object.sim_mesh = scene->object.mesh;
  return scene;
}

}  // namespace graspsim::test
