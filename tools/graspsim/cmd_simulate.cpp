// graspsim simulate SCENE PLAN [--shake] [--json] [--out DIR]: replays a plan on the dynamic
// robot in Bullet — approach, close, settle, lift by the scene's lift height, hold 3 s,
// optionally shake — and prints the verdict. Exit 0 held, 1 dropped, 2 bad input (a plan for
// another scene, unknown joints, waypoints of the wrong width: one line naming file and field).

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "replay_frames.h"
#include "core/error.h"
#include "core/text_file.h"
#include "dynamics/lift_test.h"
#include "plan/plan.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct SimulateOptions {
  std::string scene, plan, out;
  bool shake = false, json = false;
  double grip_effort = 0.0;  // 0: the rule (a quarter of each finger joint's URDF effort)
  double hold_time = LiftTestOptions{}.hold_time;
  double record_interval = 1.0 / 30.0;
  std::string preshape;
  FrameOutput frames;
};

int runSimulate(const SimulateOptions& o) {
  if (!(o.grip_effort >= 0.0)) throw Error("--grip-effort", "must not be negative");
  requireSeconds("--hold", o.hold_time, kMaxSimulatedSeconds);
  checkFrameOutput(o.frames);
  const auto scene = loadScene(o.scene);
  const std::string plan_text = readTextFile(o.plan, "plan file");
  const Plan plan = planFromJson(plan_text, o.plan);
  // Outputs are checked (and what an earlier run left there removed) before the simulation.
  std::filesystem::path verdict_file, replay_file;
  if (!o.out.empty()) {
    makeOutputDirectory("--out", o.out);
    verdict_file = std::filesystem::path(o.out) / "verdict.json";
    replay_file = std::filesystem::path(o.out) / "replay.json";
    removeStaleFile(verdict_file.string());
    removeStaleFile(replay_file.string());
  }
  if (!o.frames.dir.empty()) prepareFrameDirectory(o.frames);
  LiftTestOptions lo;
  lo.shake = o.shake;
  lo.grip_effort = o.grip_effort;
  lo.hold_time = o.hold_time;
  lo.preshape = o.preshape;
  lo.record_interval = !o.frames.dir.empty() ? 1.0 / o.frames.fps : (o.out.empty() ? 0.0 : o.record_interval);
  const LiftVerdict v = runLiftTest(*scene, plan, lo, o.plan);

  if (!o.out.empty()) {
    writeTextFile(verdict_file.string(), verdictWithPlan(verdictToJson(v), o.plan, plan_text, plan.scene, plan.seed));
    writeTextFile(replay_file.string(), verdictWithPlan(verdictToJson(v, true), o.plan, plan_text, plan.scene, plan.seed));
  }
  if (!o.frames.dir.empty()) writeReplayFrames(*scene, v, o.frames, "simulate");
  if (o.json) {
    std::cout << verdictToJson(v) << '\n';
  } else {
    std::printf("%s: %s (rise %.3f m, slip %.4f m, rotation %.2f deg, grip %.1f N, %.2f s simulated in %.2f s)\n",
                v.held ? "HELD" : "DROPPED", v.reason.c_str(), v.rise_m, v.slip_m, v.rotation_deg, v.grip_force_n, v.sim_time_s,
                v.wall_time_s);
  }
  return v.held ? 0 : 1;
}

}  // namespace

void addSimulateCommand(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = root.add_subcommand(
      "simulate", "Replay a plan in Bullet: approach, close, lift, hold 3 s (exit 0 held, 1 dropped, 2 bad input)");
  sub->add_option("scene", o->scene, "Scene file")->required();
  sub->add_option("plan", o->plan, "Plan file (JSON)")->required();
  sub->add_flag("--shake", o->shake, "Shake the hand along x, y and z after the hold");
  sub->add_flag("--json", o->json, "Print the verdict as JSON");
  sub->add_option("--out", o->out, "Write verdict.json and replay.json (recorded frames) into this directory");
  sub->add_option("--grip-effort,--grip-torque", o->grip_effort,
                  "Finger motor effort, N m (revolute) or N (prismatic), capped at the URDF effort; "
                  "default: a quarter of each finger joint's URDF effort");
  sub->add_option("--hold", o->hold_time, "Hold time in s, at most " + std::to_string(static_cast<int>(kMaxSimulatedSeconds)))->capture_default_str();
  sub->add_option("--preshape", o->preshape, "Hand preshape during the approach (default: the plan's, else the hand's first)");
  addFrameOptions(*sub, o->frames);
  sub->callback([o, &exit_code] { exit_code = runSimulate(*o); });
}

}  // namespace graspsim::cli
