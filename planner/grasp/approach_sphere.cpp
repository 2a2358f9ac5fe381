#include "grasp/approach_sphere.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace graspsim {

GeodesicSphere makeGeodesicSphere(int subdivisions) {
  GeodesicSphere s;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double raw[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                             {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& v : raw) s.vertices.push_back(Eigen::Vector3d(v[0], v[1], v[2]).normalized());
  s.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      s.vertices.push_back((s.vertices[a] + s.vertices[b]).normalized());
      return midpoint[key] = static_cast<int>(s.vertices.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& f : s.faces) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.emplace_back(f[0], ab, ca);
      next.emplace_back(f[1], bc, ab);
      next.emplace_back(f[2], ca, bc);
      next.emplace_back(ab, bc, ca);
    }
    s.faces.swap(next);
  }
  for (const auto& f : s.faces) s.centroids.push_back((s.vertices[f[0]] + s.vertices[f[1]] + s.vertices[f[2]]).normalized());
  return s;
}

ApproachSphere::ApproachSphere(const Eigen::Vector3d& centre_W, double radius, int subdivisions)
    : sphere_(makeGeodesicSphere(subdivisions)), centre_(centre_W), radius_(radius) {
  const std::size_t n = sphere_.faces.size();
  nodes_.resize(n);
  filed_.assign(n, 0);
  used_.assign(n, 0);
  attempts_.assign(n, 0);
  successes_.assign(n, 0);
  blocked_.assign(n, 0);
  reward_.assign(n, 0.0);
  active_pos_.assign(n, -1);
}

int ApproachSphere::faceOf(const Eigen::Vector3d& direction) const {
  if (direction.squaredNorm() == 0.0) return -1;
  // A direction lies in the spherical triangle (a, b, c) iff it is on the inner side of the
  // three great-circle planes through its edges. Try faces by decreasing centroid alignment so
  // that the first hit is usually the first candidate.
  int best = 0;
  double best_dot = -2.0;
  for (int f = 0; f < faceCount(); ++f) {
    const double d = sphere_.centroids[f].dot(direction);
    if (d > best_dot) {
      best_dot = d;
      best = f;
    }
  }
  auto contains = [&](int f) {
    const auto& v = sphere_.vertices;
    const Eigen::Vector3i& t = sphere_.faces[f];
    return v[t[0]].cross(v[t[1]]).dot(direction) >= 0 && v[t[1]].cross(v[t[2]]).dot(direction) >= 0 &&
           v[t[2]].cross(v[t[0]]).dot(direction) >= 0;
  };
  if (contains(best)) return best;
  for (int f = 0; f < faceCount(); ++f)
    if (contains(f)) return f;
  return best;  // rounding on a shared edge: the nearest centre is as good
}

int ApproachSphere::file(int node, const Eigen::Vector3d& p_WG) {
  const Eigen::Vector3d d = p_WG - centre_;
  if (d.norm() > radius_) return -1;
  const int f = faceOf(d);
  if (f < 0) return -1;
  nodes_[f].push_back(node);
  ++filed_[f];
  if (node >= static_cast<int>(face_of_node_.size())) face_of_node_.resize(static_cast<std::size_t>(node) + 1, -1);
  face_of_node_[static_cast<std::size_t>(node)] = f;
  if (active_pos_[f] < 0) {
    active_pos_[f] = static_cast<int>(active_.size());
    active_.push_back(f);
  }
  return f;
}

int ApproachSphere::draw(std::mt19937_64& rng, int probes) {
  if (active_.empty()) return -1;
  std::uniform_int_distribution<std::size_t> pick_face(0, active_.size() - 1);
  int face = -1;
  for (int k = 0; k < std::max(probes, 1); ++k) {
    const int f = active_[pick_face(rng)];
    if (face < 0 || used_[f] < used_[face]) face = f;
    if (used_[face] == 0) break;
  }
  return takeNode(face, rng);
}

int ApproachSphere::drawLearned(std::mt19937_64& rng, double floor, int probes) {
  if (active_.empty()) return -1;
  if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) < floor) return draw(rng, probes);
  std::uniform_int_distribution<std::size_t> pick_face(0, active_.size() - 1);
  int face = -1;
  double best = -1.0;
  for (int k = 0; k < std::max(probes, 1); ++k) {
    const int f = active_[pick_face(rng)];
    // A Beta(a, b) draw as X / (X + Y) with X ~ Gamma(a), Y ~ Gamma(b).
    const double a = reward_[f] + 1.0, b = attempts_[f] - reward_[f] + 1.0;
    const double x = std::gamma_distribution<double>(a, 1.0)(rng), y = std::gamma_distribution<double>(b, 1.0)(rng);
    const double rate = x / (x + y);
    if (rate > best) {
      best = rate;
      face = f;
    }
  }
  return takeNode(face, rng);
}

int ApproachSphere::takeNode(int face, std::mt19937_64& rng) {
  ++used_[face];
  auto& list = nodes_[face];
  std::uniform_int_distribution<std::size_t> pick_node(0, list.size() - 1);
  const std::size_t i = pick_node(rng);
  const int node = list[i];
  list[i] = list.back();
  list.pop_back();
  if (list.empty()) {
    // Swap-remove the face from the active list.
    const int pos = active_pos_[face];
    active_[pos] = active_.back();
    active_pos_[active_[pos]] = pos;
    active_.pop_back();
    active_pos_[face] = -1;
  }
  return node;
}

void ApproachSphere::record(int face, double reward, bool success, bool blocked) {
  if (face < 0 || face >= faceCount()) return;
  ++attempts_[face];
  reward_[face] += std::clamp(reward, 0.0, 1.0);
  if (success) ++successes_[face];
  else if (blocked) ++blocked_[face];
}

int ApproachSphere::faceOfNode(int node) const {
  return node >= 0 && node < static_cast<int>(face_of_node_.size()) ? face_of_node_[node] : -1;
}

}  // namespace graspsim
