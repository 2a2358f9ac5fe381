#pragma once
// Grasp force optimisation as a linear program: can finger joints, each pressing with at most
// its grip effort, hold the object against a set of external wrenches? (Boyd and Wegbreit,
// "Fast computation of optimal contact forces", IEEE T-RO 2007, with the friction cones
// linearised; finger torque limits through the contact Jacobians as in Lippiello, Siciliano and
// Villani, "A grasping force optimization algorithm for multiarm robots with multifingered
// hands", IEEE T-RO 2013.) Solved with GLPK's simplex.
//
// Conventions (SI throughout, one frame O for every vector; wrench_space.h's contact
// conventions):
// - Contact c at p_c with outward normal n_c (out of the object). The finger pushes, so its
//   force on the object f_c lies in the friction cone around -n_c, linearised by the m-sided
//   pyramid of pyramidEdges(): f_c = sum_k lambda_ck e_ck, lambda_ck >= 0 [N], each edge e_ck with
//   unit normal part (so sum_k lambda_ck is the contact's normal force in N).
// - An external wrench w = (F, T) [N, N m] acts on the object, T about the centre of mass (the
//   object's weight: F = m g, T = 0). The contacts hold it if
//       sum_c (f_c, (p_c - com) x f_c) = -w.
// - Finger joints: the force f_c on the object is, by reaction, -f_c on the finger; the finger is
//   in static equilibrium when its motors give tau = J_c^T f_c, J_c the linear Jacobian (3 x n)
//   of the contact point on the finger link with respect to the joints of the chain that carries
//   it (column j: a_j x (p_c - o_j) for a revolute joint, a_j for a prismatic one). A joint's
//   torque is the sum over the contacts its chain carries: tau_j = sum_c J_cj . f_c
//   [N m revolute, N prismatic]. Finger link weights are not modelled (their gravity torques
//   would take a share of the grip).
// - Sign: d_j = +1 if the joint closes toward its upper limit, -1 toward its lower. The lift
//   test's finger motors are position servos driven past the contact (the squeeze margin) and
//   saturated at their grip effort: they press in the closing direction and never pull
//   (a motor can only give an opening torque once the finger has passed its target, i.e. the
//   object has gone). So the default bound is one-sided:
//       0 <= d_j tau_j <= tau_max_j     (TorqueBound::kClosingOnly).
//   Relaxing the equality d_j tau_j = tau_max_j (what a saturated motor gives) to "at most" is
//   the grasp-force-optimisation view: a hand that regulates its grip can give any torque up to
//   its limit, and a finger that needs less than its saturated torque is pressed back by the
//   squeeze of the others (internal forces, the null space of the grasp map). A torque-
//   controlled hand that can also pull its fingers open is TorqueBound::kSymmetric,
//   |tau_j| <= tau_max_j (Lippiello et al.'s box).
// - Contacts on links no listed joint moves (a palm) carry any force: the arm holds them.
// - A soft-finger contact (ForceContact::torsion = k > 0) can also twist the object about its
//   normal, |tau_n| <= k f_n, coupled with friction as |f_t| / mu + |tau_n| / k <= f_n (two more
//   columns per contact: the pure push with the twist +-k n; inscribed in the elliptic limit
//   surface, so conservative).
//
// The LP for one wrench w, variables lambda >= 0 and eta >= 0 (the effort fraction):
//     minimise   eta
//     subject to sum_ck lambda_ck G_ck = -w                       (6 rows, G_ck = (e_ck, (p_c - com) x e_ck))
//                0 <= d_j tau_j(lambda) / tau_max_j               (per joint; kSymmetric: -eta <= ...)
//                d_j tau_j(lambda) / tau_max_j <= eta             (per joint)
// Everything is linear and homogeneous in (lambda, eta) and w, so the grasp resists s w within
// the torque limits iff s <= 1 / eta*: the margin of w is 1 / eta* (capped at kMaxLiftMargin when
// eta* ~ 0, e.g. the palm carries the load, or w = 0), and 0 if the LP is infeasible (no contact
// forces in the cones balance w at any grip). The margin of a wrench set is the minimum over its
// wrenches; >= 1 means every wrench is held within the grip efforts.
//
// Cost: one GLPK problem per call, built once; only the six balance rows' right-hand sides change
// from wrench to wrench, and each simplex starts from the previous optimal basis.
// Threads: GLPK keeps its environment per thread (thread-local storage, GLPK >= 4.61, checked
// with glp_config("TLS") on first use; without it the calls are serialised by a mutex). Each
// thread's environment is freed when the thread ends. GLPK's terminal output is off.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "grasp/wrench_space.h"

