// Grasp wrench space benchmarks (Google Benchmark; measures, never asserts).
//
// Targets (issue 3): a grasp without force closure rejected in <= 50 us; epsilon of a
// force-closure 5-contact grasp with m = 8 in <= 1 ms median; 10 contacts <= 3 ms; epsilon' of a
// 5,000-triangle mesh with the default N (reported). The *Qhull cases time the reference path for
// comparison. Every case cycles through a fixed corpus of grasps (fixed seed), so a time per
// iteration is a mean over different grasps; run with --benchmark_repetitions=N for medians.
// Smoke run: --benchmark_min_time=0.001. BM_LiftMargin*: the lift criterion's grasp force LP
// (grasp_force_lp.h), target <= 1 ms per grasp.

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "geometry/mesh.h"
#include "grasp/grasp_force_lp.h"
#include "grasp/lift_criterion.h"
#include "grasp/object_wrench_space.h"
#include "grasp/wrench_space.h"

namespace graspsim {
namespace {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Eigen::Vector3d randomUnit(std::mt19937_64& rng) {
  for (;;) {
    const Eigen::Vector3d v(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1);
    const double n = v.norm();
    if (n > 1e-3 && n <= 1.0) return v / n;
  }
}

constexpr double kRadius = 0.05;  // contacts on a 5 cm sphere, lambda = radius
const ObjectFrame kFrame{Eigen::Vector3d::Zero(), kRadius};
const FrictionPyramid kPyramid{0.5, 8};

enum class Kind { kForceClosure, kOneSided, kTwoContacts };

// 64 grasps of `contacts` random contacts on the sphere: force-closure ones, or ones whose
// normals all lie above 11 deg latitude (rank 6, not force closure: the LP must reject them).
std::vector<std::vector<Contact>> corpus(int contacts, Kind kind) {
  std::mt19937_64 rng(1000 + contacts + 17 * static_cast<int>(kind));
  std::vector<std::vector<Contact>> out;
  while (out.size() < 64) {
    std::vector<Contact> grasp;
    for (int i = 0; i < contacts; ++i) {
      Eigen::Vector3d n = randomUnit(rng);
      if (kind == Kind::kOneSided && n.z() < 0.2) n.z() = 0.2 + std::abs(n.z());
      n.normalize();
      grasp.push_back({kRadius * n, n, Eigen::Vector3d::Zero()});
    }
    const bool fc = evaluateGrasp(grasp, kFrame, kPyramid).force_closure;
    if (fc == (kind == Kind::kForceClosure)) out.push_back(grasp);
  }
  return out;
}

void runCorpus(benchmark::State& state, const std::vector<std::vector<Contact>>& grasps, HullMethod method) {
  GwsOptions options;
  options.method = method;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluateGrasp(grasps[i], kFrame, kPyramid, options));
    i = (i + 1) % grasps.size();
  }
}

void BM_RejectNonForceClosureLp(benchmark::State& state) {
  static const auto grasps = corpus(5, Kind::kOneSided);
  runCorpus(state, grasps, HullMethod::kFast);
}
BENCHMARK(BM_RejectNonForceClosureLp)->Unit(benchmark::kMicrosecond);

void BM_RejectTwoContactsRank(benchmark::State& state) {
  static const auto grasps = corpus(2, Kind::kTwoContacts);
  runCorpus(state, grasps, HullMethod::kFast);
}
BENCHMARK(BM_RejectTwoContactsRank)->Unit(benchmark::kMicrosecond);

void BM_EpsilonFiveContacts(benchmark::State& state) {
  static const auto grasps = corpus(5, Kind::kForceClosure);
  runCorpus(state, grasps, HullMethod::kFast);
}
BENCHMARK(BM_EpsilonFiveContacts)->Unit(benchmark::kMicrosecond);

void BM_EpsilonFiveContactsQhull(benchmark::State& state) {
  static const auto grasps = corpus(5, Kind::kForceClosure);
  runCorpus(state, grasps, HullMethod::kQhull);
}
BENCHMARK(BM_EpsilonFiveContactsQhull)->Unit(benchmark::kMicrosecond);

void BM_EpsilonTenContacts(benchmark::State& state) {
  static const auto grasps = corpus(10, Kind::kForceClosure);
  runCorpus(state, grasps, HullMethod::kFast);
}
BENCHMARK(BM_EpsilonTenContacts)->Unit(benchmark::kMicrosecond);

