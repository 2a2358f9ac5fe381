#include "grasp/wrench_space.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

#include "core/error.h"
#include "geometry/mesh.h"

#include <libqhull_r/qhull_ra.h>  // C API; the header carries its own extern "C"

namespace graspsim {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
constexpr int kDim = 6;

// ---------------------------------------------------------------------------------------------
// qhull (reference)

// One process-wide sink for qhull's messages, so that nothing reaches stdout or stderr. stdio
// streams lock internally, so concurrent qhull runs may share it.
FILE* nullFile() {
  static FILE* const file = [] {
    FILE* f = std::fopen("/dev/null", "w");
    if (f == nullptr) f = std::tmpfile();  // a sink nobody reads
    return f;
  }();
  return file;
}

struct QhullOutcome {
  int exit_code = 0;
  double min_offset_distance = 0.0;  // min over facets of -offset: signed distance origin -> facet
  double volume = 0.0;
};

// Full 6D hull of the columns of W with "qhull QJ": every facet simplicial, input joggled by
// ~1e-11 relative, deterministic (qhull's default random seed). One qhT per call.
QhullOutcome runQhull(const WrenchSet& W, bool want_volume) {
  QhullOutcome out;
  // Column-major 6 x n storage is exactly qhull's array of n points with 6 coordinates.
  std::vector<coordT> points(W.data(), W.data() + W.size());
  FILE* sink = nullFile();
  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, sink);
  char command[] = "qhull QJ";
  out.exit_code = qh_new_qhull(qh, kDim, static_cast<int>(W.cols()), points.data(), False, command,
                               sink, sink);
  if (out.exit_code == 0) {
    // Facet planes are normal . x + offset = 0 with outward normals: -offset is the signed
    // distance from the origin to the facet (positive when the origin is inside).
    double dmin = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets { dmin = std::min(dmin, -facet->offset); }
    out.min_offset_distance = dmin;
    if (want_volume) {
      qh_getarea(qh, qh->facet_list);
      out.volume = qh->totvol;
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Cheap exact rejection: rank and a phase-1 LP.

// Smallest singular value of W (6 x n, n >= 6). epsilon <= sigma_min always: along the left
// singular vector u, sum_i (u . w_i)^2 = sigma_min^2, so max_i u . w_i <= sigma_min.
double smallestSingularValue(const WrenchSet& W) {
  const Eigen::MatrixXd Wt = W.transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Wt);  // QR-preconditioned, values only
  return svd.singularValues()(kDim - 1);
}

enum class LpVerdict { kNoPositiveCombination, kFeasible, kUndecided };

// Is there alpha > 0 (every entry) with W alpha = 0? For W of rank 6 this holds iff the columns
// positively span R^6, i.e. iff the origin is in the interior of conv(W). Substituting
// alpha = 1/n + beta asks for beta >= 0 with W beta = b := -mean(w); phase 1 of the simplex
// method (artificial variables, minimise their sum) answers it. Dantzig's rule, switching to
// Bland's rule after a run of non-improving pivots; the pivot cap returns kUndecided (the
// expanding hull then decides).
LpVerdict positiveCombinationLp(const WrenchSet& W) {
  const int n = static_cast<int>(W.cols());
  const int cols = n + kDim;  // beta, artificials; the right-hand side is kept apart
  constexpr double kPivotTol = 1e-11;
  constexpr double kCostTol = 1e-12;
  constexpr double kFeasibleTol = 1e-10;  // sum of artificials at which b counts as reached
  constexpr double kRejectTol = 1e-9;     // optimum above which the LP rejects

  // Tableau: rows = constraints, rhs >= 0 (rows negated where needed).
  Eigen::Matrix<double, kDim, Eigen::Dynamic> T(kDim, cols);
  Vec6 rhs = -W.rowwise().mean();
  T.leftCols(n) = W;
  T.rightCols(kDim).setIdentity();
  for (int r = 0; r < kDim; ++r) {
    if (rhs(r) < 0.0) {
      rhs(r) = -rhs(r);
      T.row(r).head(n) *= -1.0;
    }
  }
  std::array<int, kDim> basis;
  for (int r = 0; r < kDim; ++r) basis[r] = n + r;
  // Reduced costs of phase 1 (minimise the sum of artificials); objective = sum of rhs.
  Eigen::RowVectorXd cost = Eigen::RowVectorXd::Zero(cols);
  cost.head(n) = -T.topLeftCorner(kDim, n).colwise().sum();
  double objective = rhs.sum();
  if (objective <= kFeasibleTol) return LpVerdict::kFeasible;

  // With six rows the simplex needs few pivots (6 on OWS sets, at most 16 on 3000 test grasps).
  const int max_iterations = 64 * kDim;
  int stalled = 0;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    // Entering column: most negative reduced cost (Bland: the first negative one).
    const bool bland = stalled > 2 * kDim;
    int enter = -1;
    double best = -kCostTol;
    for (int j = 0; j < n; ++j) {
      if (cost(j) < best) {
        enter = j;
        if (bland) break;
        best = cost(j);
      }
    }
    if (enter < 0) break;  // optimal
    // Leaving row: minimum ratio, ties to the smallest basic index.
    int leave = -1;
    double ratio = std::numeric_limits<double>::infinity();
    for (int r = 0; r < kDim; ++r) {
      const double a = T(r, enter);
      if (a <= kPivotTol) continue;
      const double q = rhs(r) / a;
      if (q < ratio - 1e-15 || (q <= ratio + 1e-15 && leave >= 0 && basis[r] < basis[leave])) {
        ratio = q;
        leave = r;
      }
    }
    if (leave < 0) return LpVerdict::kUndecided;  // unbounded cannot happen in phase 1
    // Pivot on (leave, enter).
    const double pivot = T(leave, enter);
    const Eigen::RowVectorXd prow = T.row(leave) / pivot;
    const double prhs = rhs(leave) / pivot;
    const Vec6 pcol = T.col(enter);
    T.noalias() -= pcol * prow;
    T.row(leave) = prow;
    rhs -= pcol * prhs;
    rhs(leave) = prhs;
    const double ce = cost(enter);
    cost -= ce * prow;
    const double previous = objective;
    objective += ce * prhs;
    basis[leave] = enter;
    stalled = objective < previous - 1e-14 ? 0 : stalled + 1;
    if (objective <= kFeasibleTol) return LpVerdict::kFeasible;
  }
  // Recompute the objective from the rhs of basic artificials (drift-free).
  double residual = 0.0;
  for (int r = 0; r < kDim; ++r) {
    if (basis[r] >= n) residual += std::abs(rhs(r));
  }
  if (residual <= kFeasibleTol) return LpVerdict::kFeasible;
  // Only an optimum (no improving column left) proves infeasibility.
  bool optimal = true;
  for (int j = 0; j < n; ++j) optimal = optimal && cost(j) >= -kCostTol;
  return optimal && residual > kRejectTol ? LpVerdict::kNoPositiveCombination : LpVerdict::kUndecided;
}

// ---------------------------------------------------------------------------------------------
// Expanding hull (EPA-style): grows conv(S), S a subset of W, only towards the origin.

class ExpandingHull {
 public:
  enum class Outcome { kEpsilon, kOriginOutside, kFailure };

