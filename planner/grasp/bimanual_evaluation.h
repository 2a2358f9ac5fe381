#pragma once
// BiGraspEvaluation (Vahrenkamp et al., Sec. IV-B, Alg. 5): a two-handed grasp is judged by the
// grasp wrench space of the union of both hands' contacts, C'_g = C_g^l ∪ C_g^r, with the same
// quality ϱ = ε / ε′ as a single hand. Each hand must bring at least n_contact contacts (the
// paper sets n_contact to the number of fingers, so that no hand holds with two fingertips
// while the other does the work); optionally each hand alone must also be force closure (the
// paper's Table I row 4, slower and more restrictive).

#include <vector>

#include "grasp/grasp_evaluation.h"
#include "grasp/hand_closing.h"
#include "scene/scene.h"

namespace graspsim {

struct BiGraspEvaluationOptions {
  int min_contacts_per_hand = 5;           ///< n_contact
  bool single_hand_force_closure = false;  ///< also demand force closure of each hand alone
  double min_quality = 0.0;                ///< ϱ_min of the union; 0 = any force-closure pair
  int cone_sides = 8;                      ///< friction pyramid edges m
  int ows_samples = kDefaultOwsSamples;
  /// kLift: the union is accepted by its lift margin (both hands' fingers, each within its grip)
  /// instead of force closure; see grasp_evaluation.h.
  GraspCriterion criterion = GraspCriterion::kForceClosure;
  LiftCriterionOptions lift{};
};

/// Why a pair was rejected, or kAccepted.
enum class BiGraspVerdict { kAccepted, kTooFewContacts, kHandNotForceClosure, kNotForceClosure, kLowQuality, kLowLiftMargin };
const char* toString(BiGraspVerdict v);

struct BiGraspScore {
  BiGraspVerdict verdict = BiGraspVerdict::kTooFewContacts;
  GraspScore combined;  ///< the union's wrench-space score (zero when rejected before it was computed)
  bool accepted() const { return verdict == BiGraspVerdict::kAccepted; }
};

/// One hand's side of a pair: its contacts and, once computed, its own wrench-space score.
struct HandGrasp {
  std::vector<GraspContactPoint> contacts;
  const HandSpec* hand = nullptr;  ///< the hand and its closed configuration: the lift criterion's Jacobians
  Eigen::VectorXd q;
  GraspScore single;  ///< filled by BiGraspEvaluator::scoreHand when single-hand force closure is asked for
};

class BiGraspEvaluator {
 public:
  /// ε′ from `cache` (computed once per object and parameter set).
  BiGraspEvaluator(const Scene& scene, const BiGraspEvaluationOptions& options, OwsCache& cache);
  /// A hand's contacts, with its own wrench-space score if the single-hand test is on (computed
  /// once per hand, not once per pair).
  HandGrasp scoreHand(const std::vector<GraspContactPoint>& contacts) const;
  /// The same with the hand closed at q_full (the lift criterion needs it).
  HandGrasp scoreHand(const HandSpec& hand, const Eigen::VectorXd& q_full, const std::vector<GraspContactPoint>& contacts) const;
  /// The wrench-space score of one contact set (a hand alone, or any union).
  GraspScore score(const std::vector<GraspContactPoint>& contacts) const { return union_.forceClosureScore(contacts); }
  /// Alg. 5 on two hands scored by scoreHand.
  BiGraspScore evaluate(const HandGrasp& a, const HandGrasp& b) const;
  double epsilonOws() const { return union_.epsilonOws(); }
  const BiGraspEvaluationOptions& options() const { return options_; }

 private:
  BiGraspEvaluationOptions options_;
  GraspEvaluator union_;  ///< wrench space of the union and of a single hand (no contact minimum of its own)
};

}  // namespace graspsim
