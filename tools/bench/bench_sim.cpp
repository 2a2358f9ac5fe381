// Benchmark: the grasp-and-lift test (approach, close, settle, lift 0.1 m, hold 3 s) in wall
// time against simulated time. Counters: sim_s (simulated seconds), rtf (real-time factor =
// simulated / wall; the target is >= 10 for every replay), us_per_step, held, and
// rest_s (simulated seconds the object spent at rest before the hand reached it). Plans come
// from the physics suite's data: the drawer scene replays a real Grasp-RRT plan (seed 104, a
// rim grasp that drops; provenance next to it) and the grasp fixture's hook without a thumb,
// which drops too (no drawer plan that holds exists yet: the cost differs from a held replay in
// the hold phase, where the cup stands on the drawer bottom instead of hanging in the hand);
// the spray bottle a Grasp-RRT plan that holds, the wok a hand-made
// bimanual plan that holds (two arms and hands, 14 + 20 joints free, a 198-piece object), with
// each arm a multibody of its own (the default) and with the whole robot as one.
// Also the cost of one step with everything at rest. Never asserts.

#include <benchmark/benchmark.h>

#include "dynamics/lift_trial.h"
#include "dynamics/simulation.h"
#include "plan/plan.h"
#include "scene/scene.h"

namespace {

using namespace graspsim;

/// approach_savings false: the object is simulated at rest and the approach runs the full
/// solver iterations (lift_trial.h), the replay as it was before those two savings.
/// split_chains false: the whole robot as one multibody (simulation.h), as before the split.
void liftTest(benchmark::State& state, const char* scene_file, const char* plan_file, double dt,
              bool approach_savings = true, bool split_chains = true) {
  const auto scene = loadScene(std::string(GRASPSIM_SOURCE_DIR) + "/" + scene_file);
  const Plan plan = loadPlan(std::string(GRASPSIM_SOURCE_DIR) + "/" + plan_file);
  LiftTestOptions o;
  o.sim.time_step = dt;
  o.sim.split_chains = split_chains;
  if (!approach_savings) {
    o.rest_object = false;
    o.approach_iterations = 0;
  }
  double sim = 0.0, wall = 0.0;
  long steps = 0;
  bool held = false;
  double rest = 0.0;
  for (auto _ : state) {
    const LiftVerdict v = runLiftTest(*scene, plan, o);
    sim += v.sim_time_s;
    wall += v.wall_time_s;
    steps += static_cast<long>(v.sim_time_s / dt + 0.5);
    held = v.held;
    rest = v.object_rest_s;
  }
  state.counters["sim_s"] = sim / static_cast<double>(state.iterations());
  state.counters["rtf"] = sim / wall;
  state.counters["us_per_step"] = 1e6 * wall / static_cast<double>(steps);
  state.counters["held"] = held ? 1 : 0;
  state.counters["rest_s"] = rest;
}

void BM_LiftTest_DrawerCupSeed104(benchmark::State& s) {
  liftTest(s, "scenes/kitchen_drawer_cup.yaml", "tests/physics/data/kitchen_drawer_cup.seed104.plan.json", 1e-3);
}
void BM_LiftTest_DrawerCupSeed104_NoApproachSavings(benchmark::State& s) {
  liftTest(s, "scenes/kitchen_drawer_cup.yaml", "tests/physics/data/kitchen_drawer_cup.seed104.plan.json", 1e-3, false);
}
void BM_LiftTest_DrawerCup(benchmark::State& s) {
  liftTest(s, "scenes/kitchen_drawer_cup.yaml", "tests/physics/data/kitchen_drawer_cup.no_thumb.plan.json", 1e-3);
}
void BM_LiftTest_SprayBottle(benchmark::State& s) {
  liftTest(s, "scenes/compare_free.yaml", "tests/physics/data/compare_free.plan.json", 1e-3);
}
void BM_LiftTest_WokBimanual(benchmark::State& s) {
  liftTest(s, "scenes/sideboard_wok.yaml", "tests/physics/data/sideboard_wok.bimanual.plan.json", 1e-3);
}
void BM_LiftTest_WokBimanual_OneMultibody(benchmark::State& s) {
  liftTest(s, "scenes/sideboard_wok.yaml", "tests/physics/data/sideboard_wok.bimanual.plan.json", 1e-3, true, false);
}
// The same at 2 ms steps, for comparison (not the default: see simulation.h).
void BM_LiftTest_DrawerCup_2ms(benchmark::State& s) {
  liftTest(s, "scenes/kitchen_drawer_cup.yaml", "tests/physics/data/kitchen_drawer_cup.no_thumb.plan.json", 2e-3);
}

/// One step of the drawer scene at rest (robot holding its start, cup on the drawer bottom),
/// with the plan's joints free and the rest locked, as in the lift test.
void BM_Step_DrawerAtRest(benchmark::State& state) {
  const auto scene = loadScene(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/kitchen_drawer_cup.yaml");
  SimOptions so;
  so.active_joints = scene->robot->groups.at("torso_right_arm").q_indices;
  for (int q : scene->robot->findHand("right")->fingerQIndices()) so.active_joints.push_back(q);
  Simulation sim(*scene, scene->robot->model, so);
  for (int k = 0; k < 200; ++k) sim.step();  // settle the contacts first
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  state.counters["object_pieces"] = sim.stats().object_pieces;
}

/// Building the simulation of a scene (the robot multibody, the environment, the object's convex
/// decomposition): the set-up every replay pays before its first step.
void simulationSetUp(benchmark::State& state, const char* scene_file) {
  const auto scene = loadScene(std::string(GRASPSIM_SOURCE_DIR) + "/" + scene_file);
  int pieces = 0;
  for (auto _ : state) {
    Simulation sim(*scene, scene->robot->model, SimOptions{});
    pieces = sim.stats().object_pieces;
  }
  state.counters["object_pieces"] = pieces;
}
void BM_SetUp_DrawerCup(benchmark::State& s) { simulationSetUp(s, "scenes/kitchen_drawer_cup.yaml"); }
void BM_SetUp_SprayBottle(benchmark::State& s) { simulationSetUp(s, "scenes/compare_free.yaml"); }
void BM_SetUp_Wok(benchmark::State& s) { simulationSetUp(s, "scenes/sideboard_wok.yaml"); }
void BM_SetUp_Bike(benchmark::State& s) { simulationSetUp(s, "scenes/bike.yaml"); }
void BM_SetUp_Mug(benchmark::State& s) { simulationSetUp(s, "scenes/panda_table_mug.yaml"); }

}  // namespace

BENCHMARK(BM_SetUp_DrawerCup)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SetUp_SprayBottle)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SetUp_Wok)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SetUp_Bike)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SetUp_Mug)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LiftTest_DrawerCupSeed104)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LiftTest_DrawerCupSeed104_NoApproachSavings)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LiftTest_DrawerCup)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LiftTest_SprayBottle)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LiftTest_WokBimanual)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LiftTest_WokBimanual_OneMultibody)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LiftTest_DrawerCup_2ms)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Step_DrawerAtRest)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