  // scale: the largest wrench norm (>= 1); distances are compared with tol = 1e-11 * scale.
  ExpandingHull(const WrenchSet& W, double scale)
      : W_(W), n_(static_cast<int>(W.cols())), scale_(scale), tol_(1e-11 * scale) {}

  // Runs to the end. On kEpsilon, *epsilon is the support value of W along the unit normal of
  // the nearest facet (an upper bound of the true epsilon, tight to ~tol).
  Outcome run(double* epsilon) {
    in_hull_.assign(n_, 0);
    facets_.reserve(1024);
    if (!initialSimplex()) return Outcome::kFailure;
    const int max_iterations = n_ + 8;
    for (int iteration = 0; iteration <= max_iterations; ++iteration) {
      // 1. Nearest live facet (most negative offset first: origin outside the partial hull).
      while (!heap_.empty() && !facets_[heap_.top().second].alive) heap_.pop();
      if (heap_.empty()) return Outcome::kFailure;
      const int f = heap_.top().second;
      const Vec6 u = facets_[f].normal;
      // 2. Support of W along its normal.
      Eigen::Index s = 0;
      const double h = (u.transpose() * W_).maxCoeff(&s);
      if (h <= kForceClosureTolerance) return Outcome::kOriginOutside;  // epsilon <= h(u) <= tol
      // 3. Nothing beyond the facet: it supports W, so it is (part of) the nearest facet of conv(W).
      if (h - facets_[f].offset <= tol_) {
        if (facets_[f].offset <= 0.0) return Outcome::kOriginOutside;  // origin on or behind it
        *epsilon = std::min(h, refinedSupport(u, facets_[f].offset));
        return Outcome::kEpsilon;
      }
      // 4. Otherwise take the furthest wrench beyond it into the hull.
      if (in_hull_[s]) return Outcome::kFailure;  // a hull vertex beyond its own hull: precision
      if (!addPoint(static_cast<int>(s), f)) return Outcome::kFailure;
    }
    return Outcome::kFailure;
  }

