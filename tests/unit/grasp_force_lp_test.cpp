// The grasp force LP (grasp/grasp_force_lp.h): analytic cases with known answers, agreement
// with the force-closure test where the two must agree, an independent brute-force solution
// (vertex enumeration), and two threads scoring at once. Random numbers come from raw
// std::mt19937_64 output (fully specified by the standard).
//
// Tolerances: GLPK's simplex meets its bounds to 1e-7 (tol_bnd, relative after scaling), so a
// margin is exact to ~1e-7 relative; the analytic checks allow 1e-6. A physical reading: on a
// 1 kg object 1e-6 of the weight is 10 uN, far below any force the simulator resolves.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "core/error.h"
#include "grasp/grasp_force_lp.h"
#include "grasp/wrench_space.h"
#include "test_util.h"

namespace graspsim {
namespace {

constexpr double kG = 9.81;

using test::randomUnit;
using test::uniform;
using test::uniform01;

Wrench force(const Eigen::Vector3d& f) {
  Wrench w = Wrench::Zero();
  w.head<3>() = f;
  return w;
}

/// A box of half-width a along x pinched by two prismatic fingers along x, each pressing with
/// at most `grip` N: contact 0 at +a (finger moves toward -x when closing), contact 1 at -a. The
/// pyramids' first edge points along +z, so the vertical friction capacity is exactly mu F_n.
GraspForceProblem pinch(double mu, double grip, double a = 0.03) {
  GraspForceProblem pr;
  pr.pyramid = {mu, 8};
  pr.joints = {{"right", 1.0, grip}, {"left", 1.0, grip}};
  ForceContact c0, c1;
  c0.contact = {Eigen::Vector3d(a, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1)};
  c0.jacobian = {{0, Eigen::Vector3d(-1, 0, 0)}};  // closing moves the pad toward -x
  c1.contact = {Eigen::Vector3d(-a, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 0, 1)};
  c1.jacobian = {{1, Eigen::Vector3d(1, 0, 0)}};
  pr.contacts = {c0, c1};
  return pr;
}

// Two opposed frictional contacts pinching with grip F hold a weight W iff 2 mu F >= W: each
// carries W / 2 by friction (the torque balance about the CoM splits it evenly), which needs a
// normal force W / (2 mu) per pad. So the margin is exactly 2 mu F / W.
TEST(GraspForceLp, PinchHoldsWeightIffFrictionTimesGripSuffices) {
  const double mass = 0.25, factor = 1.5, mu = 0.48;
  const double W = mass * kG * factor;
  const double threshold = W / (2.0 * mu);  // grip at which the margin is exactly 1
  for (double grip : {0.5 * threshold, 0.99 * threshold, 1.01 * threshold, 20.0}) {
    const GraspForceResult r = solveGraspForces(pinch(mu, grip), {force(Eigen::Vector3d(0, 0, -W))});
    EXPECT_NEAR(r.margin, 2.0 * mu * grip / W, 1e-6 * r.margin) << grip;
    EXPECT_EQ(r.margin >= 1.0, grip >= threshold) << grip;
    ASSERT_EQ(r.forces.size(), 2u);
    // At the least effort each pad presses W / (2 mu) and carries W / 2 upward.
    EXPECT_NEAR(-r.forces[0].x(), threshold, 1e-6 * threshold);
    EXPECT_NEAR(r.forces[0].z(), W / 2, 1e-6 * W);
    EXPECT_NEAR(r.forces[1].z(), W / 2, 1e-6 * W);
  }
}

// A revolute finger pressing through a lever arm L: the pad force is tau / L, so the margin of
// the same pinch falls as 1 / L, and doubling the grip doubles it: the torque limit binds.
TEST(GraspForceLp, TorqueLimitBindsThroughTheLeverArm) {
  const double mu = 0.5, tau = 0.6, W = 3.0, a = 0.03;
  for (double L : {0.03, 0.06, 0.1}) {
    GraspForceProblem pr = pinch(mu, tau, a);
    // Joint axes along -y / +y at (+-a, 0, -L): closing swings each pad toward the object, its
    // Jacobian at the contact a x (p - o) = (-+L, 0, 0).
    const Eigen::Vector3d o0(a, 0, -L), o1(-a, 0, -L);
    pr.contacts[0].jacobian = {{0, Eigen::Vector3d(0, -1, 0).cross(pr.contacts[0].contact.p - o0)}};
    pr.contacts[1].jacobian = {{1, Eigen::Vector3d(0, 1, 0).cross(pr.contacts[1].contact.p - o1)}};
    const double expected = 2.0 * mu * (tau / L) / W;
    EXPECT_NEAR(solveGraspForces(pr, {force(Eigen::Vector3d(0, 0, -W))}).margin, expected, 1e-6 * expected) << L;
    pr.joints[0].max_effort = pr.joints[1].max_effort = 2 * tau;
    EXPECT_NEAR(solveGraspForces(pr, {force(Eigen::Vector3d(0, 0, -W))}).margin, 2 * expected, 2e-6 * expected) << L;
  }
}

// With one finger weaker than the other the normal forces must still be equal (x balance), so
// the weaker grip decides.
TEST(GraspForceLp, WeakestFingerDecides) {
  GraspForceProblem pr = pinch(0.5, 10.0);
  pr.joints[1].max_effort = 4.0;
  const double W = 2.0;
  EXPECT_NEAR(solveGraspForces(pr, {force(Eigen::Vector3d(0, 0, -W))}).margin, 2 * 0.5 * 4.0 / W, 1e-6);
}

// Two point contacts cannot resist a twist about the line between them: a weight hanging at a
// distance d beside that line is never held. Soft-finger contacts (torsion k) resist it: each
// pad carries W / 2 by friction and W d / 2 by twist, |f_t| / mu + |tau| / k <= f_n, so the
// margin is exactly 2 mu k F / (W (k + mu d)) (the pyramid has edges along +-z, where the
// linearisation is exact).
TEST(GraspForceLp, SoftFingersResistTheTwistAboutThePinchLine) {
  const double mu = 0.6, F = 20.0, W = 2.5, d = 0.05;
  GraspForceProblem pr = pinch(mu, F);
  pr.com = Eigen::Vector3d(0, d, 0);
  const std::vector<Wrench> weight = {force(Eigen::Vector3d(0, 0, -W))};
  EXPECT_EQ(solveGraspForces(pr, weight).margin, 0.0);
  for (double k : {0.002, 0.01}) {
    for (auto& c : pr.contacts) c.torsion = k;
    const double expected = 2 * mu * k * F / (W * (k + mu * d));
    EXPECT_NEAR(solveGraspForces(pr, weight).margin, expected, 1e-6 * expected) << k;
  }
  // Prismatic fingers: the twist loads no joint, the same margin with the (zero) angular columns.
  pr.contacts[0].angular_jacobian = {{0, Eigen::Vector3d::Zero()}};
  pr.contacts[1].angular_jacobian = {{1, Eigen::Vector3d::Zero()}};
  EXPECT_NEAR(solveGraspForces(pr, weight).margin, 2 * mu * 0.01 * F / (W * (0.01 + mu * d)), 1e-6);
  pr.contacts[0].torsion = -1.0;
  EXPECT_THROW(solveGraspForces(pr, weight), Error);
}

/// The net wrench of contact forces about `com`.
Wrench netWrench(const GraspForceProblem& pr, const std::vector<Eigen::Vector3d>& f) {
  Wrench w = Wrench::Zero();
  for (std::size_t c = 0; c < f.size(); ++c) {
    w.head<3>() += f[c];
    w.tail<3>() += (pr.contacts[c].contact.p - pr.com).cross(f[c]);
  }
  return w;
}

// Balanced squeeze of a pinch whose fingers differ (10 N and 4 N): the normal forces must be
// equal (x balance), so the weaker finger saturates and the stronger presses only as hard:
// 4 N each, 8 N in all, no net wrench.
TEST(GraspForceLp, BalancedSqueezeMatchesTheWeakerFinger) {
  GraspForceProblem pr = pinch(0.5, 10.0);
  pr.joints[1].max_effort = 4.0;
  const SqueezeResult r = balancedSqueeze(pr);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.normal_force, 8.0, 1e-6);
  ASSERT_EQ(r.torques.size(), 2u);
  EXPECT_NEAR(r.torques[0], 4.0, 1e-6);
  EXPECT_NEAR(r.torques[1], 4.0, 1e-6);
  EXPECT_LT(netWrench(pr, r.forces).norm(), 1e-6);
}

// Three fingers against one thumb, every joint with the same grip (1 N, prismatic along x):
// saturating all four would push the object toward the thumb with 3 N - 1 N. Balanced, the
// fingers together press exactly as hard as the thumb, which saturates: 2 N of normal force in
// all, the fingers' torques summing to 1 N, each within [0, 1], and the torque about z balanced
// too (the fingers sit at y = -d, 0, +d).
TEST(GraspForceLp, BalancedSqueezeOfThreeFingersAgainstOneThumb) {
  const double a = 0.03, d = 0.02;
  GraspForceProblem pr;
  pr.pyramid = {0.5, 8};
  ForceContact thumb;
  thumb.contact = {Eigen::Vector3d(-a, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 0, 1)};
  thumb.jacobian = {{0, Eigen::Vector3d(1, 0, 0)}};
  pr.joints = {{"thumb", 1.0, 1.0}};
  pr.contacts = {thumb};
  for (int k = 0; k < 3; ++k) {
    ForceContact f;
    f.contact = {Eigen::Vector3d(a, (k - 1) * d, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1)};
    f.jacobian = {{k + 1, Eigen::Vector3d(-1, 0, 0)}};
    pr.joints.push_back({"finger" + std::to_string(k), 1.0, 1.0});
    pr.contacts.push_back(f);
  }
  const SqueezeResult r = balancedSqueeze(pr);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.normal_force, 2.0, 1e-6);
  EXPECT_NEAR(r.torques[0], 1.0, 1e-6);
  EXPECT_NEAR(r.torques[1] + r.torques[2] + r.torques[3], 1.0, 1e-6);
  for (double t : r.torques) {
    EXPECT_GE(t, -1e-9);
    EXPECT_LE(t, 1.0 + 1e-9);
  }
  EXPECT_LT(netWrench(pr, r.forces).norm(), 1e-6);
}

