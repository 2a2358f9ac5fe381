// Grasp wrench space, force closure, epsilon, OWS and rho: relations, not snapshots.
// Every input is built in code (meshes included) from fixed seeds; random numbers come from raw
// std::mt19937_64 output (fully specified by the standard), never from std::*_distribution.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

#include "core/error.h"
#include "geometry/mesh.h"
#include "grasp/object_wrench_space.h"
#include "grasp/wrench_space.h"

#include "test_util.h"

namespace graspsim {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

using test::randomUnit;
using test::uniform;
using test::uniform01;

Eigen::Isometry3d randomPose(std::mt19937_64& rng) {
  const Eigen::Vector3d axis = randomUnit(rng);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(uniform(rng, 0.0, 3.0), axis).toRotationMatrix();
  X.translation() = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  return X;
}

/// Contact on a sphere of radius r about the origin, outward normal, explicit pyramid azimuth.
Contact sphereContact(const Eigen::Vector3d& direction, double r) {
  const Eigen::Vector3d n = direction.normalized();
  return {r * n, n, n.unitOrthogonal()};
}

/// Random contact on the surface of the box [-h, h] (optionally snapped to a coarse grid, which
/// makes many wrenches coplanar).
Contact boxContact(std::mt19937_64& rng, const Eigen::Vector3d& h, bool grid) {
  const int face = static_cast<int>(rng() % 6);
  const int axis = face / 2;
  const double sign = face % 2 ? 1.0 : -1.0;
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) {
    double v = uniform(rng, -1, 1);
    if (grid) v = std::round(2.0 * v) / 2.0;
    p[k] = v * h[k];
  }
  p[axis] = sign * h[axis];
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = sign;
  return {p, n, Eigen::Vector3d::Zero()};
}

/// Icosphere of radius r: 20 * 4^subdivisions triangles, CCW from outside.
TriangleMesh icosphere(double r, int subdivisions) {
  TriangleMesh m;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double v[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : v) m.vertices.push_back(Eigen::Vector3d(p[0], p[1], p[2]).normalized());
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (const auto& q : f) m.triangles.emplace_back(q[0], q[1], q[2]);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      const int id = static_cast<int>(m.vertices.size()) - 1;
      middle[key] = id;
      return id;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const auto& tr : m.triangles) {
      const int a = mid(tr[0], tr[1]), b = mid(tr[1], tr[2]), c = mid(tr[2], tr[0]);
      finer.emplace_back(tr[0], a, c);
      finer.emplace_back(tr[1], b, a);
      finer.emplace_back(tr[2], c, b);
      finer.emplace_back(a, b, c);
    }
    m.triangles = finer;
  }
  for (auto& p : m.vertices) p *= r;
  return m;
}

/// Box [-h, h], 12 triangles, CCW from outside.
TriangleMesh boxMesh(const Eigen::Vector3d& h) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  }
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& q : f) m.triangles.emplace_back(q[0], q[1], q[2]);
  return m;
}

/// Ellipsoid with semi-axes h (an icosphere stretched), 1280 triangles.
TriangleMesh ellipsoid(const Eigen::Vector3d& h) {
  TriangleMesh m = icosphere(1.0, 3);
  for (auto& v : m.vertices) v = v.cwiseProduct(h);
  return m;
}

/// Five contacts on the ellipsoid surface, spread around it (a force-closure grasp for mu >= 0.3).
std::vector<Contact> fiveContactGrasp(const Eigen::Vector3d& h) {
  const Eigen::Vector3d dirs[5] = {{1, 0.2, 0.1}, {-1, 0.3, -0.2}, {0.1, 1, 0.3}, {-0.2, -0.6, 1}, {0.3, -0.8, -0.9}};
  std::vector<Contact> cs;
  for (const auto& d : dirs) {
    // Point on the ellipsoid along d; outward normal = gradient of sum (x_i / h_i)^2.
    const Eigen::Vector3d u = d.cwiseQuotient(h);
    const Eigen::Vector3d p = d / u.norm();
    const Eigen::Vector3d n = p.cwiseQuotient(h.cwiseProduct(h)).normalized();
    cs.push_back({p, n, n.unitOrthogonal()});
  }
  return cs;
}

