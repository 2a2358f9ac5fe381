// Convex pieces of the scene objects: hollow objects stay hollow, convex ones stay whole, and
// the pieces stay on the surface within the stated tolerance.

#include <gtest/gtest.h>

#include "dynamics/convex_decomposition.h"
#include "dynamics/decomposition_cache.h"
#include "physics_util.h"

namespace graspsim {
namespace {

std::vector<ConvexPiece> cupPieces() {
  auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  return decomposeConvex(*scene->object.mesh);
}

// Points in the cup's cavity lie in no piece: the cup is hollow. On the axis (42 mm from the
// inner wall: where a filled hull would fail), under the rim, and 4 mm from the inner wall
// near the bottom (the slabs' chords may reach at most ~1 mm into the cavity).
TEST(ConvexDecomposition, CupStaysHollow) {
  const auto pieces = cupPieces();
  ASSERT_GT(pieces.size(), 4u);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0.06), Eigen::Vector3d(0.03, 0, 0.1), Eigen::Vector3d(0, -0.038, 0.02)}) {
    for (const auto& piece : pieces) EXPECT_GT(pieceHullDistance(piece, p), 0.0) << "point " << p.transpose() << " inside a piece";
  }
}

// Every piece point is a mesh vertex or a vertex moved inward by at most the slab depth cap,
// so no piece reaches outside the cup's bounding box.
TEST(ConvexDecomposition, PiecesStayInsideTheBounds) {
  auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const Eigen::AlignedBox3d box = scene->object.mesh->bounds();
  for (const auto& piece : cupPieces())
    for (const auto& p : piece.points) EXPECT_TRUE(box.exteriorDistance(p) < 1e-9) << p.transpose();
}

// A closed convex mesh (the reference can) comes out as one exact piece.
TEST(ConvexDecomposition, ConvexObjectIsOnePiece) {
  auto scene = loadScene(test::sourcePath("scenes/reference_can.yaml"));
  const auto pieces = decomposeConvex(*scene->object.mesh);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_TRUE(pieces[0].whole_part);
}

// Deterministic: the same mesh gives the same pieces.
TEST(ConvexDecomposition, Deterministic) {
  const auto a = cupPieces(), b = cupPieces();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].points, b[i].points);
}

// The in-process cache gives decomposeConvex's pieces exactly (the same doubles), computes a
// mesh once, and a changed mesh or option is another entry, not a stale hit.
TEST(DecompositionCache, SamePiecesOncePerMeshAndOptions) {
  auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  TriangleMesh moved = *scene->object.mesh;  // a mesh no other test in this process decomposes
  for (auto& v : moved.vertices) v.x() += 1.0;
  const auto before = decompositionCacheStats();
  const auto cached = decomposeConvexCached(moved);
  const auto direct = decomposeConvex(moved);
  ASSERT_EQ(cached->size(), direct.size());
  for (std::size_t i = 0; i < direct.size(); ++i) {
    EXPECT_EQ((*cached)[i].whole_part, direct[i].whole_part);
    EXPECT_EQ((*cached)[i].points, direct[i].points) << "piece " << i;
  }
  EXPECT_EQ(decomposeConvexCached(moved).get(), cached.get());
  ConvexDecompositionOptions coarser;
  coarser.surface_tolerance = 0.002;
  EXPECT_NE(decomposeConvexCached(moved, coarser).get(), cached.get());
  moved.vertices[0].z() += 1e-6;
  EXPECT_NE(decomposeConvexCached(moved).get(), cached.get());
  const auto after = decompositionCacheStats();
  EXPECT_EQ(after.computed - before.computed, 3);
  EXPECT_EQ(after.memory_hits - before.memory_hits, 1);
}

}  // namespace
}  // namespace graspsim
