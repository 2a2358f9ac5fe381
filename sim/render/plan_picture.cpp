#include "render/plan_picture.h"

#include "core/error.h"
#include "plan/plan_check.h"
#include "render/camera.h"
#include "render/renderer.h"

namespace graspsim::render {

Camera chooseCamera(const Scene& scene, const CameraChoice& o) {
  Camera cam;
  const bool custom = o.eye || o.target || o.up;
  if (!o.name.empty()) {
    const Camera* c = scene.findCamera(o.name);
    if (!c) {
      std::string names;
      for (const Camera& k : scene.cameras) names += (names.empty() ? "" : ", ") + k.name;
      throw Error("--camera", "unknown camera '" + o.name + "' (scene '" + scene.name + "' has: " +
                                  (names.empty() ? "none" : names) + ")");
    }
    cam = *c;
  } else if (const Camera* front = scene.findCamera("front")) {
    cam = *front;
  } else if (!scene.cameras.empty()) {
    cam = scene.cameras.front();
  } else if (!o.eye || !o.target) {
    throw Error("--camera", "scene '" + scene.name + "' has no cameras: give --eye and --target");
  } else {
    cam.name = "custom";
  }
  if (custom) cam.name = cam.name.empty() ? "custom" : cam.name + "+custom";
  if (o.eye) cam.position = *o.eye;
  if (o.target) cam.target = *o.target;
  if (o.up) {
    cam.up = *o.up;
  } else if (custom) {
    const Eigen::Vector3d f = cam.target - cam.position;
    if (f.norm() > 0 && f.normalized().cross(cam.up.normalized()).norm() < 1e-3) cam.up = Eigen::Vector3d::UnitY();
  }
  if (o.fov_deg) cam.fov_deg = *o.fov_deg;
  if (o.width) cam.width = *o.width;
  if (o.height) cam.height = *o.height;
  validateCamera(cam, "camera '" + cam.name + "'");
  return cam;
}

void checkPictureRequest(const PictureRequest& r, bool with_plan) {
  if (!r.overlays.empty() && !with_plan) throw Error("--overlay", "overlays show a plan: give --plan");
  if (r.state == PlanState::Grasp && !with_plan) throw Error("--state", "grasp needs --plan");
  if (r.samples < 0 || r.samples > 16) throw Error("--samples", "expected 0-16, got " + std::to_string(r.samples));
}

Picture renderPicture(const Scene& scene, const Plan* plan, const std::string& plan_file, const PictureRequest& r) {
  checkPictureRequest(r, plan != nullptr);
  const Plan none;
  if (plan) checkPlanForScene(scene, *plan, plan_file, PlanRequirement::AnyStatus);
  Picture out;
  out.state = r.state ? *r.state : plan ? PlanState::Grasp : PlanState::Start;
  out.camera = chooseCamera(scene, r.camera);
  const Plan& p = plan ? *plan : none;
  const Eigen::VectorXd q = planConfiguration(scene, p, out.state, plan_file);
  const Overlays extra = planOverlays(scene, p, r.overlays, plan_file);
  RenderOptions ro;
  ro.samples = r.samples;
  ro.floor = r.floor;
  Renderer renderer(ro);
  out.image = renderer.renderFrame(scene, q, scene.object.X_WO, out.camera, extra);
  return out;
}

}  // namespace graspsim::render