GwsOptions qhullOptions() {
  GwsOptions o;
  o.method = HullMethod::kQhull;
  return o;
}

// ---------------------------------------------------------------------------------------------
// Force closure

TEST(WrenchSpaceTest, TwoContactsAreNeverForceClosure) {
  std::mt19937_64 rng(11);
  const ObjectFrame frame{Eigen::Vector3d::Zero(), 0.05};
  for (int trial = 0; trial < 40; ++trial) {
    // Antipodal pairs (the best two point contacts can do) and random pairs.
    const Eigen::Vector3d d = randomUnit(rng);
    const Eigen::Vector3d e = trial % 2 ? -d : randomUnit(rng);
    const std::vector<Contact> pair = {sphereContact(d, 0.05), sphereContact(e, 0.05)};
    for (const double mu : {0.0, 0.5, 1.5}) {
      for (const GwsOptions& options : {GwsOptions{}, qhullOptions()}) {
        const GwsResult r = evaluateGrasp(pair, frame, {mu, 8}, options);
        EXPECT_FALSE(r.force_closure) << "trial " << trial << " mu " << mu;
        EXPECT_EQ(r.epsilon, 0.0);
      }
    }
  }
}

TEST(WrenchSpaceTest, SpreadContactsOnASphereAreForceClosureAndEpsilonRisesWithMu) {
  // Four contacts at the corners of a regular tetrahedron on a 5 cm sphere.
  const std::vector<Contact> grasp = {sphereContact({1, 1, 1}, 0.05), sphereContact({1, -1, -1}, 0.05),
                                      sphereContact({-1, 1, -1}, 0.05), sphereContact({-1, -1, 1}, 0.05)};
  const ObjectFrame frame{Eigen::Vector3d::Zero(), 0.05};
  double previous = 0.0;
  for (const double mu : {0.1, 0.2, 0.35, 0.5, 0.8, 1.2}) {
    const GwsResult r = evaluateGrasp(grasp, frame, {mu, 8});
    EXPECT_TRUE(r.force_closure) << "mu " << mu;
    EXPECT_GT(r.epsilon, previous * (1.0 + 1e-6)) << "mu " << mu;
    previous = r.epsilon;
  }
  // Without friction the normals all pass through the centre: no torque, no force closure.
  EXPECT_FALSE(evaluateGrasp(grasp, frame, {0.0, 8}).force_closure);
}

TEST(WrenchSpaceTest, NonForceClosureIsRejectedBeforeAnyHull) {
  const ObjectFrame frame{Eigen::Vector3d::Zero(), 0.05};
  // All five normals at least 45 deg above the equator and mu = 0.5 (cone half-angle 26.6 deg):
  // every contact force points down, so no combination pushes up: origin outside.
  const std::vector<Contact> one_side = {sphereContact({0, 0, 1}, 0.05), sphereContact({1, 0, 1}, 0.05),
                                         sphereContact({-1, 0, 1}, 0.05), sphereContact({0, 1, 1}, 0.05),
                                         sphereContact({0, -1, 1.2}, 0.05)};
  const GwsResult lp = evaluateGrasp(one_side, frame, {0.5, 8});
  EXPECT_EQ(lp.status, GwsStatus::kOriginOutside);
  EXPECT_EQ(lp.path, GwsPath::kLinearProgram);
  const std::vector<Contact> pair = {sphereContact({0, 0, 1}, 0.05), sphereContact({0, 0, -1}, 0.05)};
  const GwsResult rank = evaluateGrasp(pair, frame, {0.5, 8});
  EXPECT_EQ(rank.status, GwsStatus::kRankDeficient);
  EXPECT_EQ(rank.path, GwsPath::kRank);
  EXPECT_EQ(evaluateGrasp(one_side, frame, {0.5, 8}, qhullOptions()).force_closure, false);
}

// ---------------------------------------------------------------------------------------------
// Invariances and monotonicity

