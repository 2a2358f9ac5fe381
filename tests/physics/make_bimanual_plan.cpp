// Writes tests/physics/data/sideboard_wok.bimanual.plan.json: a hand-made two-arm plan for the
// wok on the sideboard, in the layout the bimanual planner writes (plan.h: arms[] with hands
// "left" and "right", each with its joint names, pruned path and closed finger values; the
// union of both grasps in plan.grasp, hand "both").
//
// Each hand takes the outer bar of the loop handle on its side (bar along world y, 18 mm thick,
// centreline 0.211 m from the wok's axis at rim height) from above: the grasp fixture
// (grasp_fixture.h) drives the GCP down onto the bar by IK, stops at the first contact and
// closes the fingers kinematically until they touch. Candidates (approach direction on a grid,
// roll about it) are tried in a fixed order; pairs of one-hand grasps with the thumb and at
// least three other fingers on the bar, whose lift is kinematically straight, are replayed with
// the lift test, and the first pair that holds is written (see the selection in run()).
//
//   build/tests/make_bimanual_plan [OUT.json]      (default: the data file above)

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "control/cartesian.h"
#include "dynamics/lift_trial.h"
#include "grasp_fixture.h"
#include "physics_util.h"

namespace graspsim {
namespace {

struct Candidate {
  double elevation_deg, azimuth_deg, roll_deg;
};

/// One-hand grasps of the handle on the hand's side, in candidate order: approach directions on
/// a grid (elevation below the horizon, azimuth about z), rolls about them, kept when the finger
/// joint axes (the GCP's y axis, which is the hand base's y) lie within 53 deg of the bar's
/// direction (world y), so that the fingers curl around the bar.
std::vector<std::pair<Candidate, Plan>> oneHandGrasps(const std::shared_ptr<const Scene>& scene, const std::string& hand,
                                                      std::size_t wanted) {
  const double side = hand == "right" ? 1.0 : -1.0;  // +x is the robot's right
  const Eigen::Vector3d centre = scene->object.X_WO * Eigen::Vector3d(side * 0.211, 0.0, 0.091);
  std::vector<std::pair<Candidate, Plan>> out;
  for (int el = -30; el >= -70; el -= 10)
    for (int az = 90; az <= 270; az += 15)
      for (int roll = 0; roll < 360; roll += 45) {
        // Mirror the azimuth for the left hand (x -> -x).
        const double e = el * M_PI / 180.0, a = (side > 0 ? az : 180 - az) * M_PI / 180.0;
        const Eigen::Vector3d approach(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
        test::GraspTarget t;
        t.R_WG = test::approachFrame(approach, roll * M_PI / 180.0);
        if (std::abs(t.R_WG(1, 1)) < 0.6) continue;
        t.p_gcp_W = centre;
        t.standoff = 0.08;
        // Through a point above and outside the handle: a straight joint-space edge from the
        // start would sweep the fingers through the wok's rim.
        t.via_W = {centre + Eigen::Vector3d(side * 0.12, -0.08, 0.15)};
        t.overshoot = 0.02;
        std::string why;
        auto plan = test::makeGraspPlan(scene, hand, t, &why, 4, true);
        if (std::getenv("WHY")) std::printf("%s el %d az %d roll %d: %s\n", hand.c_str(), el, az, roll, plan ? "ok" : why.c_str());
        if (plan) {
          out.push_back({{double(el), double(az), double(roll)}, *plan});
          if (out.size() >= wanted) return out;
        }
      }
  return out;
}

/// The lift, kinematically: both GCPs of the grasp configuration moved up by the lift height with
/// the lift test's Cartesian controller (the union of both arms, orientation held). True if both
/// arrive within 2 mm of straight up — false when a joint limit (typically a wrist) makes the
/// reference bend away, which would drag the hands apart while they hold a rigid object.
bool liftIsStraight(const Scene& scene, const Plan& plan) {
  const RobotModel& model = scene.robot->model;
  Eigen::VectorXd q = scene.q_start;
  JointGroup all;
  all.name = "lift";
  std::vector<int> gcps;
  for (const PlanArm& arm : plan.arms) {
    const JointGroup g = makeJointGroup(model, arm.group, arm.joint_names, "plan");
    g.scatter(arm.pruned_path.back(), q);
    all.q_indices.insert(all.q_indices.end(), g.q_indices.begin(), g.q_indices.end());
    all.joints.insert(all.joints.end(), g.joints.begin(), g.joints.end());
    gcps.push_back(scene.robot->findHand(arm.hand)->gcp_frame);
  }
  CartesianController ctl(model, scene.X_WR, all, gcps, Eigen::VectorXd::Ones(all.size()), q);
  const std::vector<Eigen::Isometry3d> X0 = ctl.framePoses();
  const double h = scene.task.lift_height, v = 0.1, dt = 1e-3;
  const int n = static_cast<int>(std::ceil(h / v / dt));
  for (int k = 1; k <= n + 200; ++k) {
    const double z = std::min(h, v * k * dt);
    std::vector<Eigen::Isometry3d> X = X0;
    for (auto& x : X) x.translation().z() += z;
    ctl.step(X, std::vector<Eigen::Vector3d>(X.size(), Eigen::Vector3d(0, 0, k <= n ? v : 0.0)), dt);
  }
  const std::vector<Eigen::Isometry3d> X1 = ctl.framePoses();
  for (std::size_t i = 0; i < X1.size(); ++i)
    if ((X1[i].translation() - X0[i].translation() - Eigen::Vector3d(0, 0, h)).norm() > 0.002) return false;
  return true;
}

int run(const std::string& out_path) {
  const auto scene = loadScene(test::sourcePath("scenes/sideboard_wok.yaml"));
  const auto rights = oneHandGrasps(scene, "right", 12), lefts = oneHandGrasps(scene, "left", 12);
  std::printf("one-hand grasps: right %zu, left %zu\n", rights.size(), lefts.size());
  if (rights.empty() || lefts.empty()) {
    std::fprintf(stderr, "no one-hand grasp of a handle for one of the hands\n");
    return 1;
  }
  // Pairs whose lift is kinematically straight first, in candidate order, then (if none of them
  // holds) the others: the first whose replay holds with neither hand slipping more than 2 cm
  // even during the lift (no drop_time), else the first that holds, else the first pair.
  std::optional<Plan> chosen, held, first;
  for (const bool straight : {true, false})
    for (const auto& [cl, pl] : lefts)
      for (const auto& [cr, pr] : rights) {
        if (chosen || (!straight && held)) continue;
        Plan plan = pl;
        plan.planner = "test-fixture (bimanual)";
        plan.arms = {pl.arms[0], pr.arms[0]};  // the scene's order: left, right
        plan.grasp = {};
        plan.grasp.hand = "both";
        for (const Plan* p : {&pl, &pr}) {
          plan.grasp.hand_joint_values.insert(p->grasp.hand_joint_values.begin(), p->grasp.hand_joint_values.end());
          plan.grasp.contacts.insert(plan.grasp.contacts.end(), p->grasp.contacts.begin(), p->grasp.contacts.end());
        }
        plan.grasp.force_closure = true;  // not evaluated here; the simulator is the judge
        if (liftIsStraight(*scene, plan) != straight) continue;
        const LiftVerdict v = runLiftTest(*scene, plan);
        std::printf("pair (left el %.0f az %.0f roll %.0f, right el %.0f az %.0f roll %.0f, lift %s): %s (%s; rise %.3f m, hold slip %.4f m, "
                    "%.1f deg, %s)\n",
                    cl.elevation_deg, cl.azimuth_deg, cl.roll_deg, cr.elevation_deg, cr.azimuth_deg, cr.roll_deg,
                    straight ? "straight" : "bent at a joint limit", v.held ? "HELD" : "DROPPED", v.reason.c_str(), v.rise_m, v.slip_m,
                    v.rotation_deg,
                    v.drop_time_s ? ("slipped > 2 cm " + std::to_string(*v.drop_time_s) + " s into the lift").c_str() : "no slip in the lift");
        if (!first) first = plan;
        if (v.held && !held) held = plan;
        if (v.held && !v.drop_time_s) chosen = plan;
      }
  if (!chosen) chosen = held;
  if (!chosen) std::printf("no pair holds; writing the first\n");
  if (!first) {
    std::fprintf(stderr, "no pair of one-hand grasps with a straight lift\n");
    return 1;
  }
  savePlan(chosen ? *chosen : *first, out_path);
  std::printf("wrote %s\n", out_path.c_str());
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : graspsim::test::sourcePath("tests/physics/data/sideboard_wok.bimanual.plan.json");
  return graspsim::run(out);
}
