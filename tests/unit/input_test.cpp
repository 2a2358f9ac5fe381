// Bad input, one test per kind: each must be refused with a graspsim::Error that names the file
// and the field (exit 2 on the command line), never a crash, a hang or a silently wrong answer.
// The command-line side (exit codes, options, output folders) is in tests/e2e/cli_test.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/text_file.h"
#include "geometry/mesh.h"
#include "plan/plan.h"
#include "plan/plan_check.h"
#include "robot/robot.h"
#include "scene/scene.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::errorOf;
using test::sourcePath;
using test::writeFile;

std::string slurpFile(const std::string& path) { return readTextFile(path); }

/// Replaces the first `from` at or after `after` (which must be there).
std::string replaced(std::string text, const std::string& from, const std::string& to, const std::string& after = "") {
  const std::size_t start = after.empty() ? 0 : text.find(after);
  const std::size_t at = text.find(from, start == std::string::npos ? 0 : start);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// --- Meshes ---------------------------------------------------------------------------------

const char* kCubePlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
const char* kCubeBody =
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";

TEST(BadInput, PlyMeshesAreCheckedBeforeTheImporterReadsThem) {
  const auto dir = test::scratchDir();
  const std::string whole = std::string(kCubePlyHeader) + kCubeBody;
  EXPECT_EQ(loadMesh(writeFile(dir, "cube.ply", whole)).triangles.size(), 12u);
  // Truncated body: the importer would assert and abort the process.
  const std::string cut = writeFile(dir, "cut.ply", whole.substr(0, whole.size() - 40));
  const std::string e1 = errorOf([&] { loadMesh(cut); });
  EXPECT_TRUE(contains(e1, cut) && contains(e1, "face")) << e1;
  // More vertices declared than given: would load as another shape.
  const std::string more = writeFile(dir, "more.ply", replaced(whole, "element vertex 8", "element vertex 800"));
  const std::string e2 = errorOf([&] { loadMesh(more); });
  EXPECT_TRUE(contains(e2, more) && contains(e2, "800 vertex")) << e2;
  // A face that indexes past the vertices: segfaulted in solidCentroid.
  const std::string past = writeFile(dir, "past.ply", replaced(whole, "3 0 2 1", "3 0 2 300"));
  const std::string e3 = errorOf([&] { loadMesh(past); });
  EXPECT_TRUE(contains(e3, past) && contains(e3, "out of range")) << e3;
  // The same in a binary PLY, cut inside the faces.
  std::string bin = replaced(kCubePlyHeader, "format ascii 1.0", "format binary_little_endian 1.0");
  for (int v = 0; v < 8; ++v)
    for (int k = 0; k < 3; ++k) {
      const float x = static_cast<float>((v >> k) & 1);
      bin.append(reinterpret_cast<const char*>(&x), 4);
    }
  bin.append(std::string(5, '\3'));  // a face's count and one byte of its indices
  const std::string binary = writeFile(dir, "cut_binary.ply", bin);
  EXPECT_TRUE(contains(errorOf([&] { loadMesh(binary); }), "PLY body ends in face 0 of 12"));
}

// --- URDFs ------------------------------------------------------------------------------------

std::string urdf(const std::string& joints, bool link_b = false) {
  return "<robot name='r'><link name='base'/><link name='a'/>" + std::string(link_b ? "<link name='b'/>" : "") + joints + "</robot>";
}
std::string joint(const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& limit = "<limit lower='-1' upper='1' effort='1' velocity='1'/>") {
  return "<joint name='" + name + "' type='revolute'><parent link='" + parent + "'/><child link='" + child +
         "'/><axis xyz='0 0 1'/>" + limit + "</joint>";
}

TEST(BadInput, UrdfJointsThatFormALoopAreRefused) {
  const auto dir = test::scratchDir();
  const std::string file = writeFile(dir, "loop.urdf", urdf(joint("j1", "base", "a") + joint("j2", "a", "b") + joint("j3", "b", "a"), true));
  const std::string e = errorOf([&] { loadUrdf(file); });
  EXPECT_TRUE(contains(e, file) && contains(e, "loop")) << e;
  // A loop joint added to the real robot.
  std::string armar = slurpFile(sourcePath("robots/armar3/armar3.urdf"));
  armar = replaced(armar, "</robot>", joint("loop", "Hand_R_Base", "Hip_Roll") + "</robot>");
  const std::string real = writeFile(dir, "armar_loop.urdf", armar);  // primitives only: no mesh paths to keep
  EXPECT_TRUE(contains(errorOf([&] { loadUrdf(real); }), "loop"));
}

TEST(BadInput, UrdfValuesTheSimulatorNeedsAreCheckedWhenTheModelLoads) {
  const auto dir = test::scratchDir();
  const std::string ok = joint("j1", "base", "a");
  EXPECT_NO_THROW(loadUrdf(writeFile(dir, "ok.urdf", urdf(ok))));
  const std::string effort = writeFile(dir, "effort.urdf", urdf(replaced(ok, "effort='1'", "effort='0'")));
  EXPECT_TRUE(contains(errorOf([&] { loadUrdf(effort); }), "joint 'j1'.limit.effort"));
  const std::string velocity = writeFile(dir, "velocity.urdf", urdf(replaced(ok, "velocity='1'", "velocity='-1'")));
  EXPECT_TRUE(contains(errorOf([&] { loadUrdf(velocity); }), "joint 'j1'.limit.velocity"));
  auto inertial = [&](const std::string& mass, const std::string& inertia) {
    return "><inertial><mass value='" + mass + "'/><inertia " + inertia + "/></inertial></link";
  };
  const std::string unit = "ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'";
  EXPECT_NO_THROW(loadUrdf(writeFile(dir, "mass.urdf", replaced(urdf(ok), "<link name='a'/>", "<link name='a'" + inertial("1", unit) + ">"))));
  const std::string zero = writeFile(dir, "zero.urdf", replaced(urdf(ok), "<link name='a'/>", "<link name='a'" + inertial("0", unit) + ">"));
  EXPECT_TRUE(contains(errorOf([&] { loadUrdf(zero); }), "link 'a'.inertial.mass"));
  const std::string tri = writeFile(dir, "tri.urdf", replaced(urdf(ok), "<link name='a'/>",
                                                              "<link name='a'" + inertial("1", "ixx='1' iyy='1' izz='5' ixy='0' ixz='0' iyz='0'") + ">"));
  EXPECT_TRUE(contains(errorOf([&] { loadUrdf(tri); }), "triangle inequality"));
  const std::string neg = writeFile(dir, "neg.urdf", replaced(urdf(ok), "<link name='a'/>",
                                                              "<link name='a'" + inertial("1", "ixx='1' iyy='-1' izz='1' ixy='0' ixz='0' iyz='0'") + ">"));
  EXPECT_TRUE(contains(errorOf([&] { loadUrdf(neg); }), "positive definite"));
  // A directory is not a malformed URDF.
  EXPECT_TRUE(contains(errorOf([&] { loadUrdf(sourcePath("robots/armar3")); }), "is a directory"));
}

TEST(BadInput, ContinuousJointsAreSampledOneTurnAroundTheirValue) {
  const auto dir = test::scratchDir();
  const std::string file = writeFile(dir, "wheel.urdf",
                                     urdf("<joint name='w' type='continuous'><parent link='base'/><child link='a'/><axis xyz='0 0 1'/></joint>"));
  const RobotModel m = loadUrdf(file);
  Eigen::VectorXd q(1);
  q << 10.0;
  EXPECT_DOUBLE_EQ(m.samplingLower(q)[0], 10.0 - M_PI);
  EXPECT_DOUBLE_EQ(m.samplingUpper(q)[0], 10.0 + M_PI);
  EXPECT_TRUE(std::isinf(m.upperLimits()[0]));  // the joint itself stays unbounded
}

// --- YAML -----------------------------------------------------------------------------------

/// reference_can with absolute robot and mesh paths, so that variants can live in a scratch dir.
std::string referenceCan() {
  std::string text = slurpFile(sourcePath("scenes/reference_can.yaml"));
  text = replaced(text, "../robots/armar3/armar3.urdf", sourcePath("robots/armar3/armar3.urdf"));
  text = replaced(text, "../robots/armar3/armar3.hands.yaml", sourcePath("robots/armar3/armar3.hands.yaml"));
  return replaced(text, "meshes/can.obj", sourcePath("scenes/meshes/can.obj"));
}

TEST(BadInput, YamlKeysMustBeUniqueStrings) {
  const auto dir = test::scratchDir();
  EXPECT_NO_THROW(loadScene(writeFile(dir, "ok.yaml", referenceCan())));
  const std::string dup = writeFile(dir, "dup.yaml", replaced(referenceCan(), "format: 1\n", "format: 1\nformat: 3.0\n"));
  const std::string e = errorOf([&] { loadScene(dup); });
  EXPECT_TRUE(contains(e, dup) && contains(e, "duplicate key 'format'") && contains(e, "line 5") && contains(e, "line 4")) << e;
  const std::string list_key = writeFile(dir, "key.yaml", replaced(referenceCan(), "format: 1\n", "format: 1\n[1, 2]: 3\n"));
  const std::string e2 = errorOf([&] { loadScene(list_key); });
  EXPECT_TRUE(contains(e2, list_key) && contains(e2, "line 5") && contains(e2, "key must be a plain string")) << e2;
}

// --- Hand descriptions and tasks --------------------------------------------------------------

TEST(BadInput, HandDescriptionsMustAgreeWithTheRobotsStructure) {
  const auto dir = test::scratchDir();
  const std::string robot = sourcePath("robots/armar3/armar3.urdf");
  const std::string hands = slurpFile(sourcePath("robots/armar3/armar3.hands.yaml"));
  auto refused = [&](const std::string& name, const std::string& text, const std::string& why) {
    const std::string file = writeFile(dir, name, text);
    const std::string e = errorOf([&] { loadRobot(robot, file); });
    EXPECT_TRUE(contains(e, file) && contains(e, why)) << name << ": " << e;
  };
  EXPECT_NO_THROW(loadRobot(robot, writeFile(dir, "ok.yaml", hands)));
  refused("left_right_finger.yaml", replaced(hands, "{joint: Thumb_L_J1", "{joint: Thumb_R_J1", "  left:"), "not below the hand's base link");
  refused("arm_finger.yaml", replaced(hands, "{joint: Thumb_R_J1", "{joint: Elbow_R"), "not below the hand's base link");
  refused("two_fingers.yaml", replaced(hands, "{joint: Index_R_J1", "{joint: Thumb_R_J1"), "already in finger 'thumb'");
  refused("preshape_elbow.yaml", replaced(hands, "power: {Thumb_R_J0: 0,", "power: {Elbow_R: 0.5, Thumb_R_J0: 0,"),
          "not a finger joint of hand 'right'");
  refused("group_finger.yaml", replaced(hands, "right_arm: [Shoulder_1_R,", "right_arm: [Thumb_L_J0, Shoulder_1_R,"),
          "does not carry hand 'right'");
}

TEST(BadInput, SceneTasksAndObjectsAreChecked) {
  const auto dir = test::scratchDir();
  auto refused = [&](const std::string& name, const std::string& text, const std::string& field) {
    const std::string file = writeFile(dir, name, text);
    const std::string e = errorOf([&] { loadScene(file); });
    EXPECT_TRUE(contains(e, file + ": " + field)) << name << ": " << e;
  };
  refused("group.yaml", replaced(referenceCan(), "{left: torso_left_arm}", "{left: torso_right_arm}"), "task.groups.left");
  refused("lift.yaml", replaced(referenceCan(), "lift_height: 0.10", "lift_height: 0"), "task.lift_height");
  refused("com.yaml", replaced(referenceCan(), "  friction: 0.5\n\ntask:", "  friction: 0.5\n  com: [0, 0, 1e300]\n\ntask:"), "object.com");
  refused("hands.yaml", replaced(referenceCan(), "hands: [left]", "hands: [left, left]"), "task.hands[1]");
}

// --- Plans ------------------------------------------------------------------------------------

TEST(BadInput, PlanNumbersAndFieldsAreNamed) {
  const std::string text = slurpFile(sourcePath("tests/physics/data/compare_free.plan.json"));
  EXPECT_TRUE(contains(errorOf([&] { planFromJson("[1]", "not_object.json"); }), "not_object.json: expected a JSON object"));
  const std::string huge = replaced(text, "\"seed\":", "\"seed\": 1e400, \"x\":");
  EXPECT_TRUE(contains(errorOf([&] { planFromJson(huge, "huge.json"); }), "huge.json: malformed JSON"));
  // Seeds are integers: above 2^53 a double would round them.
  nlohmann::json j = nlohmann::json::parse(text);
  j["seed"] = 18446744073709551615ull;
  EXPECT_EQ(planFromJson(j.dump(), "p.json").seed, 18446744073709551615ull);
  j["seed"] = -3;
  EXPECT_TRUE(contains(errorOf([&] { planFromJson(j.dump(), "p.json"); }), "p.json: seed: must not be negative"));
  j = nlohmann::json::parse(text);
  j["stats"]["nodes"] = 1e300;  // a double no integer holds
  EXPECT_TRUE(contains(errorOf([&] { planFromJson(j.dump(), "p.json"); }), "p.json: stats.nodes"));
}

TEST(BadInput, APlanThatDoesNotFitTheSceneIsRefusedByTheOneCheck) {
  const auto scene = loadScene(sourcePath("scenes/compare_free.yaml"));
  const std::string text = slurpFile(sourcePath("tests/physics/data/compare_free.plan.json"));
  const Plan good = planFromJson(text, "p.json");
  EXPECT_NO_THROW(checkPlanForScene(*scene, good, "p.json"));
  auto refusal = [&](const std::function<void(Plan&)>& edit) {
    Plan p = good;
    edit(p);
    return errorOf([&] { checkPlanForScene(*scene, p, "p.json"); });
  };
  EXPECT_EQ(refusal([](Plan& p) { p.arms.clear(); }), "p.json: arms: no arm to replay");
  EXPECT_EQ(refusal([](Plan& p) { p.arms[0].pruned_path.clear(); }), "p.json: arms[0].pruned_path: empty");
  EXPECT_TRUE(contains(refusal([](Plan& p) { p.arms[0].pruned_path.resize(1); }), "arms[0].pruned_path: only the start"));
  EXPECT_TRUE(contains(refusal([](Plan& p) { p.scene = "scenes/reference_can.yaml"; }), "p.json: scene: the plan is for"));
  EXPECT_TRUE(contains(refusal([](Plan& p) {
                         for (auto& n : p.arms[0].joint_names)
                           if (n.size() > 2 && n.compare(n.size() - 2, 2, "_R") == 0) n.back() = 'L';
                       }),
                       "arms[0].joint_names: 'Shoulder_1_L' does not move hand 'right'"));
  EXPECT_TRUE(contains(refusal([](Plan& p) { p.arms[0].grasp.preshape = "fist"; }), "has no preshape 'fist'"));
}

// --- Files ------------------------------------------------------------------------------------

TEST(BadInput, TextFilesAreWrittenWholeOrNotAtAll) {
  const auto dir = test::scratchDir();
  const std::string file = (dir / "a.json").string();
  writeTextFile(file, "one\n");
  writeTextFile(file, "two\n");
  EXPECT_EQ(readTextFile(file), "two\n");
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) entries += e.exists();
  EXPECT_EQ(entries, 1);  // no temporary file left behind
  EXPECT_TRUE(contains(errorOf([&] { writeTextFile(dir.string(), "x"); }), "is a directory"));
  EXPECT_TRUE(contains(errorOf([&] { writeTextFile((dir / "a.json" / "b.json").string(), "x"); }), "is not a directory"));
  EXPECT_TRUE(contains(errorOf([&] { writeTextFile((dir / "no" / "b.json").string(), "x"); }), "does not exist"));
  EXPECT_TRUE(contains(errorOf([&] { readTextFile(dir.string(), "plan file"); }), "is a directory, not a plan file"));
}

}  // namespace
}  // namespace graspsim
