#include "dynamics/joint_motor.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace graspsim {

JointMotor::JointMotor(btMultiBody* body, int link, JointSpaceInertia* inertia)
    : btMultiBodyJointMotor(body, link, 0, 0.0, 0.0), inertia_(inertia) {
  m_bodyB = nullptr;  // the Jacobian size then covers body A only (allocateJacobiansMultiDof)
  m_linkB = -1;
}

int JointMotor::getIslandIdB() const { return getIslandIdA(); }

void JointMotor::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();  // unit Jacobian at the joint's dof
  if (m_numDofsFinalized != m_jacSizeBoth || m_maxAppliedImpulse == 0) return;  // limp: no row

  // The velocity the row asks for, as btMultiBodyJointMotor computes it:
  // kp (erp (q* - q) / dt) + qdot + kd (qdot* - qdot).
  const btScalar q = m_bodyA->getJointPosMultiDof(m_linkA)[0];
  const btScalar qd = m_bodyA->getJointVelMultiDof(m_linkA)[0];
  btScalar v_target = m_kp * (m_erp * (m_desiredPosition - q) / info.m_timeStep) + qd + m_kd * (m_desiredVelocity - qd);
  v_target = btMin(btMax(v_target, -m_rhsClamp), m_rhsClamp);

  // fillMultiBodyConstraint's right-hand side for a velocity target without position error.
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  const btScalar velocity = fillJointRow(row, data, *m_bodyA, m_linkA, 1, *inertia_);
  row.m_rhs = (v_target - velocity) * row.m_jacDiagABInv;
  row.m_lowerLimit = -m_maxAppliedImpulse;
  row.m_upperLimit = m_maxAppliedImpulse;
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
}

}  // namespace graspsim
