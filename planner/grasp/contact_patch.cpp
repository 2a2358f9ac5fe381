#include "grasp/contact_patch.h"

#include <cmath>
#include <limits>

namespace graspsim {

namespace {

struct SurfaceSample {
  Eigen::Vector3d p;       ///< on the surface
  Eigen::Vector3d normal;  ///< its triangle's outward normal
};

/// Grid samples of a mesh's surface (each corner shared by neighbouring sub-triangles is
/// repeated, once per triangle with that triangle's normal; duplicates cost a few queries and
/// are removed by the spacing rule).
std::vector<SurfaceSample> surfaceGrid(const TriangleMesh& mesh, int n) {
  std::vector<SurfaceSample> out;
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto& t = mesh.triangles[k];
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3d normal = mesh.faceNormal(static_cast<int>(k));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) out.push_back({a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n), normal});
  }
  return out;
}

}  // namespace

std::vector<GraspContactPoint> contactPatch(const CollisionWorld& world, int link, const ContactPatchOptions& o) {
  const RobotModel& m = world.model();
  const Eigen::Isometry3d& X_WL = world.state().X_WL[link];
  // Candidates: the tangent samples within the distance, as object points with their face's
  // normal; and the closest sample of all, for a link that touches with an edge (file comment).
  const double min_cos = std::cos(o.max_tangent_angle);
  const double flat_cos = std::cos(o.flat_angle);
  std::vector<GraspContactPoint> candidates;
  bool flat = false;  // a candidate sees the surface within flat_angle of its face
  GraspContactPoint closest;
  closest.distance = std::numeric_limits<double>::infinity();
  for (const PlacedShape& ps : m.links[link].collision) {
    const Eigen::Isometry3d X_WS = X_WL * ps.pose;
    for (const SurfaceSample& s : surfaceGrid(ps.shape.toMesh(16), o.grid_divisions)) {
      const auto q = world.closestObjectPointWithin(X_WS * s.p, o.distance);
      if (!(q.distance <= o.distance)) continue;  // none within the distance
      const Eigen::Vector3d face_n_W = -(X_WS.linear() * s.normal);
      const double cos_face = q.n_W.dot(face_n_W);
      if (cos_face >= min_cos) {
        candidates.push_back({link, q.p_W, face_n_W, q.distance});
        flat = flat || cos_face >= flat_cos;
      }
      if (q.distance < closest.distance) closest = {link, q.p_W, q.n_W, q.distance};
    }
  }
  // A face with a sample that sees the surface within flat_angle lies flat on it and presses
  // along its own normal; else it touches with its edge, along the closest points' normal
  // (file comment).
  if (!flat)
    for (auto& c : candidates) c.n_W = closest.n_W;
  std::vector<GraspContactPoint> chosen;
  if (candidates.empty()) {
    if (std::isfinite(closest.distance)) chosen.push_back(closest);
    return chosen;
  }
  // Farthest-point selection, starting from the sample farthest from the patch's centroid.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& c : candidates) centroid += c.p_W;
  centroid /= static_cast<double>(candidates.size());
  std::vector<double> gap(candidates.size(), std::numeric_limits<double>::infinity());
  std::size_t next = 0;
  for (std::size_t i = 1; i < candidates.size(); ++i)
    if ((candidates[i].p_W - centroid).norm() > (candidates[next].p_W - centroid).norm()) next = i;
  while (static_cast<int>(chosen.size()) < o.max_points) {
    chosen.push_back(candidates[next]);
    for (std::size_t i = 0; i < candidates.size(); ++i) gap[i] = std::min(gap[i], (candidates[i].p_W - candidates[next].p_W).norm());
    next = 0;
    for (std::size_t i = 1; i < candidates.size(); ++i)
      if (gap[i] > gap[next]) next = i;
    if (gap[next] < o.min_spacing) break;
  }
  return chosen;
}

}  // namespace graspsim
