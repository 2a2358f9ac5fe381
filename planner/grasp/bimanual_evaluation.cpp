#include "grasp/bimanual_evaluation.h"

#include "core/error.h"

namespace graspsim {

namespace {

GraspEvaluationOptions unionOptions(const BiGraspEvaluationOptions& o) {
  if (o.min_contacts_per_hand < 1) throw Error("bimanual evaluation", "min_contacts_per_hand must be at least 1");
  if (!(o.min_quality >= 0.0)) throw Error("bimanual evaluation", "min_quality must be >= 0");
  GraspEvaluationOptions e;
  e.min_contacts = 1;  // the per-hand minimum is checked here, the wrench space decides the rest
  e.min_quality = o.min_quality;
  e.cone_sides = o.cone_sides;
  e.ows_samples = o.ows_samples;
  e.criterion = o.criterion;
  e.lift = o.lift;
  return e;
}

}  // namespace

const char* toString(BiGraspVerdict v) {
  switch (v) {
    case BiGraspVerdict::kAccepted: return "accepted";
    case BiGraspVerdict::kTooFewContacts: return "too_few_contacts";
    case BiGraspVerdict::kHandNotForceClosure: return "hand_not_force_closure";
    case BiGraspVerdict::kNotForceClosure: return "not_force_closure";
    case BiGraspVerdict::kLowQuality: return "low_quality";
    case BiGraspVerdict::kLowLiftMargin: return "low_lift_margin";
  }
  return "?";
}

BiGraspEvaluator::BiGraspEvaluator(const Scene& scene, const BiGraspEvaluationOptions& options, OwsCache& cache)
    : options_(options), union_(scene, unionOptions(options), cache) {}

HandGrasp BiGraspEvaluator::scoreHand(const std::vector<GraspContactPoint>& contacts) const {
  HandGrasp h;
  h.contacts = contacts;
  h.single.contacts = static_cast<int>(contacts.size());
  if (options_.single_hand_force_closure) h.single = union_.forceClosureScore(contacts);
  return h;
}

HandGrasp BiGraspEvaluator::scoreHand(const HandSpec& hand, const Eigen::VectorXd& q_full,
                                      const std::vector<GraspContactPoint>& contacts) const {
  HandGrasp h = scoreHand(contacts);
  h.hand = &hand;
  h.q = q_full;
  return h;
}

BiGraspScore BiGraspEvaluator::evaluate(const HandGrasp& a, const HandGrasp& b) const {
  BiGraspScore s;
  const int n = options_.min_contacts_per_hand;
  if (static_cast<int>(a.contacts.size()) < n || static_cast<int>(b.contacts.size()) < n) return s;
  if (options_.single_hand_force_closure && !(a.single.force_closure && b.single.force_closure)) {
    s.verdict = BiGraspVerdict::kHandNotForceClosure;
    return s;
  }
  if (union_.liftCriterion()) {
    if (!a.hand || !b.hand) throw Error("bimanual evaluation", "criterion lift: a hand grasp without its hand and configuration");
    s.combined = union_.score({LiftHand{a.hand, a.q, a.contacts}, LiftHand{b.hand, b.q, b.contacts}});
    s.verdict = !s.combined.candidate ? BiGraspVerdict::kLowLiftMargin
                : !s.combined.accepted ? BiGraspVerdict::kLowQuality
                                       : BiGraspVerdict::kAccepted;
    return s;
  }
  std::vector<GraspContactPoint> both = a.contacts;
  both.insert(both.end(), b.contacts.begin(), b.contacts.end());
  s.combined = union_.score(both);
  s.verdict = !s.combined.force_closure ? BiGraspVerdict::kNotForceClosure
              : !s.combined.accepted   ? BiGraspVerdict::kLowQuality
                                       : BiGraspVerdict::kAccepted;
  return s;
}

}  // namespace graspsim
