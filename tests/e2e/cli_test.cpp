// End-to-end: the graspsim program on the repository's real files. Each run captures exit
// code, stdout and stderr; bad input must give exit code 2 and exactly one line on stderr
// that names the file or option.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../fuzz_mutations.h"
#include "cli_helpers.h"

namespace {

using graspsim::e2e::CliRun;
using graspsim::e2e::slurp;

std::string src(const std::string& rel) { return std::string(GRASPSIM_SOURCE_DIR) + "/" + rel; }

std::filesystem::path scratch() { return graspsim::e2e::scratchFor("graspsim_e2e"); }

/// Runs `graspsim ARGS` (args already shell-quoted by the caller where needed).
CliRun graspsim(const std::string& args) {
  // Per process: ctest runs each test in its own process, several at a time.
  return graspsim::e2e::runGraspsim(args, std::filesystem::temp_directory_path() / "graspsim_e2e" / ("run" + std::to_string(getpid())));
}

std::string q(const std::string& s) { return "'" + s + "'"; }

TEST(Cli, HelpForEverySubcommand) {
  for (const char* sub : {"", "info", "kinematics", "check", "plan", "validate", "bench", "quality", "render", "simulate"}) {
    const CliRun r = graspsim(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
  const CliRun none = graspsim("");
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(none.errLines(), 1) << none.err;
}

TEST(Cli, InfoOnTheDefaultSceneAsJson) {
  const CliRun r = graspsim("info " + q(src("scenes/kitchen_drawer_cup.yaml")) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["groups"].contains("torso_right_arm"));
  EXPECT_EQ(j["groups"]["torso_right_arm"].size(), 10u);
  EXPECT_EQ(j["groups"]["torso_right_arm"][0], "Hip_Pitch");
  EXPECT_GE(j["joints"].size(), 34u);
  EXPECT_TRUE(j["start"]["valid"].get<bool>()) << j["start"]["detail"];
  EXPECT_EQ(j["hands"].size(), 2u);
  // The grip per finger joint (robots/README.md): the thumb's J0 and J1.
  EXPECT_EQ(j["hands"][0]["fingers"][0]["grip_effort"], nlohmann::json::parse("[1.0, 0.6]"));
  const CliRun text = graspsim("info " + q(src("scenes/kitchen_drawer_cup.yaml")));
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("collision-free"), std::string::npos);
}

TEST(Cli, InfoOnAUrdf) {
  const CliRun r = graspsim("info " + q(src("robots/armar3/armar3.urdf")) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["groups"]["right_arm"].size(), 7u);
}

TEST(Cli, KinematicsMatchesTheReferenceGcp) {
  const CliRun r = graspsim("kinematics --robot " + q(src("robots/armar3/armar3.urdf")) +
                         " --group torso_right_arm --q 0,0,0,0,0,0,0,0,0,0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frame"], "GCP_R");
  EXPECT_NEAR(j["position"][0].get<double>(), 0.2898, 5e-4);
  EXPECT_NEAR(j["position"][1].get<double>(), 0.473, 5e-4);
  EXPECT_NEAR(j["position"][2].get<double>(), 1.111, 5e-4);
  EXPECT_EQ(j["jacobian"].size(), 6u);
  EXPECT_EQ(j["jacobian"][0].size(), 10u);
  EXPECT_EQ(j["matrix"].size(), 4u);
  EXPECT_EQ(j["quaternion_wxyz"].size(), 4u);
  const CliRun f = graspsim("kinematics --robot " + q(src("robots/armar3/armar3.urdf")) +
                         " --group right_arm --q 0,0,0,0,0,0,0 --frame Elbow_R --json");
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_NEAR(nlohmann::json::parse(f.out)["position"][0].get<double>(), 0.3122, 5e-4);
}

TEST(Cli, CheckReportsValidAndTheFirstCollidingPair) {
  const std::string scene = q(src("scenes/kitchen_drawer_cup.yaml"));
  const CliRun start = graspsim("check " + scene + " --json");
  EXPECT_EQ(start.code, 0) << start.out << start.err;
  EXPECT_TRUE(nlohmann::json::parse(start.out)["valid"].get<bool>());
  // The start configuration, given through the group's values.
  const CliRun same = graspsim("check " + scene + " --group torso_right_arm --q 0,0,0,0.85,0,-0.16,0.55,0,0,0 --json");
  EXPECT_EQ(same.code, 0) << same.out;
  // Hip bent fully forward with the right arm hanging down: into the counter.
  const CliRun down = graspsim("check " + scene + " --group torso_right_arm --q 0.78,0,0,0,0,-0.16,0.55,0,0,0 --json");
  EXPECT_EQ(down.code, 1) << down.out << down.err;
  const auto j = nlohmann::json::parse(down.out);
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_EQ(j["pair"].size(), 2u);
}

TEST(Cli, QualityOfAContactFile) {
  const auto dir = scratch();
  // Six contacts at the face centres of a 10 cm cube, normals outward: force closure with friction.
  std::ofstream(dir / "cube.json") << R"([{"p":[0.05,0,0],"n":[1,0,0]},{"p":[-0.05,0,0],"n":[-1,0,0]},
    {"p":[0,0.05,0],"n":[0,1,0]},{"p":[0,-0.05,0],"n":[0,-1,0]},{"p":[0,0,0.05],"n":[0,0,1]},{"p":[0,0,-0.05],"n":[0,0,-1]}])";
  std::ofstream(dir / "two.json") << R"([{"p":[0.05,0,0],"n":[1,0,0]},{"p":[-0.05,0,0],"n":[-1,0,0]}])";
  const CliRun fc = graspsim("quality --contacts " + q((dir / "cube.json").string()) + " --mu 0.5 --json");
  ASSERT_EQ(fc.code, 0) << fc.err;
  const auto j = nlohmann::json::parse(fc.out);
  EXPECT_TRUE(j["force_closure"].get<bool>());
  EXPECT_GT(j["epsilon"].get<double>(), 0.0);
  const CliRun two = graspsim("quality --contacts " + q((dir / "two.json").string()) + " --json");
  EXPECT_EQ(two.code, 1);
  EXPECT_FALSE(nlohmann::json::parse(two.out)["force_closure"].get<bool>());
  EXPECT_EQ(nlohmann::json::parse(two.out)["epsilon"].get<double>(), 0.0);
  const CliRun bad = graspsim("quality --contacts " + q((dir / "cube.json").string()) + " --mu -1");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.errLines(), 1) << bad.err;
}