TEST(WrenchSpaceTest, RigidTransformLeavesEpsilonUnchanged) {
  const Eigen::Vector3d h(0.06, 0.035, 0.025);
  const std::vector<Contact> grasp = fiveContactGrasp(h);
  const ObjectFrame frame = objectFrameFromMesh(ellipsoid(h));
  const GwsResult base = evaluateGrasp(grasp, frame, {0.5, 8});
  ASSERT_TRUE(base.force_closure);
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 8; ++trial) {
    // Move the object (its CoM) and the contacts (points, normals, pyramid azimuths) together.
    const Eigen::Isometry3d X = randomPose(rng);
    std::vector<Contact> moved;
    for (const Contact& c : grasp) moved.push_back({X * c.p, X.linear() * c.n, X.linear() * c.t});
    const ObjectFrame moved_frame{X * frame.com, frame.length};
    const GwsResult r = evaluateGrasp(moved, moved_frame, {0.5, 8});
    EXPECT_TRUE(r.force_closure);
    EXPECT_NEAR(r.epsilon, base.epsilon, 1e-12) << "trial " << trial;
  }
}

TEST(WrenchSpaceTest, ScalingObjectContactsAndLengthLeavesQualityUnchanged) {
  const Eigen::Vector3d h(0.06, 0.035, 0.025);
  const TriangleMesh mesh = ellipsoid(h);
  const std::vector<Contact> grasp = fiveContactGrasp(h);
  OwsOptions ows;
  ows.samples = 300;
  const ObjectFrame frame = objectFrameFromMesh(mesh);
  const double rho = graspQuality(evaluateGrasp(grasp, frame, ows.pyramid).epsilon,
                                  computeObjectWrenchSpace(mesh, frame, ows).epsilon);
  ASSERT_GT(rho, 0.0);
  for (const double k : {0.01, 3.7, 250.0}) {
    TriangleMesh scaled_mesh = mesh;
    for (auto& v : scaled_mesh.vertices) v *= k;
    std::vector<Contact> scaled;
    for (const Contact& c : grasp) scaled.push_back({k * c.p, c.n, c.t});
    const ObjectFrame scaled_frame = objectFrameFromMesh(scaled_mesh);  // lambda scales with the mesh
    EXPECT_NEAR(scaled_frame.length, k * frame.length, 1e-12 * k);
    const double scaled_rho = graspQuality(evaluateGrasp(scaled, scaled_frame, ows.pyramid).epsilon,
                                           computeObjectWrenchSpace(scaled_mesh, scaled_frame, ows).epsilon);
    EXPECT_NEAR(scaled_rho, rho, 1e-9 * rho) << "scale " << k;
  }
}

TEST(WrenchSpaceTest, AddingAContactNeverLowersEpsilonOrVolume) {
  std::mt19937_64 rng(7);
  const ObjectFrame frame{Eigen::Vector3d::Zero(), 0.05};
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Contact> grasp;
    double previous_epsilon = 0.0, previous_volume = 0.0;
    GwsOptions options;
    options.compute_volume = true;
    for (int k = 0; k < 9; ++k) {
      grasp.push_back(sphereContact(randomUnit(rng), 0.05));
      const GwsResult r = evaluateGrasp(grasp, frame, {0.4, 6}, options);
      EXPECT_GE(r.epsilon, previous_epsilon - 1e-12) << "trial " << trial << " contacts " << k + 1;
      EXPECT_GE(*r.volume, previous_volume * (1.0 - 1e-6)) << "trial " << trial << " contacts " << k + 1;
      previous_epsilon = r.epsilon;
      previous_volume = *r.volume;
    }
    EXPECT_GT(previous_epsilon, 0.0) << "nine spread contacts with friction should hold";
  }
}

