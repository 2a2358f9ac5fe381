#include "dynamics/joint_motor.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <initializer_list>

namespace graspsim {

JointMotor::JointMotor(btMultiBody* body, int link, JointSpaceInertia* inertia)
    : btMultiBodyJointMotor(body, link, 0, 0.0, 0.0),
      inertia_(inertia && JointSpaceInertia::supports(*body) ? inertia : nullptr) {
  m_bodyB = nullptr;  // the Jacobian size then covers body A only (allocateJacobiansMultiDof)
  m_linkB = -1;
  btSolverBody& none = no_body_.expandNonInitializing();
  none.m_worldTransform.setIdentity();
  for (btVector3* v : {&none.m_deltaLinearVelocity, &none.m_deltaAngularVelocity, &none.m_angularFactor,
                       &none.m_linearFactor, &none.m_invMass, &none.m_pushVelocity, &none.m_turnVelocity,
                       &none.m_linearVelocity, &none.m_angularVelocity, &none.m_externalForceImpulse,
                       &none.m_externalTorqueImpulse})
    v->setZero();
  none.m_originalBody = nullptr;  // no rigid body: no mass, no velocity, no response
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

  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  if (inertia_) {
    fillRow(row, data, v_target);
  } else {
    const btVector3 zero(0, 0, 0);
    btAlignedObjectArray<btSolverBody>* pool = data.m_solverBodyPool;
    data.m_solverBodyPool = &no_body_;
    row.m_solverBodyIdB = 0;
    fillMultiBodyConstraint(row, data, jacobianA(0), nullptr, zero, zero, zero, zero, 0, info, -m_maxAppliedImpulse,
                            m_maxAppliedImpulse, false, 1, false, v_target);
    data.m_solverBodyPool = pool;
  }
  row.m_solverBodyIdA = -1;  // body A is the multibody
  row.m_solverBodyIdB = -1;  // no body B
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
  // The joint axis in world, for the constraint force Bullet writes back to the link.
  const btMultibodyLink& l = m_bodyA->getLink(m_linkA);
  const btQuaternion R = l.m_cachedWorldTransform.getRotation();
  row.m_contactNormal2.setZero();
  row.m_relpos2CrossNormal.setZero();
  if (l.m_jointType == btMultibodyLink::ePrismatic) {
    row.m_contactNormal1 = quatRotate(R, l.m_axes[0].m_bottomVec);
    row.m_relpos1CrossNormal.setZero();
  } else {
    row.m_contactNormal1.setZero();
    row.m_relpos1CrossNormal = quatRotate(R, l.m_axes[0].m_topVec);
  }
}

void JointMotor::fillRow(btMultiBodySolverConstraint& row, btMultiBodyJacobianData& data, btScalar v_target) {
  // fillMultiBodyConstraint's right-hand side for a velocity target without position error.
  const btScalar velocity = fillJointRow(row, data, *m_bodyA, m_linkA, 1, *inertia_);
  row.m_rhs = (v_target - velocity) * row.m_jacDiagABInv;
  row.m_lowerLimit = -m_maxAppliedImpulse;
  row.m_upperLimit = m_maxAppliedImpulse;
}

}  // namespace graspsim
