#include "geometry/mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <string_view>

#include "core/error.h"
#include "core/hash.h"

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
  std::uint64_t h = kFnv1aOffset;
  for (const auto& v : vertices) h = fnv1a(v.data(), sizeof(double) * 3, h);
  for (const auto& f : triangles) h = fnv1a(f.data(), sizeof(int) * 3, h);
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

/// Size in bytes of a PLY scalar type, or 0 if the name is not one.
int plyTypeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

struct PlyProperty {
  bool list = false;
  int count_size = 0, value_size = 0;  // list: size of the count and of each item
  std::string count_type;
};

struct PlyElement {
  std::string name;
  unsigned long long count = 0;
  std::vector<PlyProperty> properties;
};

/// Checks that a PLY file holds what its header declares, before assimp reads it: the importer
/// asserts (and aborts the process) on a truncated body, and reads a body with fewer rows than
/// declared as some other shape. We walk the body as the header describes it, value by value
/// (ASCII) or byte by byte (binary), which costs one pass over the file, instead of isolating the
/// importer in a child process, which would cost a fork and a copy of every mesh.
void checkPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open mesh file");
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "ply") return;  // not a PLY header: whatever assimp makes of the file
  std::string format;
  std::vector<PlyElement> elements;
  for (int n = 1;; ++n) {
    if (!std::getline(in, line)) throw Error(path, "PLY header has no end_header line");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "end_header") break;
    if (word == "format") {
      ls >> format;
    } else if (word == "element") {
      PlyElement e;
      long double count = -1;
      ls >> e.name >> count;
      if (!ls || count < 0 || count > 1e10) throw Error(path, "PLY header line " + std::to_string(n + 1) + ": bad element count");
      e.count = static_cast<unsigned long long>(count);
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) throw Error(path, "PLY header line " + std::to_string(n + 1) + ": property before any element");
      PlyProperty p;
      std::string type;
      ls >> type;
      if (type == "list") {
        std::string item;
        ls >> p.count_type >> item;
        p.list = true;
        p.count_size = plyTypeSize(p.count_type);
        p.value_size = plyTypeSize(item);
        if (p.count_size == 0 || p.value_size == 0 || p.count_type == "float" || p.count_type == "double" ||
            p.count_type == "float32" || p.count_type == "float64")
          throw Error(path, "PLY header line " + std::to_string(n + 1) + ": bad list property");
      } else {
        p.value_size = plyTypeSize(type);
        if (p.value_size == 0) throw Error(path, "PLY header line " + std::to_string(n + 1) + ": unknown property type '" + type + "'");
      }
      elements.back().properties.push_back(p);
    }
  }
  const std::string declared = [&] {
    std::string d;
    for (const auto& e : elements) d += (d.empty() ? "" : ", ") + std::to_string(e.count) + " " + e.name;
    return d;
  }();
  auto truncated = [&](const PlyElement& e, unsigned long long row) -> Error {
    return Error(path, "PLY body ends in " + e.name + " " + std::to_string(row) + " of " + std::to_string(e.count) +
                           " (the header declares " + declared + ")");
  };
  if (format == "ascii") {
    // One pass over the body's bytes: token by token without copying (meshes of millions of
    // faces load through here).
    const std::string body{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::size_t at = 0;
    auto next = [&](std::string_view& token) {
      while (at < body.size() && std::isspace(static_cast<unsigned char>(body[at]))) ++at;
      if (at == body.size()) return false;
      const std::size_t b = at;
      while (at < body.size() && !std::isspace(static_cast<unsigned char>(body[at]))) ++at;
      token = std::string_view(body).substr(b, at - b);
      return true;
    };
    std::string_view token;
    for (const auto& e : elements)
      for (unsigned long long r = 0; r < e.count; ++r)
        for (const auto& p : e.properties) {
          if (!next(token)) throw truncated(e, r);
          if (!p.list) continue;
          const std::string text(token);
          char* end = nullptr;
          const double n = std::strtod(text.c_str(), &end);
          if (*end != '\0' || !(n >= 0) || n != std::floor(n) || n > 1e6)
            throw Error(path, "PLY " + e.name + " " + std::to_string(r) + ": bad list length '" + text + "'");
          for (long k = 0; k < static_cast<long>(n); ++k)
            if (!next(token)) throw truncated(e, r);
        }
    if (next(token)) throw Error(path, "PLY body holds more values than the header declares (" + declared + ")");
    return;
  }
  const bool little = format == "binary_little_endian";
  if (!little && format != "binary_big_endian") throw Error(path, "PLY header: unknown format '" + format + "'");
  std::vector<unsigned char> buf(8);
  for (const auto& e : elements) {
    for (unsigned long long r = 0; r < e.count; ++r)
      for (const auto& p : e.properties) {
        if (!p.list) {
          if (!in.ignore(p.value_size) || in.gcount() != p.value_size) throw truncated(e, r);
          continue;
        }
        if (!in.read(reinterpret_cast<char*>(buf.data()), p.count_size)) throw truncated(e, r);
        unsigned long long n = 0;
        for (int b = 0; b < p.count_size; ++b) n |= static_cast<unsigned long long>(buf[little ? b : p.count_size - 1 - b]) << (8 * b);
        if (p.count_size < 8 && p.count_type.rfind('u', 0) != 0 && (n >> (8 * p.count_size - 1)) != 0)
          throw Error(path, "PLY " + e.name + " " + std::to_string(r) + ": negative list length");
        const std::streamsize bytes = static_cast<std::streamsize>(n) * p.value_size;
        if (!in.ignore(bytes) || in.gcount() != bytes) throw truncated(e, r);
      }
  }
}

void appendNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out, const std::string& path) {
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
      // Importers pass indices through as the file gives them.
      for (int k = 0; k < 3; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw Error(path, "face " + std::to_string(f) + " uses vertex " + std::to_string(face.mIndices[k]) + " of " +
                                std::to_string(mesh->mNumVertices));
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) appendNode(scene, node->mChildren[c], X, out, path);
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path, "mesh file not found");
  if (!fs::is_regular_file(path, ec)) throw Error(path, "mesh path is not a regular file");
  if (!scale.allFinite() || (scale.array() == 0.0).any()) throw Error(path, "mesh scale must be finite and non-zero");

  checkPly(path);
  Assimp::Importer importer;
  // Collada: keep the file's own axes (z up as authored); its <unit> stays in the root transform.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // STL repeats vertices per face; dropping normals lets JoinIdenticalVertices weld them.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
  // ValidateDataStructure runs first: a face index past the vertices fails the import instead of
  // being read out of bounds by the steps after it.
  const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices |
                         aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw Error(path, std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  TriangleMesh out;
  appendNode(scene, scene->mRootNode, aiMatrix4x4(), out, path);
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
