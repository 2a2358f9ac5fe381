#pragma once
// Object wrench space (OWS) and the grasp quality rho = epsilon / epsilon'.
//
// Vahrenkamp et al., "Simultaneous Grasp and Motion Planning", Appendix b) and c), Eq. (2);
// Pollard, "Parallel methods for synthesizing whole-hand grasps from generalized prototypes"
// (the OWS idea).
//
// The OWS is the wrench space of N virtual contacts spread uniformly by area over the object
// surface, each with the same friction pyramid as the real contacts. Its epsilon' normalises the
// grasp's epsilon. Conventions (frames, outward normals, wrench scaling, lambda) are those of
// wrench_space.h; in particular the frame passed here must be the one the grasp is scored with,
// so that rho compares like with like.

#include <cstddef>
#include <cstdint>
#include <future>
#include <map>
#include <mutex>
#include <tuple>
#include <vector>

#include "grasp/wrench_space.h"

namespace graspsim {

struct TriangleMesh;

/// Default number N of virtual contacts, from a convergence study (mu 0.5, m 8, 5 seeds each;
/// relative to a single N = 51200 run): epsilon' of random area-uniform samples creeps up towards
/// its limit roughly like 1/sqrt(N), because the OWS hull's extreme points are the faces' corners.
///   object (triangles)        N = 300          N = 1000         N = 5000        N = 51200
///   icosphere r 5 cm (1280)   -8.9 % sd 0.7 %  -5.6 % sd 0.2 %  -2.8 % sd 0.2 %  0.5642
///   ellipsoid 8x3x2 (1280)    -6.9 % sd 0.7 %  -3.8 % sd 0.5 %  -1.6 % sd 0.3 %  0.2885
///   torus 5/1.5 cm (5000)     -3.3 % sd 1.1 %  -1.2 % sd 0.1 %  -0.4 % sd 0.04 % 0.5607
///   box 10x6x4 cm (12)        -4.0 % sd 0.6 %  -1.3 % sd 0.3 %  -0.3 % sd 0.2 %  0.6424
/// N = 5000 keeps the bias under 3 % and the seed spread under 0.3 % on all four, for 30-200 ms
/// once per object (the authors used 300-400). rho = epsilon / epsilon' is biased up by the same
/// few per cent.
inline constexpr int kDefaultOwsSamples = 5000;
/// Default seed of the std::mt19937_64 that draws the virtual contacts.
inline constexpr std::uint64_t kDefaultOwsSeed = 0x0de5eed5;

/// Options of the object wrench space.
struct OwsOptions {
  FrictionPyramid pyramid;               ///< the same mu and m as the grasps it normalises
  int samples = kDefaultOwsSamples;      ///< N virtual contacts, in [1, 1'000'000]
  std::uint64_t seed = kDefaultOwsSeed;  ///< seed of the sampling generator
  HullMethod method = HullMethod::kFast;
};

/// Result of an OWS computation.
struct OwsResult {
  double epsilon = 0.0;  ///< epsilon': distance from the origin to the nearest OWS hull facet; 0 if degenerate
  GwsStatus status = GwsStatus::kTooFew;  ///< kForceClosure for any proper solid
  int num_contacts = 0;  ///< virtual contacts actually used (samples with a zero normal are dropped)
  int num_wrenches = 0;
};

/// Throws graspsim::Error if samples is outside [1, 1'000'000] or the pyramid is invalid.
void validateOwsOptions(const OwsOptions& options);

/// The N virtual contacts: sampleSurfaceUniform(mesh, N, std::mt19937_64(seed)), outward face
/// normals, automatic pyramid azimuth; samples whose normal is zero are dropped. Mesh frame.
std::vector<Contact> owsVirtualContacts(const TriangleMesh& mesh, int samples, std::uint64_t seed);

/// epsilon' of the mesh (vertices in frame O, the same O as `frame`). Throws graspsim::Error for an
/// empty mesh or invalid frame/options; a flat or degenerate mesh gives epsilon' = 0.
OwsResult computeObjectWrenchSpace(const TriangleMesh& mesh, const ObjectFrame& frame,
                                   const OwsOptions& options = {});

/// rho = epsilon / epsilon_ows (Eq. 2), or 0 if either is not positive. Not bounded by 1: the
/// OWS is a finite sample of the object's possible contacts.
double graspQuality(double epsilon, double epsilon_ows);

/// Cache of OWS results keyed by (mesh contentHash, mu, m, N, seed, com, lambda, method): the OWS
/// is computed once per object and parameter set. Thread safe: concurrent requests for one key
/// compute it once, the others wait for that result. Keys compare by value (no tolerance).
class OwsCache {
 public:
  /// The cached result, or computeObjectWrenchSpace(mesh, frame, options) on the first request.
  /// Throws what computeObjectWrenchSpace throws (nothing is cached then).
  OwsResult get(const TriangleMesh& mesh, const ObjectFrame& frame, const OwsOptions& options = {});
  /// Number of cached entries.
  std::size_t size() const;
  /// Number of OWS computations this cache has started (one per distinct key).
  int computations() const;
  void clear();

 private:
  using Key = std::tuple<std::uint64_t, double, int, int, std::uint64_t, double, double, double, double, int>;
  mutable std::mutex mutex_;
  std::map<Key, std::shared_future<OwsResult>> entries_;
  int computations_ = 0;
};

}  // namespace graspsim
