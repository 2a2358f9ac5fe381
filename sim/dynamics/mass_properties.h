#pragma once
// Mass properties of the solids the simulator builds: closed triangle meshes (by the divergence
// theorem, summed over the signed tetrahedra that each triangle spans with a reference point)
// and the primitive shapes. Frames: everything is expressed in the shape's / mesh's own frame.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/mesh.h"
#include "geometry/shape.h"

namespace graspsim {

/// Mass, centre of mass and rotational inertia of a rigid body.
struct MassProperties {
  double mass = 0.0;                                  ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass, body frame (m)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg m^2, about the centre of mass, body-frame axes
};

/// Volume (m^3), centroid and inertia per unit density of the solid a closed, outward-wound
/// mesh encloses. For a union of overlapping closed parts the overlap counts twice (the
/// generator's parts overlap by millimetres, so the error is negligible). Returns mass =
/// volume (density 1) so that callers scale by their own density. An open or inverted mesh gives
/// a non-positive volume; callers must check.
MassProperties meshUnitDensityProperties(const TriangleMesh& mesh);

/// Mass properties of a body of total `mass` shaped like `mesh` (uniform density). If `com`
/// is given (not NaN) it replaces the solid centroid and the inertia is moved to it by the
/// parallel-axis rule (the scene may state a centre of mass that differs from the geometric one).
/// Throws Error naming `where` when the mesh encloses no volume.
MassProperties meshMassProperties(const TriangleMesh& mesh, double mass, const Eigen::Vector3d& com, const std::string& where);

/// Mass properties of a primitive or mesh shape of total `mass`, uniform density, in the shape frame.
MassProperties shapeMassProperties(const Shape& shape, double mass, const std::string& where);

/// Principal axes of a symmetric inertia: R (columns = axes, det +1) and the diagonal, so that
/// inertia = R * diag * R^T.
void principalAxes(const Eigen::Matrix3d& inertia, Eigen::Matrix3d& R, Eigen::Vector3d& diagonal);

}  // namespace graspsim
