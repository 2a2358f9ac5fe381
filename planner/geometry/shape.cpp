#include "geometry/shape.h"

#include <cmath>

namespace graspsim {

Eigen::AlignedBox3d Shape::localBounds() const {
  switch (type) {
    case Type::Box: return {-0.5 * size, 0.5 * size};
    case Type::Cylinder: return {Eigen::Vector3d(-radius, -radius, -0.5 * length), Eigen::Vector3d(radius, radius, 0.5 * length)};
    case Type::Sphere: return {Eigen::Vector3d::Constant(-radius), Eigen::Vector3d::Constant(radius)};
    case Type::Mesh: return mesh ? mesh->bounds() : Eigen::AlignedBox3d();
  }
  return {};
}

TriangleMesh Shape::toMesh(int segments) const {
  TriangleMesh m;
  auto quad = [&m](int a, int b, int c, int d) {
    m.triangles.emplace_back(a, b, c);
    m.triangles.emplace_back(a, c, d);
  };
  switch (type) {
    case Type::Box: {
      const Eigen::Vector3d h = 0.5 * size;
      for (int i = 0; i < 8; ++i)
        m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
      // Faces wound counter-clockwise seen from outside.
      quad(0, 2, 3, 1);  // -z
      quad(4, 5, 7, 6);  // +z
      quad(0, 1, 5, 4);  // -y
      quad(2, 6, 7, 3);  // +y
      quad(0, 4, 6, 2);  // -x
      quad(1, 3, 7, 5);  // +x
      break;
    }
    case Type::Cylinder: {
      const int n = std::max(segments, 3);
      for (int k = 0; k < n; ++k) {
        const double a = 2.0 * M_PI * k / n;
        m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -0.5 * length);
        m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.5 * length);
      }
      const int bottom = static_cast<int>(m.vertices.size());
      m.vertices.emplace_back(0, 0, -0.5 * length);
      m.vertices.emplace_back(0, 0, 0.5 * length);
      for (int k = 0; k < n; ++k) {
        const int a0 = 2 * k, a1 = 2 * k + 1, b0 = 2 * ((k + 1) % n), b1 = b0 + 1;
        quad(a0, b0, b1, a1);
        m.triangles.emplace_back(bottom, b0, a0);
        m.triangles.emplace_back(bottom + 1, a1, b1);
      }
      break;
    }
    case Type::Sphere: {
      const int rings = std::max(segments / 2, 3), n = std::max(segments, 3);
      m.vertices.emplace_back(0, 0, -radius);
      for (int r = 1; r < rings; ++r) {
        const double phi = M_PI * r / rings - M_PI / 2;
        for (int k = 0; k < n; ++k) {
          const double a = 2.0 * M_PI * k / n;
          m.vertices.emplace_back(radius * std::cos(phi) * std::cos(a), radius * std::cos(phi) * std::sin(a),
                                  radius * std::sin(phi));
        }
      }
      const int top = static_cast<int>(m.vertices.size());
      m.vertices.emplace_back(0, 0, radius);
      auto at = [n](int r, int k) { return 1 + (r - 1) * n + (k % n); };
      for (int k = 0; k < n; ++k) {
        m.triangles.emplace_back(0, at(1, k + 1), at(1, k));
        m.triangles.emplace_back(top, at(rings - 1, k), at(rings - 1, k + 1));
        for (int r = 1; r + 1 < rings; ++r) quad(at(r, k), at(r, k + 1), at(r + 1, k + 1), at(r + 1, k));
      }
      break;
    }
    case Type::Mesh:
      if (mesh) m = *mesh;
      break;
  }
  return m;
}

}  // namespace graspsim
