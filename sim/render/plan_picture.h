#pragma once
// One still picture of a scene, optionally with a plan and its overlays: `graspsim render` and
// the Python bindings' render() make it through these calls, so that the same arguments give
// the same pixels. Errors name the arguments as the command line spells them ("--camera").

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "plan/plan.h"
#include "render/image.h"
#include "render/plan_overlays.h"
#include "scene/scene.h"

namespace graspsim::render {

/// Which camera: a scene camera by name (default "front", else the scene's first), changed by
/// eye / target / up / fov / width / height; or, in a scene without cameras, one made from eye
/// and target alone. Without `up`, a changed view straight up or down takes world +y as up.
struct CameraChoice {
  std::string name;
  std::optional<Eigen::Vector3d> eye, target, up;
  std::optional<double> fov_deg;
  std::optional<int> width, height;
};

/// The camera chosen (validated: throws Error naming --camera or "camera '<name>'").
Camera chooseCamera(const Scene& scene, const CameraChoice& choice);

struct PictureRequest {
  CameraChoice camera;
  std::vector<Overlay> overlays;   ///< need a plan
  std::optional<PlanState> state;  ///< default: Grasp with a plan, else Start
  int samples = 4;                 ///< multisampling per pixel, 0-16
  bool floor = true;
};

/// Throws Error naming the argument for requests that need no files to be refused: overlays or
/// the grasp state without a plan, samples outside 0-16.
void checkPictureRequest(const PictureRequest& request, bool with_plan);

struct Picture {
  Image image;
  Camera camera;    ///< the camera used
  PlanState state;  ///< the configuration shown
};

/// Renders the scene with the robot in the requested state (off-screen, one OSMesa context for
/// this call, so not to be called from two threads at once: see renderer.h). `plan` may be null;
/// a plan of any status is accepted (a timeout plan's search can still be drawn) after
/// checkPlanForScene, whose errors name `plan_file`.
Picture renderPicture(const Scene& scene, const Plan* plan, const std::string& plan_file, const PictureRequest& request);

}  // namespace graspsim::render
