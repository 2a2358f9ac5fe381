// The classical baselines and their pieces: the free-floating hand, IK, RRT-Connect, the grasp
// planner, the reachability map, and the stepwise "RRT" and IK-RRT planners, which pass the
// same planner contract as Grasp-RRT. Iteration and trial budgets, no time-outs: deterministic.

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "grasp/grasp_planner.h"
#include "motion/ik.h"
#include "motion/motion_validator.h"
#include "motion/reachability.h"
#include "motion/rrt_connect.h"
#include "planners/ik_rrt.h"
#include "planners/stepwise_rrt.h"
#include "scene/scene.h"
#include "plan_contract.h"
#include "test_util.h"

namespace graspsim {
namespace {

using test::sourcePath;

std::shared_ptr<const Scene> compareFree() {
  static const auto scene = loadScene(sourcePath("scenes/compare_free.yaml"));
  return scene;
}

Eigen::Isometry3d gcpPose(const Scene& scene, const HandSpec& hand, const Eigen::VectorXd& q_full) {
  RobotState s;
  s.q = q_full;
  updateKinematics(scene.robot->model, scene.X_WR, s);
  return framePose(scene.robot->model, s, hand.gcp_frame);
}

/// Uniform random group configurations that are collision-free.
Eigen::VectorXd randomValid(MotionValidator& v, std::mt19937_64& rng) {
  const RobotModel& m = v.world().model();
  const Eigen::VectorXd lo = v.group().gather(m.lowerLimits()), hi = v.group().gather(m.upperLimits());
  for (;;) {
    Eigen::VectorXd q(v.group().size());
    for (int i = 0; i < q.size(); ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    if (v.isValid(q)) return q;
  }
}

TEST(FloatingLinks, MoveOnlyTheListedLinksRigidly) {
  const auto scene = compareFree();
  const HandSpec& hand = scene->robot->hands.front();
  CollisionWorld world(scene);
  const RobotState before = world.state();
  const std::vector<int> links = handSubtreeLinks(scene->robot->model, hand);
  ASSERT_GT(links.size(), 5u);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 3.0);  // far above everything
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  world.setFloatingLinks(links, X);
  for (std::size_t l = 0; l < before.X_WL.size(); ++l) {
    const bool moved = std::find(links.begin(), links.end(), static_cast<int>(l)) != links.end();
    const Eigen::Isometry3d expected = moved ? X * before.X_WL[l] : before.X_WL[l];
    EXPECT_LT((world.state().X_WL[l].matrix() - expected.matrix()).norm(), 1e-12) << l;
  }
  // Configuration changes keep the offset; clearing restores the kinematic poses.
  world.setConfiguration(scene->q_start);
  EXPECT_LT((world.state().X_WL[links[0]].matrix() - (X * before.X_WL[links[0]]).matrix()).norm(), 1e-12);
  world.clearFloatingLinks();
  EXPECT_LT((world.state().X_WL[links[0]].matrix() - before.X_WL[links[0]].matrix()).norm(), 1e-12);
}

TEST(FloatingLinks, TheFreeHandInsideTheTableCollides) {
  const auto scene = compareFree();
  const HandSpec& hand = scene->robot->hands.front();
  CollisionWorld world(scene);
  const std::vector<int> links = handSubtreeLinks(scene->robot->model, hand);
  auto anyHit = [&] {
    for (int l : links)
      if (world.linkHitsEnvironment(l)) return true;
    return false;
  };
  EXPECT_FALSE(anyHit());
  // Move the hand so that its base sits 0.4 m inside the table top (z 0.85, centre y 0.8).
  const Eigen::Vector3d p = world.state().X_WL[hand.base_link].translation();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.8, 0.45) - p;
  world.setFloatingLinks(links, X);
  EXPECT_TRUE(anyHit());
}

TEST(Ik, ReachesRandomReachableTargets) {
  const auto scene = compareFree();
  const HandSpec& hand = scene->robot->requireHand("right", "t");
  CollisionWorld world(scene);
  MotionValidator v(world, scene->groupForHand("right"), scene->q_start, 0.01);
  std::mt19937_64 rng(11);
  const IkOptions o;
  int solved = 0;
  const int n = 12;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q_target = randomValid(v, rng);
    const Eigen::Isometry3d X_WT = gcpPose(*scene, hand, v.fullConfiguration(q_target));
    const IkResult r = solveIk(v, hand.gcp_frame, X_WT, v.group().gather(scene->q_start), rng, o);
    if (!r.solved()) continue;
    ++solved;
    // The solution really puts the GCP there, within the limits, collision-free.
    const Eigen::Isometry3d X = gcpPose(*scene, hand, v.fullConfiguration(r.q));
    EXPECT_LE((X.translation() - X_WT.translation()).norm(), o.position_tolerance + 1e-12);
    EXPECT_LE(Eigen::AngleAxisd(X.linear() * X_WT.linear().transpose()).angle(), o.rotation_tolerance + 1e-12);
    EXPECT_TRUE(v.isValid(r.q));
  }
  // Every target is reachable by construction; 20 restarts may still miss a rare one.
  EXPECT_GE(solved, n - 1);
}

