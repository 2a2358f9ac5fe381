// Loading robots: the hand description's content, mesh path resolution, and a clear error
// naming the file and field for each kind of bad input.

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.h"
#include "robot/robot.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::errorOf;
using test::scratchDir;
using test::sourcePath;
using test::writeFile;

TEST(ArmarHands, HandDescriptionIsComplete) {
  const auto robot = loadRobot(sourcePath("robots/armar3/armar3.urdf"), sourcePath("robots/armar3/armar3.hands.yaml"));
  for (const char* name : {"right", "left"}) {
    const HandSpec& h = robot->requireHand(name, "t");
    EXPECT_EQ(h.fingers.size(), 5u) << name;
    for (const auto& f : h.fingers) {
      EXPECT_EQ(f.joints.size(), 2u) << f.name;
      // The grip (robots/README.md): J0 its own 1.0 N m, J1 the hand's 0.6 N m.
      ASSERT_TRUE(f.joints[0].grip_effort && f.joints[1].grip_effort) << f.name;
      EXPECT_EQ(*f.joints[0].grip_effort, 1.0) << f.name;
      EXPECT_EQ(*f.joints[1].grip_effort, 0.6) << f.name;
    }
    EXPECT_EQ(h.contact_links.size(), 10u);
    EXPECT_EQ(h.static_links.size(), 2u);
    EXPECT_GE(h.preshapes.size(), 2u);
    EXPECT_NEAR(h.approach_G.norm(), 1.0, 1e-12);
    EXPECT_FALSE(h.groups.empty());
    // Every finger link belongs to the hand, and no arm link does.
    for (int l : h.contact_links) EXPECT_NE(std::find(h.links.begin(), h.links.end(), l), h.links.end());
    EXPECT_EQ(std::find(h.links.begin(), h.links.end(), robot->model.findLink(std::string("Wrist_1_") + (name[0] == 'r' ? "R" : "L"))),
              h.links.end());
  }
  // Parent/child pairs are always allowed; hands never ignore the torso.
  const auto& m = robot->model;
  EXPECT_TRUE(robot->isAllowedPair(m.findLink("Elbow_R"), m.findLink("Underarm_R")));
  EXPECT_FALSE(robot->isAllowedPair(m.findLink("Hand_Palm_1_R"), m.findLink("Hip_Yaw")));
  EXPECT_FALSE(robot->isAllowedPair(m.findLink("Index_R_J1"), m.findLink("Middle_R_J1")));
}

TEST(MeshPaths, ResolutionRules) {
  const auto dir = scratchDir();
  writeFile(dir, "pkgs/mybot/meshes/a.obj", "v 0 0 0\n");
  const std::string urdf = writeFile(dir, "robot/r.urdf", "");
  EXPECT_EQ(resolveMeshPath("meshes/x.stl", urdf), (dir / "robot/meshes/x.stl").string());
  EXPECT_EQ(resolveMeshPath("file:///abs/x.stl", urdf), "/abs/x.stl");
  EXPECT_EQ(resolveMeshPath("/abs/y.stl", urdf), "/abs/y.stl");
  setenv("GRASPSIM_PACKAGE_PATH", (dir / "pkgs").c_str(), 1);
  EXPECT_EQ(resolveMeshPath("package://mybot/meshes/a.obj", urdf), (dir / "pkgs/mybot/meshes/a.obj").string());
  unsetenv("GRASPSIM_PACKAGE_PATH");
}

// A minimal valid robot, then one defect at a time.
const char* kGoodUrdf = R"(<robot name="r">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry>GEOM</geometry></collision></link>
</robot>)";

std::string urdfWith(const std::string& geometry) {
  std::string s = kGoodUrdf;
  s.replace(s.find("GEOM"), 4, geometry);
  return s;
}

TEST(BadRobotInput, UrdfProblemsNameTheFile) {
  const auto dir = scratchDir();
  const auto good = writeFile(dir, "good.urdf", urdfWith("<sphere radius=\"0.1\"/>"));
  EXPECT_NO_THROW(loadRobot(good, ""));

  const auto missing_file = (dir / "none.urdf").string();
  EXPECT_NE(errorOf([&] { loadRobot(missing_file, ""); }).find("none.urdf: cannot open"), std::string::npos);

  const auto malformed = writeFile(dir, "malformed.urdf", "<robot name='r'><link name='a'></robot");
  EXPECT_NE(errorOf([&] { loadRobot(malformed, ""); }).find("malformed.urdf: malformed URDF"), std::string::npos);

  std::string nolimit = urdfWith("<sphere radius=\"0.1\"/>");
  nolimit.replace(nolimit.find("<limit"), nolimit.find("/></joint>") + 2 - nolimit.find("<limit"), "");
  const auto no_limit = writeFile(dir, "nolimit.urdf", nolimit);
  const std::string e1 = errorOf([&] { loadRobot(no_limit, ""); });
  EXPECT_NE(e1.find("nolimit.urdf"), std::string::npos) << e1;

  const auto missing_mesh = writeFile(dir, "mesh.urdf", urdfWith("<mesh filename=\"meshes/gone.stl\"/>"));
  const std::string e2 = errorOf([&] { loadRobot(missing_mesh, ""); });
  EXPECT_NE(e2.find("mesh.urdf: link 'l1'.collision[0].mesh"), std::string::npos) << e2;
  EXPECT_NE(e2.find("not found"), std::string::npos) << e2;

  const auto empty_mesh_file = writeFile(dir, "meshes/empty.obj", "");
  (void)empty_mesh_file;
  const auto empty_mesh = writeFile(dir, "emptymesh.urdf", urdfWith("<mesh filename=\"meshes/empty.obj\"/>"));
  EXPECT_NE(errorOf([&] { loadRobot(empty_mesh, ""); }).find("emptymesh.urdf"), std::string::npos);

  std::string nan_origin = urdfWith("<sphere radius=\"0.1\"/>");
  nan_origin.replace(nan_origin.find("<axis"), 0, "<origin xyz=\"nan 0 0\"/>");
  const auto nan_file = writeFile(dir, "nan.urdf", nan_origin);
  EXPECT_NE(errorOf([&] { loadRobot(nan_file, ""); }).find("nan.urdf"), std::string::npos);
}

