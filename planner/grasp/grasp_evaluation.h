#pragma once
// GraspEvaluation (Vahrenkamp et al., Sec. III-D and Appendix): a grasp is accepted when it has
// enough contacts on the object, is force closure, and its quality ϱ = ε / ε′ reaches ϱ_min,
// with ε from the grasp wrench space of the contacts and ε′ from the object wrench space
// (computed once per object and cached). The friction coefficient is the object's (scene).

#include <memory>
#include <vector>

#include "grasp/hand_closing.h"
#include "grasp/object_wrench_space.h"
#include "grasp/wrench_space.h"
#include "scene/scene.h"

namespace graspsim {

struct GraspEvaluationOptions {
  int min_contacts = 3;       ///< contacts on the object (the authors' default)
  double min_quality = 0.0;   ///< ϱ_min; 0 = any force-closure grasp
  int cone_sides = 8;         ///< friction pyramid edges m
  int ows_samples = kDefaultOwsSamples;
};

struct GraspScore {
  int contacts = 0;
  bool force_closure = false;
  double epsilon = 0.0;
  double quality = 0.0;  ///< ϱ = ε / ε′
  bool accepted = false; ///< enough contacts, force closure and ϱ >= ϱ_min
};

/// The process-wide object wrench space cache the planners score with: ε′ depends only on the
/// object mesh and the wrench parameters, so it is computed once per process (thread safe).
OwsCache& sharedOwsCache();

class GraspEvaluator {
 public:
  /// Computes (or takes from `cache`) the object's ε′. The object frame: the scene's centre of
  /// mass and λ = objectLength() of the planner mesh about it.
  GraspEvaluator(const Scene& scene, const GraspEvaluationOptions& options, OwsCache& cache);
  /// Scores world-frame contacts (object surface points, outward normals).
  GraspScore score(const std::vector<GraspContactPoint>& contacts) const;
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
};

}  // namespace graspsim
