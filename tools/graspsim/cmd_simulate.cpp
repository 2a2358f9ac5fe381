// graspsim simulate SCENE PLAN [--shake] [--json] [--out DIR]: replays a plan on the dynamic
// robot in Bullet — approach, close, settle, lift by the scene's lift height, hold 3 s,
// optionally shake — and prints the verdict. Exit 0 held, 1 dropped, 2 bad input (a plan for
// another scene, unknown joints, waypoints of the wrong width: one line naming file and field).
// --robustness replays it under perturbations too (held / marginal / dropped).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli_util.h"
#include "commands.h"
#include "replay_frames.h"
#include "core/error.h"
#include "core/text_file.h"
#include "dynamics/lift_frames.h"
#include "dynamics/lift_trial.h"
#include "plan/plan.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct SimulateOptions {
  std::string scene, plan, out;
  bool shake = false, json = false, robustness = false, full_hold = false;
  double dt = LiftTestOptions{}.sim.time_step;
  std::optional<double> grip_effort;  // unset: the hand description's grip
  double hold_time = LiftTestOptions{}.hold_time;
  double record_interval = 1.0 / 30.0;
  std::string preshape;
  std::string squeeze = toString(LiftTestOptions{}.squeeze);
  double load_coupling = LiftTestOptions{}.load_coupling;
  FrameOutput frames;
};

int runSimulate(const SimulateOptions& o) {
  LiftTestOptions lo;
  lo.shake = o.shake;
  lo.grip_effort = o.grip_effort;
  lo.hold_time = o.hold_time;
  lo.end_hold_when_settled = !o.full_hold;
  lo.preshape = o.preshape;
  lo.squeeze = squeezeModeFromName(o.squeeze, "--squeeze");
  lo.load_coupling = o.load_coupling;
  lo.sim.time_step = o.dt;
  checkLiftTestArguments(lo);
  checkFrameOutput(o.frames);
  const auto scene = loadScene(o.scene);
  // Frames for --frames (at its fps) or for replay.json (--out).
  std::optional<LiftFrameRecorder> recorder;
  if (!o.frames.dir.empty() || !o.out.empty())
    recorder.emplace(*scene, !o.frames.dir.empty() ? 1.0 / o.frames.fps : o.record_interval);
  if (recorder) recorder->attach(lo);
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
  std::optional<RobustnessVerdict> robust;
  if (o.robustness) robust = judgeRobustness(*scene, plan, lo, o.plan);
  const LiftVerdict v = robust ? robust->variants.front().second : runLiftTest(*scene, plan, lo, o.plan);
  const std::string json = robust ? robustnessToJson(*robust) : verdictToJson(v);

  if (!o.out.empty()) {
    writeTextFile(verdict_file.string(), verdictWithPlan(json, o.plan, plan_text, plan.scene, plan.seed));
    nlohmann::ordered_json replay = nlohmann::ordered_json::parse(verdictToJson(v));
    replay["frames"] = nlohmann::ordered_json::parse(framesToJson(recorder->frames()));
    writeTextFile(replay_file.string(), verdictWithPlan(replay.dump(1), o.plan, plan_text, plan.scene, plan.seed));
  }
  if (!o.frames.dir.empty()) writeReplayFrames(*scene, recorder->frames(), o.frames, "simulate");
  if (o.json) {
    std::cout << json << '\n';
  } else {
    std::printf("%s: %s (rise %.3f m, slip %.4f m, rotation %.2f deg, grip %.1f N, %d hand contact points for %d planned contacts, "
                "pushed %.4f m while closing, %.2f s simulated in %.2f s)\n",
                v.failure == LiftFailure::SimulationFault ? "SIMULATION FAULT" : v.held ? "HELD" : "DROPPED", v.reason.c_str(),
                v.rise_m, v.slip_m, v.rotation_deg, v.grip_force_n, v.hand_contacts, v.planned_contacts,
                v.closing_displacement_m, v.sim_time_s, v.wall_time_s);
    if (robust) {
      std::printf("robustness: %s (", toString(robust->robustness));
      for (std::size_t i = 0; i < robust->variants.size(); ++i)
        std::printf("%s%s %s", i ? ", " : "", robust->variants[i].first.c_str(), robust->variants[i].second.held ? "held" : "dropped");
      std::printf(")\n");
    }
  }
  // A marginal grasp is not a held one: the exit status follows the strictest answer asked for.
  return (robust ? robust->robustness == Robustness::Held : v.held) ? 0 : 1;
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
  sub->add_option_function<double>("--grip-effort,--grip-torque", [o](const double& v) { o->grip_effort = v; },
                  "Finger motor effort for every finger joint, N m (revolute) or N (prismatic), capped at the URDF "
                  "effort; default: each joint's grip_effort from the hand description");
  sub->add_option("--hold", o->hold_time, "Hold time in s, at most " + std::to_string(static_cast<int>(kMaxSimulatedSeconds)))->capture_default_str();
  sub->add_option("--dt", o->dt, "Simulation time step in s")->capture_default_str();
  sub->add_flag("--robustness", o->robustness,
                "Also replay with the object's friction x0.8 and x1.2 and with half the time step: held (all hold), "
                "marginal (some do) or dropped (none do); exit 0 only when all hold");
  sub->add_option("--preshape", o->preshape, "Hand preshape during the approach (default: the plan's, else the hand's first)");
  addSqueezeOption(*sub, o->squeeze);
  addLoadCouplingOption(*sub, o->load_coupling);
  addFullHoldOption(*sub, o->full_hold);
  addFrameOptions(*sub, o->frames);
  sub->callback([o, &exit_code] { exit_code = runSimulate(*o); });
}

}  // namespace graspsim::cli
