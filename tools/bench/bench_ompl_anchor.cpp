// An outside anchor for the motion core: our RRT-Connect against OMPL's RRTConnect on the same
// start and goal configurations, both checking states and edges with our collision world and
// MotionValidator (so the edge resolution is the same by construction: metres of robot
// motion). Goals: collision-free IK solutions of grasps planned for the free hand on
// compare_free and compare_obstacle (the goals the stepwise pipeline plans to). Each run r uses
// goal r mod (number of goals); ours is seeded with seed + r, OMPL's global seed is set once
// (OMPL seeds its generators from it in creation order), so both sequences are reproducible.
// Prints median times per scene and the median time ratio ours / OMPL, for ours as the
// stepwise pipeline runs it (planRrtConnect: a direct start-goal connection is tried first)
// and without that first attempt (plain RRT-Connect iterations, as OMPL's). Built only when
// OMPL is found (optional dependency of the benchmarks).
//
//   bench_ompl_anchor [--runs 50] [--seed 1] [--timeout 10] [--range R] [--grasps 60] [--scenes DIR]

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>

#include "collision/collision_world.h"
#include "grasp/grasp_planner.h"
#include "motion/ik.h"
#include "motion/motion_validator.h"
#include "motion/rrt_connect.h"
#include "scene/scene.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

Eigen::VectorXd toEigen(const ob::State* s, int n) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = v->values[i];
  return q;
}