// Nothing balances a single contact, nor two contacts pushing the same way: no squeeze.
TEST(GraspForceLp, BalancedSqueezeNeedsOpposingContacts) {
  GraspForceProblem one = pinch(0.5, 10.0);
  one.contacts.pop_back();
  EXPECT_FALSE(balancedSqueeze(one).found);
  GraspForceProblem same = pinch(0.5, 10.0);
  same.contacts[1].contact.n = Eigen::Vector3d(1, 0, 0);
  same.contacts[1].contact.p = Eigen::Vector3d(0.03, 0.01, 0);
  same.contacts[1].jacobian = {{1, Eigen::Vector3d(-1, 0, 0)}};
  EXPECT_FALSE(balancedSqueeze(same).found);
  EXPECT_THROW(balancedSqueeze(pinch(0.5, 10.0), 0.0), Error);
}

// One contact cannot hold a weight it does not lie under, nor a tilted load even when it does:
// a force off the line through the CoM leaves a torque. (Directly below the CoM it carries the
// vertical weight, as a tray does.)
TEST(GraspForceLp, SingleContactNeverResistsTheLiftSet) {
  GraspForceProblem pr;
  pr.pyramid = {0.5, 8};
  pr.joints = {{"f", 1.0, 50.0}};
  ForceContact side;
  side.contact = {Eigen::Vector3d(0.03, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero()};
  side.jacobian = {{0, Eigen::Vector3d(-1, 0, 0)}};
  pr.contacts = {side};
  const Wrench down = force(Eigen::Vector3d(0, 0, -5));
  EXPECT_EQ(solveGraspForces(pr, {down}).margin, 0.0);
  ForceContact below;
  below.contact = {Eigen::Vector3d(0, 0, -0.03), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::Zero()};
  below.jacobian = {{0, Eigen::Vector3d(0, 0, 1)}};
  pr.contacts = {below};
  EXPECT_NEAR(solveGraspForces(pr, {down}).margin, 10.0, 1e-6);
  const double t = 10.0 * M_PI / 180;  // tilted well inside the cone (atan 0.5 = 26.6 deg)
  const GraspForceResult r = solveGraspForces(pr, {down, force(5 * Eigen::Vector3d(std::sin(t), 0, -std::cos(t)))});
  EXPECT_EQ(r.margin, 0.0);
  EXPECT_EQ(r.worst, 1);
  EXPECT_NEAR(r.margins[0], 10.0, 1e-6);
}

// Frictionless contacts only push along their normals: a load across the normals cannot be held
// at any grip; a load along a normal is held by that pad alone (margin = grip / load).
TEST(GraspForceLp, FrictionlessConeFailsATangentialLoad) {
  const GraspForceProblem pr = pinch(0.0, 100.0);
  EXPECT_EQ(solveGraspForces(pr, {force(Eigen::Vector3d(0, 0, -1))}).margin, 0.0);
  EXPECT_EQ(solveGraspForces(pr, {force(Eigen::Vector3d(0, 0.5, 0))}).margin, 0.0);
  EXPECT_NEAR(solveGraspForces(pr, {force(Eigen::Vector3d(4, 0, 0))}).margin, 25.0, 1e-5);
  // And with friction the same tangential load is held: the zero above is the cone's doing.
  EXPECT_GT(solveGraspForces(pinch(0.3, 100.0), {force(Eigen::Vector3d(0, 0, -1))}).margin, 1.0);
}

// The sign convention: a finger whose contact would need an opening torque (it would have to
// pull) cannot help under kClosingOnly; kSymmetric lets it.
TEST(GraspForceLp, FingersPressButDoNotPull) {
  GraspForceProblem pr = pinch(0.5, 10.0);
  // Contact 0's finger closes toward +x (away from the object): pressing into the object (-x)
  // is an opening torque for it.
  pr.joints[0].direction = -1.0;
  const Wrench down = force(Eigen::Vector3d(0, 0, -2));
  EXPECT_EQ(solveGraspForces(pr, {down}).margin, 0.0);
  pr.bound = TorqueBound::kSymmetric;
  EXPECT_NEAR(solveGraspForces(pr, {down}).margin, 2 * 0.5 * 10.0 / 2.0, 1e-6);
}

// The margin of a set is its smallest; a zero wrench needs nothing; nothing else is free.
TEST(GraspForceLp, SetMarginIsTheMinimum) {
  const GraspForceProblem pr = pinch(0.5, 10.0);
  const GraspForceResult r = solveGraspForces(pr, {Wrench::Zero(), force(Eigen::Vector3d(0, 0, -2)), force(Eigen::Vector3d(0, 0, -4))});
  ASSERT_EQ(r.margins.size(), 3u);
  EXPECT_EQ(r.margins[0], kMaxLiftMargin);
  EXPECT_NEAR(r.margins[1], 5.0, 1e-6);
  EXPECT_NEAR(r.margins[2], 2.5, 1e-6);
  EXPECT_EQ(r.worst, 2);
  EXPECT_EQ(r.margin, r.margins[2]);
  EXPECT_EQ(solveGraspForces(GraspForceProblem{}, {force(Eigen::Vector3d(0, 0, -1))}).margin, 0.0);  // no contacts
}

/// A degenerate pinch the planner met: the Panda-like gripper on the mug's rim under the lift
/// criterion (an earlier contact model, seed 6; object frame, SI). GLPK's dual simplex cycled on
/// its first wrench without end, which hung the planner. The pivot bound stops it and the primal
/// simplex from a fresh basis solves it: no wrench is left stalled, and every margin is the one
/// the same wrench gets alone.
TEST(GraspForceLp, DegeneratePinchIsSolvedNotCycled) {
  GraspForceProblem pr;
  pr.pyramid.mu = 0.48;
  pr.pyramid.sides = 8;
  pr.com = Eigen::Vector3d(-0.006840661062005774, 5.0359599747285615e-18, 0.042702944364645765);
  pr.joints.push_back({"panda_finger_joint_left", -1.0, 20.0});
  pr.joints.push_back({"panda_finger_joint_right", -1.0, 20.0});
  const Eigen::Vector3d closing(-0.8950288780000455, 0.4455800217999983, 0.019538467664923814);  // joint 0's column; joint 1's is its negative
  const double contacts[][7] = {  // p, n, joint
      {-0.033808282929318284, 0.0015103785792066615, 0.0949999988079071, 0.0, 0.0, 1.0, 0},
      {-0.0339914997709172, -0.00012966350135101834, 0.08316452823023601, -0.9978571740803269, -0.06542981076256589, 5.818795109400575e-14, 0},
      {-0.033958575465394006, 0.0006317856087673102, 0.08975222111732917, -0.9978571740803264, 0.06542981076257455, 0.0, 0},
      {-0.03398757866555359, 0.0001894635079808804, 0.08645837467378259, -0.9978571740803288, 0.06542981076253393, 0.0, 0},
      {0.02168069648581612, -0.02611237675289979, 0.0949999988079071, 0.021858484160379537, -0.024929991486730124, 0.9994501999572974, 1},
      {0.02020463160336535, -0.02730366824825603, 0.0819531432350108, 0.55558206837533, -0.8314617040488342, -2.2432692303369263e-14, 1},
      {0.020937840962034333, -0.02676370853168064, 0.08854083612210384, 0.6592685534972552, -0.7519075570637908, 0.0, 1},
      {0.020597436492134434, -0.027041196325006234, 0.08524698967855726, 0.5555820683753249, -0.8314617040488376, 0.0, 1},
  };
  for (const auto& c : contacts) {
    ForceContact fc;
    fc.contact.p = Eigen::Vector3d(c[0], c[1], c[2]);
    fc.contact.n = Eigen::Vector3d(c[3], c[4], c[5]);
    const int j = static_cast<int>(c[6]);
    fc.jacobian.emplace_back(j, j == 0 ? closing : Eigen::Vector3d(-closing));
    fc.torsion = 0.0015999999999999999;  // (2/3) mu a, a = 5 mm
    fc.angular_jacobian.emplace_back(j, Eigen::Vector3d::Zero());  // prismatic
    pr.contacts.push_back(fc);
  }
  std::vector<Wrench> wrenches;
  const double loads[][6] = {
      {0.0, -0.0, -3.86625, 0.0, 0.0, 0.0},
      {1.9331249999999998, 0.0, -3.348270717381586, 0.0, 0.0, 0.0},
      {0.9665625, 1.6741353586907926, -3.348270717381586, 0.0, 0.0, 0.0},
      {-0.9665624999999994, 1.6741353586907928, -3.348270717381586, 0.0, 0.0, 0.0},
      {-1.9331249999999998, 2.367395343601727e-16, -3.348270717381586, 0.0, 0.0, 0.0},
      {-0.9665625000000007, -1.674135358690792, -3.348270717381586, 0.0, 0.0, 0.0},
      {0.9665625, -1.6741353586907926, -3.348270717381586, 0.0, 0.0, 0.0},
  };
  for (const auto& l : loads) wrenches.push_back((Wrench() << l[0], l[1], l[2], l[3], l[4], l[5]).finished());
  const GraspForceResult r = solveGraspForces(pr, wrenches);
  EXPECT_EQ(r.stalled, 0);
  ASSERT_EQ(r.margins.size(), wrenches.size());
  for (std::size_t k = 0; k < wrenches.size(); ++k) {
    const double alone = solveGraspForces(pr, {wrenches[k]}).margin;
    EXPECT_NEAR(r.margins[k], alone, 1e-6 * std::max(1.0, alone)) << k;
  }
}

TEST(GraspForceLp, BadProblemsThrow) {
  GraspForceProblem pr = pinch(0.5, 10.0);
  const std::vector<Wrench> w{force(Eigen::Vector3d(0, 0, -1))};
  auto err = [&](GraspForceProblem p, std::vector<Wrench> ws = {}) {
    if (ws.empty()) ws = w;
    return test::errorOf([&] { solveGraspForces(p, ws); });
  };
  GraspForceProblem p = pr;
  p.joints[0].max_effort = 0.0;
  EXPECT_NE(err(p).find("joints[0] (right).max_effort"), std::string::npos);
  p = pr;
  p.joints[1].direction = 0.5;
  EXPECT_NE(err(p).find("joints[1] (left).direction"), std::string::npos);
  p = pr;
  p.contacts[1].jacobian[0].first = 7;
  EXPECT_NE(err(p).find("contacts[1].jacobian: joint index 7"), std::string::npos);
  p = pr;
  p.contacts[0].contact.n.setZero();
  EXPECT_NE(err(p).find("contacts[0]"), std::string::npos);
  p = pr;
  p.pyramid.mu = -1;
  EXPECT_NE(err(p).find("mu"), std::string::npos);
  EXPECT_NE(err(pr, {force(Eigen::Vector3d(0, 0, NAN))}).find("wrenches[0]"), std::string::npos);
}

// Force closure (the wrench-space test) and the LP must agree where torque limits play no part
// (palm contacts, no joints): a force-closure grasp holds every wrench with finite forces
// (margin capped: no finger effort is spent), and a grasp that is clearly not force closure has
// a wrench it cannot hold at all. Clear non-force-closure cases by construction: two contacts
// (they cannot resist a torque about the line through them), and contacts all within 25 deg of
// the top pole, whose pyramid edges all point down (z <= -cos 25 + 0.5 sin 25 = -0.69), so
// nothing holds a downward load.
TEST(GraspForceLp, AgreesWithForceClosureWithoutTorqueLimits) {
  std::mt19937_64 rng(77);
  const FrictionPyramid pyramid{0.5, 8};
  const ObjectFrame frame{Eigen::Vector3d::Zero(), 0.05};
  auto probes = [&]() {
    // The 12 signed unit axes and 40 random directions (torques scaled by the object size).
    std::vector<Wrench> out;
    for (int i = 0; i < 6; ++i)
      for (double s : {1.0, -1.0}) {
        Wrench w = Wrench::Zero();
        w[i] = s * (i < 3 ? 1.0 : 0.05);
        out.push_back(w);
      }
    for (int k = 0; k < 40; ++k) {
      Wrench w;
      w.head<3>() = randomUnit(rng);
      w.tail<3>() = 0.05 * randomUnit(rng);
      out.push_back(w);
    }
    return out;
  };
  auto lpOf = [&](const std::vector<Contact>& contacts) {
    GraspForceProblem pr;
    pr.pyramid = pyramid;
    for (const auto& c : contacts) pr.contacts.push_back({c, {}});
    return solveGraspForces(pr, probes()).margin;
  };
  int fc = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 3);
    std::vector<Contact> contacts;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d d = randomUnit(rng);
      contacts.push_back({0.05 * d, d, Eigen::Vector3d::Zero()});
    }
    const GwsResult gws = evaluateGrasp(contacts, frame, pyramid);
    if (!(gws.force_closure && gws.epsilon > 1e-3)) continue;
    ++fc;
    EXPECT_EQ(lpOf(contacts), kMaxLiftMargin) << trial;
  }
  EXPECT_GT(fc, 10);  // the branch is not vacuous
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Contact> contacts;
    const bool two = trial % 2 == 0;
    for (int i = 0; i < (two ? 2 : 3 + static_cast<int>(rng() % 3)); ++i) {
      Eigen::Vector3d d = randomUnit(rng);
      if (!two) {
        const double polar = uniform(rng, 0.0, 25.0) * M_PI / 180, az = uniform(rng, 0.0, 2 * M_PI);
        d = Eigen::Vector3d(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar));
      }
      contacts.push_back({0.05 * d, d, Eigen::Vector3d::Zero()});
    }
    EXPECT_FALSE(evaluateGrasp(contacts, frame, pyramid).force_closure) << trial;
    EXPECT_EQ(lpOf(contacts), 0.0) << trial;
  }
}

