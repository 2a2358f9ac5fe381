#include "dynamics/convex_decomposition.h"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <set>
#include <utility>

namespace graspsim {

namespace {

/// Union-find over vertices, to split the mesh into connected parts.
int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/// Distance along the ray o + t d (t > eps) to the first triangle hit (Moeller-Trumbore), or INF.
double rayHit(const TriangleMesh& mesh, const Eigen::Vector3d& o, const Eigen::Vector3d& d, int skip) {
  double best = INFINITY;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    if (t == skip) continue;
    const auto& f = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d e1 = mesh.vertices[f[1]] - a, e2 = mesh.vertices[f[2]] - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-18) continue;
    const double inv = 1.0 / det;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double dist = e2.dot(q) * inv;
    if (dist > 1e-9 && dist < best) best = dist;
  }
  return best;
}

struct Plane {
  Eigen::Vector3d n;  // outward unit normal
  double d;           // n . x = d on the plane
};

/// Face planes of the convex hull of points (empty if the hull is degenerate).
std::vector<Plane> hullPlanes(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> coords;
  coords.reserve(3 * points.size());
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer hc;
  hc.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(points.size()), 0.0, 0.0);
  std::vector<Plane> planes;
  for (int f = 0; f < hc.faces.size(); ++f) {
    const btConvexHullComputer::Edge* e0 = &hc.edges[hc.faces[f]];
    const btConvexHullComputer::Edge* e1 = e0->getNextEdgeOfFace();
    const btConvexHullComputer::Edge* e2 = e1->getNextEdgeOfFace();
    const btVector3& a = hc.vertices[e0->getSourceVertex()];
    const btVector3& b = hc.vertices[e1->getSourceVertex()];
    const btVector3& c = hc.vertices[e2->getSourceVertex()];
    const Eigen::Vector3d pa(a.x(), a.y(), a.z()), pb(b.x(), b.y(), b.z()), pc(c.x(), c.y(), c.z());
    Eigen::Vector3d n = (pb - pa).cross(pc - pa);
    if (n.norm() < 1e-18) continue;
    n.normalize();
    planes.push_back({n, n.dot(pa)});
  }
  return planes;
}

