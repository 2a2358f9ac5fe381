// graspsim run SCENE [--seed N] [--timeout S] [--iterations N] [--min-quality Q] [--out DIR] [--frames DIR]
//              [--summary FILE.png]: plan with Grasp-RRT (the bimanual one for a two-hand task),
// validate the plan, replay it in Bullet, and write DIR/plan.json and DIR/verdict.json;
// optionally the replay as PNG frames and one picture of the plan with the paper's overlays
// (of the search alone when no grasp was found).
// Exit 0 when a valid plan's grasp held, 1 otherwise (no plan, invalid, dropped).

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "planners/plan_request.h"
#include "commands.h"
#include "approach_option.h"
#include "lift_margin_option.h"
#include "cli_util.h"
#include "core/error.h"
#include "core/text_file.h"
#include "dynamics/lift_frames.h"
#include "dynamics/lift_trial.h"
#include "plan/plan_validation.h"
#include "planners/grasp_rrt.h"
#include "render/plan_overlays.h"
#include "render/renderer.h"
#include "replay_frames.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct RunOptions {
  std::string scene, out = "out/run", summary;
  unsigned long long seed = 1;
  double timeout = 10.0, min_quality = 0.0;
  long iterations = 0;
  FrameOutput frames;
  std::string criterion = "force-closure";
  std::string squeeze = toString(LiftTestOptions{}.squeeze);
  double load_coupling = LiftTestOptions{}.load_coupling;
  double min_lift_margin = LiftCriterionOptions{}.min_margin;
  bool full_hold = false;
  ApproachRule approach = GraspRrtOptions{}.approach_rule;
};

/// The plan in one picture: the grasp with tree, approach movements, paths, friction cones and
/// the ApproachSphere; without a grasp, the start with the search alone.
void writeSummary(const Scene& scene, const Plan& plan, const RunOptions& o, const std::string& plan_file) {
  using render::Overlay;
  const bool grasp = plan.success();
  std::vector<Overlay> overlays;
  if (!plan.search.empty()) overlays = {Overlay::Tree, Overlay::Approach, Overlay::Sphere};  // the bimanual planner records none
  if (grasp) overlays.insert(overlays.end(), {Overlay::Path, Overlay::Cones});
  const Camera& cam = requireCamera(scene, o.frames.camera);
  const Eigen::VectorXd q =
      render::planConfiguration(scene, plan, grasp ? render::PlanState::Grasp : render::PlanState::Start, plan_file);
  render::Renderer renderer;
  render::writePng(renderer.renderFrame(scene, q, scene.object.X_WO, cam, render::planOverlays(scene, plan, overlays, plan_file)),
                   o.summary);
  std::cout << "summary: " << (grasp ? "grasp" : "start") << " with the search overlays -> " << o.summary << '\n';
}

int runRun(const RunOptions& o) {
  GraspRrtOptions rrt;
  rrt.termination.timeout_s = o.timeout;
  rrt.termination.max_iterations = o.iterations;
  rrt.evaluation.min_quality = o.min_quality;
  rrt.evaluation.criterion = parseGraspCriterion(o.criterion, "--criterion");
  rrt.evaluation.lift.min_margin = o.min_lift_margin;
  rrt.approach_rule = o.approach;
  rrt.validate();  // before the scene is read: usage mistakes fail fast
  LiftTestOptions lift;
  lift.squeeze = squeezeModeFromName(o.squeeze, "--squeeze");
  lift.load_coupling = o.load_coupling;
  lift.end_hold_when_settled = !o.full_hold;
  checkLiftTestArguments(lift);
  checkFrameOutput(o.frames);
  const auto scene = loadScene(o.scene);
  // Outputs can be written before the long work starts, and nothing an earlier run left in
  // them can be mistaken for this run's: a failed run leaves no older verdict beside its plan.
  makeOutputDirectory("--out", o.out);
  const std::string plan_file = (std::filesystem::path(o.out) / "plan.json").string();
  const std::string verdict_file = (std::filesystem::path(o.out) / "verdict.json").string();
  removeStaleFile(plan_file);
  removeStaleFile(verdict_file);
  if (!o.summary.empty()) {
    requireOutputDirectory(o.summary);
    removeStaleFile(o.summary);
  }
  if (!o.frames.dir.empty()) prepareFrameDirectory(o.frames);

  const bool bimanual = useBimanualPlanner("grasp-rrt", *scene, "");
  rrt.record_search = !bimanual;  // the bimanual planner records no search
  const Plan plan = bimanual ? planBimanual(scene, rrt, {}, o.seed) : planGraspRrt(scene, rrt, o.seed);
  const std::string plan_text = planToJson(plan) + "\n";
  writeTextFile(plan_file, plan_text);
  std::cout << std::fixed << std::setprecision(3) << "plan: " << toString(plan.status) << " in " << plan.stats.total_time_s << " s -> "
            << plan_file << '\n';
  if (!o.summary.empty()) writeSummary(*scene, plan, o, plan_file);
  if (!plan.success()) return 1;

  const std::vector<std::string> problems = planProblems(scene, plan, 0.002, plan_file);
  std::cout << "validate: " << (problems.empty() ? "valid" : problems.front()) << '\n';
  if (!problems.empty()) return 1;

  std::optional<LiftFrameRecorder> recorder;
  if (!o.frames.dir.empty()) recorder.emplace(*scene, 1.0 / o.frames.fps);
  if (recorder) recorder->attach(lift);
  const LiftVerdict v = runLiftTest(*scene, plan, lift, plan_file);
  writeTextFile(verdict_file, verdictWithPlan(verdictToJson(v), plan_file, plan_text, plan.scene, plan.seed));
  std::cout << "simulate: " << (v.failure == LiftFailure::SimulationFault ? "SIMULATION FAULT" : v.held ? "HELD" : "DROPPED") << " ("
            << v.reason << "; " << v.hand_contacts << " hand contact points for " << v.planned_contacts
            << " planned contacts, slip in the hold " << v.slip_m << " m) -> " << verdict_file << '\n';
  std::cout.flush();  // the frame writer reports on stderr: keep the lines in order when piped
  if (recorder) writeReplayFrames(*scene, recorder->frames(), o.frames, "run");
  return v.held ? 0 : 1;
}

}  // namespace

void addRunCommand(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = root.add_subcommand("run", "Plan, validate and simulate in one go; writes plan.json and verdict.json");
  sub->add_option("scene", o->scene, "Scene file")->required();
  sub->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  sub->add_option("--timeout", o->timeout, "Planning time-out (s; 0: none, needs --iterations)")->capture_default_str();
  sub->add_option("--iterations", o->iterations, "Planning iteration budget (0: unlimited)")->capture_default_str();
  sub->add_option("--min-quality", o->min_quality, "Minimum grasp quality")->capture_default_str();
  sub->add_option("--criterion", o->criterion, "Grasp acceptance: force-closure (the paper's) or lift (see plan --help)")
      ->check(CLI::IsMember({"force-closure", "lift"}))
      ->capture_default_str();
  addMinLiftMarginOption(*sub, o->min_lift_margin);
  sub->add_option("--out", o->out, "Output directory")->capture_default_str();
  addSqueezeOption(*sub, o->squeeze);
  addLoadCouplingOption(*sub, o->load_coupling);
  addFullHoldOption(*sub, o->full_hold);
  addApproachOption(*sub, o->approach);
  addFrameOptions(*sub, o->frames);
  sub->add_option("--summary", o->summary, "Render the plan with its search overlays into FILE.png");
  sub->callback([o, &exit_code] { exit_code = runRun(*o); });
}

}  // namespace graspsim::cli
