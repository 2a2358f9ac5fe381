// Plans: the JSON round trip keeps every field, and bad plan files name the field.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "plan/plan.h"
#include "test_util.h"

namespace graspsim {
namespace {

Plan samplePlan() {
  Plan p;
  p.status = PlanStatus::kSuccess;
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

TEST(PlanJson, TheCopiesOfAFactMustAgree) {
  // A single-arm plan's top-level grasp and paths are copies of arms[0]'s: an edit of one copy
  // only is refused by name instead of being silently ignored by readers of the other.
  const nlohmann::json good = nlohmann::json::parse(planToJson(samplePlan()));
  nlohmann::json j = good;
  j["grasp"]["contacts"][0]["p"][0] = 0.5;
  EXPECT_NE(test::errorOf([&] { planFromJson(j.dump(), "p.json"); })
                .find("p.json: grasp.contacts[0]: differs from arms[0].grasp.contacts[0]"),
            std::string::npos);
  j = good;
  j["arms"][0]["grasp"]["hand_joint_values"]["f1"] = 0.2;
  EXPECT_NE(test::errorOf([&] { planFromJson(j.dump(), "p.json"); }).find("grasp.hand_joint_values.f1: differs"),
            std::string::npos);
  j = good;
  j["pruned_path"][1][0] = 0.9;
  EXPECT_NE(test::errorOf([&] { planFromJson(j.dump(), "p.json"); }).find("p.json: pruned_path: differs from arms[0].pruned_path"),
            std::string::npos);
  // The same rule in memory.
  Plan p = samplePlan();
  p.grasp.quality = 0.3;
  EXPECT_NE(test::errorOf([&] { checkGraspCopies(p, "mem"); }).find("mem: grasp.quality: differs"), std::string::npos);

  // A bimanual plan's combined grasp holds each arm's finger values and contacts.
  Plan b = samplePlan();
  PlanArm left = b.arms[0];
  left.hand = left.grasp.hand = "left";
  left.grasp.hand_joint_values = {{"g1", 0.4}};
  left.grasp.contacts = {{Eigen::Vector3d(-0.1, 0.2, 0.3), Eigen::Vector3d(0, 0, 1), "g1"}};
  b.arms.insert(b.arms.begin(), left);
  b.grasp.hand = "both";
  b.grasp.hand_joint_values = {{"g1", 0.4}, {"f1", 0.7}, {"f2", 1.1}};
  b.grasp.contacts = {left.grasp.contacts[0], b.arms[1].grasp.contacts[0]};
  EXPECT_NO_THROW(planFromJson(planToJson(b), "b.json"));
  Plan moved = b;
  moved.grasp.hand_joint_values["g1"] = 0.5;
  EXPECT_NE(test::errorOf([&] { planFromJson(planToJson(moved), "b.json"); })
                .find("b.json: grasp.hand_joint_values.g1: differs from arms[0].grasp.hand_joint_values.g1"),
            std::string::npos);
  Plan swapped = b;
  std::swap(swapped.grasp.contacts[0], swapped.grasp.contacts[1]);
  EXPECT_NE(test::errorOf([&] { planFromJson(planToJson(swapped), "b.json"); }).find("b.json: grasp.contacts: differs"),
            std::string::npos);
  // The readers' accessors: an arm's own grasp, else (an older bimanual plan) the union.
  Plan older = b;
  older.arms[0].grasp.contacts.clear();
  older.arms[0].grasp.hand_joint_values.clear();
  EXPECT_EQ(plannedContacts(older, 0).size(), 2u);
  EXPECT_EQ(closedFingerValues(older, 0).size(), 3u);
  EXPECT_EQ(plannedContacts(older, 1).size(), 1u);
  EXPECT_EQ(allPlannedContacts(older).size(), 2u);
}

}  // namespace
}  // namespace graspsim