TEST(Ik, ReportsFailureOnUnreachableTargetsWithinItsBudget) {
  const auto scene = compareFree();
  const HandSpec& hand = scene->robot->requireHand("right", "t");
  CollisionWorld world(scene);
  MotionValidator v(world, scene->groupForHand("right"), scene->q_start, 0.01);
  std::mt19937_64 rng(3);
  IkOptions o;
  o.max_attempts = 5;
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() = Eigen::Vector3d(0.0, 3.0, 1.0);  // 3 m in front: beyond any arm
  const IkResult r = solveIk(v, hand.gcp_frame, X_WT, v.group().gather(scene->q_start), rng, o);
  EXPECT_FALSE(r.solved());
  EXPECT_EQ(r.status, IkStatus::NotReached);
  EXPECT_EQ(r.attempts, 5);
  EXPECT_LE(r.iterations, 5 * o.max_iterations);
  EXPECT_GT(r.position_error, 1.0);
}

TEST(RrtConnect, SolvesAFreeProblemWithValidEdges) {
  const auto scene = compareFree();
  CollisionWorld world(scene);
  const JointGroup& g = scene->groupForHand("right");
  MotionValidator v(world, g, scene->q_start, 0.01);
  std::mt19937_64 rng(5);
  const Eigen::VectorXd start = g.gather(scene->q_start);
  const Eigen::VectorXd goal = randomValid(v, rng);
  RrtConnectOptions o;
  o.termination.timeout_s = 0.0;
  o.termination.max_iterations = 5000;
  const RrtConnectResult r = planRrtConnect(v, start, goal, rng, o);
  ASSERT_TRUE(r.solved);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), start);
  EXPECT_EQ(r.path.back(), goal);
  MotionValidator fine(world, g, scene->q_start, 0.002);
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(fine.isEdgeValid(r.path[i - 1], r.path[i])) << i;
}

TEST(RrtConnect, WithoutAGoalTreeItGrowsButNeverSolvesWithinItsBudget) {
  // No goal root at all (what a search sees before IK-RRT has found a goal): the start tree
  // grows, nothing connects, and the iteration count is what the caller ran.
  const auto scene = compareFree();
  CollisionWorld world(scene);
  const JointGroup& g = scene->groupForHand("right");
  MotionValidator v(world, g, scene->q_start, 0.01);
  std::mt19937_64 rng(6);
  BiRrt rrt(v, g.gather(scene->q_start), {});
  for (int k = 0; k < 50; ++k) rrt.iterate(rng);  // no goal root: only the start tree grows
  EXPECT_FALSE(rrt.solved());
  EXPECT_EQ(rrt.iterations(), 50);
  EXPECT_GT(rrt.nodes(), 1);
}

GraspPlannerOptions fewGrasps(int n) {
  GraspPlannerOptions o;
  o.count = n;
  o.max_trials = 400L * n;
  return o;
}

TEST(GraspPlanner, GraspsAreForceClosureAndTheOpenHandIsCollisionFree) {
  const auto scene = compareFree();
  const GraspSet set = planGrasps(scene, fewGrasps(6), 1);
  ASSERT_EQ(set.grasps.size(), 6u) << set.trials << " trials";
  const HandSpec& hand = scene->robot->requireHand(set.hand, "t");
  const RobotModel& m = scene->robot->model;
  // Re-place the free hand at each grasp: the open hand touches nothing, the closed one holds.
  CollisionWorld world(scene);
  OwsCache cache;
  const GraspEvaluator eval(*scene, {}, cache);
  Eigen::VectorXd q0 = scene->q_start;
  applyPreshape(hand, 0, q0);
  const Eigen::Isometry3d X_WG0 = gcpPose(*scene, hand, q0);
  const std::vector<int> links = handSubtreeLinks(m, hand);
  for (const auto& g : set.grasps) {
    EXPECT_TRUE(g.quality > 0.0);
    EXPECT_GE(g.contacts, 3);
    world.setConfiguration(q0);
    world.setFloatingLinks(links, scene->object.X_WO * g.X_OG * X_WG0.inverse());
    for (int l : links) {
      EXPECT_FALSE(world.linkHitsObject(l)) << m.links[l].name;
      EXPECT_FALSE(world.linkHitsEnvironment(l)) << m.links[l].name;
    }
    const HandClosingResult closing = closeHand(world, hand, q0);
    const GraspScore score = eval.score(closing.contacts);
    EXPECT_TRUE(score.force_closure);
    EXPECT_NEAR(score.quality, g.quality, 1e-9);
    for (const auto& [name, value] : g.finger_values)
      EXPECT_NEAR(closing.q[m.joints[m.findJoint(name)].q_index], value, 1e-12) << name;
  }
}

