#include "dynamics/mass_properties.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/error.h"

namespace graspsim {

MassProperties meshUnitDensityProperties(const TriangleMesh& mesh) {
  // Reference point at the box centre keeps the tetrahedra small (less cancellation).
  const Eigen::Vector3d o = mesh.bounds().center();
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // integral of x dV
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T dV
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - o, b = mesh.vertices[t[1]] - o, c = mesh.vertices[t[2]] - o;
    const double v = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron (o, a, b, c)
    const Eigen::Vector3d s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    // Second moment of a tetrahedron with one vertex at the origin:
    // V/20 (a a^T + b b^T + c c^T + s s^T).
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MassProperties p;
  p.mass = volume;
  if (!(std::abs(volume) > 0.0)) return p;
  const Eigen::Vector3d centroid = first / volume;
  // Inertia about the reference point, then moved to the centroid (parallel axes).
  const Eigen::Matrix3d I_o = second.trace() * Eigen::Matrix3d::Identity() - second;
  p.inertia = I_o - volume * (centroid.squaredNorm() * Eigen::Matrix3d::Identity() - centroid * centroid.transpose());
  p.com = centroid + o;
  return p;
}

MassProperties meshMassProperties(const TriangleMesh& mesh, double mass, const Eigen::Vector3d& com, const std::string& where) {
  const MassProperties unit = meshUnitDensityProperties(mesh);
  if (!(unit.mass > 1e-12))
    throw Error(where, "mesh encloses no volume (" + std::to_string(unit.mass) + " m^3): not a closed, outward-wound solid");
  MassProperties p;
  p.mass = mass;
  p.com = unit.com;
  p.inertia = unit.inertia * (mass / unit.mass);
  if (com.allFinite()) {
    const Eigen::Vector3d d = com - unit.com;
    p.inertia += mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    p.com = com;
  }
  return p;
}

MassProperties shapeMassProperties(const Shape& shape, double mass, const std::string& where) {
  MassProperties p;
  p.mass = mass;
  switch (shape.type) {
    case Shape::Type::Box: {
      const Eigen::Vector3d s2 = shape.size.cwiseProduct(shape.size);
      p.inertia = (mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal();
      break;
    }
    case Shape::Type::Cylinder: {
      const double r2 = shape.radius * shape.radius, h2 = shape.length * shape.length;
      const double ixx = mass * (3.0 * r2 + h2) / 12.0;
      p.inertia = Eigen::Vector3d(ixx, ixx, 0.5 * mass * r2).asDiagonal();
      break;
    }
    case Shape::Type::Sphere:
      p.inertia = Eigen::Matrix3d::Identity() * (0.4 * mass * shape.radius * shape.radius);
      break;
    case Shape::Type::Mesh:
      return meshMassProperties(*shape.mesh, mass, Eigen::Vector3d::Constant(NAN), where);
  }
  return p;
}

void principalAxes(const Eigen::Matrix3d& inertia, Eigen::Matrix3d& R, Eigen::Vector3d& diagonal) {
  const Eigen::Matrix3d sym = 0.5 * (inertia + inertia.transpose());
  // Already diagonal (the common case): keep the axes as they are, so that frames stay readable.
  if (std::abs(sym(0, 1)) + std::abs(sym(0, 2)) + std::abs(sym(1, 2)) <= 1e-12 * sym.trace()) {
    R.setIdentity();
    diagonal = sym.diagonal();
    return;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sym);
  R = es.eigenvectors();
  diagonal = es.eigenvalues();
  if (R.determinant() < 0) R.col(2) *= -1.0;
}

}  // namespace graspsim
