// Kinematics: forward kinematics of ARMAR-III against the reference poses of the model facts
// (armar3-model-facts.md §7, given to 0.1 mm), and geometric Jacobians against central finite
// differences of forward kinematics.

#include <gtest/gtest.h>

#include <random>

#include "robot/kinematics.h"
#include "robot/robot.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::sourcePath;

std::shared_ptr<const Robot> armar() {
  static auto robot = loadRobot(sourcePath("robots/armar3/armar3.urdf"), sourcePath("robots/armar3/armar3.hands.yaml"));
  return robot;
}

Eigen::Vector3d positionMm(const Robot& r, const RobotState& s, const std::string& frame) {
  return framePose(r.model, s, requireFrame(r.model, frame, "test")).translation() * 1000.0;
}

RobotState stateAt(const Robot& r, const std::vector<std::pair<std::string, double>>& values) {
  RobotState s;
  s.q = Eigen::VectorXd::Zero(r.model.nq());
  for (const auto& [name, v] : values) s.q[r.model.joints[r.model.findJoint(name)].q_index] = v;
  updateKinematics(r.model, Eigen::Isometry3d::Identity(), s);
  return s;
}

// The facts give positions to 0.1 mm; the issue asks for 0.5 mm.
constexpr double kTolMm = 0.5;

