#pragma once
// A collision or visual shape in its own frame. Primitives are centred on their frame origin
// (a cylinder's axis is its local z); a mesh's vertices are in the shape frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "geometry/mesh.h"

namespace graspsim {

struct Shape {
  enum class Type { Box, Cylinder, Sphere, Mesh };
  Type type = Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< Box: full extents along x, y, z (m)
  double radius = 0.0;                             ///< Cylinder, Sphere (m)
  double length = 0.0;                             ///< Cylinder: along local z (m)
  std::shared_ptr<const TriangleMesh> mesh;        ///< Mesh: vertices in the shape frame, scale applied
  bool convex = true;                              ///< Mesh: treat as its convex hull (false: exact triangles)
  std::string source;                              ///< Mesh: the file it came from (for messages)

  static Shape box(const Eigen::Vector3d& full_size) { Shape s; s.type = Type::Box; s.size = full_size; return s; }
  static Shape cylinder(double r, double len) { Shape s; s.type = Type::Cylinder; s.radius = r; s.length = len; return s; }
  static Shape sphere(double r) { Shape s; s.type = Type::Sphere; s.radius = r; return s; }

  /// Axis-aligned bounds in the shape frame.
  Eigen::AlignedBox3d localBounds() const;
  /// A triangle mesh of the shape (primitives tessellated with `segments` around curves).
  TriangleMesh toMesh(int segments = 32) const;
};

/// A shape at a pose in some parent frame (a link, or the world), with a display colour.
struct PlacedShape {
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
};

}  // namespace graspsim