TEST(BadRobotInput, HandDescriptionProblemsNameTheField) {
  const auto dir = scratchDir();
  // An arm joint j0 that carries the hand (link arm) and its finger joint j1: a hand's group may
  // hold only joints between the root and the hand, its fingers only joints below it.
  std::string arm = urdfWith("<sphere radius=\"0.1\"/>");
  const std::string to_base = "<parent link=\"base\"/>";
  arm.replace(arm.find(to_base), to_base.size(), "<parent link=\"arm\"/>");
  arm.replace(arm.find("<joint name=\"j1\""), 0,
              "<joint name=\"j0\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/>"
              "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n  <link name=\"arm\"><inertial><mass value=\"1\"/>"
              "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n  ");
  const auto urdf = writeFile(dir, "r.urdf", arm);
  auto hands = [&](const std::string& text) { return writeFile(dir, "r.hands.yaml", text); };

  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands("groups: {g: [j1]\n")); }).find("r.hands.yaml: malformed YAML"), std::string::npos);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands("groups: {g: [j9]}\n")); }).find("groups.g: group 'g': unknown joint 'j9'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands("frames: {F: {parent: nowhere}}\n")); }).find("frames.F.parent: unknown link 'nowhere'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands("frames: {F: {parent: l1, xyz: [0, .nan, 0]}}\n")); }).find("frames.F.xyz"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands("grops: {}\n")); }).find("grops: unknown field"), std::string::npos);
  const std::string hand =
      "groups: {g: [j0]}\nhands:\n  h:\n    groups: [g]\n    base_link: arm\n    tcp: l1\n    gcp: l1\n"
      "    fingers: [{name: f, joints: [{joint: JOINT}]}]\n    preshapes: {open: {j1: 0}}\n";
  auto handWith = [&](const std::string& joint) {
    std::string s = hand;
    s.replace(s.find("JOINT"), 5, joint);
    return s;
  };
  EXPECT_NO_THROW(loadRobot(urdf, hands(handWith("j1"))));
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands(handWith("jx"))); }).find("hands.h.fingers[0].joints[0].joint: unknown joint 'jx'"),
            std::string::npos);
  // The contact model: point (default) or patch with 1-16 points per link.
  EXPECT_EQ(loadRobot(urdf, hands(handWith("j1")))->hands.front().contact_model, ContactModel::Point);
  const auto patch = loadRobot(urdf, hands(handWith("j1") + "    contact_model: patch\n    patch_points: 3\n"));
  EXPECT_EQ(patch->hands.front().contact_model, ContactModel::Patch);
  EXPECT_EQ(patch->hands.front().patch_points, 3);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands(handWith("j1") + "    contact_model: soft\n")); })
                .find("hands.h.contact_model: expected point or patch, got 'soft'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands(handWith("j1") + "    patch_points: 0\n")); }).find("hands.h.patch_points: expected 1-16"),
            std::string::npos);

  // The grip: optional; a hand default, a joint's own value wins; > 0, finite, <= the URDF's
  // effort limit (1 N m for j1 here).
  EXPECT_FALSE(loadRobot(urdf, hands(handWith("j1")))->hands.front().fingers[0].joints[0].grip_effort);
  EXPECT_EQ(*loadRobot(urdf, hands(handWith("j1") + "    grip_effort: 0.4\n"))->hands.front().fingers[0].joints[0].grip_effort, 0.4);
  EXPECT_EQ(*loadRobot(urdf, hands(handWith("j1, grip_effort: 0.7") + "    grip_effort: 0.4\n"))->hands.front().fingers[0].joints[0].grip_effort,
            0.7);
  EXPECT_EQ(*loadRobot(urdf, hands(handWith("j1, grip_effort: 1")))->hands.front().fingers[0].joints[0].grip_effort, 1.0);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands(handWith("j1, grip_effort: 0"))); })
                .find("r.hands.yaml: hands.h.fingers[0].joints[0].grip_effort: must be > 0"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands(handWith("j1, grip_effort: .nan"))); })
                .find("hands.h.fingers[0].joints[0].grip_effort: must be finite"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands(handWith("j1, grip_effort: 1.5"))); })
                .find("hands.h.fingers[0].joints[0].grip_effort: 1.5 N m exceeds joint j1's URDF effort limit 1 N m"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands(handWith("j1") + "    grip_effort: 2\n")); })
                .find("r.hands.yaml: hands.h.grip_effort: 2 N m exceeds joint j1's URDF effort limit"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadRobot(urdf, hands(handWith("j1") + "    grip_effort: -1\n")); }).find("hands.h.grip_effort: must be > 0"),
            std::string::npos);
}

}  // namespace
}  // namespace graspsim