  int points() const { return points_; }

 private:
  struct Facet {
    std::array<int, kDim> v;   // wrench indices
    std::array<int, kDim> nb;  // neighbour across the ridge opposite v[k]
    Vec6 normal;               // outward unit normal
    double offset = 0.0;       // plane normal . x = offset; interior side < offset
    double dist = 0.0;         // signed distance of the point being added (valid when stamp matches)
    int stamp = -1;            // point insertion that last measured dist
    bool alive = true;
    std::array<int, kDim> cone{};  // visible facet: new facet built on the horizon ridge opposite v[k]
    int source = -1;             // new facet: the visible facet and slot whose ridge it cones
    int source_slot = -1;
  };

  static int slotOf(const Facet& f, int vertex) {
    for (int k = 0; k < kDim; ++k) {
      if (f.v[k] == vertex) return k;
    }
    return -1;
  }

  using HeapEntry = std::pair<double, int>;  // (offset, facet)

  Vec6 point(int i) const { return W_.col(i); }

  // Plane through six wrenches by Gaussian elimination with complete pivoting on the 5 x 6 edge
  // matrix; false if they are (numerically) affinely dependent: a facet too thin to trust.
  bool planeThrough(const std::array<int, kDim>& v, Vec6* normal) const {
    double E[kDim - 1][kDim];
    for (int k = 0; k < kDim - 1; ++k) {
      for (int j = 0; j < kDim; ++j) E[k][j] = W_(j, v[k]) - W_(j, v[kDim - 1]);
    }
    std::array<int, kDim> col = {0, 1, 2, 3, 4, 5};
    double first = 0.0;
    for (int r = 0; r < kDim - 1; ++r) {
      int pi = r, pc = r;
      double best = -1.0;
      for (int i = r; i < kDim - 1; ++i) {
        for (int c = r; c < kDim; ++c) {
          if (std::abs(E[i][c]) > best) {
            best = std::abs(E[i][c]);
            pi = i;
            pc = c;
          }
        }
      }
      if (r == 0) first = best;
      if (!(best > kSliver * first)) return false;
      if (pi != r) std::swap(E[pi], E[r]);
      if (pc != r) {
        for (int i = 0; i < kDim - 1; ++i) std::swap(E[i][pc], E[i][r]);
        std::swap(col[pc], col[r]);
      }
      for (int i = r + 1; i < kDim - 1; ++i) {
        const double factor = E[i][r] / E[r][r];
        for (int c = r; c < kDim; ++c) E[i][c] -= factor * E[r][c];
      }
    }
    // Null vector of the upper trapezoidal system, free variable (last column) = 1.
    double y[kDim];
    y[kDim - 1] = 1.0;
    for (int r = kDim - 2; r >= 0; --r) {
      double s = E[r][kDim - 1];
      for (int c = r + 1; c < kDim - 1; ++c) s += E[r][c] * y[c];
      y[r] = -s / E[r][r];
    }
    for (int c = 0; c < kDim; ++c) (*normal)(col[c]) = y[c];
    normal->normalize();
    return true;
  }

  // Sets the offset from the vertices and orients the plane away from the interior point; false
  // if the interior point lies on the plane.
  bool orient(Facet& f) const {
    double offset = 0.0;
    for (int k = 0; k < kDim; ++k) offset += f.normal.dot(point(f.v[k]));
    offset /= kDim;
    const double inside = offset - f.normal.dot(interior_);
    if (std::abs(inside) <= tol_) return false;
    if (inside < 0.0) {
      f.normal = -f.normal;
      offset = -offset;
    }
    f.offset = offset;
    return true;
  }

