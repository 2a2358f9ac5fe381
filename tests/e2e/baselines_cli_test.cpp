// End-to-end: the baseline subcommands (grasps, reachability, plan --planner rrt|ik-rrt,
// bench --suite checks) on the repository's scenes. Bad input: exit 2, one line naming the
// file or option.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "cli_helpers.h"

namespace {

using CliResult = graspsim::e2e::CliRun;
using graspsim::e2e::slurp;

std::string src(const std::string& rel) {
  std::string quoted = "'";
  quoted += GRASPSIM_SOURCE_DIR;
  quoted += "/" + rel + "'";
  return quoted;
}

std::filesystem::path scratch() { return graspsim::e2e::scratchFor("graspsim_e2e_baselines"); }

// From the repository: the table2 suite reads scenes/.
CliResult graspsim(const std::filesystem::path& dir, const std::string& args) {
  return graspsim::e2e::runGraspsim(args, dir, GRASPSIM_SOURCE_DIR);
}

TEST(BaselinesCli, Help) {
  const auto dir = scratch();
  for (const char* sub : {"grasps", "reachability"}) {
    const CliResult r = graspsim(dir, std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST(BaselinesCli, GraspSetThenBothBaselinesGiveValidPlans) {
  const auto dir = scratch();
  const std::string grasps = (dir / "grasps.json").string();
  const CliResult g =
      graspsim(dir, "grasps " + src("scenes/compare_free.yaml") + " --count 3 --trials 3000 --out '" + grasps + "'");
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_EQ(g.errLines(), 1) << g.err;
  const auto j = nlohmann::json::parse(slurp(grasps));
  ASSERT_EQ(j["grasps"].size(), 3u);
  EXPECT_GT(j["grasps"][0]["quality"].get<double>(), 0.0);
  for (const char* planner : {"rrt", "ik-rrt"}) {
    const std::string plan = (dir / (std::string(planner) + ".json")).string();
    const CliResult p =
        graspsim(dir, "plan " + src("scenes/compare_free.yaml") + " --planner " + planner + " --grasps '" + grasps +
                          "' --timeout 0 --iterations 3000 --seed 3 --out '" + plan + "'");
    ASSERT_EQ(p.code, 0) << planner << ": " << p.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(plan))["planner"], planner);
    const CliResult v = graspsim(dir, "validate " + src("scenes/compare_free.yaml") + " '" + plan + "'");
    EXPECT_EQ(v.code, 0) << planner << ": " << v.out << v.err;
  }
}

TEST(BaselinesCli, ReachabilityMapIsWrittenAndRead) {
  const auto dir = scratch();
  const std::string map = (dir / "map.bin").string();
  const CliResult r =
      graspsim(dir, "reachability " + src("scenes/compare_free.yaml") + " --samples 20000 --out '" + map + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(map), 1000u);
  // A map for another group is refused by the planner.
  const std::string other = (dir / "other.bin").string();
  ASSERT_EQ(graspsim(dir, "reachability " + src("scenes/compare_free.yaml") +
                              " --group right_arm --samples 1000 --out '" + other + "'")
                .code,
            0);
  const CliResult p =
      graspsim(dir, "plan " + src("scenes/compare_free.yaml") + " --planner rrt --reachability '" + other + "'");
  EXPECT_EQ(p.code, 2);
  EXPECT_EQ(p.errLines(), 1) << p.err;
  EXPECT_NE(p.err.find("--reachability"), std::string::npos) << p.err;
}

TEST(BaselinesCli, Table2SuiteWritesTheTableJsonLinesAndTheOmplLog) {
  // A 1 s budget: the runs may time out; this checks the layout and the files, not the speed.
  const auto dir = scratch();
  const std::string jsonl = (dir / "runs.jsonl").string(), log = (dir / "runs.log").string();
  const CliResult r = graspsim(dir, "bench --suite table2 --runs 1 --timeout 1 --reachability-samples 20000 --out '" +
                                        jsonl + "' --ompl-log '" + log + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* text :
       {"| Total | Grasp Planning | IK-Solving | Motion Planning |", "reachability map (built once",
        "No Obstacle, 50 grasps", "With Obstacle, 200 grasps", "| RRT |", "| IK-RRT |", "| Grasp-RRT |"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  std::ifstream in(jsonl);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    const auto j = nlohmann::json::parse(line);
    for (const char* key : {"scene", "planner", "seed", "status", "total_time_s", "grasp_planning_time_s", "ik_time_s",
                            "motion_planning_time_s"})
      EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(lines, 6);  // 2 scenes x 3 planners
  // The OMPL log: preamble, then per planner its properties, one run and a closing ".".
  const std::string text = slurp(log);
  EXPECT_EQ(text.rfind("graspsim version ", 0), 0u);
  for (const char* part :
       {"\nExperiment graspsim_table2\n", " seconds per run\n", " runs per planner\n", "\n6 planners\n",
        "\nrrt@compare_free\n0 common properties\n", "\ntime REAL\nsolved BOOLEAN\n", "\n1 runs\n"})
    EXPECT_NE(text.find(part), std::string::npos) << part;
  int closers = 0;
  for (std::size_t p = text.find("\n.\n"); p != std::string::npos; p = text.find("\n.\n", p + 1)) ++closers;
  EXPECT_EQ(closers, 6);
}

TEST(BaselinesCli, Table2SuiteWithTheAuthorsCollisionSetsRunsTheirScenes) {
  const auto dir = scratch();
  const std::string jsonl = (dir / "runs.jsonl").string();
  const CliResult r = graspsim(dir, "bench --suite table2 --runs 1 --timeout 0.5 --reachability-samples 2000 "
                                    "--collision-sets paper --out '" + jsonl + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("collision sets: the authors'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("No Obstacle, 50 grasps"), std::string::npos) << r.out;
  std::ifstream in(jsonl);
  std::string line;
  std::set<std::string> scenes;
  while (std::getline(in, line)) scenes.insert(nlohmann::json::parse(line).at("scene").get<std::string>());
  EXPECT_EQ(scenes, (std::set<std::string>{"compare_free_paper_sets", "compare_obstacle_paper_sets"}));
}

TEST(BaselinesCli, BadInputIsOneLineAndExitTwo) {
  const auto dir = scratch();
  const std::string bad = (dir / "bad.json").string();
  std::ofstream(bad) << R"({"format": 1, "hand": "right", "grasps": [{"gcp_pose_object": {"xyz": [0, 0, 0]}}]})";
  const std::string nomap = (dir / "missing.bin").string();
  struct Case {
    std::string args, names;
  };
  const Case cases[] = {
      {"grasps " + src("scenes/compare_free.yaml") + " --count 0 --out '" + (dir / "g.json").string() + "'", "--count"},
      {"reachability " + src("scenes/compare_free.yaml") + " --voxel -1 --out '" + (dir / "m.bin").string() + "'",
       "--voxel"},
      {"plan " + src("scenes/compare_free.yaml") + " --planner rrt --grasps '" + bad + "'",
       "grasps[0].gcp_pose_object"},
      {"plan " + src("scenes/compare_free.yaml") + " --planner ik-rrt --reachability '" + nomap + "'", "missing.bin"},
      {"plan " + src("scenes/compare_free.yaml") + " --planner ik-rrt --ik-probability 0", "--ik-probability"},
      {"plan " + src("scenes/compare_free.yaml") + " --planner nope", "--planner"},
      {"bench --suite nope", "--suite"},
      {"bench --suite table2 --scene compare_free", "--scene"},
      {"bench --scene compare_free --ompl-log x.log", "--ompl-log"},
      {"bench --scene compare_free --grasp-probability 0", "--grasp-probability"},
      {"bench --suite table2 --grasp-probability 1.5", "--grasp-probability"},
      {"bench --suite table2 --collision-sets some", "--collision-sets"},
      {"bench --scene compare_free --collision-sets paper", "--collision-sets"},
  };
  for (const auto& c : cases) {
    const CliResult r = graspsim(dir, c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.errLines(), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << "\n" << r.err;
  }
}

}  // namespace