TEST(GraspPlanner, SameSeedSameGraspsAndAJsonRoundTrip) {
  const auto scene = compareFree();
  const GraspSet a = planGrasps(scene, fewGrasps(3), 4), b = planGrasps(scene, fewGrasps(3), 4);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i) EXPECT_TRUE(a.grasps[i].X_OG.isApprox(b.grasps[i].X_OG, 0.0));
  const GraspSet c = graspSetFromJson(graspSetToJson(a), "t.json");
  ASSERT_EQ(c.grasps.size(), a.grasps.size());
  EXPECT_EQ(c.hand, a.hand);
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_LT((c.grasps[i].X_OG.matrix() - a.grasps[i].X_OG.matrix()).norm(), 1e-12);
    EXPECT_EQ(c.grasps[i].finger_values, a.grasps[i].finger_values);
    EXPECT_EQ(c.grasps[i].quality, a.grasps[i].quality);
  }
  EXPECT_NE(
      test::errorOf([] { graspSetFromJson(R"({"format": 1, "hand": "right"})", "g.json"); }).find("g.json: grasps"),
      std::string::npos);
  EXPECT_NE(test::errorOf([] {
              graspSetFromJson(R"({"format": 1, "hand": "right", "grasps": [{"gcp_pose_object": {"xyz": [0, 0]}}]})",
                               "g.json");
            }).find("grasps[0].gcp_pose_object"),
            std::string::npos);
}

TEST(Reachability, MapsSampledPosesAndRoundTrips) {
  const auto scene = compareFree();
  const HandSpec& hand = scene->robot->requireHand("right", "t");
  const JointGroup& g = scene->groupForHand("right");
  ReachabilityOptions o;  // coarse, so that 200k samples cover the workspace densely
  o.samples = 200000;
  o.voxel_size = 0.1;
  o.roll_bins = 2;
  const ReachabilityMap map =
      ReachabilityMap::build(*scene->robot, g, hand.gcp_frame, hand.approach_G, scene->q_start, o, 1);
  EXPECT_GT(map.filledBins(), 0);
  EXPECT_LT(map.filledBins(), map.totalBins());
  // Far away: outside the grid.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(0, 5, 1);
  EXPECT_FALSE(map.isReachable(far));
  EXPECT_EQ(map.binOf(far), -1);
  // Poses of fresh random configurations land mostly in reached bins (sampling leaves holes).
  std::mt19937_64 rng(99);
  const Eigen::VectorXd lo = g.gather(scene->robot->model.lowerLimits()),
                        hi = g.gather(scene->robot->model.upperLimits());
  int hits = 0;
  const int n = 500;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd q = scene->q_start;
    for (int i = 0; i < g.size(); ++i) q[g.q_indices[i]] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    RobotState s;
    s.q = q;
    updateKinematics(scene->robot->model, Eigen::Isometry3d::Identity(), s);
    hits += map.isReachable(framePose(scene->robot->model, s, hand.gcp_frame));
  }
  EXPECT_GT(hits, n * 8 / 10);
  const auto path = (test::scratchDir() / "map.bin").string();
  map.save(path);
  const ReachabilityMap back = ReachabilityMap::load(path);
  EXPECT_EQ(back.filledBins(), map.filledBins());
  EXPECT_EQ(back.group(), map.group());
  const Eigen::Isometry3d X_RG = gcpPose(*scene, hand, scene->q_start);
  EXPECT_EQ(back.binOf(X_RG), map.binOf(X_RG));
  EXPECT_EQ(back.isReachable(X_RG), map.isReachable(X_RG));
  const auto bad = test::writeFile(test::scratchDir(), "bad.bin", "GSRMxx");
  EXPECT_NE(test::errorOf([&] { ReachabilityMap::load(bad); }).find("bad.bin"), std::string::npos);
}

BaselineOptions baselineBudget() {
  BaselineOptions o;
  o.termination.timeout_s = 0.0;  // budgets decide: deterministic
  o.termination.max_iterations = 3000;
  o.grasp_planner = fewGrasps(10);
  return o;
}

