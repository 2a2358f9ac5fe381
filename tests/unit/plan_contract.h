#pragma once
// The planner contract shared by every single-arm planner's tests: a successful plan with one
// arm whose pruned path starts at the scene's start, ends at the grasp and is valid at
// validate's 2 mm resolution, with a force-closure grasp of at least 3 contacts.

#include <gtest/gtest.h>

#include <memory>

#include "collision/collision_world.h"
#include "motion/motion_validator.h"
#include "plan/plan.h"
#include "scene/scene.h"

namespace graspsim::test {

inline void expectSingleArmPlanContract(const std::shared_ptr<const Scene>& scene, const Plan& plan) {
  ASSERT_TRUE(plan.success());
  ASSERT_EQ(plan.arms.size(), 1u);
  const PlanArm& arm = plan.arms[0];
  const JointGroup& g = scene->robot->requireGroup(arm.group, "t");
  ASSERT_GE(arm.pruned_path.size(), 2u);
  EXPECT_LT((arm.pruned_path.front() - g.gather(scene->q_start)).norm(), 1e-12);
  EXPECT_LT((arm.pruned_path.back() - arm.path.back()).norm(), 1e-12) << "ends at the grasp";
  CollisionWorld world(scene);
  MotionValidator fine(world, g, scene->q_start, 0.002);
  for (std::size_t i = 0; i < arm.pruned_path.size(); ++i) {
    EXPECT_TRUE(fine.isValid(arm.pruned_path[i])) << "waypoint " << i;
    if (i > 0) {
      EXPECT_TRUE(fine.isEdgeValid(arm.pruned_path[i - 1], arm.pruned_path[i])) << "edge " << i;
    }
  }
  EXPECT_TRUE(plan.grasp.force_closure);
  EXPECT_GE(plan.grasp.contacts.size(), 3u);
  EXPECT_GT(plan.grasp.quality, 0.0);
}

}  // namespace graspsim::test
