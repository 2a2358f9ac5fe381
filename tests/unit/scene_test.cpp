// Scenes: every scene of the paper's experiments loads, its start configuration is
// collision-free, and its object rests on its support (touching, not sunk into it); and each
// kind of bad scene input gives one error naming the file and field.

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "core/error.h"
#include "scene/scene.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::errorOf;
using test::scratchDir;
using test::sourcePath;
using test::writeFile;

const char* kScenes[] = {"kitchen_drawer_cup", "sideboard_wok",          "sideboard_bowl_ketchup",
                         "bike",               "compare_free",           "compare_obstacle",
                         "quality_over_time",  "reference_can",          "compare_free_paper_sets",
                         "compare_obstacle_paper_sets"};

class EveryScene : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryScene, LoadsWithAFreeStartAndARestingObject) {
  const auto scene = loadScene(sourcePath(std::string("scenes/") + GetParam() + ".yaml"));
  EXPECT_EQ(scene->name, GetParam());
  ASSERT_FALSE(scene->task.hands.empty());
  for (const auto& h : scene->task.hands) EXPECT_NO_THROW(scene->groupForHand(h));
  EXPECT_NE(scene->findCamera("front"), nullptr);
  EXPECT_NE(scene->findCamera("side"), nullptr);

  CollisionWorld world(scene);
  const CollisionReport start = world.check(scene->q_start);
  EXPECT_TRUE(start.valid) << start.describe();

