// A small fuzz pass over scene and plan files, in-process: a few hundred seeded mutations of a
// real scene and a real plan, each read as the program reads it. Every outcome must be a loaded
// file or a graspsim::Error whose message starts with a file (the mutant or a file it names); any
// other exception would reach the user as exit 3, a crash fails the suite, and a case that takes
// longer than its time limit fails it as a hang. tests/e2e/cli_test.cpp runs some of the same
// mutants through the program to check the exit codes.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <future>
#include <iostream>

#include "../fuzz_mutations.h"
#include "core/error.h"
#include "plan/plan.h"
#include "plan/plan_check.h"
#include "scene/scene.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::sourcePath;

std::string slurpFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The scene text with its relative paths made absolute, so that a mutant can live elsewhere.
std::string absoluteScene(const std::string& scene_file) {
  std::string text = slurpFile(sourcePath(scene_file));
  auto replaceAll = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  };
  replaceAll("../robots/", sourcePath("robots/"));
  replaceAll(" meshes/", " " + sourcePath("scenes/meshes/"));
  return text;
}

enum class Outcome { Accepted, Rejected };

/// Runs f on another thread with a time limit; a graspsim::Error must name a file under one of
/// `roots`. Anything else fails the test (the mutant is in the message).
template <class F>
Outcome judge(F f, const std::string& mutant, const std::vector<std::string>& roots, double limit_s) {
  auto future = std::async(std::launch::async, [&]() -> std::string {
    try {
      f();
      return "";
    } catch (const Error& e) {
      return std::string("E") + e.what();
    } catch (const std::exception& e) {
      return std::string("X") + e.what();
    }
  });
  if (future.wait_for(std::chrono::duration<double>(limit_s)) != std::future_status::ready) {
    // The worker cannot be stopped: report and end the process rather than hang the suite.
    std::cerr << "fuzz: no answer within " << limit_s << " s for " << mutant << "\n";
    std::_Exit(1);
  }
  const std::string r = future.get();
  if (r.empty()) return Outcome::Accepted;
  const std::string message = r.substr(1);
  EXPECT_EQ(r[0], 'E') << "not a graspsim::Error (exit 3): " << message << "\n  mutant: " << mutant;
  bool names_file = false;
  for (const auto& root : roots) names_file = names_file || message.rfind(root, 0) == 0;
  EXPECT_TRUE(names_file) << "message does not start with a file: " << message << "\n  mutant: " << mutant;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  return Outcome::Rejected;
}

TEST(Fuzz, MutatedScenesLoadOrAreRejectedNamingTheFile) {
  const auto dir = test::scratchDir();
  const std::string original = absoluteScene("scenes/reference_can.yaml");
  std::mt19937_64 rng(20261218);
  int accepted = 0, rejected = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) {
    std::string text = fuzz::mutateYaml(original, rng);
    if (i % 4 == 3) text = fuzz::mutateYaml(text, rng);  // now and then two at once
    const std::string file = test::writeFile(dir, "scene" + std::to_string(i) + ".yaml", text);
    // A mutated path names a file beside the mutant: the message names that file.
    const Outcome o = judge([&] { loadScene(file); }, file, {dir.string(), sourcePath("")}, 20.0);
    (o == Outcome::Accepted ? accepted : rejected)++;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "fuzz: 200 scene mutants, " << accepted << " loaded, " << rejected << " rejected, " << s << " s\n";
  EXPECT_GT(rejected, 50);  // the mutations do bite
}

TEST(Fuzz, MutatedPlansAreCheckedOrRejectedNamingTheFile) {
  const auto dir = test::scratchDir();
  const auto scene = loadScene(sourcePath("scenes/compare_free.yaml"));
  const std::string original = slurpFile(sourcePath("tests/physics/data/compare_free.plan.json"));
  std::mt19937_64 rng(20261219);
  int accepted = 0, rejected = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) {
    std::string text = fuzz::mutateJson(original, rng);
    const std::string file = test::writeFile(dir, "plan" + std::to_string(i) + ".json", text);
    const Outcome o = judge(
        [&] {
          const Plan plan = loadPlan(file);
          checkPlanForScene(*scene, plan, file, plan.success() ? PlanRequirement::Success : PlanRequirement::AnyStatus);
        },
        file, {file}, 20.0);
    (o == Outcome::Accepted ? accepted : rejected)++;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "fuzz: 200 plan mutants, " << accepted << " accepted, " << rejected << " rejected, " << s << " s\n";
  EXPECT_GT(rejected, 50);
}

}  // namespace
}  // namespace graspsim