  // Seven affinely independent wrenches, picked greedily for a well-shaped simplex.
  bool initialSimplex() {
    std::array<int, kDim + 1> s;
    const Vec6 mean = W_.rowwise().mean();
    (W_.colwise() - mean).colwise().squaredNorm().maxCoeff(&s[0]);
    Eigen::Matrix<double, kDim, kDim> basis;  // orthonormal directions spanned so far
    auto residual = [&](int i, int k) {
      Vec6 r = point(i) - point(s[0]);
      for (int pass = 0; pass < 2; ++pass) {
        for (int j = 0; j < k; ++j) r -= basis.col(j).dot(r) * basis.col(j);
      }
      return r;
    };
    for (int k = 1; k <= kDim; ++k) {
      double best = -1.0;
      int best_i = -1;
      for (int i = 0; i < n_; ++i) {
        const double d = residual(i, k - 1).squaredNorm();
        if (d > best) {
          best = d;
          best_i = i;
        }
      }
      if (best_i < 0 || std::sqrt(best) <= 1e3 * tol_) return false;
      basis.col(k - 1) = residual(best_i, k - 1).normalized();
      s[k] = best_i;
    }
    interior_.setZero();
    for (int i : s) interior_ += point(i);
    interior_ /= kDim + 1;
    // Facet j omits s[j]; its neighbour across the ridge opposite s[k] is facet k.
    for (int j = 0; j <= kDim; ++j) {
      Facet f;
      int slot = 0;
      for (int k = 0; k <= kDim; ++k) {
        if (k == j) continue;
        f.v[slot] = s[k];
        f.nb[slot] = k;
        ++slot;
      }
      if (!planeThrough(f.v, &f.normal) || !orient(f)) return false;
      facets_.push_back(f);
      heap_.push({f.offset, j});
    }
    for (int i : s) in_hull_[i] = 1;
    points_ = kDim + 1;
    return true;
  }

  // Plane of the new facet = horizon ridge (shared by visible f and hidden g) + the new point x.
  // Every plane through the ridge is a combination of the planes of f and g; the one through x is
  // dist_f * plane_g - dist_g * plane_f (dist_f > 0 >= dist_g, so no cancellation). Checked
  // against its six vertices; recomputed from the vertices if it has drifted.
  bool conePlane(const Facet& f, const Facet& g, Facet& h) const {
    h.normal = f.dist * g.normal - g.dist * f.normal;
    const double norm = h.normal.norm();
    if (norm > 0.0) {
      h.normal /= norm;
      h.offset = (f.dist * g.offset - g.dist * f.offset) / norm;
      // x satisfies the plane by construction; the ridge vertices show any drift.
      bool ok = h.offset - h.normal.dot(interior_) > tol_;
      for (int k = 0; k < kDim - 1 && ok; ++k) {
        ok = std::abs(h.normal.dot(point(h.v[k])) - h.offset) <= kResidual * scale_;
      }
      if (ok) return true;
    }
    return planeThrough(h.v, &h.normal) && orient(h);
  }