TEST(Cli, PlanValidateAndRenderOnReferenceCan) {
  const auto dir = scratch();
  const std::string scene = q(src("scenes/reference_can.yaml"));
  const std::string plan = q((dir / "plan.json").string());
  const CliRun p = graspsim("plan " + scene + " --seed 1 --iterations 3000 --timeout 0 --save-search --out " + plan);
  ASSERT_EQ(p.code, 0) << p.err;
  const CliRun v = graspsim("validate " + scene + " " + plan + " --json");
  EXPECT_EQ(v.code, 0) << v.out;
  EXPECT_TRUE(nlohmann::json::parse(v.out)["valid"].get<bool>());
  const CliRun r = graspsim("render " + scene + " --plan " + plan + " --overlay tree,approach,path,cones,sphere --out " +
                            q((dir / "summary.png").string()));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::file_size(dir / "summary.png") > 1000);
  // A plan of another arm's joints does not validate against this scene's robot names.
  std::string text = slurp(dir / "plan.json");
  text.replace(text.find("Shoulder_1_L"), 12, "Shoulder_9_L");
  std::ofstream(dir / "bad_plan.json") << text;
  const CliRun bad = graspsim("validate " + scene + " " + q((dir / "bad_plan.json").string()));
  EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
  EXPECT_EQ(bad.errLines(), 1) << bad.err;
  // No time-out and no iteration budget is refused rather than run forever.
  const CliRun unbounded = graspsim("plan " + scene + " --timeout 0");
  EXPECT_EQ(unbounded.code, 2);
}

