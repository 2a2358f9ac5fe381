#include "geometry/mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "core/error.h"

namespace graspsim {

Eigen::Vector3d TriangleMesh::faceNormal(int t) const {
  const Eigen::Vector3i& f = triangles[t];
  const Eigen::Vector3d n = (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double TriangleMesh::faceArea(int t) const {
  const Eigen::Vector3i& f = triangles[t];
  return 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
}

double TriangleMesh::surfaceArea() const {
  double a = 0.0;
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) a += faceArea(t);
  return a;
}

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

double TriangleMesh::signedVolume() const {
  double v6 = 0.0;
  for (const auto& f : triangles) v6 += vertices[f[0]].dot(vertices[f[1]].cross(vertices[f[2]]));
  return v6 / 6.0;
}

Eigen::Vector3d TriangleMesh::solidCentroid() const {
  // Sum of signed tetrahedra (origin, a, b, c): each contributes volume * (a + b + c) / 4.
  double v6 = 0.0;
  Eigen::Vector3d c6 = Eigen::Vector3d::Zero();
  for (const auto& f : triangles) {
    const Eigen::Vector3d &a = vertices[f[0]], &b = vertices[f[1]], &c = vertices[f[2]];
    const double d = a.dot(b.cross(c));
    v6 += d;
    c6 += d * (a + b + c);
  }
  const double area = surfaceArea();
  const double scale = std::cbrt(std::max(bounds().volume(), 1e-30));
  if (std::abs(v6 / 6.0) > 1e-9 * scale * scale * scale && area > 0.0) return c6 / (4.0 * v6);
  // Open or flat mesh: area-weighted centroid of the surface.
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    const auto& f = triangles[t];
    s += faceArea(t) * (vertices[f[0]] + vertices[f[1]] + vertices[f[2]]) / 3.0;
  }
  return area > 0.0 ? Eigen::Vector3d(s / area) : Eigen::Vector3d::Zero();
}

std::uint64_t TriangleMesh::contentHash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  };
  for (const auto& v : vertices) mix(v.data(), sizeof(double) * 3);
  for (const auto& f : triangles) mix(f.data(), sizeof(int) * 3);
  return h;
}

TriangleMesh TriangleMesh::transformed(const Eigen::Isometry3d& X) const {
  TriangleMesh out = *this;
  for (auto& v : out.vertices) v = X * v;
  return out;
}

std::vector<SurfacePoint> sampleSurfaceUniform(const TriangleMesh& mesh, int n, std::mt19937_64& rng) {
  std::vector<SurfacePoint> out;
  if (mesh.empty() || n <= 0) return out;
  // Cumulative areas for choosing a triangle with probability proportional to its area.
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    total += mesh.faceArea(static_cast<int>(t));
    cumulative[t] = total;
  }
  if (total <= 0.0) return out;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  out.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double r = u01(rng) * total;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), r);
    const int t = static_cast<int>(std::min<std::ptrdiff_t>(it - cumulative.begin(), cumulative.size() - 1));
    // Uniform point in the triangle (square-root parametrisation).
    const double s = std::sqrt(u01(rng)), w = u01(rng);
    const auto& f = mesh.triangles[t];
    const Eigen::Vector3d p = (1.0 - s) * mesh.vertices[f[0]] + s * (1.0 - w) * mesh.vertices[f[1]] +
                              s * w * mesh.vertices[f[2]];
    out.push_back({p, mesh.faceNormal(t)});
  }
  return out;
}

namespace {

void appendNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) appendNode(scene, node->mChildren[c], X, out);
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path, "mesh file not found");
  if (!fs::is_regular_file(path, ec)) throw Error(path, "mesh path is not a regular file");
  if (!scale.allFinite() || (scale.array() == 0.0).any()) throw Error(path, "mesh scale must be finite and non-zero");

  Assimp::Importer importer;
  // Collada: keep the file's own axes (z up as authored); its <unit> stays in the root transform.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // STL repeats vertices per face; dropping normals lets JoinIdenticalVertices weld them.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
  const unsigned flags = aiProcess_Triangulate | aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices |
                         aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw Error(path, std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  TriangleMesh out;
  appendNode(scene, scene->mRootNode, aiMatrix4x4(), out);
  if (out.triangles.empty()) throw Error(path, "mesh has no triangles");
  for (auto& v : out.vertices) {
    v = v.cwiseProduct(scale);
    if (!v.allFinite()) throw Error(path, "mesh has a non-finite vertex");
  }
  // A negative scale determinant mirrors the mesh: restore outward winding.
  if (scale.prod() < 0.0) {
    for (auto& f : out.triangles) std::swap(f[1], f[2]);
  }
  return out;
}

void saveObj(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error(path, "cannot open for writing");
  out << std::setprecision(9);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& f : mesh.triangles) out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
  if (!out) throw Error(path, "write failed");
}

}  // namespace graspsim
