#include "grasp/grasp_evaluation.h"

#include "core/error.h"

namespace graspsim {

const char* toString(GraspCriterion c) { return c == GraspCriterion::kLift ? "lift" : "force-closure"; }

GraspCriterion parseGraspCriterion(const std::string& text, const std::string& where) {
  if (text == "force-closure") return GraspCriterion::kForceClosure;
  if (text == "lift") return GraspCriterion::kLift;
  throw Error(where, "expected force-closure or lift, got '" + text + "'");
}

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
  if (options.criterion == GraspCriterion::kLift) lift_.emplace(scene, options.lift);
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
  if (lift_) throw Error("grasp evaluation", "criterion lift: scoring needs the hands' closed configurations");
  return forceClosureScore(contacts);
}

GraspScore GraspEvaluator::score(const HandSpec& hand, const Eigen::VectorXd& q_full,
                                 const std::vector<GraspContactPoint>& contacts) const {
  if (!lift_) return forceClosureScore(contacts);  // the planner's hot path under the paper's criterion
  return score({LiftHand{&hand, q_full, contacts}});
}

GraspScore GraspEvaluator::score(const std::vector<LiftHand>& hands) const {
  std::vector<GraspContactPoint> all;
  for (const auto& h : hands) all.insert(all.end(), h.contacts.begin(), h.contacts.end());
  GraspScore s = forceClosureScore(all);
  if (!lift_ || s.contacts < options_.min_contacts) return s;
  const LiftScore l = lift_->score(hands);
  s.lift_margin = l.margin;
  s.candidate = l.accepted;
  s.accepted = l.accepted && s.quality >= options_.min_quality;
  return s;
}

GraspScore GraspEvaluator::forceClosureScore(const std::vector<GraspContactPoint>& contacts) const {
  GraspScore s;
  s.contacts = static_cast<int>(contacts.size());
  if (s.contacts < options_.min_contacts) return s;
  const GwsResult gws = evaluateGrasp(toObjectFrame(contacts), frame_, pyramid_);
  s.force_closure = gws.force_closure;
  s.epsilon = gws.force_closure ? gws.epsilon : 0.0;
  s.quality = graspQuality(s.epsilon, epsilon_ows_);
  s.accepted = s.force_closure && s.quality >= options_.min_quality;
  s.candidate = s.force_closure;
  return s;
}

}  // namespace graspsim