TEST(WrenchSpaceTest, ContactOrderDoesNotMatter) {
  const Eigen::Vector3d h(0.06, 0.035, 0.025);
  std::vector<Contact> grasp = fiveContactGrasp(h);
  const ObjectFrame frame = objectFrameFromMesh(ellipsoid(h));
  const double reference = evaluateGrasp(grasp, frame, {0.5, 8}).epsilon;
  ASSERT_GT(reference, 0.0);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    for (std::size_t i = grasp.size() - 1; i > 0; --i) std::swap(grasp[i], grasp[rng() % (i + 1)]);
    EXPECT_NEAR(evaluateGrasp(grasp, frame, {0.5, 8}).epsilon, reference, 1e-12);
    EXPECT_NEAR(evaluateGrasp(grasp, frame, {0.5, 8}, qhullOptions()).epsilon, reference, 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------
// A hand-worked epsilon

TEST(WrenchSpaceTest, HandWorkedCubeEpsilon) {
  // Cube [-a, a]^3, com at the origin, lambda = L, twelve frictionless contacts (mu = 0: one
  // wrench w = (-n, (c x -n) / L) each), two per face at offset s from the face centre:
  //   faces +-x at (+-a, 0, +-s):  c x f = (0, -+z, 0)  ->  (f_x, tau_y) in {+-1} x {+-t},
  //   faces +-y at (+-s, +-a, 0):  c x f = (0, 0, -+x)  ->  (f_y, tau_z) in {+-1} x {+-t},
  //   faces +-z at (0, +-s, +-a):  c x f = (-+y, 0, 0)  ->  (f_z, tau_x) in {+-1} x {+-t},
  // with t = s / L (all four sign pairs occur on each face pair). So W is three rectangles
  // R_k = {+-1} x {+-t} lying in three mutually orthogonal coordinate planes. Their hull is the
  // free sum R_1 (+) R_2 (+) R_3, whose polar is the product of the polars: every facet is
  // conv(e_1, e_2, e_3) for edges e_k of R_k, with plane sum_k (u_k / d_k) . x_k = 1 (u_k, d_k:
  // unit normal and distance of edge e_k) at distance 1 / sqrt(sum_k 1 / d_k^2) from the origin.
  // A rectangle's edges lie at distance 1 (force sides) and t (torque sides); for t < 1 the
  // nearest facet takes the torque side of all three: epsilon = t / sqrt(3) = s / (sqrt(3) L).
  const double a = 0.05, s = 0.02, L = 0.05;
  std::vector<Contact> cs;
  for (const double sign : {1.0, -1.0}) {
    for (const double off : {s, -s}) {
      cs.push_back({{sign * a, 0, off}, {sign, 0, 0}, Eigen::Vector3d::Zero()});
      cs.push_back({{off, sign * a, 0}, {0, sign, 0}, Eigen::Vector3d::Zero()});
      cs.push_back({{0, off, sign * a}, {0, 0, sign}, Eigen::Vector3d::Zero()});
    }
  }
  const double expected = s / (std::sqrt(3.0) * L);  // 0.23094
  const ObjectFrame frame{Eigen::Vector3d::Zero(), L};
  const GwsResult fast = evaluateGrasp(cs, frame, {0.0, 8});
  const GwsResult ref = evaluateGrasp(cs, frame, {0.0, 8}, qhullOptions());
  EXPECT_TRUE(fast.force_closure);
  EXPECT_NEAR(fast.epsilon, expected, 0.01 * expected);
  EXPECT_NEAR(ref.epsilon, expected, 0.01 * expected);
  // Friction can only enlarge each contact's force set: epsilon does not drop.
  EXPECT_GE(evaluateGrasp(cs, frame, {0.3, 8}).epsilon, fast.epsilon - 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Object wrench space

TEST(ObjectWrenchSpaceTest, EpsilonPrimeConvergesAsNGrows) {
  const TriangleMesh mesh = ellipsoid({0.08, 0.03, 0.02});
  const ObjectFrame frame = objectFrameFromMesh(mesh);
  auto epsilon = [&](int n, std::uint64_t seed) {
    OwsOptions o;
    o.samples = n;
    o.seed = seed;
    const OwsResult r = computeObjectWrenchSpace(mesh, frame, o);
    EXPECT_EQ(r.status, GwsStatus::kForceClosure);
    return r.epsilon;
  };
  const double limit = epsilon(6400, 99);
  double previous_error = std::numeric_limits<double>::infinity();
  double previous_spread = std::numeric_limits<double>::infinity();
  for (const int n : {50, 200, 800}) {
    double lo = 1e9, hi = 0.0, sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const double e = epsilon(n, seed);
      lo = std::min(lo, e);
      hi = std::max(hi, e);
      sum += e;
    }
    const double error = std::abs(sum / 3.0 - limit);
    EXPECT_LT(error, previous_error) << "N " << n;
    EXPECT_LT(hi - lo, previous_spread) << "N " << n;
    previous_error = error;
    previous_spread = hi - lo;
  }
  EXPECT_LT(previous_error, 0.05 * limit);
}

TEST(ObjectWrenchSpaceTest, QualityIsEpsilonOverEpsilonPrime) {
  const Eigen::Vector3d h(0.06, 0.035, 0.025);
  const TriangleMesh mesh = ellipsoid(h);
  const ObjectFrame frame = objectFrameFromMesh(mesh);
  OwsOptions o;
  o.samples = 200;
  const double eps_ows = computeObjectWrenchSpace(mesh, frame, o).epsilon;
  const double eps = evaluateGrasp(fiveContactGrasp(h), frame, o.pyramid).epsilon;
  ASSERT_GT(eps_ows, 0.0);
  EXPECT_DOUBLE_EQ(graspQuality(eps, eps_ows), eps / eps_ows);
  EXPECT_EQ(graspQuality(0.0, eps_ows), 0.0);
  EXPECT_EQ(graspQuality(eps, 0.0), 0.0);
}

TEST(ObjectWrenchSpaceTest, CacheComputesEachKeyOnceAcrossThreads) {
  const TriangleMesh mesh = boxMesh({0.05, 0.03, 0.02});
  const ObjectFrame frame = objectFrameFromMesh(mesh);
  OwsOptions o;
  o.samples = 300;
  OwsCache cache;
  std::vector<double> results(4, -1.0);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) threads.emplace_back([&, i] { results[i] = cache.get(mesh, frame, o).epsilon; });
  for (auto& t : threads) t.join();
  EXPECT_EQ(cache.computations(), 1);
  EXPECT_EQ(cache.size(), 1u);
  for (const double r : results) EXPECT_EQ(r, results[0]);
  EXPECT_EQ(results[0], computeObjectWrenchSpace(mesh, frame, o).epsilon);
  // Any key field changes the entry.
  o.seed += 1;
  cache.get(mesh, frame, o);
  o.pyramid.mu = 0.3;
  cache.get(mesh, frame, o);
  ObjectFrame moved = frame;
  moved.length *= 2.0;
  cache.get(mesh, moved, o);
  cache.get(mesh, moved, o);
  EXPECT_EQ(cache.computations(), 4);
  // Bad options throw and leave nothing behind.
  o.samples = 0;
  EXPECT_THROW(cache.get(mesh, frame, o), Error);
  EXPECT_EQ(cache.size(), 4u);
}

// ---------------------------------------------------------------------------------------------
// Degenerate input

TEST(WrenchSpaceTest, DegenerateInputGivesZeroEpsilonAndNoOutput) {
  const ObjectFrame frame{Eigen::Vector3d::Zero(), 0.05};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* name;
    std::vector<Contact> contacts;
    double mu = 0.5;
  };
  std::vector<Case> cases;
  cases.push_back({"no contact", {}});
  cases.push_back({"one contact", {sphereContact({0, 0, 1}, 0.05)}});
  cases.push_back({"two contacts", {sphereContact({0, 0, 1}, 0.05), sphereContact({0, 0, -1}, 0.05)}});
  {
    // Coplanar: points in z = 0, normals in the plane, frictionless -> wrenches span (f_x, f_y, tau_z).
    std::vector<Contact> cs;
    for (int k = 0; k < 10; ++k) {
      const double phi = 2.0 * 3.14159265358979 * k / 10.0;
      const Eigen::Vector3d n(std::cos(phi), std::sin(phi), 0.0);
      cs.push_back({0.05 * n + Eigen::Vector3d(0.0, 0.01 * (k % 3), 0.0), n, Eigen::Vector3d::Zero()});
    }
    cases.push_back({"coplanar", cs, 0.0});
  }
  {
    // Collinear: contacts on the x axis pushing along it, with friction (rank 3 at most).
    std::vector<Contact> cs;
    for (int k = 0; k < 6; ++k) {
      const double sign = k % 2 ? 1.0 : -1.0;
      cs.push_back({{sign * 0.05, 0, 0}, {sign, 0, 0}, Eigen::Vector3d::Zero()});
    }
    cases.push_back({"collinear", cs});
  }
  {
    std::vector<Contact> cs = {sphereContact({1, 1, 1}, 0.05), sphereContact({1, -1, -1}, 0.05),
                               sphereContact({-1, 1, -1}, 0.05), sphereContact({-1, -1, 1}, 0.05)};
    cs[2].n.y() = nan;
    cases.push_back({"nan normal", cs});
    cs[2].n = Eigen::Vector3d::Zero();
    cases.push_back({"zero normal", cs});
    cs[2] = sphereContact({-1, 1, -1}, 0.05);
    cs[1].p.x() = nan;
    cases.push_back({"nan point", cs});
  }
  for (const auto& [name, contacts, mu] : cases) {
    for (const HullMethod method : {HullMethod::kFast, HullMethod::kQhull}) {
      GwsOptions options;
      options.method = method;
      options.compute_volume = true;
      std::fflush(stdout);
      testing::internal::CaptureStdout();
      testing::internal::CaptureStderr();
      const GwsResult r = evaluateGrasp(contacts, frame, {mu, 8}, options);
      std::fflush(stdout);
      std::fflush(stderr);
      const std::string out = testing::internal::GetCapturedStdout();
      const std::string err = testing::internal::GetCapturedStderr();
      EXPECT_FALSE(r.force_closure) << name;
      EXPECT_EQ(r.epsilon, 0.0) << name;
      EXPECT_TRUE(out.empty() && err.empty()) << name << ": printed '" << out << err << "'";
    }
  }
  // Wrench sets handed over directly: empty, and with a NaN column.
  EXPECT_EQ(evaluateWrenches(WrenchSet(6, 0)).status, GwsStatus::kTooFew);
  WrenchSet W = WrenchSet::Identity(6, 12);
  W.rightCols(6) = -Eigen::Matrix<double, 6, 6>::Identity();
  EXPECT_TRUE(evaluateWrenches(W).force_closure);  // the cross-polytope: epsilon = 1 / sqrt(6)
  EXPECT_NEAR(evaluateWrenches(W).epsilon, 1.0 / std::sqrt(6.0), 1e-12);
  W(3, 4) = nan;
  EXPECT_EQ(evaluateWrenches(W).status, GwsStatus::kInvalidInput);
}

TEST(WrenchSpaceTest, BadParametersThrow) {
  const std::vector<Contact> grasp = fiveContactGrasp({0.06, 0.035, 0.025});
  const ObjectFrame frame{Eigen::Vector3d::Zero(), 0.05};
  EXPECT_THROW(evaluateGrasp(grasp, frame, {-0.1, 8}), Error);
  EXPECT_THROW(evaluateGrasp(grasp, frame, {0.5, 2}), Error);
  EXPECT_THROW(evaluateGrasp(grasp, {Eigen::Vector3d::Zero(), 0.0}, {0.5, 8}), Error);
  EXPECT_THROW(evaluateGrasp(grasp, {Eigen::Vector3d::Constant(std::nan("")), 0.05}, {0.5, 8}), Error);
  EXPECT_THROW(objectFrameFromMesh(TriangleMesh{}), Error);
}

TEST(WrenchSpaceTest, PyramidFollowsMu) {
  // Every edge has unit normal component and rim radius mu: half-angle atan(mu).
  const Contact c{{0, 0, 0.05}, {0, 0, 2.0}, Eigen::Vector3d::Zero()};
  for (const double mu : {0.1, 0.35, 1.0}) {
    const Eigen::Matrix3Xd edges = pyramidEdges(c, {mu, 8});
    ASSERT_EQ(edges.cols(), 8);
    for (int k = 0; k < 8; ++k) {
      EXPECT_NEAR(edges(2, k), -1.0, 1e-15);
      EXPECT_NEAR(edges.col(k).head<2>().norm(), mu, 1e-15);
    }
  }
  EXPECT_EQ(pyramidEdges(c, {0.0, 8}).cols(), 1);
}

// ---------------------------------------------------------------------------------------------
// Fast path against the qhull reference

TEST(WrenchSpaceTest, FastPathAgreesWithQhullOnACorpus) {
  std::mt19937_64 rng(2024);
  const double mus[] = {0.0, 0.2, 0.5, 1.0};
  const int sides[] = {4, 6, 8};
  int force_closure = 0, fell_back = 0;
  const int kCases = 320;
  for (int trial = 0; trial < kCases; ++trial) {
    const int kind = trial % 4;
    const double mu = mus[rng() % 4];
    const int m = sides[rng() % 3];
    const int count = 2 + static_cast<int>(rng() % 8) + (mu == 0.0 ? 6 : 0);
    std::vector<Contact> cs;
    ObjectFrame frame{Eigen::Vector3d::Zero(), 0.05};
    for (int i = 0; i < count; ++i) {
      switch (kind) {
        case 0:  // random on a sphere
          cs.push_back(sphereContact(randomUnit(rng), 0.05));
          break;
        case 1:  // random on a box face
          cs.push_back(boxContact(rng, {0.05, 0.03, 0.02}, false));
          frame.length = std::sqrt(0.05 * 0.05 + 0.03 * 0.03 + 0.02 * 0.02);
          break;
        case 2:  // cube, coarse grid: many coplanar and symmetric wrenches
          cs.push_back(boxContact(rng, {0.05, 0.05, 0.05}, true));
          frame.length = 0.05 * std::sqrt(3.0);
          break;
        default: {  // sphere, biased to one side: many grasps near the force-closure boundary
          Contact c = sphereContact(randomUnit(rng), 0.05);
          if (c.n.z() < -0.3) c = sphereContact({c.n.x(), c.n.y(), -c.n.z()}, 0.05);
          cs.push_back(c);
        }
      }
    }
    const GwsResult fast = evaluateGrasp(cs, frame, {mu, m});
    const GwsResult ref = evaluateGrasp(cs, frame, {mu, m}, qhullOptions());
    EXPECT_EQ(fast.force_closure, ref.force_closure) << "case " << trial;
    EXPECT_NEAR(fast.epsilon, ref.epsilon, 1e-9) << "case " << trial;
    force_closure += fast.force_closure;
    fell_back += fast.fell_back;
  }
  // The corpus must exercise both outcomes, and the fast path must rarely need qhull.
  EXPECT_GT(force_closure, kCases / 5);
  EXPECT_LT(force_closure, kCases * 4 / 5);
  EXPECT_LE(fell_back, kCases / 50);

  // An OWS-sized set (many wrenches, smooth object).
  const TriangleMesh mesh = ellipsoid({0.06, 0.035, 0.025});
  const ObjectFrame frame = objectFrameFromMesh(mesh);
  const std::vector<Contact> virtual_contacts = owsVirtualContacts(mesh, 40, 1);
  const GwsResult fast = evaluateGrasp(virtual_contacts, frame, {0.5, 8});
  const GwsResult ref = evaluateGrasp(virtual_contacts, frame, {0.5, 8}, qhullOptions());
  EXPECT_TRUE(fast.force_closure);
  EXPECT_NEAR(fast.epsilon, ref.epsilon, 1e-9);
}

TEST(WrenchSpaceTest, VolumeAgreesBetweenMethods) {
  const Eigen::Vector3d h(0.06, 0.035, 0.025);
  const ObjectFrame frame = objectFrameFromMesh(ellipsoid(h));
  GwsOptions fast;
  fast.compute_volume = true;
  GwsOptions ref = qhullOptions();
  ref.compute_volume = true;
  const GwsResult a = evaluateGrasp(fiveContactGrasp(h), frame, {0.5, 8}, fast);
  const GwsResult b = evaluateGrasp(fiveContactGrasp(h), frame, {0.5, 8}, ref);
  ASSERT_TRUE(a.volume && b.volume);
  EXPECT_GT(*a.volume, 0.0);
  EXPECT_NEAR(*a.volume, *b.volume, 1e-9 * *b.volume);
  EXPECT_FALSE(evaluateGrasp(fiveContactGrasp(h), frame, {0.5, 8}).volume.has_value());
}

}  // namespace
}  // namespace graspsim