// The convex decomposition cache on disk (dynamics/decomposition_cache.h): the first run writes
// one file per decomposed mesh, a second run reads it (the file is not written again) and replays
// the same verdict to the last bit; a corrupt file is ignored and rewritten, with the same
// verdict again.
TEST(Cli, DecompositionCacheOnDiskGivesTheSameReplay) {
  const auto dir = scratch() / "decomposition_cache";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(setenv("GRASPSIM_CACHE_DIR", dir.c_str(), 1), 0);
  const std::string args = "simulate " + q(src("scenes/compare_free.yaml")) + " " +
                           q(src("tests/physics/data/compare_free.plan.json")) + " --hold 0.5 --json";
  const auto files = [&] {
    std::map<std::filesystem::path, std::filesystem::file_time_type> f;
    if (std::filesystem::exists(dir))
      for (const auto& e : std::filesystem::directory_iterator(dir)) f[e.path()] = e.last_write_time();
    return f;
  };
  const auto outcome = [](const CliRun& r) {
    const auto j = nlohmann::json::parse(r.out);
    return j["final_object_pose"].dump() + " " + j["slip_m"].dump() + " " + j["held"].dump();
  };
  const CliRun first = graspsim(args);
  ASSERT_EQ(first.code, 0) << first.err;
  const auto written = files();
  ASSERT_FALSE(written.empty()) << "no cache file in " << dir;
  for (const auto& [path, t] : written) EXPECT_EQ(path.extension(), ".bin") << path;  // no temporary left behind
  const CliRun second = graspsim(args);
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_EQ(files(), written) << "a cached file was written again";
  EXPECT_EQ(outcome(second), outcome(first));
  for (const auto& [path, t] : written) std::ofstream(path, std::ios::trunc) << "not hulls";
  const CliRun third = graspsim(args);
  ASSERT_EQ(third.code, 0) << third.err;
  EXPECT_EQ(outcome(third), outcome(first));
  for (const auto& [path, t] : files()) EXPECT_GT(std::filesystem::file_size(path), 100u) << path << " not rewritten";
  unsetenv("GRASPSIM_CACHE_DIR");
}

TEST(Cli, SimulateAPlannedGrasp) {
  // A lift-criterion plan that holds, also under --robustness (its .md file).
  const std::string scene = q(src("scenes/kitchen_drawer_cup.yaml"));
  const auto dir = scratch();
  const CliRun r = graspsim("simulate " + scene + " " + q(src("tests/physics/data/kitchen_drawer_cup.seed43.lift.plan.json")) +
                            " --json --frames " + q((dir / "frames").string()) + " --fps 2");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // 2 frames per simulated second over the whole replay (8.1 s): at least 14 PNG files.
  int frames = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "frames")) frames += e.path().extension() == ".png";
  EXPECT_GE(frames, 14);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["held"].get<bool>());
  for (const char* key : {"rise_m", "slip_m", "rotation_deg", "drop_time_s", "max_penetration_m", "tracking_error_rad",
                          "sim_time_s", "wall_time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  // A plan for another scene's object is refused, not simulated.
  const CliRun other = graspsim("simulate " + q(src("scenes/reference_can.yaml")) + " " +
                                q(src("tests/physics/data/compare_free.plan.json")));
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_EQ(other.errLines(), 1) << other.err;
}

/// The main job: plan, validate, simulate, frames and the summary picture in one go. The
/// iteration budget makes the plan independent of the machine's speed.
TEST(Cli, RunWritesPlanVerdictFramesAndSummary) {
  const auto dir = scratch();
  const CliRun r = graspsim("run " + q(src("scenes/compare_free.yaml")) + " --seed 3 --timeout 0 --iterations 4000 --fps 2 --out " +
                            q(dir.string()) + " --frames " + q((dir / "frames").string()) + " --summary " +
                            q((dir / "summary.png").string()));
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.out << r.err;
  ASSERT_EQ(nlohmann::json::parse(slurp(dir / "plan.json"))["status"], "success") << r.out;
  const auto verdict = nlohmann::json::parse(slurp(dir / "verdict.json"));
  EXPECT_EQ(r.code == 0, verdict["held"].get<bool>()) << r.out;
  int frames = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "frames")) frames += e.path().extension() == ".png";
  EXPECT_GE(frames, 10);  // 2 per simulated second; the replay lasts longer than the 5 s of close, lift and hold
  EXPECT_GT(std::filesystem::file_size(dir / "summary.png"), 1000u);
  // The verdict says which plan it judged: the plan file's bytes, scene and seed.
  const std::string plan_text = slurp(dir / "plan.json");
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : plan_text) h = (h ^ c) * 1099511628211ull;
  char id[17];
  std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(verdict["plan"]["id"], id);
  EXPECT_EQ(verdict["plan"]["seed"], 3);
  EXPECT_EQ(verdict["plan"]["scene"], nlohmann::json::parse(plan_text)["scene"]);
  // A run into the same folder that finds no plan leaves no earlier verdict or frames beside its plan.
  const CliRun again = graspsim("run " + q(src("scenes/compare_free.yaml")) + " --seed 3 --timeout 0 --iterations 1 --out " +
                                q(dir.string()) + " --frames " + q((dir / "frames").string()));
  EXPECT_EQ(again.code, 1) << again.out << again.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "plan.json"))["status"], "timeout");
  EXPECT_FALSE(std::filesystem::exists(dir / "verdict.json"));
  EXPECT_TRUE(std::filesystem::is_empty(dir / "frames"));
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();  // no temporary file left
}

