// Benchmark: one full-robot validity check (limits, environment, object, self-collision) in
// the kitchen_drawer_cup scene, on free and on colliding configurations of torso_right_arm.
// The configurations are drawn uniformly within the joint limits with a fixed seed, sorted
// into free and colliding once, then checked round-robin. Scene: $GRASPSIM_SCENE or the
// repository's scenes/kitchen_drawer_cup.yaml.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>

#include "collision/collision_world.h"
#include "scene/scene.h"

namespace {

using graspsim::CollisionWorld;

struct Fixture {
  std::shared_ptr<const graspsim::Scene> scene;
  std::unique_ptr<CollisionWorld> world;
  std::vector<Eigen::VectorXd> free, colliding;

  Fixture() {
    const char* env = std::getenv("GRASPSIM_SCENE");
    scene = graspsim::loadScene(env ? env : GRASPSIM_SOURCE_DIR "/scenes/kitchen_drawer_cup.yaml");
    world = std::make_unique<CollisionWorld>(scene);
    const auto& group = scene->groupForHand(scene->task.hands.front());
    const auto& m = scene->robot->model;
    std::mt19937_64 rng(7);
    for (int i = 0; i < 4000 && (free.size() < 500 || colliding.size() < 500); ++i) {
      Eigen::VectorXd q = scene->q_start;
      for (int k = 0; k < group.size(); ++k) {
        const auto& j = m.joints[group.joints[k]];
        q[group.q_indices[k]] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      }
      (world->check(q).valid ? free : colliding).push_back(q);
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void run(benchmark::State& state, const std::vector<Eigen::VectorXd>& configs, bool expect_valid) {
  if (configs.empty()) {
    state.SkipWithError("no configurations of this kind");
    return;
  }
  std::size_t i = 0, wrong = 0;
  for (auto _ : state) {
    const bool valid = fixture().world->check(configs[i]).valid;
    wrong += valid != expect_valid;
    benchmark::DoNotOptimize(valid);
    i = (i + 1) % configs.size();
  }
  state.counters["configs"] = static_cast<double>(configs.size());
  if (wrong) state.SkipWithError("validity changed between runs");
}

void BM_CheckFree(benchmark::State& state) { run(state, fixture().free, true); }
void BM_CheckColliding(benchmark::State& state) { run(state, fixture().colliding, false); }
void BM_CheckStart(benchmark::State& state) { run(state, {fixture().scene->q_start}, true); }

BENCHMARK(BM_CheckFree)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_CheckColliding)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_CheckStart)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