void expectValidPlan(const std::shared_ptr<const Scene>& scene, const Plan& plan) {
  test::expectSingleArmPlanContract(scene, plan);
  if (::testing::Test::HasFatalFailure()) return;
  // The grasp is the hand closed at the path's end.
  const PlanArm& arm = plan.arms[0];
  const JointGroup& g = scene->robot->requireGroup(arm.group, "t");
  CollisionWorld world(scene);
  const HandSpec& hand = scene->robot->requireHand(arm.hand, "t");
  Eigen::VectorXd q = scene->q_start;
  applyPreshape(hand, 0, q);
  g.scatter(arm.path.back(), q);
  const HandClosingResult closing = closeHand(world, hand, q);
  EXPECT_EQ(closing.contacts.size(), plan.grasp.contacts.size());
  for (const char* key : {"grasp_planning_time_s", "ik_time_s", "motion_planning_time_s", "planned_grasps", "ik_calls"})
    EXPECT_TRUE(plan.stats.extra.count(key)) << key;
}

TEST(StepwiseRrtContract, CompareFreeWithinABudget) {
  const auto scene = compareFree();
  const Plan plan = planStepwiseRrt(scene, baselineBudget(), 2);
  expectValidPlan(scene, plan);
  EXPECT_EQ(plan.planner, "rrt");
  EXPECT_GE(plan.stats.extra.at("ik_calls"), 1.0);
}

TEST(IkRrtContract, CompareFreeWithinABudget) {
  const auto scene = compareFree();
  const Plan plan = planIkRrt(scene, baselineBudget(), 2);
  expectValidPlan(scene, plan);
  EXPECT_EQ(plan.planner, "ik-rrt");
  EXPECT_GE(plan.stats.extra.at("goal_roots"), 1.0);
}

TEST(StepwiseRrt, APathThatFailsTheSolutionCheckIsPlannedAgain) {
  // A search resolution of 1 m (one check per tree edge) lets RRT-Connect pass the fingers
  // through the spray bottle now and then; the 2 mm solution check must catch such a path and
  // the planner plan again, so that every returned plan passes the contract's 2 mm check.
  // Several seeds, so that some of them meet such a path whatever the rounding of the day.
  BaselineOptions o;
  o.termination.timeout_s = 0.0;
  o.termination.max_iterations = 5000;
  o.grasp_planner.count = 10;
  o.edge_resolution_m = 1.0;
  double failing = 0.0;
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Plan plan = planStepwiseRrt(compareFree(), o, seed);
    const auto it = plan.stats.extra.find("paths_failing_solution_check");
    if (it != plan.stats.extra.end()) failing += it->second;
    if (!plan.success()) continue;  // a budget may run out; what is returned must be valid
    ++solved;
    expectValidPlan(compareFree(), plan);
  }
  EXPECT_GE(solved, 5);
  EXPECT_GE(failing, 1.0) << "no seed met a path that fails the 2 mm check: the test checks nothing";
}

TEST(BaselinesContract, SameSeedSamePlan) {
  const auto scene = compareFree();
  for (auto planner : {&planStepwiseRrt, &planIkRrt}) {
    const Plan a = planner(scene, baselineBudget(), 9), b = planner(scene, baselineBudget(), 9);
    ASSERT_EQ(a.status, b.status);
    ASSERT_EQ(a.arms[0].path.size(), b.arms[0].path.size());
    for (std::size_t i = 0; i < a.arms[0].path.size(); ++i) EXPECT_EQ(a.arms[0].path[i], b.arms[0].path[i]);
    EXPECT_EQ(a.arms[0].pruned_path.size(), b.arms[0].pruned_path.size());
    EXPECT_EQ(a.grasp.quality, b.grasp.quality);
    EXPECT_EQ(a.stats.nodes, b.stats.nodes);
  }
}

TEST(Baselines, RefuseAnUnboundedSearch) {
  BaselineOptions o;
  o.termination.timeout_s = 0.0;
  o.termination.max_iterations = 0;
  EXPECT_NE(test::errorOf([&] { planIkRrt(compareFree(), o, 1); }).find("termination"), std::string::npos);
  EXPECT_NE(test::errorOf([&] { planStepwiseRrt(compareFree(), o, 1); }).find("termination"), std::string::npos);
}

TEST(Baselines, ReachabilityMapMustMatchTheGroup) {
  const auto scene = compareFree();
  const HandSpec& hand = scene->robot->requireHand("right", "t");
  ReachabilityOptions ro;
  ro.samples = 1000;
  auto map = std::make_shared<ReachabilityMap>(
      ReachabilityMap::build(*scene->robot, scene->robot->requireGroup("right_arm", "t"), hand.gcp_frame,
                             hand.approach_G, scene->q_start, ro, 1));
  BaselineOptions o = baselineBudget();
  o.reachability = map;
  EXPECT_NE(test::errorOf([&] { planStepwiseRrt(scene, o, 1); }).find("reachability: the map is for group"), std::string::npos);
}

}  // namespace
}  // namespace graspsim