/// The second robot through the same commands: nothing in them is ARMAR-III's.
TEST(Cli, PandaLikeArmPlansValidatesAndRenders) {
  const auto dir = scratch();
  const std::string scene = q(src("scenes/panda_table_mug.yaml"));
  const std::string plan = q((dir / "plan.json").string());
  const CliRun p = graspsim("plan " + scene + " --seed 2 --iterations 3000 --timeout 0 --out " + plan);
  ASSERT_EQ(p.code, 0) << p.out << p.err;
  const auto j = nlohmann::json::parse(slurp(dir / "plan.json"));
  EXPECT_TRUE(j["grasp"]["force_closure"].get<bool>());
  EXPECT_EQ(j["arms"][0]["joint_names"].size(), 7u);
  const CliRun v = graspsim("validate " + scene + " " + plan);
  EXPECT_EQ(v.code, 0) << v.out;
  const CliRun r = graspsim("render " + scene + " --plan " + plan + " --overlay path,cones --out " + q((dir / "grasp.png").string()));
  EXPECT_EQ(r.code, 0) << r.err;
}

/// --criterion lift: the plan records the lift margin (>= 1, the acceptance threshold) and the
/// criterion's options; the paper's default writes neither.
TEST(Cli, PlanWithTheLiftCriterion) {
  const auto dir = scratch();
  const std::string scene = q(src("scenes/compare_free.yaml"));
  const CliRun p = graspsim("plan " + scene + " --seed 3 --iterations 3000 --timeout 0 --criterion lift --out " +
                            q((dir / "lift.json").string()));
  ASSERT_EQ(p.code, 0) << p.err;
  const auto j = nlohmann::json::parse(slurp(dir / "lift.json"));
  ASSERT_TRUE(j["grasp"].contains("lift_margin"));
  EXPECT_GE(j["grasp"]["lift_margin"].get<double>(), 1.0);
  EXPECT_EQ(j["options"]["criterion_lift"].get<double>(), 1.0);
  EXPECT_EQ(j["options"]["lift_min_margin"].get<double>(), 1.0);
  // More headroom asked for: the grasp found has it.
  const CliRun h = graspsim("plan " + scene + " --seed 3 --iterations 6000 --timeout 0 --criterion lift --min-lift-margin 1.5 --out " +
                            q((dir / "lift15.json").string()));
  ASSERT_EQ(h.code, 0) << h.err;
  const auto jh = nlohmann::json::parse(slurp(dir / "lift15.json"));
  EXPECT_GE(jh["grasp"]["lift_margin"].get<double>(), 1.5);
  EXPECT_EQ(jh["options"]["lift_min_margin"].get<double>(), 1.5);
  const CliRun f = graspsim("plan " + scene + " --seed 3 --iterations 3000 --timeout 0 --out " + q((dir / "fc.json").string()));
  ASSERT_EQ(f.code, 0) << f.err;
  const auto k = nlohmann::json::parse(slurp(dir / "fc.json"));
  EXPECT_FALSE(k["grasp"].contains("lift_margin"));
  EXPECT_FALSE(k["options"].contains("criterion_lift"));
  for (const std::string& bad : {std::string("plan ") + scene + " --criterion slip --iterations 5",
                                 std::string("plan ") + scene + " --criterion lift --planner rrt --iterations 5",
                                 std::string("plan ") + scene + " --criterion lift --min-lift-margin 0 --iterations 5",
                                 std::string("simulate ") + scene + " " + q(src("tests/physics/data/compare_free.plan.json")) +
                                     " --grip-effort 0"}) {
    const CliRun r = graspsim(bad);
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.err;
    EXPECT_EQ(r.errLines(), 1) << bad << "\n" << r.err;
    EXPECT_TRUE(r.err.find("--criterion") != std::string::npos || r.err.find("--grip-effort") != std::string::npos ||
                r.err.find("--min-lift-margin") != std::string::npos)
        << r.err;
  }
}