// ---------------------------------------------------------------------------------------------
// An independent solution: the same LP in standard form (slacks for the joint rows), solved by
// enumerating every basis and keeping the best feasible vertex. An LP with a finite optimum has
// one at a vertex, so this finds the optimum without any simplex logic.

double bruteForceMargin(const GraspForceProblem& pr, const Wrench& w) {
  const int nc = static_cast<int>(pr.contacts.size()), nj = static_cast<int>(pr.joints.size());
  const int m = pr.pyramid.sides;
  const int nl = nc * m, nvar = nl + 1 + 2 * nj, nrow = 6 + 2 * nj;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nrow, nvar);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nrow);
  b.head<6>() = -w;
  for (int c = 0; c < nc; ++c) {
    const Eigen::Matrix3Xd E = pyramidEdges(pr.contacts[c].contact, pr.pyramid);
    for (int k = 0; k < m; ++k) {
      const int col = c * m + k;
      A.block<3, 1>(0, col) = E.col(k);
      A.block<3, 1>(3, col) = (pr.contacts[c].contact.p - pr.com).cross(E.col(k));
      for (const auto& [j, J] : pr.contacts[c].jacobian) {
        const double a = pr.joints[j].direction * J.dot(E.col(k)) / pr.joints[j].max_effort;
        A(6 + 2 * j, col) += a;      // a.lambda - s_lo = 0  (a.lambda >= 0)
        A(7 + 2 * j, col) += a;      // a.lambda - eta + s_up = 0
      }
    }
  }
  for (int j = 0; j < nj; ++j) {
    A(6 + 2 * j, nl + 1 + j) = -1.0;
    A(7 + 2 * j, nl) = -1.0;
    A(7 + 2 * j, nl + 1 + nj + j) = 1.0;
  }
  double best = -1.0;  // eta
  std::vector<int> pick(nrow);
  // All nrow-subsets of the nvar columns.
  std::vector<bool> sel(nvar, false);
  std::fill(sel.begin(), sel.begin() + nrow, true);
  do {
    int r = 0;
    for (int v = 0; v < nvar; ++v)
      if (sel[v]) pick[r++] = v;
    Eigen::MatrixXd B(nrow, nrow);
    for (int i = 0; i < nrow; ++i) B.col(i) = A.col(pick[i]);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(B);
    if (lu.rank() < nrow) continue;
    const Eigen::VectorXd x = lu.solve(b);
    if ((B * x - b).norm() > 1e-9 * (1.0 + b.norm()) || x.minCoeff() < -1e-9) continue;
    double eta = 0.0;
    for (int i = 0; i < nrow; ++i)
      if (pick[i] == nl) eta = x[i];
    if (best < 0.0 || eta < best) best = eta;
  } while (std::prev_permutation(sel.begin(), sel.end()));
  if (best < 0.0) return 0.0;
  return best > 1.0 / kMaxLiftMargin ? 1.0 / best : kMaxLiftMargin;
}

