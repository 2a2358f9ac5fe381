#pragma once
// Triangle meshes: loading (assimp), and the properties that grasp analysis and the simulator
// need (area, volume, centroid, bounding box, area-uniform surface samples).
//
// Convention: triangles are wound counter-clockwise seen from outside, so the face normal
// (b - a) x (c - a) points out of the object. Every normal graspsim reports for an object
// surface points OUT of the object.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace graspsim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   ///< metres, in the mesh's own frame
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices, CCW seen from outside

  bool empty() const { return triangles.empty(); }
  /// Outward unit normal of triangle t (zero vector for a degenerate triangle).
  Eigen::Vector3d faceNormal(int t) const;
  double faceArea(int t) const;
  double surfaceArea() const;
  /// Axis-aligned bounding box of the vertices.
  Eigen::AlignedBox3d bounds() const;
  /// Signed volume by the divergence theorem (positive for a closed, outward-wound mesh).
  double signedVolume() const;
  /// Centroid of the enclosed solid; for an open or flat mesh (|volume| tiny) the area-weighted
  /// surface centroid instead.
  Eigen::Vector3d solidCentroid() const;
  /// A 64-bit FNV-1a hash of the vertex and index data, for caches keyed by mesh content.
  std::uint64_t contentHash() const;
  /// The mesh with every vertex mapped by X.
  TriangleMesh transformed(const Eigen::Isometry3d& X) const;
};

/// A point on a surface with the outward surface normal there.
struct SurfacePoint {
  Eigen::Vector3d p;
  Eigen::Vector3d n;  ///< unit, out of the object
};

/// n points drawn uniformly by area over the surface (triangle chosen by area, then a uniform
/// point inside it), with the face normal. Deterministic for a given rng state.
std::vector<SurfacePoint> sampleSurfaceUniform(const TriangleMesh& mesh, int n, std::mt19937_64& rng);

/// Loads OBJ, STL, PLY, DAE (anything assimp reads) into one mesh with every node transform
/// applied, then multiplies each vertex by `scale` (files carry no units: graspsim reads them
/// as metres times scale; Collada <unit> is honoured, its up axis is ignored). Throws
/// graspsim::Error naming the file if it is missing, unreadable or has no triangles.
TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// Writes a Wavefront OBJ (used by the mesh generators and tests).
void saveObj(const TriangleMesh& mesh, const std::string& path);

}  // namespace graspsim
