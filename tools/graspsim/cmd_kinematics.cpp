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
  const std::vector<double> values = parseNumberList(o.q, "--q");
  if (static_cast<int>(values.size()) != group.size())
    throw Error("--q", "group '" + o.group + "' has " + std::to_string(group.size()) + " joints, got " +
                           std::to_string(values.size()) + " values");

  // Joints outside the group sit at 0 (clamped into their limits).
  RobotState state;
  state.q = Eigen::VectorXd::Zero(m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    const Joint& j = m.joints[m.q_joints[i]];
    state.q[i] = std::clamp(0.0, j.lower, j.upper);
  }
  for (int i = 0; i < group.size(); ++i) {
    const Joint& j = m.joints[group.joints[i]];
    if (values[i] < j.lower || values[i] > j.upper)
      throw Error("--q", "value " + std::to_string(i + 1) + " (" + std::to_string(values[i]) + ") is outside the limits of " +
                             j.name + " [" + std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
    state.q[group.q_indices[i]] = values[i];
  }

  int frame = -1;
  if (!o.frame.empty()) {
    frame = requireFrame(m, o.frame, "--frame");
  } else {
    for (const auto& h : robot->hands)
      for (const auto& g : h.groups)
        if (g == o.group && frame < 0) frame = h.gcp_frame;
    if (frame < 0) throw Error("--frame", "group '" + o.group + "' belongs to no hand; name a frame with --frame");
  }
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
