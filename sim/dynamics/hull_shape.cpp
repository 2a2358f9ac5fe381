#include "dynamics/hull_shape.h"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>

#include <algorithm>

namespace graspsim {

HullShape::HullShape(const btConvexHullComputer& hull) {
  m_shapeType = CUSTOM_CONVEX_SHAPE_TYPE;
  const int n = hull.vertices.size();
  for (int i = 0; i < n; ++i) addPoint(hull.vertices[i], false);
  std::vector<std::vector<int>> adjacent(n);
  for (int e = 0; e < hull.edges.size(); ++e) {
    const btConvexHullComputer::Edge& edge = hull.edges[e];
    adjacent[edge.getSourceVertex()].push_back(edge.getTargetVertex());  // the reverse edge adds the other way
  }
  first_.assign(1, 0);
  for (const auto& a : adjacent) {
    neighbour_.insert(neighbour_.end(), a.begin(), a.end());
    first_.push_back(static_cast<int>(neighbour_.size()));
  }
}

btVector3 HullShape::localGetSupportingVertexWithoutMargin(const btVector3& dir) const {
  const int n = m_unscaledPoints.size();
  if (n == 0) return btVector3(0, 0, 0);
  const btVector3 d = dir * m_localScaling;  // dot(d, s * p) = dot(d * s, p), as Bullet's scan
  int v = last_ < n ? last_ : 0;
  btScalar best = d.dot(m_unscaledPoints[v]);
  // Steepest ascent along the edges: each step strictly increases the dot product.
  for (bool moved = true; moved;) {
    moved = false;
    int next = v;
    for (int k = first_[v]; k < first_[v + 1]; ++k) {
      const btScalar x = d.dot(m_unscaledPoints[neighbour_[k]]);
      if (x > best) {
        best = x;
        next = neighbour_[k];
        moved = true;
      }
    }
    v = next;
  }
  // Ties: the lowest index among the connected vertices at the same value (a flat face or an
  // edge facing `d`), which is the vertex Bullet's first-maximum scan returns.
  int lowest = v;
  for (int k = first_[v]; k < first_[v + 1]; ++k)
    if (d.dot(m_unscaledPoints[neighbour_[k]]) == best) {
      std::vector<int> stack{v}, seen{v};
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        lowest = std::min(lowest, u);
        for (int j = first_[u]; j < first_[u + 1]; ++j) {
          const int w = neighbour_[j];
          if (d.dot(m_unscaledPoints[w]) == best && std::find(seen.begin(), seen.end(), w) == seen.end()) {
            seen.push_back(w);
            stack.push_back(w);
          }
        }
      }
      break;
    }
  last_ = v;
  return m_unscaledPoints[lowest] * m_localScaling;
}

}  // namespace graspsim
