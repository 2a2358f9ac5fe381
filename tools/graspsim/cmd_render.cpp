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
#include "render/plan_picture.h"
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

int runRender(const RenderCmdOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // Arguments that need no files first, so that usage mistakes fail fast.
  render::PictureRequest request;
  request.overlays = render::parseOverlayList(o.overlay, "--overlay");
  if (!o.state.empty()) request.state = render::planStateFromName(o.state, "--state");
  request.samples = o.samples;
  request.floor = !o.no_floor;
  render::checkPictureRequest(request, !o.plan.empty());
  const std::filesystem::path out(o.out);
  const std::filesystem::path dir = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw Error(o.out, "cannot write: directory '" + dir.string() + "' does not exist");

  // Scene, plan, camera; the picture (render/plan_picture.h) and the file.
  const auto scene = loadScene(o.scene);
  Plan plan;
  if (!o.plan.empty()) plan = loadPlan(o.plan);
  render::CameraChoice& cam = request.camera;
  cam.name = o.camera;
  if (!o.eye.empty()) cam.eye = parseVector3(o.eye, "--eye");
  if (!o.target.empty()) cam.target = parseVector3(o.target, "--target");
  if (!o.up.empty()) cam.up = parseVector3(o.up, "--up");
  cam.fov_deg = o.fov_deg;
  cam.width = o.width;
  cam.height = o.height;
  const render::Picture picture = render::renderPicture(*scene, o.plan.empty() ? nullptr : &plan, o.plan, request);
  const render::Image& img = picture.image;
  const render::PlanState state = picture.state;
  const std::vector<render::Overlay>& overlays = request.overlays;
  render::writePng(img, o.out);

  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::string names;
  for (render::Overlay ov : overlays) names += (names.empty() ? "" : ",") + std::string(render::overlayName(ov));
  std::cout << "wrote " << o.out << " (" << img.width << "x" << img.height << ", camera '" << picture.camera.name << "', state "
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
