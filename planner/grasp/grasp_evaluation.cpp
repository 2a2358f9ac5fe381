#include "grasp/grasp_evaluation.h"

#include "core/error.h"

namespace graspsim {

OwsCache& sharedOwsCache() {
  static OwsCache cache;
  return cache;
}

GraspEvaluator::GraspEvaluator(const Scene& scene, const GraspEvaluationOptions& options, OwsCache& cache)
    : options_(options), X_OW_(scene.object.X_WO.inverse()) {
  const TriangleMesh& mesh = *scene.object.mesh;
  frame_.com = scene.object.com_O;
  frame_.length = objectLength(mesh, frame_.com);
  if (frame_.length <= 0.0) throw Error(scene.source, "object: degenerate mesh");
  pyramid_.mu = scene.object.friction;
  pyramid_.sides = options.cone_sides;
  OwsOptions ows;
  ows.pyramid = pyramid_;
  ows.samples = options.ows_samples;
  epsilon_ows_ = cache.get(mesh, frame_, ows).epsilon;
}

std::vector<Contact> GraspEvaluator::toObjectFrame(const std::vector<GraspContactPoint>& contacts) const {
  std::vector<Contact> out;
  out.reserve(contacts.size());
  for (const auto& c : contacts) {
    Contact k;
    k.p = X_OW_ * c.p_W;
    k.n = X_OW_.linear() * c.n_W;
    out.push_back(k);
  }
  return out;
}

GraspScore GraspEvaluator::score(const std::vector<GraspContactPoint>& contacts) const {
  GraspScore s;
  s.contacts = static_cast<int>(contacts.size());
  if (s.contacts < options_.min_contacts) return s;
  const GwsResult gws = evaluateGrasp(toObjectFrame(contacts), frame_, pyramid_);
  s.force_closure = gws.force_closure;
  s.epsilon = gws.force_closure ? gws.epsilon : 0.0;
  s.quality = graspQuality(s.epsilon, epsilon_ows_);
  s.accepted = s.force_closure && s.quality >= options_.min_quality;
  return s;
}

}  // namespace graspsim