TEST(GraspForceLp, MatchesVertexEnumeration) {
  std::mt19937_64 rng(2024);
  int held = 0, dropped = 0;
  for (int trial = 0; trial < 12; ++trial) {
    // Three contacts on a 4 cm sphere; contacts 0 and 1 on a two-joint finger (the distal one
    // moved by both joints), contact 2 on a one-joint thumb; random joint axes and origins near
    // the object, directions chosen so that pressing is closing.
    GraspForceProblem pr;
    pr.pyramid = {uniform(rng, 0.2, 0.8), 4};
    pr.com = Eigen::Vector3d(uniform(rng, -0.01, 0.01), uniform(rng, -0.01, 0.01), uniform(rng, -0.01, 0.01));
    pr.joints = {{"j0", 1.0, uniform(rng, 0.3, 1.0)}, {"j1", 1.0, uniform(rng, 0.3, 1.0)}, {"thumb", 1.0, uniform(rng, 0.3, 1.0)}};
    const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(1, 0.2, 0.1), Eigen::Vector3d(0.7, -0.6, 0.3), Eigen::Vector3d(-1, 0.1, -0.2)};
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d n = (dirs[c] + 0.3 * randomUnit(rng)).normalized();
      ForceContact fc;
      fc.contact = {0.04 * n, n, Eigen::Vector3d::Zero()};
      auto column = [&]() {
        const Eigen::Vector3d axis = randomUnit(rng);
        const Eigen::Vector3d o = fc.contact.p + 0.05 * randomUnit(rng);
        Eigen::Vector3d J = axis.cross(fc.contact.p - o);
        if (J.dot(-n) < 0) J = -J;  // closing moves the link into the object
        return J;
      };
      if (c < 2) {
        fc.jacobian.emplace_back(0, column());
        if (c == 1) fc.jacobian.emplace_back(1, column());
      } else {
        fc.jacobian.emplace_back(2, column());
      }
      pr.contacts.push_back(fc);
    }
    // Every third trial the thumb closes away from its contact: it cannot press, and most loads
    // cannot be held by the two finger contacts on one side.
    if (trial % 3 == 0) pr.joints[2].direction = -1.0;
    Wrench w;
    w.head<3>() = uniform(rng, 0.5, 5.0) * randomUnit(rng);
    w.tail<3>() = 0.02 * randomUnit(rng);
    const double lp = solveGraspForces(pr, {w}).margin;
    const double brute = bruteForceMargin(pr, w);
    if (brute > 0.0) ++held; else ++dropped;
    EXPECT_NEAR(lp, brute, 1e-6 * std::max(1.0, brute)) << trial;
  }
  EXPECT_GT(held, 0);
  EXPECT_GT(dropped, 0);
}

