#include "grasp/contact_patch.h"

#include <limits>

namespace graspsim {

namespace {

/// Grid samples of a mesh's surface (each corner shared by neighbouring sub-triangles is
/// repeated; duplicates cost a few queries and are removed by the spacing rule).
std::vector<Eigen::Vector3d> surfaceGrid(const TriangleMesh& mesh, int n) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) out.push_back(a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n));
  }
  return out;
}

}  // namespace

std::vector<GraspContactPoint> contactPatch(const CollisionWorld& world, int link, const ContactPatchOptions& o) {
  const RobotModel& m = world.model();
  const Eigen::Isometry3d& X_WL = world.state().X_WL[link];
  // Candidates: surface samples within the distance, as object points and normals.
  std::vector<GraspContactPoint> candidates;
  for (const PlacedShape& ps : m.links[link].collision) {
    for (const Eigen::Vector3d& p_S : surfaceGrid(ps.shape.toMesh(16), o.grid_divisions)) {
      const auto q = world.closestObjectPoint(X_WL * (ps.pose * p_S));
      if (q.distance <= o.distance) candidates.push_back({link, q.p_W, q.n_W, q.distance});
    }
  }
  std::vector<GraspContactPoint> chosen;
  if (candidates.empty()) return chosen;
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