TEST(ArmarKinematics, ReferencePosesAtZero) {
  const Robot& r = *armar();
  const RobotState s = stateAt(r, {});
  const struct {
    const char* frame;
    Eigen::Vector3d mm;
  } expected[] = {
      {"Hip_Pitch", {0, 158, 890}},         {"Shoulder_1_R", {232, 123, 1375}},  {"Shoulder_1_L", {-232, 123, 1375}},
      {"Elbow_R", {312.2, 143, 1075.6}},    {"Elbow_L", {-312.2, 143, 1075.6}},  {"Underarm_R", {319.5, 143, 1077.5}},
      {"Underarm_L", {-319.5, 143, 1077.5}}, {"Hand_R_Base", {319.5, 383, 1077.5}}, {"Hand_L_Base", {-319.5, 383, 1077.5}},
      {"TCP_R", {319.5, 513, 1077.5}},      {"TCP_L", {-319.5, 513, 1077.5}},    {"GCP_R", {289.8, 473, 1111.0}},
      {"GCP_L", {-289.8, 473, 1111.0}},
  };
  for (const auto& e : expected) {
    EXPECT_LT((positionMm(r, s, e.frame) - e.mm).norm(), kTolMm) << e.frame << " at " << positionMm(r, s, e.frame).transpose();
  }
  // Hand base orientations (columns = its axes in the robot frame) and GCP approach axes.
  const Eigen::Matrix3d R_r = framePose(r.model, s, r.model.findFrame("Hand_R_Base")).linear();
  EXPECT_LT((R_r.col(0) - Eigen::Vector3d(0.259, 0, -0.966)).norm(), 1e-3);
  EXPECT_LT((R_r.col(1) - Eigen::Vector3d(-0.966, 0, -0.259)).norm(), 1e-3);
  EXPECT_LT((R_r.col(2) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-3);
  const Eigen::Matrix3d R_l = framePose(r.model, s, r.model.findFrame("Hand_L_Base")).linear();
  EXPECT_LT((R_l.col(0) - Eigen::Vector3d(-0.259, 0, -0.966)).norm(), 1e-3);
  EXPECT_LT((R_l.col(1) - Eigen::Vector3d(-0.966, 0, 0.259)).norm(), 1e-3);
  const Eigen::Vector3d z_r = framePose(r.model, s, r.model.findFrame("GCP_R")).linear().col(2);
  EXPECT_LT((z_r - Eigen::Vector3d(-0.183, 0.707, 0.683)).norm(), 1.5e-3);
  const Eigen::Vector3d z_l = framePose(r.model, s, r.model.findFrame("GCP_L")).linear().col(2);
  EXPECT_LT((z_l - Eigen::Vector3d(0.183, 0.707, 0.683)).norm(), 1.5e-3);
}

TEST(ArmarKinematics, ReferencePosesAtArmsReady) {
  const Robot& r = *armar();
  const RobotState s = stateAt(r, {{"Shoulder_1_L", 0.85}, {"Upperarm_L", 0.16}, {"Elbow_L", 0.55},
                                   {"Shoulder_1_R", 0.85}, {"Upperarm_R", -0.16}, {"Elbow_R", 0.55}});
  EXPECT_LT((positionMm(r, s, "GCP_L") - Eigen::Vector3d(-290.0, 238.3, 1105.1)).norm(), kTolMm);
  EXPECT_LT((positionMm(r, s, "GCP_R") - Eigen::Vector3d(290.0, 238.3, 1105.1)).norm(), kTolMm);
  EXPECT_LT((positionMm(r, s, "TCP_L") - Eigen::Vector3d(-321.0, 268.0, 1063.2)).norm(), kTolMm);
  EXPECT_LT((positionMm(r, s, "Elbow_L") - Eigen::Vector3d(-315.3, -88.3, 1163.1)).norm(), kTolMm);
  EXPECT_LT((positionMm(r, s, "Elbow_R") - Eigen::Vector3d(315.3, -88.3, 1163.1)).norm(), kTolMm);
  const Eigen::Vector3d z_l = framePose(r.model, s, r.model.findFrame("GCP_L")).linear().col(2);
  EXPECT_LT((z_l - Eigen::Vector3d(0.216, 0.865, 0.453)).norm(), 1.5e-3);
  const Eigen::Vector3d z_r = framePose(r.model, s, r.model.findFrame("GCP_R")).linear().col(2);
  EXPECT_LT((z_r - Eigen::Vector3d(-0.216, 0.865, 0.453)).norm(), 1.5e-3);
}

TEST(ArmarKinematics, GroupsAndLimitsFollowTheFacts) {
  const Robot& r = *armar();
  EXPECT_EQ(r.requireGroup("torso_right_arm", "t").size(), 10);
  EXPECT_EQ(r.requireGroup("right_arm", "t").size(), 7);
  EXPECT_EQ(r.requireGroup("torso_left_arm", "t").size(), 10);
  EXPECT_EQ(r.requireGroup("left_arm", "t").size(), 7);
  const auto& m = r.model;
  auto limits = [&](const char* n) { const Joint& j = m.joints[m.findJoint(n)]; return std::make_pair(j.lower, j.upper); };
  EXPECT_NEAR(limits("Hip_Pitch").first, -0.7854, 1e-4);
  EXPECT_NEAR(limits("Shoulder_1_R").first, -1.8665, 1e-4);
  EXPECT_NEAR(limits("Shoulder_2_L").second, 0.2417, 1e-4);
  EXPECT_NEAR(limits("Elbow_L").first, -2.1461, 1e-4);
  EXPECT_NEAR(limits("Wrist_2_R").second, 0.8878, 1e-4);
  EXPECT_NEAR(limits("Index_R_J1").second, 3.1416, 1e-4);
  for (int qi = 0; qi < m.nq(); ++qi) {
    const Joint& j = m.joints[m.q_joints[qi]];
    EXPECT_LE(j.lower, j.upper) << j.name;
    EXPECT_NEAR(j.max_velocity, 1.0, 1e-12) << j.name << ": the facts give 1 rad/s for every joint";
    EXPECT_GT(m.links[j.child_link].inertial.mass, 0.0) << j.name << " moves a massless link";
  }
}

/// Central differences of the frame's position and orientation against the analytic Jacobian.
void expectJacobianMatchesFiniteDifferences(const Robot& r, const JointGroup& g, int frame, const Eigen::VectorXd& q0) {
  RobotState s;
  s.q = q0;
  updateKinematics(r.model, Eigen::Isometry3d::Identity(), s);
  const Eigen::MatrixXd J = frameJacobian(r.model, s, g, frame);
  // Error O(h^2) for central differences with h = 1e-6, so 1e-7 is loose yet meaningful.
  const double h = 1e-6;
  for (int c = 0; c < g.size(); ++c) {
    RobotState sp = s, sm = s;
    sp.q[g.q_indices[c]] += h;
    sm.q[g.q_indices[c]] -= h;
    updateKinematics(r.model, Eigen::Isometry3d::Identity(), sp);
    updateKinematics(r.model, Eigen::Isometry3d::Identity(), sm);
    const Eigen::Isometry3d Xp = framePose(r.model, sp, frame), Xm = framePose(r.model, sm, frame);
    const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
    const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
    const Eigen::Vector3d w = dR.axis() * dR.angle() / (2 * h);
    const double linear_error = (J.block<3, 1>(0, c) - v).norm(), angular_error = (J.block<3, 1>(3, c) - w).norm();
    EXPECT_LT(linear_error, 1e-7) << "linear column " << c;
    EXPECT_LT(angular_error, 1e-7) << "angular column " << c;
  }
}

/// framePoseAt walks only the frame's chain, yet gives the full update's pose bit for bit (the
/// planner files tree nodes by it, and the same seed must give the same plan).
TEST(ArmarKinematics, FramePoseAlongTheChainIsTheFullUpdatesBitForBit) {
  const Robot& r = *armar();
  std::mt19937_64 rng(3);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.3, -0.2, 0.05);
  X_WB.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int trial = 0; trial < 5; ++trial) {
    RobotState s;
    s.q = Eigen::VectorXd::Zero(r.model.nq());
    for (int i = 0; i < r.model.nq(); ++i) {
      const Joint& j = r.model.joints[r.model.q_joints[i]];
      s.q[i] = std::uniform_real_distribution<double>(std::max(j.lower, -3.0), std::min(j.upper, 3.0))(rng);
    }
    updateKinematics(r.model, X_WB, s);
    for (const char* frame : {"GCP_R", "GCP_L", "Elbow_R", "Head_Tilt", "Platform"}) {
      const int f = requireFrame(r.model, frame, "t");
      EXPECT_TRUE(framePoseAt(r.model, X_WB, s.q, f).matrix() == framePose(r.model, s, f).matrix()) << frame;
    }
  }
}

