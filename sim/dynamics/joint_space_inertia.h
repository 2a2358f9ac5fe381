#pragma once
// JointSpaceInertia: the inverse joint-space inertia matrix M^-1 of a fixed-base btMultiBody,
// by the composite-rigid-body algorithm and one Cholesky factorisation.
//
// A joint motor's solver row needs the multibody's velocity response to a unit impulse on its
// joint: column k of M^-1. Bullet computes it per row with one articulated-body pass
// (btMultiBody::calcAccelerationDeltasMultiDof), so ~20 motors cost ~20 passes per step, ~40 %
// of a contact-free step. All columns together cost a fraction of that: M by composite
// inertias (Featherstone's CRBA, in Bullet's own spatial algebra and link caches, so it is the
// matrix Bullet's passes invert), then an LDLT. The matrix is cached for the configuration it
// was computed at and recomputed when a joint value changes.
//
// Bullet-level helper for JointMotor (joint_motor.h); nothing outside sim/dynamics uses it.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include <vector>

namespace graspsim {

class JointSpaceInertia {
 public:
  /// True for the multibodies this handles: a fixed base and no kinematic links (Bullet's
  /// response has other terms then).
  static bool supports(const btMultiBody& body);
  /// The velocity response (6 + numDofs values, Bullet's velocity-vector order: six zeros for
  /// the fixed base, then the joints) to a unit generalised impulse on dof `dof` (0-based
  /// over the joints), at the body's current configuration. Valid until the next call.
  const btScalar* response(const btMultiBody& body, int dof);

 private:
  void compute(const btMultiBody& body);

  std::vector<btScalar> q_;         // the configuration the columns belong to
  std::vector<btScalar> columns_;   // column-major, (6 + n) x n
  bool valid_ = false;
};

/// Fills the solver row of a one-dof joint constraint on `link` of `body` with Jacobian
/// `sign` * e_dof and no body B: the solver's slots, the Jacobian, the response from `inertia`,
/// the effective mass (what Bullet's fillMultiBodyConstraint does for such a row) and the joint
/// axis in world that Bullet's write-back turns into the link's constraint force. The caller
/// sets the right-hand side, the bounds and the origin. Returns the row's velocity now
/// (`sign` * the joint velocity).
btScalar fillJointRow(btMultiBodySolverConstraint& row, btMultiBodyJacobianData& data, btMultiBody& body, int link,
                      btScalar sign, JointSpaceInertia& inertia);

}  // namespace graspsim