  // Adds W_p, which lies beyond facet `seed`: removes the facets it sees, cones the horizon.
  bool addPoint(int p, int seed) {
    const Vec6 x = point(p);
    ++stamp_;
    auto measure = [&](Facet& g) {
      g.stamp = stamp_;
      g.dist = g.normal.dot(x) - g.offset;
    };
    // 1. Visible facets: flood fill from the seed over neighbours the point lies beyond.
    visible_.clear();
    measure(facets_[seed]);
    visible_.push_back(seed);
    for (std::size_t q = 0; q < visible_.size(); ++q) {
      const std::array<int, kDim> nb = facets_[visible_[q]].nb;
      for (const int gi : nb) {
        Facet& g = facets_[gi];
        if (g.stamp == stamp_) continue;
        measure(g);
        if (g.dist > tol_) visible_.push_back(gi);
      }
    }
    // 2. One new facet per horizon ridge (visible facet | hidden neighbour).
    const int first_new = static_cast<int>(facets_.size());
    for (const int fi : visible_) {
      for (int k = 0; k < kDim; ++k) {
        const int gi = facets_[fi].nb[k];
        if (facets_[gi].dist > tol_) continue;  // visible too (all neighbours were measured above)
        const int hi = static_cast<int>(facets_.size());
        Facet& h = facets_.emplace_back();  // facets_ may move: index from here on
        int slot = 0;
        for (int j = 0; j < kDim; ++j) {
          if (j != k) h.v[slot++] = facets_[fi].v[j];
        }
        h.v[kDim - 1] = p;
        h.nb.fill(-1);
        h.nb[kDim - 1] = gi;
        h.source = fi;
        h.source_slot = k;
        if (!conePlane(facets_[fi], facets_[gi], h)) return false;
        facets_[fi].cone[k] = hi;
        // Point the hidden neighbour's slot at the new facet.
        Facet& g = facets_[gi];
        int back = -1;
        for (int j = 0; j < kDim; ++j) {
          if (g.nb[j] == fi) back = j;
        }
        if (back < 0) return false;
        g.nb[back] = hi;
      }
    }
    // 3. Link the new facets to each other across their sub-ridges. The neighbour of new facet h
    // (from horizon ridge R of visible facet f) across S + p, S = R minus vertex a, comes from the
    // next horizon ridge around S: rotate around S through visible facets until the next one is
    // hidden.
    for (int hi = first_new; hi < static_cast<int>(facets_.size()); ++hi) {
      for (int i = 0; i < kDim - 1; ++i) {
        int cur = facets_[hi].source;
        int a = facets_[hi].v[i];                            // leaves S: we cross the ridge opposite it
        int b = facets_[cur].v[facets_[hi].source_slot];     // the other vertex of cur outside S
        int found = -1;
        for (int step = 0; step < kMaxRotation && found < 0; ++step) {
          const int sa = slotOf(facets_[cur], a);
          if (sa < 0) return false;
          const int next = facets_[cur].nb[sa];
          if (facets_[next].stamp != stamp_ || !(facets_[next].dist > tol_)) {
            found = facets_[cur].cone[sa];  // (cur, sa) is a horizon ridge
            break;
          }
          // next = S + b + c, c opposite the ridge shared with cur; continue across next minus b.
          int c = -1;
          for (int j = 0; j < kDim; ++j) {
            if (facets_[next].nb[j] == cur) c = facets_[next].v[j];
          }
          if (c < 0) return false;
          cur = next;
          a = b;
          b = c;
        }
        if (found < 0 || found == hi) return false;
        facets_[hi].nb[i] = found;
      }
    }
    // 4. Retire the visible facets, queue the new ones.
    for (const int fi : visible_) facets_[fi].alive = false;
    for (int hi = first_new; hi < static_cast<int>(facets_.size()); ++hi) heap_.push({facets_[hi].offset, hi});
    in_hull_[p] = 1;
    ++points_;
    return true;
  }

  // Support value along the plane fitted to every wrench within 1e-9 of the facet plane (all
  // points of the true, possibly non-simplicial facet): sharper than the simplex normal when that
  // simplex is thin. Returns +inf when the fit is not a clean 5-flat.
  double refinedSupport(const Vec6& u, double offset) const {
    const Eigen::RowVectorXd d = u.transpose() * W_;
    std::vector<int> active;
    for (int i = 0; i < n_; ++i) {
      if (d(i) >= offset - 1e-9 * scale_) active.push_back(i);
    }
    const double inf = std::numeric_limits<double>::infinity();
    if (static_cast<int>(active.size()) < kDim) return inf;
    Vec6 centre = Vec6::Zero();
    for (int i : active) centre += point(i);
    centre /= static_cast<double>(active.size());
    Eigen::MatrixXd B(active.size(), kDim);
    for (std::size_t r = 0; r < active.size(); ++r) {
      B.row(static_cast<Eigen::Index>(r)) = (point(active[r]) - centre).transpose();
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullV);
    const auto& sv = svd.singularValues();
    if (!(sv(kDim - 2) > 1e-6 * sv(0)) || sv(kDim - 1) > 1e-9 * scale_) return inf;
    Vec6 v = svd.matrixV().col(kDim - 1);
    if (v.dot(u) < 0.0) v = -v;
    return (v.transpose() * W_).maxCoeff();
  }

  static constexpr double kSliver = 1e-10;    // smallest/largest elimination pivot below this: too thin
  static constexpr double kResidual = 1e-13;  // vertex-to-plane residual accepted from conePlane (x scale)
  static constexpr int kMaxRotation = 4096;  // steps allowed when rotating around a sub-ridge

