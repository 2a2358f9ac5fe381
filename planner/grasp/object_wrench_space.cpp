#include "grasp/object_wrench_space.h"

#include <exception>
#include <random>
#include <string>

#include "core/error.h"
#include "geometry/mesh.h"

namespace graspsim {

void validateOwsOptions(const OwsOptions& options) {
  validateFrictionPyramid(options.pyramid);
  if (options.samples < 1 || options.samples > 1'000'000) {
    throw Error("ows", "samples must be in [1, 1000000], got " + std::to_string(options.samples));
  }
}

std::vector<Contact> owsVirtualContacts(const TriangleMesh& mesh, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::vector<SurfacePoint> points = sampleSurfaceUniform(mesh, samples, rng);
  std::vector<Contact> contacts;
  contacts.reserve(points.size());
  for (const SurfacePoint& s : points) {
    Contact c{s.p, s.n, Eigen::Vector3d::Zero()};
    if (isValidContact(c)) contacts.push_back(c);  // drops zero normals of degenerate faces
  }
  return contacts;
}

OwsResult computeObjectWrenchSpace(const TriangleMesh& mesh, const ObjectFrame& frame, const OwsOptions& options) {
  validateOwsOptions(options);
  validateObjectFrame(frame);
  if (mesh.empty()) throw Error("mesh", "has no triangles");
  // 1. Virtual contacts, uniform by area, fixed seed.
  const std::vector<Contact> contacts = owsVirtualContacts(mesh, options.samples, options.seed);
  // 2. Their wrench space, with the same pyramid and scaling as a grasp.
  GwsOptions gws;
  gws.method = options.method;
  const GwsResult r = evaluateGrasp(contacts, frame, options.pyramid, gws);
  OwsResult out;
  out.epsilon = r.epsilon;
  out.status = r.status;
  out.num_contacts = static_cast<int>(contacts.size());
  out.num_wrenches = r.num_wrenches;
  return out;
}

double graspQuality(double epsilon, double epsilon_ows) {
  if (!(epsilon > 0.0) || !(epsilon_ows > 0.0)) return 0.0;
  return epsilon / epsilon_ows;
}

OwsResult OwsCache::get(const TriangleMesh& mesh, const ObjectFrame& frame, const OwsOptions& options) {
  // Validate first so that a bad request never leaves an entry behind.
  validateOwsOptions(options);
  validateObjectFrame(frame);
  if (mesh.empty()) throw Error("mesh", "has no triangles");
  const Key key{mesh.contentHash(), options.pyramid.mu, options.pyramid.sides, options.samples, options.seed,
                frame.com.x(),      frame.com.y(),      frame.com.z(),         frame.length,    static_cast<int>(options.method)};
  // 1. Look up, or claim the key with a future that the other threads will wait on.
  std::promise<OwsResult> promise;
  std::shared_future<OwsResult> future;
  bool owner = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    if (it != entries_.end()) {
      future = it->second;
    } else {
      future = promise.get_future().share();
      entries_.emplace(key, future);
      ++computations_;
      owner = true;
    }
  }
  // 2. The owner computes outside the lock.
  if (owner) {
    try {
      promise.set_value(computeObjectWrenchSpace(mesh, frame, options));
    } catch (...) {
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        entries_.erase(key);
      }
      promise.set_exception(std::current_exception());
    }
  }
  return future.get();
}

std::size_t OwsCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

int OwsCache::computations() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return computations_;
}

void OwsCache::clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
}

}  // namespace graspsim