/// The solid a closed mesh encloses, on a voxel grid of spacing h, dilated by `dilate` voxels:
/// answers "is this point in the material, or within ~dilate * h of it?" in O(1). Filled column by
/// column along z with the winding number of the crossings (+1 entering through a face whose
/// normal points down, -1 leaving), so overlapping closed parts (a handle fused into a wall)
/// count as solid where they overlap.
class SolidGrid {
 public:
  SolidGrid(const TriangleMesh& mesh, double h, int dilate) : h_(h) {
    const Eigen::AlignedBox3d b = mesh.bounds();
    origin_ = b.min() - Eigen::Vector3d::Constant((dilate + 1) * h);
    const Eigen::Vector3d size = b.sizes() + Eigen::Vector3d::Constant(2 * (dilate + 1) * h);
    for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(std::ceil(size[k] / h)));
    std::vector<unsigned char> solid(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], 0);
    // Columns: for each triangle, the columns whose (x, y) centre it covers.
    std::vector<std::vector<std::pair<double, int>>> crossings(static_cast<std::size_t>(n_[0]) * n_[1]);
    for (const auto& f : mesh.triangles) {
      const Eigen::Vector3d &a = mesh.vertices[f[0]], &bb = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
      const double nz = (bb - a).cross(c - a).z();
      if (std::abs(nz) < 1e-18) continue;  // vertical triangle: no crossing
      const double x0 = std::min({a.x(), bb.x(), c.x()}), x1 = std::max({a.x(), bb.x(), c.x()});
      const double y0 = std::min({a.y(), bb.y(), c.y()}), y1 = std::max({a.y(), bb.y(), c.y()});
      const int i0 = std::max(0, static_cast<int>(std::floor((x0 - origin_.x()) / h - 0.5))),
                i1 = std::min(n_[0] - 1, static_cast<int>(std::ceil((x1 - origin_.x()) / h - 0.5)));
      const int j0 = std::max(0, static_cast<int>(std::floor((y0 - origin_.y()) / h - 0.5))),
                j1 = std::min(n_[1] - 1, static_cast<int>(std::ceil((y1 - origin_.y()) / h - 0.5)));
      for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) {
          // Column centre, nudged off the lattice so that it never runs exactly along an edge.
          const double x = origin_.x() + (i + 0.5) * h + 1.234e-7, y = origin_.y() + (j + 0.5) * h + 2.345e-7;
          const double d = (bb.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (bb.y() - a.y());
          const double u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / d;
          const double v = ((bb.x() - a.x()) * (y - a.y()) - (x - a.x()) * (bb.y() - a.y())) / d;
          if (u < 0 || v < 0 || u + v > 1) continue;
          const double z = a.z() + u * (bb.z() - a.z()) + v * (c.z() - a.z());
          crossings[i * n_[1] + j].push_back({z, nz < 0 ? +1 : -1});
        }
    }
    for (int i = 0; i < n_[0]; ++i)
      for (int j = 0; j < n_[1]; ++j) {
        auto& cr = crossings[i * n_[1] + j];
        if (cr.empty()) continue;
        std::sort(cr.begin(), cr.end());
        int winding = 0;
        std::size_t next = 0;
        for (int k = 0; k < n_[2]; ++k) {
          const double z = origin_.z() + (k + 0.5) * h;
          while (next < cr.size() && cr[next].first < z) winding += cr[next++].second;
          if (winding > 0) solid[index(i, j, k)] = 1;
        }
      }
    // Dilation (26-neighbourhood), `dilate` times.
    ok_ = solid;
    for (int it = 0; it < dilate; ++it) {
      std::vector<unsigned char> grown = ok_;
      for (int i = 0; i < n_[0]; ++i)
        for (int j = 0; j < n_[1]; ++j)
          for (int k = 0; k < n_[2]; ++k) {
            if (!ok_[index(i, j, k)]) continue;
            for (int di = -1; di <= 1; ++di)
              for (int dj = -1; dj <= 1; ++dj)
                for (int dk = -1; dk <= 1; ++dk) {
                  const int a = i + di, b = j + dj, c = k + dk;
                  if (a >= 0 && b >= 0 && c >= 0 && a < n_[0] && b < n_[1] && c < n_[2]) grown[index(a, b, c)] = 1;
                }
          }
      ok_.swap(grown);
    }
  }

  bool accepts(const Eigen::Vector3d& p) const {
    int idx[3];
    for (int k = 0; k < 3; ++k) {
      idx[k] = static_cast<int>(std::floor((p[k] - origin_[k]) / h_));
      if (idx[k] < 0 || idx[k] >= n_[k]) return false;
    }
    return ok_[index(idx[0], idx[1], idx[2])] != 0;
  }

 private:
  std::size_t index(int i, int j, int k) const { return (static_cast<std::size_t>(i) * n_[1] + j) * n_[2] + k; }
  double h_;
  Eigen::Vector3d origin_;
  int n_[3];
  std::vector<unsigned char> ok_;
};

/// Vertices of the convex hull of points (the hull computer drops interior points).
std::vector<Eigen::Vector3d> hullVertices(const std::vector<Eigen::Vector3d>& points, btConvexHullComputer& hc) {
  std::vector<double> coords;
  coords.reserve(3 * points.size());
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  hc.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(points.size()), 0.0, 0.0);
  std::vector<Eigen::Vector3d> out;
  out.reserve(hc.vertices.size());
  for (int i = 0; i < hc.vertices.size(); ++i) out.emplace_back(hc.vertices[i].x(), hc.vertices[i].y(), hc.vertices[i].z());
  return out;
}

