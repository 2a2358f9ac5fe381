#include "render/camera.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace graspsim::render {
namespace {

std::string str(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void validateCamera(const Camera& c, const std::string& where) {
  if (!c.position.allFinite()) throw Error(where, "position is not finite: " + str(c.position));
  if (!c.target.allFinite()) throw Error(where, "target is not finite: " + str(c.target));
  if (!c.up.allFinite()) throw Error(where, "up is not finite: " + str(c.up));
  const Eigen::Vector3d f = c.target - c.position;
  if (f.norm() < 1e-9) throw Error(where, "target " + str(c.target) + " coincides with the position");
  if (c.up.norm() < 1e-9 || f.normalized().cross(c.up.normalized()).norm() < 1e-6)
    throw Error(where, "up " + str(c.up) + " is zero or parallel to the view direction " + str(f.normalized()));
  if (!std::isfinite(c.fov_deg) || c.fov_deg <= 0.0 || c.fov_deg >= 180.0)
    throw Error(where, "fov_deg must lie in (0, 180), got " + num(c.fov_deg));
  if (c.width < 1 || c.height < 1 || c.width > kMaxImageSide || c.height > kMaxImageSide)
    throw Error(where, "image size must be 1-" + std::to_string(kMaxImageSide) + " pixels a side, got " +
                           std::to_string(c.width) + "x" + std::to_string(c.height));
}

Eigen::Isometry3d viewTransform(const Camera& c) {
  const Eigen::Vector3d f = (c.target - c.position).normalized();
  const Eigen::Vector3d s = f.cross(c.up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix3d R_CW;
  R_CW.row(0) = s.transpose();
  R_CW.row(1) = u.transpose();
  R_CW.row(2) = -f.transpose();
  Eigen::Isometry3d X_CW = Eigen::Isometry3d::Identity();
  X_CW.linear() = R_CW;
  X_CW.translation() = -R_CW * c.position;
  return X_CW;
}

Eigen::Matrix4d projectionMatrix(const Camera& c, double n, double f) {
  const double t = 1.0 / std::tan(0.5 * c.fov_deg * M_PI / 180.0);
  const double aspect = static_cast<double>(c.width) / c.height;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = (f + n) / (n - f);
  P(2, 3) = 2.0 * f * n / (n - f);
  P(3, 2) = -1.0;
  return P;
}

std::optional<Eigen::Vector2d> projectToPixel(const Camera& c, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = viewTransform(c) * p_W;
  if (p_C.z() >= 0.0) return std::nullopt;
  const double t = 1.0 / std::tan(0.5 * c.fov_deg * M_PI / 180.0);
  const double aspect = static_cast<double>(c.width) / c.height;
  const double x_ndc = t / aspect * p_C.x() / -p_C.z();
  const double y_ndc = t * p_C.y() / -p_C.z();
  return Eigen::Vector2d(0.5 * (x_ndc + 1.0) * c.width, 0.5 * (1.0 - y_ndc) * c.height);
}

}  // namespace graspsim::render
