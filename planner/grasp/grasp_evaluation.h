#pragma once
// GraspEvaluation (Vahrenkamp et al., Sec. III-D and Appendix): a grasp is accepted when it has
// enough contacts on the object, is force closure, and its quality ϱ = ε / ε′ reaches ϱ_min,
// with ε from the grasp wrench space of the contacts and ε′ from the object wrench space
// (computed once per object and cached). The friction coefficient is the object's (scene).
//
// GraspEvaluationOptions::criterion chooses what "accepted" means: kForceClosure (the paper's,
// the default: force closure and ϱ >= ϱ_min) or kLift (grasp/lift_criterion.h: the finger
// joints, within the hand description's grip efforts, hold the lift wrench set, lift margin >=
// LiftCriterionOptions::min_margin, and ϱ >= ϱ_min, which with ϱ_min > 0 also asks for force
// closure). Under kLift the ε and ϱ of the contacts are still computed, for the record.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grasp/hand_closing.h"
#include "grasp/lift_criterion.h"
#include "grasp/object_wrench_space.h"
#include "grasp/wrench_space.h"
#include "scene/scene.h"

namespace graspsim {

/// What a grasp must satisfy to be accepted (see the header comment).
enum class GraspCriterion {
  kForceClosure,  ///< the paper's: force closure, ϱ >= ϱ_min
  kLift,          ///< the lift margin >= LiftCriterionOptions::min_margin (and ϱ >= ϱ_min)
};
/// "force-closure" or "lift".
const char* toString(GraspCriterion criterion);
/// Parses "force-closure" / "lift"; throws Error naming `where` otherwise.
GraspCriterion parseGraspCriterion(const std::string& text, const std::string& where);

struct GraspEvaluationOptions {
  int min_contacts = 3;       ///< contacts on the object (the authors' default)
  double min_quality = 0.0;   ///< ϱ_min; 0 = any force-closure grasp
  int cone_sides = 8;         ///< friction pyramid edges m
  int ows_samples = kDefaultOwsSamples;
  GraspCriterion criterion = GraspCriterion::kForceClosure;
  LiftCriterionOptions lift{};  ///< used under GraspCriterion::kLift
};

struct GraspScore {
  int contacts = 0;
  bool force_closure = false;
  double epsilon = 0.0;
  double quality = 0.0;  ///< ϱ = ε / ε′
  bool accepted = false; ///< enough contacts and the criterion (force closure and ϱ >= ϱ_min, or the lift margin)
  std::optional<double> lift_margin;  ///< under GraspCriterion::kLift, when the contacts were enough
  /// Worth keeping as a candidate: force closure (kForceClosure), or a lift margin reaching the
  /// minimum (kLift). The planners skip other grasps.
  bool candidate = false;
};

/// The process-wide object wrench space cache the planners score with: ε′ depends only on the
/// object mesh and the wrench parameters, so it is computed once per process (thread safe).
OwsCache& sharedOwsCache();

class GraspEvaluator {
 public:
  /// Computes (or takes from `cache`) the object's ε′. The object frame: the scene's centre of
  /// mass and λ = objectLength() of the planner mesh about it.
  GraspEvaluator(const Scene& scene, const GraspEvaluationOptions& options, OwsCache& cache);
  /// Scores world-frame contacts (object surface points, outward normals) by force closure and
  /// ϱ. Under kLift this cannot judge (it has no finger configuration) and throws Error; use
  /// the overload below.
  GraspScore score(const std::vector<GraspContactPoint>& contacts) const;
  /// The same, with the hands' closed configurations, which kLift needs (one LiftHand per hand;
  /// the contacts are their union). Under kForceClosure identical to score(contacts).
  GraspScore score(const std::vector<LiftHand>& hands) const;
  /// One hand closed at q_full (under kForceClosure: score(contacts), nothing copied).
  GraspScore score(const HandSpec& hand, const Eigen::VectorXd& q_full, const std::vector<GraspContactPoint>& contacts) const;
  /// Force closure, ε and ϱ alone, under either criterion (the record of a hand's own grasp).
  GraspScore forceClosureScore(const std::vector<GraspContactPoint>& contacts) const;
  /// The lift criterion (kLift only, else nullptr).
  const LiftCriterion* liftCriterion() const { return lift_ ? &*lift_ : nullptr; }
  /// The contacts in the wrench-space form (object frame).
  std::vector<Contact> toObjectFrame(const std::vector<GraspContactPoint>& contacts) const;
  double epsilonOws() const { return epsilon_ows_; }
  const ObjectFrame& objectFrame() const { return frame_; }
  const GraspEvaluationOptions& options() const { return options_; }

 private:
  GraspEvaluationOptions options_;
  Eigen::Isometry3d X_OW_;
  ObjectFrame frame_;
  FrictionPyramid pyramid_;
  double epsilon_ows_ = 0.0;
  std::optional<LiftCriterion> lift_;
};

}  // namespace graspsim