// GLPK's environment is per thread: two threads scoring at once give exactly the numbers one
// thread gives alone.
TEST(GraspForceLp, TwoThreadsGiveTheSameNumbers) {
  std::mt19937_64 rng(5);
  std::vector<GraspForceProblem> problems;
  std::vector<Wrench> wrenches;
  for (int k = 0; k < 7; ++k) {
    Wrench w;
    w.head<3>() = 3.0 * randomUnit(rng);
    w.tail<3>() = 0.01 * randomUnit(rng);
    wrenches.push_back(w);
  }
  for (int i = 0; i < 60; ++i) {
    GraspForceProblem pr;
    pr.pyramid = {0.5, 8};
    const int n = 3 + static_cast<int>(rng() % 6);
    for (int c = 0; c < n; ++c) {
      std::string name = "j";  // (not "j" + ...: GCC 12's -Wrestrict false positive)
      name += std::to_string(c);
      pr.joints.push_back({name, 1.0, uniform(rng, 0.3, 1.0)});
      const Eigen::Vector3d d = randomUnit(rng);
      ForceContact fc;
      fc.contact = {0.04 * d, d, Eigen::Vector3d::Zero()};
      fc.jacobian = {{c, -0.05 * d + 0.02 * randomUnit(rng)}};
      pr.contacts.push_back(fc);
    }
    problems.push_back(pr);
  }
  auto run = [&](std::vector<double>& out) {
    out.clear();
    for (int rep = 0; rep < 3; ++rep)
      for (const auto& p : problems) {
        const GraspForceResult r = solveGraspForces(p, wrenches);
        out.insert(out.end(), r.margins.begin(), r.margins.end());
      }
  };
  std::vector<double> alone, a, b;
  run(alone);
  std::thread ta([&] { run(a); }), tb([&] { run(b); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, alone);
  EXPECT_EQ(b, alone);
  int positive = 0;
  for (double v : alone) positive += v > 0.0;
  EXPECT_GT(positive, 0);  // not all trivially infeasible
}

}  // namespace
}  // namespace graspsim