TEST(ArmarKinematics, JacobianMatchesFiniteDifferences) {
  const Robot& r = *armar();
  std::mt19937_64 rng(11);
  for (const char* group : {"torso_right_arm", "left_arm"}) {
    const JointGroup& g = r.requireGroup(group, "t");
    const HandSpec& hand = r.requireHand(std::string(group).find("right") != std::string::npos ? "right" : "left", "t");
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(r.model.nq());
      for (int k = 0; k < g.size(); ++k) {
        const Joint& j = r.model.joints[g.joints[k]];
        q[g.q_indices[k]] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      }
      expectJacobianMatchesFiniteDifferences(r, g, hand.gcp_frame, q);
      expectJacobianMatchesFiniteDifferences(r, g, r.model.findFrame("Elbow_R"), q);
    }
  }
}

/// Each diagonal entry of the joint-space inertia is twice the kinetic energy of the robot when
/// that joint alone turns at unit speed: Σ over links of m |v_com|² + ωᵀ I ω, with the velocities
/// from the geometric Jacobians of frames placed at every link's centre of mass (an independent
/// path through frameJacobian).
TEST(ArmarKinematics, JointInertiaDiagonalIsTwiceTheKineticEnergyOfEachJointAlone) {
  RobotModel m = armar()->model;
  std::vector<std::pair<int, int>> com_frames;  // link, frame
  for (std::size_t l = 0; l < m.links.size(); ++l)
    if (m.links[l].has_inertial)
      com_frames.emplace_back(static_cast<int>(l), m.addFrame("com_" + m.links[l].name, static_cast<int>(l), m.links[l].inertial.X_LI, "t"));
  const JointGroup& g = armar()->requireGroup("torso_right_arm", "t");
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    RobotState s;
    s.q = Eigen::VectorXd::Zero(m.nq());
    for (int k = 0; k < g.size(); ++k) {
      const Joint& j = m.joints[g.joints[k]];
      s.q[g.q_indices[k]] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    updateKinematics(m, Eigen::Isometry3d::Identity(), s);
    const Eigen::VectorXd diagonal = jointInertiaDiagonal(m, s, g);
    Eigen::VectorXd energy = Eigen::VectorXd::Zero(g.size());
    for (const auto& [l, f] : com_frames) {
      const Eigen::MatrixXd J = frameJacobian(m, s, g, f);
      const Eigen::Matrix3d R = framePose(m, s, f).linear();
      const Eigen::Matrix3d I_W = R * m.links[l].inertial.inertia * R.transpose();
      for (int c = 0; c < g.size(); ++c) {
        const Eigen::Vector3d v = J.block<3, 1>(0, c), w = J.block<3, 1>(3, c);
        energy[c] += m.links[l].inertial.mass * v.squaredNorm() + w.dot(I_W * w);
      }
    }
    for (int c = 0; c < g.size(); ++c) EXPECT_NEAR(diagonal[c], energy[c], 1e-12 * energy[c]) << m.joints[g.joints[c]].name;
    // The hip carries the torso, the head and the other arm: it outweighs the wrist by far.
    EXPECT_GT(diagonal[0], 100.0 * diagonal[g.size() - 1]);
  }
}