  // The object's lowest point lies on the support's top face: within 0.5 mm, the contact
  // tolerance of the mesh generator (it writes 6 decimals, i.e. micrometres), and its centre
  // of mass is above the support's footprint.
  ASSERT_FALSE(scene->task.support.empty()) << "scene names no support";
  const Body& support = scene->environment[scene->findBody(scene->task.support)];
  const TriangleMesh obj = scene->object.mesh->transformed(scene->object.X_WO);
  const TriangleMesh sup = support.shape.toMesh().transformed(support.X_WB);
  const Eigen::AlignedBox3d ob = obj.bounds();
  const Eigen::AlignedBox3d sb = sup.bounds();
  if (support.shape.type == Shape::Type::Box && support.X_WB.linear().isIdentity(1e-12)) {
    EXPECT_NEAR(ob.min().z(), sb.max().z(), 5e-4) << "object bottom vs support top";
    const Eigen::Vector3d com = scene->object.X_WO * scene->object.com_O;
    EXPECT_TRUE(com.x() > sb.min().x() && com.x() < sb.max().x() && com.y() > sb.min().y() && com.y() < sb.max().y())
        << "centre of mass is not above the support";
  }
  // No environment box holds an object vertex deeper than 0.5 mm.
  for (const auto& b : scene->environment) {
    if (b.shape.type != Shape::Type::Box) continue;
    const Eigen::Isometry3d X_BW = b.X_WB.inverse();
    const Eigen::Vector3d h = 0.5 * b.shape.size;
    double deepest = 0.0;
    for (const auto& v : obj.vertices) {
      const Eigen::Vector3d p = X_BW * v;
      const Eigen::Vector3d depth = h - p.cwiseAbs();
      if ((depth.array() > 0).all()) deepest = std::max(deepest, depth.minCoeff());
    }
    EXPECT_LT(deepest, 5e-4) << "object sinks into " << b.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, EveryScene, ::testing::ValuesIn(kScenes));

// kitchen_drawer_cup as the shared scenes.md fixes it (the numbers that decide whether the
// planner finds grasps): the cup 10 mm from the inner right wall and 28 mm from the inner front
// wall, 60 mm walls (tops at z = 0.78, 50 mm below the rim), the counter front at y = 0.70 so
// that the drawer is open from above for y in [0.412, 0.70]. 0.1 mm: the mesh is written to
// micrometres, the cup's rim is a 64-gon (inscribed radius 0.045 cos(pi / 64) = 0.04495).
TEST(KitchenDrawerCup, GeometryAsSpecified) {
  const auto scene = loadScene(sourcePath("scenes/kitchen_drawer_cup.yaml"));
  auto box = [&](const std::string& name) {
    const Body& b = scene->environment[scene->findBody(name)];
    EXPECT_EQ(b.shape.type, Shape::Type::Box) << name;
    return b.shape.toMesh().transformed(b.X_WB).bounds();
  };
  const Eigen::AlignedBox3d cup = scene->object.mesh->transformed(scene->object.X_WO).bounds();
  const Eigen::AlignedBox3d right = box("drawer_right"), front = box("drawer_front"), top = box("counter_top");
  const double tol = 1e-4;
  EXPECT_NEAR(right.min().x() - cup.max().x(), 0.010, tol) << "gap to the inner right wall";
  EXPECT_NEAR(cup.min().y() - front.max().y(), 0.028, tol) << "gap to the inner front wall";
  for (const char* wall : {"drawer_front", "drawer_back", "drawer_left", "drawer_right"})
    EXPECT_NEAR(box(wall).max().z(), 0.78, 1e-9) << wall;
  EXPECT_NEAR(cup.max().z() - right.max().z(), 0.050, tol) << "rim above the wall tops";
  EXPECT_NEAR(top.min().y(), 0.70, 1e-9) << "counter front";
  EXPECT_NEAR(top.min().z(), 0.86, 1e-9);
  EXPECT_NEAR(top.min().y() - front.min().y(), 0.30, 1e-9) << "the drawer protrudes 0.30 m";
}

TEST(SceneRobot, UncheckedPairsAddToTheHandDescriptionsAllowedPairs) {
  // compare_obstacle_paper_sets leaves the body set's pairs (the platform with the left arm) out
  // of the self-collision check and keeps the moving arm against the body; the plain scene's
  // robot keeps them all.
  const auto plain = loadScene(sourcePath("scenes/compare_obstacle.yaml"));
  const auto paper = loadScene(sourcePath("scenes/compare_obstacle_paper_sets.yaml"));
  const RobotModel& m = paper->robot->model;
  const int platform = m.findLink("Platform"), forearm_l = m.findLink("Underarm_L"), forearm_r = m.findLink("Underarm_R");
  const int palm_r = m.findLink("Hand_Palm_2_R"), index_r = m.findLink("Index_R_J1");
  EXPECT_FALSE(plain->robot->isAllowedPair(platform, forearm_l));
  EXPECT_TRUE(paper->robot->isAllowedPair(platform, forearm_l));
  EXPECT_FALSE(paper->robot->isAllowedPair(platform, forearm_r));  // moving arm vs body: checked
  EXPECT_TRUE(paper->robot->isAllowedPair(forearm_r, index_r));    // within the moving set: not
  EXPECT_FALSE(paper->robot->isAllowedPair(palm_r, index_r));      // the hand's own pairs: checked
  EXPECT_GT(paper->robot->allowedPairs().size(), plain->robot->allowedPairs().size());
}

// A valid scene using the ARMAR-III files, then one defect at a time.
std::string sceneText(const std::string& replace_from = "", const std::string& replace_to = "") {
  std::string s = "format: 1\nname: tiny\nrobot:\n  urdf: " + sourcePath("robots/armar3/armar3.urdf") +
                  "\n  hands: " + sourcePath("robots/armar3/armar3.hands.yaml") +
                  "\n  start: {Shoulder_1_R: 0.85, Elbow_R: 0.55}\n"
                  "environment:\n  - {name: table, shape: {box: [1, 0.6, 0.8]}, pose: {xyz: [0, 0.9, 0.4]}, friction: 0.6}\n"
                  "object: {name: box, mesh: box.obj, pose: {xyz: [0, 0.8, 0.85]}, mass: 0.2, friction: 0.5}\n"
                  "task: {hands: [right], lift_height: 0.1, support: table}\n"
                  "cameras:\n  front: {position: [-1.5, -1, 1.6], target: [0, 0.8, 0.9]}\n";
  if (!replace_from.empty()) {
    const auto at = s.find(replace_from);
    EXPECT_NE(at, std::string::npos) << replace_from;
    s.replace(at, replace_from.size(), replace_to);
  }
  return s;
}

TEST(BadSceneInput, EachDefectNamesTheFileAndField) {
  const auto dir = scratchDir();
  saveObj(Shape::box({0.1, 0.1, 0.1}).toMesh(), (dir / "box.obj").string());
  auto load = [&](const std::string& text) { return errorOf([&] { loadScene(writeFile(dir, "s.yaml", text)); }); };
  EXPECT_EQ(load(sceneText()), "");
  const struct {
    std::string from, to, expect;
  } cases[] = {
      {"format: 1", "format: [1", "s.yaml: malformed YAML"},
      {"format: 1", "format: 2", "s.yaml: format: unsupported format"},
      {"name: tiny\n", "", "s.yaml: name: missing"},
      {"mesh: box.obj", "mesh: nothing.obj", "s.yaml: object.mesh: "},
      {"xyz: [0, 0.8, 0.85]", "xyz: [0, .nan, 0.85]", "s.yaml: object.pose.xyz[1]: must be finite"},
      {"xyz: [0, 0.8, 0.85]", "xyz: [0, .inf, 0.85]", "s.yaml: object.pose.xyz[1]: must be finite"},
      {"xyz: [0, 0.8, 0.85]", "xyz: [0, 0.8]", "s.yaml: object.pose.xyz: expected 3 numbers"},
      {"Elbow_R: 0.55", "Elbo_R: 0.55", "s.yaml: robot.start.Elbo_R: unknown joint 'Elbo_R'"},
      {"Elbow_R: 0.55", "Elbow_R: 2.0", "s.yaml: robot.start.Elbow_R: value 2.000000 outside the joint limits"},
      {"hands: [right]", "hands: [third]", "s.yaml: task.hands[0]: the robot has no hand 'third'"},
      {"mass: 0.2", "mass: -0.2", "s.yaml: object.mass: must be positive"},
      {"mass: 0.2", "mass: heavy", "s.yaml: object.mass: expected a number, got 'heavy'"},
      {"friction: 0.6}", "frition: 0.6}", "s.yaml: environment[0].frition: unknown field"},
      {"box: [1, 0.6, 0.8]", "box: [1, 0, 0.8]", "s.yaml: environment[0].shape.box: extents must be positive"},
      {"support: table", "support: shelf", "s.yaml: task.support: no body named 'shelf'"},
      {"target: [0, 0.8, 0.9]", "target: [-1.5, -1, 1.6]", "s.yaml: cameras.front.target: camera target coincides"},
      {"Elbow_R: 0.55}\n", "Elbow_R: 0.55}\n  unchecked_pairs: [{links: [Platform], with: [Upperarm_X]}]\n",
       "s.yaml: robot.unchecked_pairs[0].with[0]: unknown link 'Upperarm_X'"},
      {"Elbow_R: 0.55}\n", "Elbow_R: 0.55}\n  unchecked_pairs: [{links: [Platform]}]\n",
       "s.yaml: robot.unchecked_pairs[0].with: missing"},
      {"Elbow_R: 0.55}\n", "Elbow_R: 0.55}\n  unchecked_pairs: [{links: [], with: [Platform]}]\n",
       "s.yaml: robot.unchecked_pairs[0].links: expected a list of link names"},
  };
  for (const auto& c : cases) {
    const std::string e = load(sceneText(c.from, c.to));
    EXPECT_NE(e.find(c.expect), std::string::npos) << "case '" << c.to << "' gave: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  }
  const std::string missing = (dir / "none.yaml").string();
  EXPECT_NE(errorOf([&] { loadScene(missing); }).find("none.yaml: file not found"), std::string::npos);
}

}  // namespace
}  // namespace graspsim