TEST(Cli, BadInputGivesOneLineAndExitCode2) {
  const auto dir = scratch();
  const std::string scene = q(src("scenes/kitchen_drawer_cup.yaml"));
  const std::string urdf = q(src("robots/armar3/armar3.urdf"));
  std::ofstream(dir / "bad.yaml") << "format: 1\nname: [unclosed\n";
  std::ofstream(dir / "bad.urdf") << "<robot name='x'><link name='a'>";
  std::ofstream(dir / "nomesh.yaml") << slurp(src("scenes/kitchen_drawer_cup.yaml"));
  const struct {
    std::string args, expect;
  } cases[] = {
      {"info " + q((dir / "bad.yaml").string()), "bad.yaml: malformed YAML"},
      {"info " + q((dir / "missing.yaml").string()), "missing.yaml: file not found"},
      {"info " + q((dir / "bad.urdf").string()), "bad.urdf: malformed URDF"},
      {"kinematics --robot " + urdf + " --group nope --q 0", "--group: unknown group 'nope'"},
      {"kinematics --robot " + urdf + " --group right_arm --q 0,0,0", "--q: group 'right_arm' has 7 joints, got 3"},
      {"kinematics --robot " + urdf + " --group right_arm --q 0,0,nan,0,0,0,0", "--q: value 3 is not finite"},
      {"kinematics --robot " + urdf + " --group right_arm --q 0,0,x,0,0,0,0", "--q: value 3 ('x') is not a number"},
      {"kinematics --robot " + urdf + " --group right_arm --q 9,0,0,0,0,0,0", "--q: value 1 (9.000000) is outside the limits"},
      {"kinematics --robot " + urdf + " --group right_arm --q 0,0,0,0,0,0,0 --frame Nose", "--frame: unknown link or frame 'Nose'"},
      {"check " + scene + " --group torso_right_arm --q 0,0", "--q: group 'torso_right_arm' has 10 joints, got 2"},
      {"check " + scene + " --q 0,0", "--q: needs --group"},
      {"info", "input is required"},
      {"plan " + q(src("scenes/reference_can.yaml")) + " --out /nonexistent/dir/p.json", "/nonexistent/dir/p.json: the directory"},
      {"plan " + q(src("scenes/reference_can.yaml")) + " --hand middle --iterations 5", "--hand: unknown hand 'middle'"},
      {"render " + q(src("scenes/reference_can.yaml")) + " --camera top --out " + q((dir / "x.png").string()), "--camera: unknown camera 'top'"},
  };
  for (const auto& c : cases) {
    const CliRun r = graspsim(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.errLines(), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
}

/// Bad input as a hostile user brings it: options out of range, plans that do not fit, output
/// folders that cannot be written, files whose content is odd. Each is exit 2 with one line
/// naming the file and field or the option.
TEST(Cli, BadInputTriedAtScaleGivesExit2AndOneLine) {
  const auto dir = scratch();
  const std::string free_scene = q(src("scenes/compare_free.yaml"));
  const std::string plan_file = src("tests/physics/data/compare_free.plan.json");
  const std::string plan = q(plan_file);
  std::ofstream(dir / "cube.json") << R"([{"p":[0.05,0,0],"n":[1,0,0]},{"p":[-0.05,0,0],"n":[-1,0,0]},
    {"p":[0,0.05,0],"n":[0,1,0]},{"p":[0,-0.05,0],"n":[0,-1,0]},{"p":[0,0,0.05],"n":[0,0,1]},{"p":[0,0,-0.05],"n":[0,0,-1]}])";
  std::ofstream(dir / "long_normal.json") << R"([{"p":[0.05,0,0],"n":[1e200,0,0]},{"p":[-0.05,0,0],"n":[-1,0,0]}])";
  const std::string cube = q((dir / "cube.json").string());
  auto planWith = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = nlohmann::json::parse(slurp(plan_file));
    edit(j);
    std::ofstream(dir / name) << j.dump(1);
    return q((dir / name).string());
  };
  std::string huge = slurp(plan_file);
  huge.replace(huge.find("\"seed\":"), 7, "\"seed\": 1e400, \"x\":");
  std::ofstream(dir / "huge.json") << huge;
  std::string scene_text = slurp(src("scenes/compare_free.yaml"));
  std::ofstream(dir / "key.yaml") << scene_text.replace(scene_text.find("format: 1"), 9, "format: 1\n[1, 2]: 3");
  std::ofstream(dir / "a_file") << "x";
  const struct {
    std::string args, expect;
  } cases[] = {
      {"quality --contacts " + cube + " --length 1e-300", "--length: must lie in [1e-6, 1e6] m"},
      {"quality --contacts " + cube + " --mu 1e300", "--mu: must be at most 100"},
      {"quality --contacts " + q((dir / "long_normal.json").string()), "contact 0: n: length must lie in"},
      {"quality --contacts " + cube + " --sides 64 --object " + q(src("scenes/meshes/can.obj")), "--sides: with --object at most 32"},
      {"simulate " + free_scene + " " + plan + " --hold 1e9", "--hold: must be a finite number of seconds in [0, 600]"},
      {"simulate " + free_scene + " " + plan + " --hold inf", "--hold: must be a finite number of seconds"},
      {"plan " + free_scene + " --timeout nan", "--timeout: must be a finite number of seconds"},
      {"validate " + free_scene + " " + plan + " --resolution 1e-300", "--resolution: must be a finite number in"},
      {"validate " + free_scene + " " + planWith("no_arms.json", [](auto& j) { j["arms"] = nlohmann::json::array(); }),
       "no_arms.json: arms: no arm to replay"},
      {"validate " + free_scene + " " + planWith("start_only.json", [](auto& j) {
         auto& path = j["arms"][0]["pruned_path"];
         path = nlohmann::json::array({path[0]});
         j["pruned_path"] = path;  // a single-arm plan's top-level copy agrees with arms[0]'s
       }),
       "start_only.json: arms[0].pruned_path: only the start configuration"},
      {"validate " + free_scene + " " + planWith("left.json", [](auto& j) { j["joint_names"][3] = j["arms"][0]["joint_names"][3] = "Shoulder_1_L"; }),
       "left.json: arms[0].joint_names: 'Shoulder_1_L' does not move hand 'right'"},
      {"validate " + q(src("scenes/reference_can.yaml")) + " " + plan, "compare_free.plan.json: scene: the plan is for"},
      {"validate " + free_scene + " " + q((dir / "huge.json").string()), "huge.json: malformed JSON"},
      {"render " + free_scene + " --plan " + q((dir / "huge.json").string()) + " --out " + q((dir / "x.png").string()), "huge.json: malformed JSON"},
      {"info " + q((dir / "key.yaml").string()), "key.yaml: line 5: a key must be a plain string"},
      {"info " + q(src("robots/armar3")), "is a directory"},
      {"run " + free_scene + " --iterations 1 --out " + q((dir / "a_file").string()), "--out: '"},
      {"run " + free_scene + " --iterations 1 --out " + q((dir / "a_file" / "sub").string()), "--out: cannot create the directory"},
      {"run " + free_scene + " --iterations 1 --out ''", "--out: empty directory name"},
      {"run " + free_scene + " --iterations 1 --out " + q((dir / "o").string()) + " --frames " + q((dir / "a_file").string()),
       "--frames: '"},
  };
  for (const auto& c : cases) {
    const CliRun r = graspsim(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out << r.err;
    EXPECT_EQ(r.errLines(), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
}

/// Many contacts: epsilon still comes (the volume, the full 6D hull, is left out above its limit),
/// and the command answers in seconds, not minutes.
TEST(Cli, QualityOfManyContactsAnswersQuickly) {
  const auto dir = scratch();
  std::ofstream f(dir / "many.json");
  f << "[";
  for (int i = 0; i < 1000; ++i) {
    // Points on a sphere (golden-angle spiral), normals outward.
    const double z = 1.0 - 2.0 * (i + 0.5) / 1000, r = std::sqrt(1.0 - z * z), t = 2.399963229728653 * i;
    f << (i ? "," : "") << "{\"p\":[" << 0.05 * r * std::cos(t) << "," << 0.05 * r * std::sin(t) << "," << 0.05 * z
      << "],\"n\":[" << r * std::cos(t) << "," << r * std::sin(t) << "," << z << "]}";
  }
  f << "]";
  f.close();
  const auto t0 = std::chrono::steady_clock::now();
  const CliRun r = graspsim("quality --contacts " + q((dir / "many.json").string()) + " --json");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["force_closure"].get<bool>());
  EXPECT_TRUE(j["volume"].is_null());
  EXPECT_LT(s, 30.0);
  // More wrenches than that: refused at once rather than computed for minutes.
  const CliRun big = graspsim("quality --contacts " + q((dir / "many.json").string()) + " --sides 1024");
  EXPECT_EQ(big.code, 2);
  EXPECT_NE(big.err.find("1000 contacts x 1024 pyramid sides = 1024000 wrenches; at most 10000"), std::string::npos) << big.err;
}

/// Some of the fuzz pass's mutants (tests/unit/fuzz_test.cpp runs a few hundred in-process)
/// through the program: every outcome is exit 0, 1 or 2, and a 2 is one line naming a file.
TEST(Cli, FuzzedScenesAndPlansGiveExit012) {
  const auto dir = scratch();
  std::string scene_text = slurp(src("scenes/reference_can.yaml"));
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"../robots/", src("robots/")}, {" meshes/", " " + src("scenes/meshes/")}})
    for (std::size_t at = scene_text.find(from); at != std::string::npos; at = scene_text.find(from, at + to.size()))
      scene_text.replace(at, from.size(), to);
  const std::string plan_text = slurp(src("tests/physics/data/compare_free.plan.json"));
  std::mt19937_64 rng(20261220);
  for (int i = 0; i < 24; ++i) {
    const bool scene = i % 2 == 0;
    const std::string file = (dir / (scene ? "s" + std::to_string(i) + ".yaml" : "p" + std::to_string(i) + ".json")).string();
    std::ofstream(file) << (scene ? graspsim::fuzz::mutateYaml(scene_text, rng) : graspsim::fuzz::mutateJson(plan_text, rng));
    const CliRun r = graspsim(scene ? "info " + q(file) : "validate " + q(src("scenes/compare_free.yaml")) + " " + q(file));
    EXPECT_TRUE(r.code == 0 || r.code == 1 || r.code == 2) << file << " exit " << r.code << "\n" << r.err;
    if (r.code == 2) {
      EXPECT_EQ(r.errLines(), 1) << file << "\n" << r.err;
      EXPECT_TRUE(r.err.rfind("graspsim: " + file, 0) == 0 || r.err.rfind("graspsim: " + src(""), 0) == 0) << file << "\n" << r.err;
    }
  }
}

