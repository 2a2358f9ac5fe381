#pragma once
// Small pose helpers shared by loaders and algorithms. Conventions: right-handed frames;
// roll-pitch-yaw as in URDF, R = Rz(yaw) * Ry(pitch) * Rx(roll); quaternions in files are (w, x, y, z).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace graspsim {

/// R = Rz(yaw) * Ry(pitch) * Rx(roll), rpy = (roll, pitch, yaw) in rad.
inline Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotationFromRpy(rpy);
  X.translation() = xyz;
  return X;
}

/// Rotation about a unit axis by angle (rad).
inline Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& unit_axis, double angle) {
  return Eigen::AngleAxisd(angle, unit_axis).toRotationMatrix();
}

/// The rotation vector (axis * angle, |angle| <= pi) of R.
inline Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

/// Quaternion (w, x, y, z) of R with w >= 0.
inline Eigen::Vector4d quaternionWxyz(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace graspsim