/// OMPL's edge check delegated to ours: the same points are checked in the same order.
class DelegatingMotionValidator : public ob::MotionValidator {
 public:
  DelegatingMotionValidator(const ob::SpaceInformationPtr& si, graspsim::MotionValidator& v)
      : ob::MotionValidator(si), v_(v) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = v_.isEdgeValid(toEigen(s1, v_.group().size()), toEigen(s2, v_.group().size()));
    (ok ? valid_ : invalid_)++;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    // In order from s1, at our resolution: the last valid point is where the edge stops.
    const int n = v_.group().size();
    const Eigen::VectorXd q1 = toEigen(s1, n), q2 = toEigen(s2, n);
    const int steps = v_.edgeChecks(q1, q2);
    for (int k = 1; k <= steps; ++k) {
      if (!v_.isValid(q1 + (q2 - q1) * (static_cast<double>(k) / steps))) {
        const double t = static_cast<double>(k - 1) / steps;
        if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
        last_valid.second = t;
        invalid_++;
        return false;
      }
    }
    valid_++;
    return true;
  }

 private:
  graspsim::MotionValidator& v_;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Our RRT-Connect against OMPL's RRTConnect with the same validity checking"};
  int runs = 50;
  unsigned seed = 1;
  double timeout = 10.0, range = 1.0;
  int grasp_count = 60;
  std::string scenes = GRASPSIM_SOURCE_DIR "/scenes";
  app.add_option("--runs", runs, "Runs per scene")->capture_default_str();
  app.add_option("--seed", seed, "First seed")->capture_default_str();
  app.add_option("--timeout", timeout, "Time-out per run (s)")->capture_default_str();
  app.add_option("--range", range, "OMPL's range (our longest extension is 1.0 rad)")->capture_default_str();
  app.add_option("--scenes", scenes, "Scene folder")->capture_default_str();
  app.add_option("--grasps", grasp_count, "Grasps planned per scene for the IK goals")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (runs < 1 || grasp_count < 1 || !(timeout > 0.0) || !(range > 0.0)) {
    std::cerr << "bench_ompl_anchor: --runs, --grasps, --timeout and --range must be positive\n";
    return 2;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(seed);
  std::cout << std::fixed << std::setprecision(2);
  std::vector<double> ratios_all, plain_all;
  for (const char* name : {"compare_free", "compare_obstacle"}) {
    const auto scene = graspsim::loadScene(scenes + "/" + name + ".yaml");
    const graspsim::HandSpec& hand = scene->robot->requireHand(scene->task.hands.front(), "scene");
    const graspsim::JointGroup& group = scene->groupForHand(hand.name);
    graspsim::CollisionWorld world(scene);
    Eigen::VectorXd q0 = scene->q_start;
    graspsim::applyPreshape(hand, 0, q0);
    graspsim::MotionValidator validator(world, group, q0, 0.01);
    const Eigen::VectorXd start = group.gather(q0);

    // Goals: collision-free IK solutions of planned grasps.
    graspsim::GraspPlannerOptions gp;
    gp.count = grasp_count;
    const graspsim::GraspSet grasps = graspsim::planGrasps(scene, gp, seed);
    std::vector<Eigen::VectorXd> goals;
    std::mt19937_64 ik_rng(seed);
    for (const auto& g : grasps.grasps) {
      const auto r = graspsim::solveIk(validator, hand.gcp_frame, scene->object.X_WO * g.X_OG, start, ik_rng);
      if (r.solved()) goals.push_back(r.q);
    }
    if (goals.empty()) {
      std::cout << name << ": no collision-free IK goal among " << grasps.grasps.size() << " grasps; skipped\n";
      continue;
    }

    auto space = std::make_shared<ob::RealVectorStateSpace>(group.size());
    ob::RealVectorBounds bounds(group.size());
    const Eigen::VectorXd lo = group.gather(scene->robot->model.lowerLimits()),
                          hi = group.gather(scene->robot->model.upperLimits());
    for (int i = 0; i < group.size(); ++i) {
      bounds.setLow(i, lo[i]);
      bounds.setHigh(i, hi[i]);
    }
    space->setBounds(bounds);
    std::vector<double> ours, plain, theirs, ratios, plain_ratios;
    int ours_solved = 0, plain_solved = 0, theirs_solved = 0;
    for (int r = 0; r < runs; ++r) {
      const Eigen::VectorXd& goal = goals[static_cast<std::size_t>(r) % goals.size()];
      // Ours.
      std::mt19937_64 rng(seed + static_cast<unsigned>(r));
      graspsim::RrtConnectOptions ro;
      ro.termination.timeout_s = timeout;
      auto t = Clock::now();
      const auto mine = graspsim::planRrtConnect(validator, start, goal, rng, ro);
      const double t_ours = std::chrono::duration<double>(Clock::now() - t).count();
      // Ours without the first direct connection.
      std::mt19937_64 rng_plain(seed + static_cast<unsigned>(r));
      t = Clock::now();
      graspsim::BiRrt birrt(validator, start, ro);
      birrt.addGoalRoot(goal);
      while (!birrt.solved() && std::chrono::duration<double>(Clock::now() - t).count() < timeout)
        birrt.iterate(rng_plain);
      const double t_plain = std::chrono::duration<double>(Clock::now() - t).count();
      // OMPL, same start, goal and checking.
      og::SimpleSetup ss(space);
      const int n = group.size();
      ss.setStateValidityChecker([&](const ob::State* s) { return validator.isValid(toEigen(s, n)); });
      ss.getSpaceInformation()->setMotionValidator(
          std::make_shared<DelegatingMotionValidator>(ss.getSpaceInformation(), validator));
      ob::ScopedState<> s(space), g(space);
      for (int i = 0; i < n; ++i) {
        s[i] = start[i];
        g[i] = goal[i];
      }
      ss.setStartAndGoalStates(s, g);
      auto planner = std::make_shared<og::RRTConnect>(ss.getSpaceInformation());
      planner->setRange(range);
      ss.setPlanner(planner);
      ss.setup();
      t = Clock::now();
      const ob::PlannerStatus status = planner->ob::Planner::solve(timeout);
      const double t_ompl = std::chrono::duration<double>(Clock::now() - t).count();
      const bool omple_solved = status == ob::PlannerStatus::EXACT_SOLUTION;
      ours_solved += mine.solved;
      plain_solved += birrt.solved();
      if (birrt.solved()) plain.push_back(t_plain);
      theirs_solved += omple_solved;
      if (mine.solved) ours.push_back(t_ours);
      if (omple_solved) theirs.push_back(t_ompl);
      if (mine.solved && omple_solved) ratios.push_back(t_ours / t_ompl);
      if (birrt.solved() && omple_solved) plain_ratios.push_back(t_plain / t_ompl);
    }
    std::cout << name << " (" << goals.size() << " IK goals, " << runs << " runs, seeds " << seed << ".."
              << seed + runs - 1 << "): ours solved " << ours_solved << ", median " << 1000.0 * median(ours)
              << " ms; OMPL RRTConnect (range " << range << ") solved " << theirs_solved << ", median "
              << 1000.0 * median(theirs) << " ms; ratio of medians " << median(ours) / median(theirs)
              << ", median per-run ratio ours/OMPL " << median(ratios) << "\n";
    std::cout << "  without the first direct connection: ours solved " << plain_solved << ", median "
              << 1000.0 * median(plain) << " ms, ratio of medians " << median(plain) / median(theirs)
              << ", median per-run ratio " << median(plain_ratios) << "\n";
    ratios_all.insert(ratios_all.end(), ratios.begin(), ratios.end());
    plain_all.insert(plain_all.end(), plain_ratios.begin(), plain_ratios.end());
  }
  std::cout << "all scenes: median per-run time ratio ours / OMPL = " << median(ratios_all)
            << " (target <= 1.0); without "
            << "the first direct connection " << median(plain_all) << "\n";
  return 0;
}