/// True if every sample point of the hull's surface (spacing about `spacing`) is accepted by the
/// grid. The hull's vertices are left in `verts` (the merge keeps them when the test passes).
bool hullInsideSolid(const std::vector<Eigen::Vector3d>& points, const SolidGrid& grid, double spacing,
                     std::vector<Eigen::Vector3d>& verts) {
  btConvexHullComputer hc;
  verts = hullVertices(points, hc);
  for (const auto& v : verts)
    if (!grid.accepts(v)) return false;
  for (int f = 0; f < hc.faces.size(); ++f) {
    // Fan-triangulate the face polygon and sample each triangle on a barycentric grid.
    const btConvexHullComputer::Edge* e0 = &hc.edges[hc.faces[f]];
    const int a = e0->getSourceVertex();
    for (const btConvexHullComputer::Edge* e = e0->getNextEdgeOfFace(); e->getTargetVertex() != a; e = e->getNextEdgeOfFace()) {
      const Eigen::Vector3d& A = verts[a];
      const Eigen::Vector3d& B = verts[e->getSourceVertex()];
      const Eigen::Vector3d& C = verts[e->getTargetVertex()];
      const double len = std::max({(B - A).norm(), (C - A).norm(), (C - B).norm()});
      const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
      for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j) {
          const Eigen::Vector3d p = A + (B - A) * (double(i) / n) + (C - A) * (double(j) / n);
          if (!grid.accepts(p)) return false;
        }
    }
  }
  return true;
}

/// Area of the 2D convex hull of points (Andrew's monotone chain).
double hullArea2d(std::vector<Eigen::Vector2d> p) {
  if (p.size() < 3) return 0.0;
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  double area = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const auto& a = h[i];
    const auto& b = h[(i + 1) % h.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * std::abs(area);
}

}  // namespace

double pieceHullDistance(const ConvexPiece& piece, const Eigen::Vector3d& p) {
  const std::vector<Plane> planes = hullPlanes(piece.points);
  if (planes.empty()) return NAN;
  double d = -INFINITY;
  for (const Plane& pl : planes) d = std::max(d, pl.n.dot(p) - pl.d);
  return d;
}