namespace graspsim {

/// Largest margin reported (the load needs (almost) no finger torque).
inline constexpr double kMaxLiftMargin = 1e6;

/// How a finger joint's torque may range.
enum class TorqueBound {
  kClosingOnly,  ///< 0 <= d tau <= tau_max: the motor presses in the closing direction (the lift test's fingers)
  kSymmetric,    ///< |tau| <= tau_max: a torque-controlled finger that can also pull
};

/// One actuated finger joint of the problem.
struct ForceJoint {
  std::string name;         ///< for diagnostics
  double direction = 1.0;   ///< +1: closes toward its upper limit, -1: toward its lower
  double max_effort = 0.0;  ///< grip effort tau_max > 0 [N m revolute, N prismatic]
};

/// One frictional point contact and the joints that carry it.
struct ForceContact {
  Contact contact;  ///< p, outward n (and optional pyramid azimuth t), frame O
  /// (joint index into GraspForceProblem::joints, column J_cj of the contact point's linear
  /// Jacobian in frame O [m/rad or m/m]): tau_j += J_cj . f_c. Empty: a palm contact.
  std::vector<std::pair<int, Eigen::Vector3d>> jacobian;
  /// Soft-finger contact (a pad pressing over a small patch): the largest twist about the normal
  /// per unit normal force, k [m], |tau_n| <= k f_n (a disc of radius a under uniform pressure:
  /// k = (2/3) mu a). 0: a point contact, no twist.
  double torsion = 0.0;
  /// (joint index, the joint's axis in frame O for a revolute joint, zero for a prismatic one):
  /// tau_j += A_cj . twist, the twist's load on the finger. Only read when torsion > 0.
  std::vector<std::pair<int, Eigen::Vector3d>> angular_jacobian;
};

struct GraspForceProblem {
  std::vector<ForceContact> contacts;
  std::vector<ForceJoint> joints;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< torque reference, frame O [m]
  FrictionPyramid pyramid;                        ///< the planning mu (scene mu times a margin) and m
  TorqueBound bound = TorqueBound::kClosingOnly;
};

struct GraspForceResult {
  double margin = 0.0;              ///< min over the wrenches; 0 if any is infeasible
  int worst = -1;                   ///< index of the wrench with the smallest margin (-1: no wrenches)
  std::vector<double> margins;      ///< per wrench
  /// Contact forces on the object [N, frame O] that hold the worst wrench itself at the least
  /// effort fraction 1 / margin (empty if it is infeasible or the margin is capped).
  std::vector<Eigen::Vector3d> forces;
  int simplex_iterations = 0;       ///< over all wrenches (diagnostics)
  int stalled = 0;                  ///< wrenches whose simplex hit its pivot bound twice (judged not held: margin 0)
};

/// The squeeze a hand can hold an object with without pushing it: finger torques whose contact
/// forces balance among themselves (no net wrench on the object), as large as the grip efforts
/// allow. A hand closing with every motor saturated at its grip effort pushes the object toward
/// its weaker side until the geometry balances the torques: ARMAR-III's four fingers press with
/// four times the thumb's torque, and the lift test measured the cup pushed 9-14 mm (median)
/// while the hand closed. A hand that regulates its grip (Lippiello et al.'s internal forces)
/// presses with torques of this kind instead.
///
/// The LP, variables lambda >= 0 (problem.pyramid's edges per contact):
///     maximise   sum lambda                      (the total normal force, N)
///     subject to sum_ck lambda_ck G_ck = 0          (6 rows: balanced)
///                0 <= d_j tau_j(lambda) <= tau_max_j (per joint, whatever problem.bound says:
///                                                    a squeeze presses, it never pulls)
///                sum_k lambda_ck <= max_contact_force (per contact; bounds a palm pressed
///                                                    against another palm)
struct SqueezeResult {
  bool found = false;               ///< false: no balanced squeeze with any normal force (e.g. one contact)
  std::vector<double> torques;      ///< per problem joint: d_j tau_j in [0, max_effort_j] (closing-positive)
  std::vector<Eigen::Vector3d> forces;  ///< per contact, on the object [N, frame O]
  double normal_force = 0.0;        ///< N, the sum over the contacts
};

SqueezeResult balancedSqueeze(const GraspForceProblem& problem, double max_contact_force = 1000.0);

/// Throws graspsim::Error for a bad problem: invalid pyramid, non-finite or zero-length contact
/// data, a joint index out of range, a joint whose max_effort is not finite and > 0 or whose
/// direction is not +-1, a non-finite wrench.
void validateGraspForceProblem(const GraspForceProblem& problem, const std::vector<Wrench>& wrenches);

/// The lift margin of `wrenches` (SI: force N, torque N m about problem.com, frame O, each the
/// external load on the object). Validates first (throws as above); never prints.
GraspForceResult solveGraspForces(const GraspForceProblem& problem, const std::vector<Wrench>& wrenches);

}  // namespace graspsim