void BM_EpsilonTenContactsQhull(benchmark::State& state) {
  static const auto grasps = corpus(10, Kind::kForceClosure);
  runCorpus(state, grasps, HullMethod::kQhull);
}
BENCHMARK(BM_EpsilonTenContactsQhull)->Unit(benchmark::kMillisecond);

// The lift criterion's LP per grasp (target <= 1 ms): the force-closure corpus on a hand like
// ARMAR-III's, five fingers of two joints (1.0 and 0.6 N m): contact c on finger c mod 5, on its
// distal link (both joints carry it) for the first five contacts, on its proximal link (J0
// only) for the next five; against the 7-wrench lift set of a 0.3 kg object. The Jacobian
// columns point into the object (pressing is closing) with a fixed random tangential part, lever
// arms 4-9 cm. Includes building the GLPK problem.
std::vector<GraspForceProblem> liftCorpus(int contacts) {
  std::mt19937_64 rng(4000 + contacts);
  std::vector<GraspForceProblem> out;
  for (const auto& grasp : corpus(contacts, Kind::kForceClosure)) {
    GraspForceProblem pr;
    pr.pyramid = {0.4, 8};
    for (int f = 0; f < 5; ++f) {
      pr.joints.push_back({"j0", 1.0, 1.0});
      pr.joints.push_back({"j1", 1.0, 0.6});
    }
    for (std::size_t c = 0; c < grasp.size(); ++c) {
      const int f = static_cast<int>(c % 5);
      ForceContact fc;
      fc.contact = grasp[c];
      fc.jacobian = {{2 * f, -0.09 * grasp[c].n + 0.03 * randomUnit(rng)}};
      if (c < 5) fc.jacobian.emplace_back(2 * f + 1, -0.04 * grasp[c].n + 0.02 * randomUnit(rng));
      pr.contacts.push_back(fc);
    }
    out.push_back(pr);
  }
  return out;
}

void runLift(benchmark::State& state, const std::vector<GraspForceProblem>& problems) {
  static const std::vector<Wrench> wrenches = liftWrenchSet(0.3, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), {});
  std::size_t i = 0, held = 0, n = 0;
  for (auto _ : state) {
    const GraspForceResult r = solveGraspForces(problems[i], wrenches);
    benchmark::DoNotOptimize(r.margin);
    held += r.margin >= 1.0;
    ++n;
    i = (i + 1) % problems.size();
  }
  state.counters["held_fraction"] = n ? static_cast<double>(held) / n : 0.0;
  state.counters["wrenches"] = static_cast<double>(wrenches.size());
}

void BM_LiftMarginFiveContacts(benchmark::State& state) {
  static const auto problems = liftCorpus(5);
  runLift(state, problems);
}
BENCHMARK(BM_LiftMarginFiveContacts)->Unit(benchmark::kMicrosecond);

void BM_LiftMarginTenContacts(benchmark::State& state) {
  static const auto problems = liftCorpus(10);
  runLift(state, problems);
}
BENCHMARK(BM_LiftMarginTenContacts)->Unit(benchmark::kMicrosecond);

// Torus, 50 x 50 quads = 5,000 triangles, major radius 5 cm, minor 1.5 cm.
TriangleMesh torus5000() {
  TriangleMesh m;
  const int nu = 50, nv = 50;
  const double R = 0.05, r = 0.015, two_pi = 2.0 * 3.14159265358979323846;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double u = two_pi * i / nu, v = two_pi * j / nv;
      m.vertices.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const int a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                d = i * nv + (j + 1) % nv;
      m.triangles.emplace_back(a, b, c);
      m.triangles.emplace_back(a, c, d);
    }
  }
  return m;
}

void BM_OwsEpsilonTorus5000(benchmark::State& state) {
  static const TriangleMesh mesh = torus5000();
  static const ObjectFrame frame = objectFrameFromMesh(mesh);
  OwsOptions options;  // default N, seed, mu 0.5, m 8
  for (auto _ : state) benchmark::DoNotOptimize(computeObjectWrenchSpace(mesh, frame, options));
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
  state.counters["N"] = options.samples;
}
BENCHMARK(BM_OwsEpsilonTorus5000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspsim
