#pragma once
// Camera geometry for the renderer. The camera type itself is graspsim::Camera (scene.h):
// a pinhole at `position` (world, m) looking at `target`, `up` roughly up in the picture,
// `fov_deg` the vertical field of view, `width` x `height` pixels. Square pixels.
//
// Picture conventions: pixel (x, y) has its centre at (x + 0.5, y + 0.5), x to the right,
// y down from the top row (as Image stores it).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace graspsim::render {

/// Largest image side the renderer accepts (pixels).
constexpr int kMaxImageSide = 8192;

/// Checks a camera: finite vectors, target != position, up not parallel to the view
/// direction, 0 < fov_deg < 180, 1 <= width, height <= kMaxImageSide. Throws graspsim::Error
/// naming `where` (e.g. "camera 'front'") and the offending value.
void validateCamera(const Camera& camera, const std::string& where);

/// World-to-camera transform (OpenGL eye frame: x right, y up, looking along -z). X_CW.
Eigen::Isometry3d viewTransform(const Camera& camera);

/// OpenGL perspective projection (clip from eye coordinates) with near / far planes in m.
Eigen::Matrix4d projectionMatrix(const Camera& camera, double near_m, double far_m);

/// Where a world point lands in the picture (pixel coordinates as above, continuous), or
/// nothing if it lies behind the camera.
std::optional<Eigen::Vector2d> projectToPixel(const Camera& camera, const Eigen::Vector3d& p_W);

}  // namespace graspsim::render
