// graspsim kinematics --robot URDF --group G --q v1,...,vn [--frame F] [--json]: a frame's
// world pose and the group's geometric Jacobian for that frame (rows: linear then angular).

#include <iomanip>
#include <iostream>
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "core/error.h"
#include "robot/robot.h"

namespace graspsim::cli {
namespace {

struct KinematicsOptions {
  std::string robot, hands, group, q, frame;
  bool json = false;
};

int runKinematics(const KinematicsOptions& o) {
  const std::string hands = o.hands.empty() ? defaultHandsPath(o.robot) : o.hands;
  const auto robot = loadRobot(o.robot, hands);
  const RobotModel& m = robot->model;
  const JointGroup& group = robot->requireGroup(o.group, "--group");
  RobotState state;
  state.q = groupQueryConfiguration(*robot, group, parseNumberList(o.q, "--q"), "--q");
  const int frame = o.frame.empty() ? groupGcpFrame(*robot, o.group, "--frame") : requireFrame(m, o.frame, "--frame");
  updateKinematics(m, Eigen::Isometry3d::Identity(), state);
  const Eigen::Isometry3d X_WF = framePose(m, state, frame);
  const Eigen::MatrixXd J = frameJacobian(m, state, group, frame);

  nlohmann::json j = poseToJson(X_WF);
  j["frame"] = m.frames[frame].name;
  j["group"] = o.group;
  nlohmann::json names = nlohmann::json::array();
  for (int ji : group.joints) names.push_back(m.joints[ji].name);
  j["joint_names"] = names;
  j["jacobian"] = toJson(J);
  if (o.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << std::fixed << std::setprecision(6) << "frame " << m.frames[frame].name << "\nposition "
              << X_WF.translation().transpose() << "\nrotation\n"
              << X_WF.linear() << "\njacobian (linear; angular)\n"
              << J << '\n';
  }
  return 0;
}

}  // namespace

void addKinematicsCommand(CLI::App& root, int& exit_code) {
  auto opts = std::make_shared<KinematicsOptions>();
  CLI::App* sub = root.add_subcommand("kinematics", "Pose of a frame and the group's Jacobian for it, at a configuration");
  sub->add_option("--robot", opts->robot, "URDF file")->required();
  sub->add_option("--hands", opts->hands, "Hand description (default: <urdf stem>.hands.yaml next to the URDF)");
  sub->add_option("--group", opts->group, "Joint group, e.g. torso_right_arm")->required();
  sub->add_option("--q", opts->q, "Group joint values v1,...,vn (rad / m); other joints are 0")->required();
  sub->add_option("--frame", opts->frame, "A link or named frame (default: the GCP of the hand that owns the group)");
  sub->add_flag("--json", opts->json, "Print JSON");
  sub->callback([opts, &exit_code] { exit_code = runKinematics(*opts); });
}

}  // namespace graspsim::cli
