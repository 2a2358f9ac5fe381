// Meshes: properties of closed solids, area-uniform sampling, loading every supported format,
// and clear errors for missing, empty or unreadable files.

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "geometry/mesh.h"
#include "geometry/shape.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::errorOf;
using test::scratchDir;
using test::writeFile;

TEST(Mesh, BoxVolumeAreaCentroid) {
  const TriangleMesh box = Shape::box({0.2, 0.1, 0.4}).toMesh().transformed(Eigen::Isometry3d(Eigen::Translation3d(1, 2, 3)));
  EXPECT_NEAR(box.signedVolume(), 0.2 * 0.1 * 0.4, 1e-12);
  EXPECT_NEAR(box.surfaceArea(), 2 * (0.02 + 0.08 + 0.04), 1e-12);
  EXPECT_TRUE(box.solidCentroid().isApprox(Eigen::Vector3d(1, 2, 3), 1e-12));
  // Outward winding: every face normal points away from the centre.
  for (int t = 0; t < static_cast<int>(box.triangles.size()); ++t) {
    const Eigen::Vector3d c = (box.vertices[box.triangles[t][0]] + box.vertices[box.triangles[t][1]] + box.vertices[box.triangles[t][2]]) / 3;
    EXPECT_GT(box.faceNormal(t).dot(c - Eigen::Vector3d(1, 2, 3)), 0.0);
  }
}

TEST(Mesh, PrimitiveTessellationsAreClosedAndOutward) {
  // The tessellated volume approaches the analytic one from below (inscribed polygons).
  const double r = 0.05, len = 0.2;
  const double vc = Shape::cylinder(r, len).toMesh(64).signedVolume();
  EXPECT_LT(vc, M_PI * r * r * len);
  EXPECT_GT(vc, 0.99 * M_PI * r * r * len);
  const double vs = Shape::sphere(r).toMesh(64).signedVolume();
  EXPECT_LT(vs, 4.0 / 3.0 * M_PI * r * r * r);
  EXPECT_GT(vs, 0.98 * 4.0 / 3.0 * M_PI * r * r * r);
}

TEST(Mesh, SurfaceSamplesAreUniformByArea) {
  // A 1 x 1 x 0.01 slab: the two big faces carry 1 / (1 + 0.02) of the area each... together
  // 2 / 2.04 of it. With n samples the fraction on them has standard error sqrt(p(1-p)/n).
  const TriangleMesh slab = Shape::box({1.0, 1.0, 0.01}).toMesh();
  std::mt19937_64 rng(3);
  const int n = 20000;
  const auto samples = sampleSurfaceUniform(slab, n, rng);
  ASSERT_EQ(static_cast<int>(samples.size()), n);
  int on_big = 0;
  for (const auto& s : samples) {
    EXPECT_NEAR(s.n.norm(), 1.0, 1e-12);
    if (std::abs(s.n.z()) > 0.99) {
      ++on_big;
      EXPECT_NEAR(std::abs(s.p.z()), 0.005, 1e-12);
    }
  }
  const double p = 2.0 / 2.04, se = std::sqrt(p * (1 - p) / n);
  EXPECT_NEAR(static_cast<double>(on_big) / n, p, 5 * se);
  // Same seed, same samples.
  std::mt19937_64 rng2(3);
  EXPECT_TRUE(sampleSurfaceUniform(slab, 5, rng2)[4].p.isApprox(samples[4].p));
}

constexpr const char* kTetraObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST(Mesh, LoadsObjStlPlyAndDaeWithScaleAndUnits) {
  const auto dir = scratchDir();
  const double v = 1.0 / 6.0;
  const auto obj = loadMesh(writeFile(dir, "t.obj", kTetraObj), Eigen::Vector3d::Constant(0.001));
  EXPECT_EQ(obj.triangles.size(), 4u);
  EXPECT_NEAR(obj.signedVolume(), v * 1e-9, 1e-18);

  std::string stl = "solid t\n";
  const char* faces[4][3] = {{"0 0 0", "0 1 0", "1 0 0"}, {"0 0 0", "1 0 0", "0 0 1"}, {"0 0 0", "0 0 1", "0 1 0"}, {"1 0 0", "0 1 0", "0 0 1"}};
  for (auto& f : faces) {
    stl += " facet normal 0 0 0\n  outer loop\n";
    for (auto* p : f) stl += std::string("   vertex ") + p + "\n";
    stl += "  endloop\n endfacet\n";
  }
  stl += "endsolid t\n";
  const auto s = loadMesh(writeFile(dir, "t.stl", stl));
  EXPECT_EQ(s.vertices.size(), 4u) << "STL vertices are welded";
  EXPECT_NEAR(s.signedVolume(), v, 1e-12);

  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  EXPECT_NEAR(loadMesh(writeFile(dir, "t.ply", ply)).signedVolume(), v, 1e-6);

  // Collada in millimetres, authored z-up: the unit is honoured, the up axis ignored.
  const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0 1000 0 0 0 1000 0 0 0 1000</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>)";
  const auto d = loadMesh(writeFile(dir, "t.dae", dae));
  EXPECT_NEAR(d.signedVolume(), v, 1e-6);
  EXPECT_NEAR(d.bounds().max().z(), 1.0, 1e-9) << "z stays up";
}

TEST(Mesh, BadFilesGiveErrorsNamingTheFile) {
  const auto dir = scratchDir();
  const std::string missing = (dir / "nope.obj").string();
  EXPECT_NE(errorOf([&] { loadMesh(missing); }).find("nope.obj: mesh file not found"), std::string::npos);
  const auto empty = writeFile(dir, "empty.obj", "");
  EXPECT_NE(errorOf([&] { loadMesh(empty); }).find("empty.obj"), std::string::npos);
  const auto garbage = writeFile(dir, "garbage.stl", "this is not a mesh\x01\x02");
  EXPECT_NE(errorOf([&] { loadMesh(garbage); }).find("garbage.stl"), std::string::npos);
  const auto points = writeFile(dir, "points.obj", "v 0 0 0\nv 1 0 0\n");
  EXPECT_NE(errorOf([&] { loadMesh(points); }).find("points.obj"), std::string::npos);
}

}  // namespace
}  // namespace graspsim
