// Loads the ARMAR-III model through the installed library, prints the right GCP height
// (reference: 1.111 m) and retimes a two-point path: exit 0 when both work.
#include <cmath>
#include <cstdio>

#include "control/retime.h"
#include "robot/robot.h"

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const auto robot = graspsim::loadRobot(argv[1], argv[2]);
  graspsim::RobotState s;
  s.q = Eigen::VectorXd::Zero(robot->model.nq());
  graspsim::updateKinematics(robot->model, Eigen::Isometry3d::Identity(), s);
  const double z = graspsim::framePose(robot->model, s, robot->requireHand("right", "consumer").gcp_frame).translation().z();
  const auto path = graspsim::retimePath({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)}, Eigen::Vector2d(1, 1), Eigen::Vector2d(10, 10));
  std::printf("GCP_R z = %.4f m, retimed duration %.3f s\n", z, path.duration());
  return std::abs(z - 1.111) < 5e-4 && std::abs(path.duration() - 1.1) < 1e-9 ? 0 : 1;
}