std::vector<ConvexPiece> decomposeConvex(const TriangleMesh& mesh, const ConvexDecompositionOptions& options) {
  std::vector<ConvexPiece> pieces;
  const int nv = static_cast<int>(mesh.vertices.size());
  const int nt = static_cast<int>(mesh.triangles.size());
  if (nt == 0) return pieces;

  // 1. Connected parts (by shared vertices), in order of their first triangle.
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& f : mesh.triangles) {
    const int r0 = findRoot(parent, f[0]);
    for (int k = 1; k < 3; ++k) {
      const int rk = findRoot(parent, f[k]);
      if (rk != r0) parent[rk] = r0;
    }
  }
  std::map<int, int> part_of_root;
  std::vector<std::vector<int>> parts;  // triangle indices per part
  for (int t = 0; t < nt; ++t) {
    const int r = findRoot(parent, mesh.triangles[t][0]);
    auto [it, inserted] = part_of_root.emplace(r, static_cast<int>(parts.size()));
    if (inserted) parts.emplace_back();
    parts[it->second].push_back(t);
  }

  std::vector<Eigen::Vector3d> normal(nt), centre(nt);
  for (int t = 0; t < nt; ++t) {
    normal[t] = mesh.faceNormal(t);
    const auto& f = mesh.triangles[t];
    centre[t] = (mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3.0;
  }

  // Edge adjacency for region growing.
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      edge_faces[{a, b}].push_back(t);
    }

  const double cos_cone = std::cos(options.normal_cone_deg * M_PI / 180.0);
  std::vector<double> thickness(nt, -1.0);
  auto faceThickness = [&](int t) {
    if (thickness[t] < 0.0) {
      const double hit = rayHit(mesh, centre[t] - 1e-7 * normal[t], -normal[t], t);
      thickness[t] = std::clamp(hit, options.min_thickness, options.max_thickness);
    }
    return thickness[t];
  };

  for (const auto& part : parts) {
    // 2. Convex part: one exact hull.
    std::set<int> verts;
    for (int t : part)
      for (int k = 0; k < 3; ++k) verts.insert(mesh.triangles[t][k]);
    bool convex = true;
    for (int t : part) {
      if (normal[t].squaredNorm() == 0.0) continue;
      const Eigen::Vector3d& a = mesh.vertices[mesh.triangles[t][0]];
      for (int v : verts)
        if (normal[t].dot(mesh.vertices[v] - a) > options.convex_tolerance) {
          convex = false;
          break;
        }
      if (!convex) break;
    }
    if (convex) {
      ConvexPiece piece;
      piece.whole_part = true;
      for (int v : verts) piece.points.push_back(mesh.vertices[v]);
      pieces.push_back(std::move(piece));
      continue;
    }

    // 3. Concave part: surface-region slabs. A face joins a region when (a) every vertex of the
    //    grown region lies within `surface_tolerance` of every face plane of it, on either side
    //    (bounds the chord sagitta of curved walls, convex or concave), (b) the 2D convex hull of
    //    the region projected along its mean normal exceeds the projected region by at most
    //    `max_area_ratio` (a ring or an L-shaped patch must not be spanned by one hull), and (c)
    //    its wall thickness is like the seed's.
    std::map<int, bool> assigned;
    for (int t : part) assigned[t] = false;
    for (int seed : part) {
      if (assigned[seed] || normal[seed].squaredNorm() == 0.0) continue;
      const double t_seed = faceThickness(seed);
      std::vector<int> region;
      std::vector<int> region_verts;  // sorted unique
      auto addVerts = [&](int t, std::vector<int>& out) {
        for (int k = 0; k < 3; ++k) {
          const int v = mesh.triangles[t][k];
          auto it = std::lower_bound(out.begin(), out.end(), v);
          if (it == out.end() || *it != v) out.insert(it, v);
        }
      };
      Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();
      auto accepts = [&](int u) {
        if (normal[u].dot(normal[seed]) < cos_cone) return false;
        const double t_u = faceThickness(u);
        if (std::abs(t_u - t_seed) > 0.5 * t_seed + options.min_thickness) return false;
        // (a) two-sided plane deviation, incrementally: u's vertices against the region's
        //     planes, the region's vertices against u's plane.
        const Eigen::Vector3d& au = mesh.vertices[mesh.triangles[u][0]];
        for (int v : region_verts)
          if (std::abs(normal[u].dot(mesh.vertices[v] - au)) > options.surface_tolerance) return false;
        for (int t : region) {
          const Eigen::Vector3d& at = mesh.vertices[mesh.triangles[t][0]];
          for (int k = 0; k < 3; ++k)
            if (std::abs(normal[t].dot(mesh.vertices[mesh.triangles[u][k]] - at)) > options.surface_tolerance) return false;
        }
        // (b) projected hull area against the projected region area.
        std::vector<int> verts = region_verts;
        addVerts(u, verts);
        const Eigen::Vector3d an = area_normal + mesh.faceArea(u) * normal[u];
        if (an.norm() <= 0.0) return false;
        const Eigen::Vector3d n = an.normalized();
        double region_area = 0.0;
        for (int t : region) region_area += mesh.faceArea(t) * normal[t].dot(n);
        region_area += mesh.faceArea(u) * normal[u].dot(n);
        if (region_area <= 0.0) return false;
        const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
        std::vector<Eigen::Vector2d> pts;
        pts.reserve(verts.size());
        for (int v : verts) pts.emplace_back(e1.dot(mesh.vertices[v]), e2.dot(mesh.vertices[v]));
        return hullArea2d(pts) <= options.max_area_ratio * region_area;
      };
      std::deque<int> queue{seed};
      assigned[seed] = true;
      region.push_back(seed);
      addVerts(seed, region_verts);
      area_normal = mesh.faceArea(seed) * normal[seed];
      while (!queue.empty()) {
        const int t = queue.front();
        queue.pop_front();
        for (int k = 0; k < 3; ++k) {
          int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
          if (a > b) std::swap(a, b);
          for (int u : edge_faces[{a, b}]) {
            auto it = assigned.find(u);
            if (it == assigned.end() || it->second) continue;
            if (!accepts(u)) continue;
            it->second = true;
            region.push_back(u);
            addVerts(u, region_verts);
            area_normal += mesh.faceArea(u) * normal[u];
            queue.push_back(u);
          }
        }
      }
      // Thicken the region inward by its thinnest face, along its area-weighted mean normal.
      Eigen::Vector3d n_mean = Eigen::Vector3d::Zero();
      double depth = INFINITY;
      for (int t : region) {
        n_mean += mesh.faceArea(t) * normal[t];
        depth = std::min(depth, faceThickness(t));
      }
      n_mean.normalize();
      ConvexPiece piece;
      for (int v : region_verts) {
        piece.points.push_back(mesh.vertices[v]);
        piece.points.push_back(mesh.vertices[v] - depth * n_mean);
      }
      // Faces the slab already contains (the far side of a thin wall, a rim between two walls)
      // need no piece of their own.
      const std::vector<Plane> planes = hullPlanes(piece.points);
      for (auto& [u, done] : assigned) {
        if (done) continue;
        bool inside = !planes.empty();
        for (int k = 0; inside && k < 3; ++k)
          for (const Plane& pl : planes)
            if (pl.n.dot(mesh.vertices[mesh.triangles[u][k]]) - pl.d > options.cover_tolerance) {
              inside = false;
              break;
            }
        if (inside) done = true;
      }
      pieces.push_back(std::move(piece));
    }
  }
  if (options.merge_spacing <= 0.0 || pieces.size() < 2) return pieces;

  // 4. Merge pass: two pieces whose bounding boxes touch become one when the hull of their
  //    union lies in the material (or within the grid's tolerance band of it). On thick solids
  //    this fuses the slabs into a few large convex chunks (fewer contacts, cheaper steps); on
  //    thin walls it fuses nothing that would bridge a cavity.
  // Voxel size: merge_spacing, coarser for big objects so the grid stays within ~4M voxels.
  const Eigen::Vector3d ext = mesh.bounds().sizes();
  const double spacing = std::max(options.merge_spacing, std::cbrt(ext.prod() / 4e6));
  const SolidGrid grid(mesh, spacing, 1);
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const auto& p : pieces) {
    Eigen::AlignedBox3d b;
    for (const auto& v : p.points) b.extend(v);
    boxes.push_back(b);
  }
  std::vector<bool> alive(pieces.size(), true);
  const double touch = 2.0 * spacing;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (!alive[i]) continue;
    bool grew = true;
    while (grew) {
      grew = false;
      for (std::size_t j = i + 1; j < pieces.size(); ++j) {
        if (!alive[j]) continue;
        Eigen::AlignedBox3d grown_i = boxes[i];
        grown_i.min().array() -= touch;
        grown_i.max().array() += touch;
        if (!grown_i.intersects(boxes[j])) continue;
        std::vector<Eigen::Vector3d> united = pieces[i].points;
        united.insert(united.end(), pieces[j].points.begin(), pieces[j].points.end());
        std::vector<Eigen::Vector3d> hull;
        if (!hullInsideSolid(united, grid, 2.0 * spacing, hull)) continue;
        pieces[i].points = std::move(hull);
        pieces[i].whole_part = pieces[i].whole_part && pieces[j].whole_part;
        boxes[i].extend(boxes[j]);
        alive[j] = false;
        grew = true;
      }
    }
  }
  std::vector<ConvexPiece> merged;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (alive[i]) merged.push_back(std::move(pieces[i]));
  return merged;
}

}  // namespace graspsim
