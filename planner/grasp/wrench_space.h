#pragma once
// Grasp wrench space (GWS) analysis: friction pyramids, contact wrenches, force closure, the
// Ferrari-Canny epsilon and the hull volume.
//
// Vahrenkamp et al., "Simultaneous Grasp and Motion Planning", Appendix, Eq. (1); Ferrari and
// Canny, "Planning optimal grasps", ICRA 1992.
//
// Conventions (every symbol in this header keeps to them):
// - One frame O for everything: contact points, normals and the centre of mass. Use the object
//   frame so that results do not depend on the object's pose.
// - A contact normal n points OUT of the object (as TriangleMesh normals do). The finger pushes
//   on the object, so every contact force lies in the friction cone around -n.
// - Friction cone: Coulomb, coefficient mu, linearised by an m-sided pyramid with edges
//     f_k = -n + mu (cos(theta_k) t1 + sin(theta_k) t2),   theta_k = 2 pi k / m,  k = 0..m-1,
//   i.e. unit normal force, rim radius mu, half-angle atan(mu). mu = 0 gives the single edge -n.
// - Wrench of the force f at the contact point c:
//     w = (f, (1/lambda) (c - p_com) x f)  in R^6,
//   dimensionless per unit normal force (force in units of the normal force, torque in units of
//   normal force times lambda).
// - lambda ("object length", ObjectFrame::length) is the largest distance of an object vertex from
//   p_com: the radius of the smallest CoM-centred ball holding the object. Why this one:
//   it does not change when the object is rotated (the longest bounding-box edge does), it scales
//   with the object, it bounds every surface contact's torque part by its force part (|tau| <= |f|,
//   so neither part dominates the hull; GraspIt's "max radius"), and it is close to the authors'
//   effective divisor (half the longest AABB edge, algorithm-notes.md 3.4). The GWS and the OWS
//   use the same definition (object_wrench_space.h).
// - epsilon = distance from the wrench-space origin to the nearest facet of the hull of all
//   wrenches (Ferrari-Canny, L1 contact-force bound); 0 without force closure.
// - Force closure: the origin lies strictly inside the hull, decided as
//   epsilon > kForceClosureTolerance.
//
// Two ways to compute the same numbers (HullMethod):
// - kQhull, the reference: the full 6D hull from qhull's reentrant C library (libqhull_r, option
//   QJ), epsilon = min over facets of -offset. Thread safe (one qhT per call); qhull never prints
//   (its files are /dev/null).
// - kFast, the default: (1) a rank test (smallest singular value of the wrench matrix) and (2) a
//   small phase-1 simplex LP (is there a strictly positive combination of the wrenches that sums to
//   zero?) reject a grasp without force closure before any hull; (3) otherwise an expanding hull
//   (EPA-style) is grown only towards the origin: take the nearest facet of the current partial
//   hull, add the wrench that lies furthest beyond it, until the nearest facet supports the whole
//   set; epsilon is then the support value of the wrench set along that facet's unit normal (a
//   certified upper bound, tight to ~1e-11 times the largest wrench norm). If that construction
//   meets a numerical inconsistency it falls back to kQhull. The unit test checks kFast against
//   kQhull to 1e-9 on a corpus. (On large degenerate sets, e.g. an OWS of a box, QJ retries with
//   a joggle raised to 1e-8..1e-7 and its epsilon drifts by up to ~2e-8; there kFast matched
//   qhull's unjoggled "Qt" to 1e-12.)

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace graspsim {

struct TriangleMesh;

/// Force closure iff epsilon > kForceClosureTolerance (absolute, in the dimensionless wrench units
/// above; force-closure grasps typically have epsilon 1e-3..0.5). Any wrench set whose smallest
/// singular value is at or below this value is rank deficient for our purposes (epsilon <= sigma_min).
inline constexpr double kForceClosureTolerance = 1e-9;

/// A point contact on the object surface, in frame O.
struct Contact {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< p_OC: contact point on the surface [m]
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  ///< surface normal at p, pointing OUT of the object
                                                ///< (any length > 0; normalised on use)
  /// Optional azimuth reference of the friction pyramid: the first edge leans along the part of t
  /// orthogonal to n. Zero (or parallel to n): a fixed function of n alone (Eigen unitOrthogonal).
  /// Give it when contacts are moved rigidly and epsilon must stay bit-for-bit comparable.
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

/// The object quantities the wrench definition needs, in frame O.
struct ObjectFrame {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< p_OCom: centre of mass, the torque reference [m]
  double length = 1.0;                            ///< lambda > 0 [m], see the header comment
};

/// com = solid centroid of the mesh (uniform density; TriangleMesh::solidCentroid), length =
/// largest distance of a mesh vertex from com. Throws graspsim::Error if the mesh has no
/// triangles or all its vertices coincide with com.
ObjectFrame objectFrameFromMesh(const TriangleMesh& mesh);

/// lambda for a given centre of mass: the largest distance of a vertex used by a triangle from com.
double objectLength(const TriangleMesh& mesh, const Eigen::Vector3d& com);

/// Linearised Coulomb friction cone.
struct FrictionPyramid {
  double mu = 0.5;  ///< friction coefficient >= 0 (from the object's friction in the scene)
  int sides = 8;    ///< m >= 3 pyramid edges (ignored when mu == 0)
};

using Wrench = Eigen::Matrix<double, 6, 1>;
/// One wrench per column: rows 0-2 force, rows 3-5 torque / lambda.
using WrenchSet = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Throws graspsim::Error if mu is negative or not finite, or sides is outside [3, 1024].
void validateFrictionPyramid(const FrictionPyramid& pyramid);
/// Throws graspsim::Error if com is not finite or length is not a finite positive number.
void validateObjectFrame(const ObjectFrame& frame);

/// True if p and n are finite and |n| > 0 (t may be anything finite).
bool isValidContact(const Contact& c);

/// The pyramid edge forces of one contact: `sides` columns (1 if mu == 0), each with unit normal
/// component along -n. Precondition: isValidContact(c) and a valid pyramid.
Eigen::Matrix3Xd pyramidEdges(const Contact& c, const FrictionPyramid& pyramid);

/// All contact wrenches w = (f, (1/lambda)(p - com) x f) of all pyramid edges, contact by contact.
/// Throws graspsim::Error for an invalid pyramid or frame, or a contact failing isValidContact.
WrenchSet contactWrenches(const std::vector<Contact>& contacts, const ObjectFrame& frame,
                          const FrictionPyramid& pyramid);

/// How the hull is computed (see the header comment). Both give the same results to ~1e-10.
enum class HullMethod {
  kFast,   ///< rank + LP rejection, then the expanding hull (falls back to kQhull on trouble)
  kQhull,  ///< full hull from libqhull_r (reference)
};

/// Why a result is (or is not) force closure.
enum class GwsStatus {
  kForceClosure,      ///< origin strictly inside: epsilon > kForceClosureTolerance
  kTooFew,            ///< fewer than 2 contacts or fewer than 7 wrenches
  kInvalidInput,      ///< a contact or wrench is not finite, or a normal has zero length
  kRankDeficient,     ///< the wrenches do not span R^6 (sigma_min <= tolerance): e.g. two point
                      ///< contacts, planar or collinear configurations, frictionless sets < 7
  kOriginOutside,     ///< the origin is outside the hull or within the tolerance of its boundary
  kPrecisionFailure,  ///< qhull returned an error code (degenerate input it could not joggle away)
};

/// Short name of a status, e.g. "force_closure", "rank_deficient".
const char* toString(GwsStatus status);

/// Which computation produced a result (diagnostics and benchmarks).
enum class GwsPath {
  kInputCheck,     ///< decided by the input checks alone (too few, invalid)
  kRank,           ///< rejected by the rank test
  kLinearProgram,  ///< rejected by the positive-combination LP
  kExpandingHull,  ///< the fast expanding hull
  kQhull,          ///< qhull (requested, or the fast path fell back to it)
};

/// Options of evaluateWrenches / evaluateGrasp.
struct GwsOptions {
  HullMethod method = HullMethod::kFast;
  /// Also compute the 6D hull volume (always a full qhull hull, about 1-30 ms; the planner's hot
  /// path leaves this off).
  bool compute_volume = false;
};

/// Result of a grasp wrench space evaluation.
struct GwsResult {
  GwsStatus status = GwsStatus::kTooFew;
  bool force_closure = false;  ///< status == kForceClosure
  /// Ferrari-Canny epsilon: distance from the origin to the nearest hull facet (dimensionless
  /// wrench units, see the header comment); exactly 0 without force closure.
  double epsilon = 0.0;
  /// 6D hull volume (wrench units^6, from qhull) if GwsOptions::compute_volume, else nullopt.
  /// 0 if the wrenches are too few or invalid or qhull failed, and (kFast) if rank deficient;
  /// kQhull reports qhull's joggled value there (about 1e-11 for two antipodal contacts).
  std::optional<double> volume;
  int num_wrenches = 0;            ///< columns of the wrench set
  GwsPath path = GwsPath::kInputCheck;
  bool fell_back = false;          ///< the fast path met a numerical inconsistency and used qhull
  int hull_points = 0;             ///< kFast: points taken into the expanding hull (0 otherwise)
};

/// Force closure, epsilon and optionally the volume of conv(W). Never throws for degenerate or
/// non-finite W (they give a status with epsilon 0) and never prints.
GwsResult evaluateWrenches(const WrenchSet& W, const GwsOptions& options = {});

/// evaluateWrenches(contactWrenches(contacts, frame, pyramid), options), except that invalid
/// contacts give kInvalidInput and fewer than two contacts kTooFew instead of throwing.
/// Throws graspsim::Error only for an invalid pyramid or frame (bad arguments, not bad grasps).
GwsResult evaluateGrasp(const std::vector<Contact>& contacts, const ObjectFrame& frame,
                        const FrictionPyramid& pyramid, const GwsOptions& options = {});

}  // namespace graspsim
