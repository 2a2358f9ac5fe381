#include "dynamics/joint_limit.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace graspsim {

JointLimit::JointLimit(btMultiBody* body, int link, btScalar lower, btScalar upper, JointSpaceInertia* inertia)
    : btMultiBodyConstraint(body, nullptr, link, -1, 2, true, MULTIBODY_CONSTRAINT_LIMIT),
      lower_(lower),
      upper_(upper),
      inertia_(inertia) {}

void JointLimit::finalizeMultiDof() {
  allocateJacobiansMultiDof();  // also the two rows' position slots
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointLimit::getIslandIdA() const {
  const btMultiBodyLinkCollider* col = m_bodyA->getLink(m_linkA).m_collider;
  return col ? col->getIslandTag() : -1;
}

void JointLimit::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const btScalar q = m_bodyA->getJointPos(m_linkA);
  setPosition(0, q - lower_);
  setPosition(1, upper_ - q);
  for (int r = 0; r < 2; ++r) {
    const btScalar penetration = getPosition(r);
    if (penetration > 0) continue;  // inside the limits: no row
    const btScalar sign = r ? -1 : 1;  // the lower limit pushes up, the upper one down
    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    const btScalar velocity = fillJointRow(row, data, *m_bodyA, m_linkA, sign, *inertia_);
    row.m_orgConstraint = this;
    row.m_orgDofIndex = r;
    row.m_lowerLimit = 0;
    row.m_upperLimit = m_maxAppliedImpulse;
    // Bullet's limit rule: push back the penetration by erp per step, and stop the approach.
    const bool combined = !info.m_splitImpulse || penetration > info.m_splitImpulsePenetrationThreshold;
    const btScalar erp = combined ? info.m_erp : info.m_erp2;
    const btScalar push = -penetration * erp / info.m_timeStep * row.m_jacDiagABInv;
    const btScalar stop = -velocity * row.m_jacDiagABInv;
    if (combined) {
      row.m_rhs = push + stop;
      row.m_rhsPenetration = 0;
    } else {
      row.m_rhs = stop;
      row.m_rhsPenetration = push;
    }
  }
}

}  // namespace graspsim
