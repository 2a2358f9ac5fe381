#pragma once
// Does this plan fit this scene? The one check that every reader of a plan calls before using
// it (validate, run, simulate's lift test, render, the tests), with one tolerance and one set of
// messages. It answers "can this plan be replayed here at all" (bad input: Error, exit 2);
// whether the motion is collision-free is the separate, geometric question of `validate`.

#include <string>

#include "plan/plan.h"
#include "scene/scene.h"

namespace graspsim {

enum class PlanRequirement {
  Success,    ///< a plan to replay: status "success", a path that moves, closed finger values
  AnyStatus,  ///< a plan to inspect: a timeout plan may have empty paths and no grasp
};

/// How far (rad or m) a path's first waypoint may lie from the scene's start configuration:
/// a plan file round-trips its numbers exactly, so this only absorbs rounding by other writers.
inline constexpr double kPlanStartTolerance = 1e-6;
/// How far a waypoint or finger value may lie outside its joint's limits.
inline constexpr double kPlanLimitTolerance = 1e-6;

/// Throws Error naming `where` (the plan file) and the field when the plan does not fit the
/// scene: a plan for another scene; with Success a status other than "success", no arm, an
/// empty or start-only pruned path, no closed finger values; an unknown hand, a hand the scene's
/// task does not use, the same hand twice; joints that are unknown, fixed, or do not move the
/// arm's hand (another arm's joints, finger joints); waypoints of the wrong width, not finite or
/// outside the limits; a path that does not start at the scene's start configuration; a
/// preshape the hand does not have; finger values for joints that are not the hand's fingers;
/// grasp copies that disagree (checkGraspCopies, plan.h).
void checkPlanForScene(const Scene& scene, const Plan& plan, const std::string& where,
                       PlanRequirement requirement = PlanRequirement::Success);

/// The check for a plan to replay (PlanRequirement::Success).
inline void validatePlanForScene(const Scene& scene, const Plan& plan, const std::string& where) {
  checkPlanForScene(scene, plan, where, PlanRequirement::Success);
}

}  // namespace graspsim
