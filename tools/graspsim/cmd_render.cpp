// graspsim render SCENE [--plan PLAN] [--state start|grasp] [--camera NAME] [--eye X,Y,Z]
//                 [--target X,Y,Z] [--fov DEG] [--overlay tree,approach,path,cones,sphere]
//                 [--width W] [--height H] [--samples N] [--no-floor] --out FILE.png
// Renders the scene off-screen (OSMesa) with the robot in the start or the planned grasp
// configuration, optionally with the paper's overlays of the plan and its search.

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_util.h"
#include "commands.h"
#include "core/error.h"
#include "plan/plan.h"
#include "plan/plan_check.h"
#include "render/camera.h"
#include "render/plan_overlays.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct RenderCmdOptions {
  std::string scene, plan, state, camera, eye, target, up, overlay, out;
  std::optional<double> fov_deg;
  std::optional<int> width, height;
  int samples = 4;
  bool no_floor = false;
};

Eigen::Vector3d parseVector3(const std::string& text, const std::string& option) {
  const std::vector<double> v = parseNumberList(text, option);
  if (v.size() != 3) throw Error(option, "expected 3 numbers x,y,z, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

// The camera: a scene camera by name (default "front", else the scene's first), changed by
// --eye / --target / --up / --fov / --width / --height; or one made from --eye and --target
// alone. Without --up, a view straight up or down takes world +y as up.
Camera chooseCamera(const Scene& scene, const RenderCmdOptions& o) {
  Camera cam;
  const bool custom = !o.eye.empty() || !o.target.empty() || !o.up.empty();
  if (!o.camera.empty()) {
    const Camera* c = scene.findCamera(o.camera);
    if (!c) {
      std::string names;
      for (const Camera& k : scene.cameras) names += (names.empty() ? "" : ", ") + k.name;
      throw Error("--camera", "unknown camera '" + o.camera + "' (scene '" + scene.name + "' has: " +
                                  (names.empty() ? "none" : names) + ")");
    }
    cam = *c;
  } else if (const Camera* front = scene.findCamera("front")) {
    cam = *front;
  } else if (!scene.cameras.empty()) {
    cam = scene.cameras.front();
  } else if (o.eye.empty() || o.target.empty()) {
    throw Error("--camera", "scene '" + scene.name + "' has no cameras: give --eye and --target");
  } else {
    cam.name = "custom";
  }
  if (custom) cam.name = cam.name.empty() ? "custom" : cam.name + "+custom";
  if (!o.eye.empty()) cam.position = parseVector3(o.eye, "--eye");
  if (!o.target.empty()) cam.target = parseVector3(o.target, "--target");
  if (!o.up.empty()) {
    cam.up = parseVector3(o.up, "--up");
  } else if (custom) {
    const Eigen::Vector3d f = cam.target - cam.position;
    if (f.norm() > 0 && f.normalized().cross(cam.up.normalized()).norm() < 1e-3) cam.up = Eigen::Vector3d::UnitY();
  }
  if (o.fov_deg) cam.fov_deg = *o.fov_deg;
  if (o.width) cam.width = *o.width;
  if (o.height) cam.height = *o.height;
  render::validateCamera(cam, "camera '" + cam.name + "'");
  return cam;
}

int runRender(const RenderCmdOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // Arguments that need no files first, so that usage mistakes fail fast.
  const std::vector<render::Overlay> overlays = render::parseOverlayList(o.overlay, "--overlay");
  if (!overlays.empty() && o.plan.empty()) throw Error("--overlay", "overlays show a plan: give --plan");
  const render::PlanState state =
      render::planStateFromName(o.state.empty() ? (o.plan.empty() ? "start" : "grasp") : o.state, "--state");
  if (state == render::PlanState::Grasp && o.plan.empty()) throw Error("--state", "grasp needs --plan");
  if (o.samples < 0 || o.samples > 16) throw Error("--samples", "expected 0-16, got " + std::to_string(o.samples));
  const std::filesystem::path out(o.out);
  const std::filesystem::path dir = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw Error(o.out, "cannot write: directory '" + dir.string() + "' does not exist");

  // Scene, plan, camera, configuration and overlays.
  const auto scene = loadScene(o.scene);
  Plan plan;
  if (!o.plan.empty()) {
    plan = loadPlan(o.plan);
    // Any status: a timeout plan's search can still be drawn.
    checkPlanForScene(*scene, plan, o.plan, PlanRequirement::AnyStatus);
  }
  const Camera cam = chooseCamera(*scene, o);
  const Eigen::VectorXd q = render::planConfiguration(*scene, plan, state, o.plan);
  const render::Overlays extra = render::planOverlays(*scene, plan, overlays, o.plan);

  // Render and write.
  render::RenderOptions ro;
  ro.samples = o.samples;
  ro.floor = !o.no_floor;
  render::Renderer renderer(ro);
  const render::Image img = renderer.renderFrame(*scene, q, scene->object.X_WO, cam, extra);
  render::writePng(img, o.out);

  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::string names;
  for (render::Overlay ov : overlays) names += (names.empty() ? "" : ",") + std::string(render::overlayName(ov));
  std::cout << "wrote " << o.out << " (" << img.width << "x" << img.height << ", camera '" << cam.name << "', state "
            << (state == render::PlanState::Start ? "start" : "grasp") << ", overlays " << (names.empty() ? "none" : names)
            << ", " << static_cast<long>(ms + 0.5) << " ms)\n";
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<RenderCmdOptions>();
  CLI::App* sub = root.add_subcommand("render", "Render a scene off-screen (OSMesa) to PNG, optionally with a plan and its search");
  sub->add_option("scene", o->scene, "Scene file")->required();
  sub->add_option("--plan", o->plan, "Plan file (JSON) to show");
  sub->add_option("--state", o->state, "Robot configuration: start or grasp (default: grasp with --plan, else start)");
  sub->add_option("--camera", o->camera, "Scene camera (default: front, else the scene's first)");
  sub->add_option("--eye", o->eye, "Camera position x,y,z (m, world): overrides the scene camera's");
  sub->add_option("--target", o->target, "Point the camera looks at x,y,z (m, world)");
  sub->add_option("--up", o->up, "Camera up direction x,y,z (world; default the camera's, +y for a vertical view)");
  sub->add_option("--fov", o->fov_deg, "Vertical field of view (degrees)");
  sub->add_option("--overlay", o->overlay, "Comma-separated: tree, approach, path, cones, sphere (need --plan)");
  sub->add_option("--width", o->width, "Image width (pixels; default: the camera's)");
  sub->add_option("--height", o->height, "Image height (pixels; default: the camera's)");
  sub->add_option("--samples", o->samples, "Multisampling per pixel (0: none)")->capture_default_str();
  sub->add_flag("--no-floor", o->no_floor, "Leave out the checkered floor");
  sub->add_option("--out", o->out, "PNG file to write")->required();
  sub->callback([o, &exit_code] { exit_code = runRender(*o); });
}

}  // namespace graspsim::cli