TEST(Cli, BimanualPlanOnTheWokValidates) {
  const auto dir = scratch();
  const std::string scene = q(src("scenes/sideboard_wok.yaml"));
  const std::string plan = q((dir / "plan.json").string());
  const CliRun p = graspsim("plan " + scene + " --deterministic --seed 1 --iterations 6000 --timeout 0 --out " + plan);
  ASSERT_EQ(p.code, 0) << p.err;
  const auto j = nlohmann::json::parse(slurp(dir / "plan.json"));
  EXPECT_EQ(j["planner"], "bimanual-grasp-rrt");
  ASSERT_EQ(j["arms"].size(), 2u);
  EXPECT_EQ(j["arms"][0]["hand"], "left");
  EXPECT_EQ(j["arms"][1]["hand"], "right");
  EXPECT_EQ(j["grasp"]["hand"], "both");
  EXPECT_TRUE(j["grasp"]["force_closure"].get<bool>());
  EXPECT_TRUE(j["stats"]["hands"].contains("left") && j["stats"]["hands"].contains("right"));
  const CliRun v = graspsim("validate " + scene + " " + plan + " --json");
  EXPECT_EQ(v.code, 0) << v.out;
  EXPECT_TRUE(nlohmann::json::parse(v.out)["valid"].get<bool>()) << v.out;
  // Options the bimanual planner does not have are refused.
  const CliRun anytime = graspsim("plan " + scene + " --anytime 1");
  EXPECT_EQ(anytime.code, 2);
  EXPECT_EQ(anytime.errLines(), 1) << anytime.err;
}

}  // namespace
