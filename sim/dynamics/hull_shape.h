#pragma once
// HullShape: a convex hull whose support point is found by walking its edges.
//
// Bullet's btConvexHullShape scans every vertex for each support query. GJK asks for a support
// point several times per shape pair and step, so an object hull with hundreds of vertices
// (the spray bottle's body has 528) made these scans ~20 % of a lift test. A convex polytope's
// vertex that is not the support point in a direction has a neighbour that is farther along
// it, so climbing along the edges from the previous answer reaches the support point in a few
// steps. Ties (a face or an edge exactly perpendicular to the direction) go to the lowest
// vertex index, as in Bullet's scan, so both give the same point.
//
// The shape reports CUSTOM_CONVEX_SHAPE_TYPE: Bullet's GJK calls a btConvexHullShape's scan
// directly (not through the virtual), and only other convex types reach the override. Bullet
// treats it as a convex shape without polyhedral features, which is what a btConvexHullShape
// without initializePolyhedralFeatures() is as well: the same GJK/EPA contact path.
//
// Bullet-level helper for Simulation (simulation.cpp); nothing outside sim/dynamics uses it.

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include <vector>

namespace graspsim {

class HullShape : public btConvexHullShape {
 public:
  /// The hull computed by `hull` (its vertices and edges).
  explicit HullShape(const btConvexHullComputer& hull);

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& dir) const override;
  const char* getName() const override { return "HullShape"; }

 private:
  std::vector<int> first_;      // vertex v's neighbours are neighbour_[first_[v] .. first_[v + 1])
  std::vector<int> neighbour_;
  mutable int last_ = 0;        // where the previous query ended: the next one starts there
};

}  // namespace graspsim
