// Plans: the JSON round trip keeps every field, and bad plan files name the field.

#include <gtest/gtest.h>

#include "plan/plan.h"
#include "test_util.h"

namespace graspsim {
namespace {

Plan samplePlan() {
  Plan p;
  p.status = "success";
  p.scene = "scenes/kitchen_drawer_cup.yaml";
  p.seed = 42;
  p.options = {{"timeout_s", 10}, {"min_quality", 0.08}};
  PlanArm a;
  a.hand = "right";
  a.group = "torso_right_arm";
  a.joint_names = {"j1", "j2"};
  a.path = {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.5, -0.25), Eigen::Vector2d(1, 0.125)};
  a.pruned_path = {a.path.front(), a.path.back()};
  a.grasp.hand = "right";
  a.grasp.preshape = "power";
  a.grasp.hand_joint_values = {{"f1", 0.7}, {"f2", 1.1}};
  a.grasp.contacts = {{Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0, 0, 1), "f1"}};
  a.grasp.epsilon = 0.02;
  a.grasp.quality = 0.1;
  a.grasp.force_closure = true;
  p.arms = {a};
  p.grasp = a.grasp;
  p.stats.total_time_s = 1.5;
  p.stats.nodes = 123;
  p.stats.quality_over_time = {{0.5, 0.01}, {1.0, 0.1}};
  p.stats.approach_sphere_counts = {0, 3, 1};
  return p;
}

TEST(PlanJson, RoundTripKeepsEveryField) {
  const Plan p = samplePlan();
  const Plan q = planFromJson(planToJson(p), "mem");
  EXPECT_EQ(q.status, p.status);
  EXPECT_EQ(q.seed, 42u);
  EXPECT_EQ(q.options.at("min_quality"), 0.08);
  ASSERT_EQ(q.arms.size(), 1u);
  EXPECT_EQ(q.arms[0].joint_names, p.arms[0].joint_names);
  ASSERT_EQ(q.arms[0].path.size(), 3u);
  EXPECT_TRUE(q.arms[0].path[1].isApprox(p.arms[0].path[1]));
  EXPECT_EQ(q.arms[0].pruned_path.size(), 2u);
  EXPECT_EQ(q.grasp.hand_joint_values.at("f2"), 1.1);
  EXPECT_EQ(q.grasp.preshape, "power");
  ASSERT_EQ(q.grasp.contacts.size(), 1u);
  EXPECT_EQ(q.grasp.contacts[0].link, "f1");
  EXPECT_TRUE(q.grasp.force_closure);
  EXPECT_EQ(q.stats.nodes, 123);
  EXPECT_EQ(q.stats.quality_over_time.size(), 2u);
  EXPECT_EQ(q.stats.approach_sphere_counts, p.stats.approach_sphere_counts);
  // The top-level names are present for a single-arm plan.
  const auto j = planToJson(p);
  for (const char* key : {"\"format\"", "\"joint_names\"", "\"pruned_path\"", "\"total_time_s\"", "\"approach_sphere_counts\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
}

TEST(PlanJson, BadPlansNameTheField) {
  std::string j = planToJson(samplePlan());
  EXPECT_NE(test::errorOf([&] { planFromJson("{", "p.json"); }).find("p.json: malformed JSON"), std::string::npos);
  std::string wrong_width = j;
  const auto at = wrong_width.find("0.125");
  wrong_width.replace(at, 5, "0.125, 7");
  EXPECT_NE(test::errorOf([&] { planFromJson(wrong_width, "p.json"); }).find("expected 2 joint values"), std::string::npos);
  std::string bad_status = j;
  bad_status.replace(bad_status.find("\"success\""), 9, "\"maybe\"");
  EXPECT_NE(test::errorOf([&] { planFromJson(bad_status, "p.json"); }).find("p.json: status: expected success or timeout"),
            std::string::npos);
}

}  // namespace
}  // namespace graspsim
