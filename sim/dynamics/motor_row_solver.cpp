#include "dynamics/motor_row_solver.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace graspsim {

btScalar MotorRowSolver::solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int num_bodies,
                                                           btPersistentManifold** manifolds, int num_manifolds,
                                                           btTypedConstraint** constraints, int num_constraints,
                                                           const btContactSolverInfo& info, btIDebugDraw* debug_draw) {
  // Take the single-joint rows out of the non-contact list; Bullet's iterations see the rest.
  motor_rows_.resize(0);
  motor_dof_.clear();
  btMultiBodyConstraintArray& rows = m_multiBodyNonContactConstraints;
  int kept = 0;
  for (int i = 0; i < rows.size(); ++i) {
    btMultiBodySolverConstraint& c = rows[i];
    // A row on one joint of one multibody: one non-zero Jacobian entry (+-1 for JointMotor and
    // JointLimit rows), no body B.
    int dof = -1;
    if (c.m_multiBodyA && !c.m_multiBodyB) {
      const int n = c.m_multiBodyA->getNumDofs() + 6;
      for (int k = 0; k < n && dof != -2; ++k)
        if (m_data.m_jacobians[c.m_jacAindex + k] != 0) dof = dof < 0 ? k : -2;
    }
    if (dof >= 0) {
      motor_rows_.push_back(c);
      motor_dof_.push_back(dof);
    } else {
      if (kept != i) rows[kept] = c;
      ++kept;
    }
  }
  rows.resize(kept);

  const btScalar residual = btMultiBodyConstraintSolver::solveGroupCacheFriendlyIterations(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_draw);

  // The multibody's own velocity change, once per row, and the rows back for Bullet's write-back.
  for (int i = 0; i < motor_rows_.size(); ++i) {
    btMultiBodySolverConstraint& c = motor_rows_[i];
    c.m_multiBodyA->applyDeltaVeeMultiDof2(&m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex], c.m_appliedImpulse);
    rows.push_back(c);
  }
  return residual;
}

btScalar MotorRowSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                              btPersistentManifold** manifolds, int num_manifolds,
                                              btTypedConstraint** constraints, int num_constraints,
                                              const btContactSolverInfo& info, btIDebugDraw* debug_draw) {
  btScalar residual = 0;
  const int n = motor_rows_.size();
  for (int j = 0; j < n; ++j) {
    const int i = iteration & 1 ? j : n - 1 - j;
    const btScalar r = resolveMotorRow(motor_rows_[i], motor_dof_[i]);
    residual = btMax(residual, r * r);
  }
  return btMax(residual, btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, num_bodies, manifolds,
                                                                           num_manifolds, constraints, num_constraints,
                                                                           info, debug_draw));
}

btScalar MotorRowSolver::resolveMotorRow(btMultiBodySolverConstraint& c, int dof) const {
  // The row's velocity change is the one entry of the accumulated velocity change its Jacobian
  // picks (times that entry).
  btScalar impulse = c.m_rhs - btScalar(c.m_appliedImpulse) * c.m_cfm;
  const btScalar jac = m_data.m_jacobians[c.m_jacAindex + dof];
  impulse -= jac * m_data.m_deltaVelocities[c.m_deltaVelAindex + dof] * c.m_jacDiagABInv;
  const btScalar sum = btScalar(c.m_appliedImpulse) + impulse;
  if (sum < c.m_lowerLimit) {
    impulse = c.m_lowerLimit - c.m_appliedImpulse;
    c.m_appliedImpulse = c.m_lowerLimit;
  } else if (sum > c.m_upperLimit) {
    impulse = c.m_upperLimit - c.m_appliedImpulse;
    c.m_appliedImpulse = c.m_upperLimit;
  } else {
    c.m_appliedImpulse = sum;
  }
  // A fixed base does not move: the first six entries (its velocity) of every response are 0.
  const int n = c.m_multiBodyA->getNumDofs() + 6;
  const int first = c.m_multiBodyA->hasFixedBase() ? 6 : 0;
  const btScalar* response = &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex];
  btScalar* dv = const_cast<btScalar*>(&m_data.m_deltaVelocities[c.m_deltaVelAindex]);
  for (int k = first; k < n; ++k) dv[k] += response[k] * impulse;
  return c.m_jacDiagABInv != 0 ? impulse / c.m_jacDiagABInv : 0;
}

}  // namespace graspsim
