// The Grasp-RRT planner contract: within an iteration budget it succeeds, its path starts at
// the start configuration, every waypoint and edge is valid at a resolution finer than the
// planner's, it ends at the grasp, the grasp is force closure; and the same seed gives the
// same plan.

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "motion/motion_validator.h"
#include "planners/grasp_rrt.h"
#include "scene/scene.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::sourcePath;

GraspRrtOptions budget(long iterations) {
  GraspRrtOptions o;
  o.timeout_s = 0.0;  // the iteration budget decides: deterministic
  o.max_iterations = iterations;
  return o;
}

void expectValidPlan(const std::shared_ptr<const Scene>& scene, const Plan& plan) {
  ASSERT_TRUE(plan.success());
  ASSERT_EQ(plan.arms.size(), 1u);
  const PlanArm& arm = plan.arms[0];
  const JointGroup& g = scene->robot->requireGroup(arm.group, "t");
  ASSERT_GE(arm.pruned_path.size(), 2u);
  EXPECT_LT((arm.pruned_path.front() - g.gather(scene->q_start)).norm(), 1e-12);
  EXPECT_LT((arm.pruned_path.back() - arm.path.back()).norm(), 1e-12) << "ends at the grasp";
  CollisionWorld world(scene);
  world.setConfiguration(scene->q_start);
  MotionValidator fine(world, g, 0.002);
  for (std::size_t i = 0; i < arm.pruned_path.size(); ++i) {
    EXPECT_TRUE(fine.isValid(arm.pruned_path[i])) << "waypoint " << i;
    if (i > 0) {
      EXPECT_TRUE(fine.isEdgeValid(arm.pruned_path[i - 1], arm.pruned_path[i])) << "edge " << i;
    }
  }
  EXPECT_TRUE(plan.grasp.force_closure);
  EXPECT_GE(plan.grasp.contacts.size(), 3u);
  EXPECT_GT(plan.grasp.quality, 0.0);
  EXPECT_EQ(plan.stats.approach_sphere_counts.size(), 320u);
}

TEST(GraspRrtContract, ReferenceCanWithinAnIterationBudget) {
  const auto scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  expectValidPlan(scene, planGraspRrt(scene, budget(3000), 1));
}

TEST(GraspRrtContract, CompareFreeWithinAnIterationBudget) {
  const auto scene = loadScene(sourcePath("scenes/compare_free.yaml"));
  expectValidPlan(scene, planGraspRrt(scene, budget(4000), 2));
}

TEST(GraspRrtContract, SameSeedSamePlan) {
  const auto scene = loadScene(sourcePath("scenes/reference_can.yaml"));
  const Plan a = planGraspRrt(scene, budget(3000), 7), b = planGraspRrt(scene, budget(3000), 7);
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.arms[0].path.size(), b.arms[0].path.size());
  for (std::size_t i = 0; i < a.arms[0].path.size(); ++i) EXPECT_EQ(a.arms[0].path[i], b.arms[0].path[i]);
  EXPECT_EQ(a.arms[0].pruned_path.size(), b.arms[0].pruned_path.size());
  EXPECT_EQ(a.grasp.quality, b.grasp.quality);
  EXPECT_EQ(a.stats.nodes, b.stats.nodes);
  EXPECT_EQ(a.stats.approach_sphere_counts, b.stats.approach_sphere_counts);
}

}  // namespace
}  // namespace graspsim