TEST(Kinematics, PrismaticAndContinuousJointsOnAnInlineRobot) {
  const auto dir = test::scratchDir();
  const std::string urdf = test::writeFile(dir, "arm.urdf", R"(<robot name="arm">
  <link name="base"/>
  <joint name="yaw" type="continuous"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.5" rpy="0.1 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="l1"/><child link="l2"/><origin xyz="0.3 0 0" rpy="0 0.3 0.2"/><axis xyz="1 1 0"/><limit lower="-0.2" upper="0.4" effort="10" velocity="1"/></joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="pitch" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0.1 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="tool_mount" type="fixed"><parent link="l3"/><child link="tool"/><origin xyz="0.2 0 0.05" rpy="0 0 0.4"/></joint>
  <link name="tool"/>
</robot>)");
  const auto robot = loadRobot(urdf, "");
  const RobotModel& m = robot->model;
  ASSERT_EQ(m.nq(), 3);
  const JointGroup g = makeJointGroup(m, "all", {"yaw", "slide", "pitch"}, "t");
  expectJacobianMatchesFiniteDifferences(*robot, g, m.findFrame("tool"), Eigen::Vector3d(0.7, 0.15, -0.4));
  // The prismatic column is the joint axis (unit) in world; it has no angular part.
  RobotState s;
  s.q = Eigen::Vector3d(0.7, 0.15, -0.4);
  updateKinematics(m, Eigen::Isometry3d::Identity(), s);
  const Eigen::MatrixXd J = frameJacobian(m, s, g, m.findFrame("tool"));
  const double linear_norm = J.block<3, 1>(0, 1).norm(), angular_norm = J.block<3, 1>(3, 1).norm();
  EXPECT_NEAR(linear_norm, 1.0, 1e-12);
  EXPECT_LT(angular_norm, 1e-15);
  // A frame above a joint does not depend on it.
  EXPECT_LT(frameJacobian(m, s, g, m.findFrame("l1")).rightCols(2).norm(), 1e-15);
  // A prismatic joint's inertia is the mass it carries (l2 and l3); the last joint's, the last
  // link's inertia about the pitch axis through its origin (its centre of mass is there).
  const Eigen::VectorXd diagonal = jointInertiaDiagonal(m, s, g);
  EXPECT_NEAR(diagonal[1], 2.0, 1e-12);
  EXPECT_NEAR(diagonal[2], 0.01, 1e-12);
}

}  // namespace
}  // namespace graspsim