  const WrenchSet& W_;
  const int n_;
  const double scale_;
  const double tol_;  // visibility, termination and orientation tolerance
  Vec6 interior_ = Vec6::Zero();
  std::vector<Facet> facets_;
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>> heap_;
  std::vector<char> in_hull_;
  std::vector<int> visible_;
  int stamp_ = 0;
  int points_ = 0;
};

// ---------------------------------------------------------------------------------------------

GwsResult qhullResult(const WrenchSet& W, bool want_volume, GwsResult r) {
  const QhullOutcome q = runQhull(W, want_volume);
  r.path = GwsPath::kQhull;
  if (q.exit_code != 0) {
    r.status = GwsStatus::kPrecisionFailure;
    if (want_volume) r.volume = 0.0;
    return r;
  }
  if (want_volume) r.volume = q.volume;
  if (q.min_offset_distance > kForceClosureTolerance) {
    r.status = GwsStatus::kForceClosure;
    r.force_closure = true;
    r.epsilon = q.min_offset_distance;
  } else {
    r.status = GwsStatus::kOriginOutside;
  }
  return r;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

void validateFrictionPyramid(const FrictionPyramid& pyramid) {
  if (!std::isfinite(pyramid.mu) || pyramid.mu < 0.0) {
    throw Error("friction", "mu must be a finite number >= 0, got " + std::to_string(pyramid.mu));
  }
  if (pyramid.sides < 3 || pyramid.sides > 1024) {
    throw Error("friction", "pyramid sides must be in [3, 1024], got " + std::to_string(pyramid.sides));
  }
}

void validateObjectFrame(const ObjectFrame& frame) {
  if (!frame.com.allFinite()) throw Error("object frame", "centre of mass is not finite");
  if (!std::isfinite(frame.length) || frame.length <= 0.0) {
    throw Error("object frame", "length must be a finite number > 0, got " + std::to_string(frame.length));
  }
}

double objectLength(const TriangleMesh& mesh, const Eigen::Vector3d& com) {
  // Only vertices used by a triangle count.
  double r2 = 0.0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) r2 = std::max(r2, (mesh.vertices[t[k]] - com).squaredNorm());
  return std::sqrt(r2);
}

ObjectFrame objectFrameFromMesh(const TriangleMesh& mesh) {
  if (mesh.empty()) throw Error("mesh", "has no triangles");
  ObjectFrame frame;
  frame.com = mesh.solidCentroid();
  frame.length = objectLength(mesh, frame.com);
  if (!frame.com.allFinite() || !std::isfinite(frame.length) || frame.length <= 0.0) {
    throw Error("mesh", "degenerate: no vertex away from its centroid");
  }
  return frame;
}

bool isValidContact(const Contact& c) {
  return c.p.allFinite() && c.n.allFinite() && c.t.allFinite() && c.n.norm() > 0.0;
}

Eigen::Matrix3Xd pyramidEdges(const Contact& c, const FrictionPyramid& pyramid) {
  const Eigen::Vector3d n = c.n.normalized();
  if (pyramid.mu == 0.0) return -n;
  // Tangent basis (t1, t2, n) right-handed; t1 from the reference tangent when usable.
  Eigen::Vector3d t1 = c.t - c.t.dot(n) * n;
  if (!(t1.norm() > 1e-9 * std::max(1.0, c.t.norm()))) t1 = n.unitOrthogonal();
  t1.normalize();
  const Eigen::Vector3d t2 = n.cross(t1);
  Eigen::Matrix3Xd edges(3, pyramid.sides);
  for (int k = 0; k < pyramid.sides; ++k) {
    const double theta = 2.0 * std::numbers::pi * k / pyramid.sides;
    edges.col(k) = -n + pyramid.mu * (std::cos(theta) * t1 + std::sin(theta) * t2);
  }
  return edges;
}

WrenchSet contactWrenches(const std::vector<Contact>& contacts, const ObjectFrame& frame,
                          const FrictionPyramid& pyramid) {
  validateFrictionPyramid(pyramid);
  validateObjectFrame(frame);
  const int per_contact = pyramid.mu == 0.0 ? 1 : pyramid.sides;
  WrenchSet W(6, static_cast<Eigen::Index>(contacts.size()) * per_contact);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    if (!isValidContact(c)) {
      throw Error("contact " + std::to_string(i), "non-finite value or zero-length normal");
    }
    // Lever arm in units of lambda: torque / lambda = ((p - com) / lambda) x f.
    const Eigen::Vector3d r = (c.p - frame.com) / frame.length;
    const Eigen::Matrix3Xd edges = pyramidEdges(c, pyramid);
    for (int k = 0; k < per_contact; ++k) {
      const Eigen::Index col = static_cast<Eigen::Index>(i) * per_contact + k;
      W.col(col).head<3>() = edges.col(k);
      W.col(col).tail<3>() = r.cross(Eigen::Vector3d(edges.col(k)));
    }
  }
  return W;
}

const char* toString(GwsStatus status) {
  switch (status) {
    case GwsStatus::kForceClosure: return "force_closure";
    case GwsStatus::kTooFew: return "too_few";
    case GwsStatus::kInvalidInput: return "invalid_input";
    case GwsStatus::kRankDeficient: return "rank_deficient";
    case GwsStatus::kOriginOutside: return "origin_outside";
    case GwsStatus::kPrecisionFailure: return "precision_failure";
  }
  return "unknown";
}

GwsResult evaluateWrenches(const WrenchSet& W, const GwsOptions& options) {
  GwsResult r;
  r.num_wrenches = static_cast<int>(W.cols());
  if (options.compute_volume) r.volume = 0.0;
  // 1. Input checks: a 6D hull needs 7 points; nothing non-finite may reach qhull.
  if (!W.allFinite()) {
    r.status = GwsStatus::kInvalidInput;
    return r;
  }
  if (W.cols() < kDim + 1) {
    r.status = GwsStatus::kTooFew;
    return r;
  }
  // 2. Reference path: qhull alone decides.
  if (options.method == HullMethod::kQhull) return qhullResult(W, options.compute_volume, r);

  // 3. Rank: sigma_min <= tolerance implies epsilon <= tolerance (flat hull).
  if (smallestSingularValue(W) <= kForceClosureTolerance) {
    r.status = GwsStatus::kRankDeficient;
    r.path = GwsPath::kRank;
    return r;
  }
  // 4. LP: no strictly positive combination summing to zero -> origin not inside.
  if (positiveCombinationLp(W) == LpVerdict::kNoPositiveCombination) {
    r.status = GwsStatus::kOriginOutside;
    r.path = GwsPath::kLinearProgram;
    if (options.compute_volume) r.volume = runQhull(W, true).volume;
    return r;
  }
  // 5. Expanding hull towards the origin; qhull if it meets a numerical inconsistency.
  const double scale = std::max(1.0, W.colwise().norm().maxCoeff());
  ExpandingHull hull(W, scale);
  double epsilon = 0.0;
  const ExpandingHull::Outcome outcome = hull.run(&epsilon);
  r.hull_points = hull.points();
  if (outcome == ExpandingHull::Outcome::kFailure) {
    r = qhullResult(W, options.compute_volume, r);
    r.fell_back = true;
    return r;
  }
  r.path = GwsPath::kExpandingHull;
  if (outcome == ExpandingHull::Outcome::kEpsilon && epsilon > kForceClosureTolerance) {
    r.status = GwsStatus::kForceClosure;
    r.force_closure = true;
    r.epsilon = epsilon;
  } else {
    r.status = GwsStatus::kOriginOutside;
  }
  if (options.compute_volume) {
    const QhullOutcome q = runQhull(W, true);
    r.volume = q.exit_code == 0 ? q.volume : 0.0;
  }
  return r;
}

GwsResult evaluateGrasp(const std::vector<Contact>& contacts, const ObjectFrame& frame,
                        const FrictionPyramid& pyramid, const GwsOptions& options) {
  validateFrictionPyramid(pyramid);
  validateObjectFrame(frame);
  GwsResult r;
  if (options.compute_volume) r.volume = 0.0;
  for (const Contact& c : contacts) {
    if (!isValidContact(c)) {
      r.status = GwsStatus::kInvalidInput;
      return r;
    }
  }
  if (contacts.size() < 2) {
    r.status = GwsStatus::kTooFew;
    r.num_wrenches = static_cast<int>(contacts.size()) * (pyramid.mu == 0.0 ? 1 : pyramid.sides);
    return r;
  }
  return evaluateWrenches(contactWrenches(contacts, frame, pyramid), options);
}

}  // namespace graspsim
