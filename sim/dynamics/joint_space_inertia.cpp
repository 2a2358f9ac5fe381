#include "dynamics/joint_space_inertia.h"

#include <BulletDynamics/Featherstone/btMultiBodyLink.h>
#include <LinearMath/btSpatialAlgebra.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace graspsim {

bool JointSpaceInertia::supports(const btMultiBody& body) {
  if (!body.hasFixedBase()) return false;
  for (int i = 0; i < body.getNumLinks(); ++i)
    if (body.isLinkAndAllAncestorsKinematic(i)) return false;
  return true;
}

const btScalar* JointSpaceInertia::response(const btMultiBody& body, int dof) {
  const int n = body.getNumDofs();
  bool same = valid_ && static_cast<int>(q_.size()) == body.getNumPosVars();
  for (int i = 0, k = 0; same && i < body.getNumLinks(); ++i) {
    const btScalar* q = body.getJointPosMultiDof(i);
    for (int c = 0; c < body.getLink(i).m_posVarCount; ++c, ++k) same = q_[k] == q[c];
  }
  if (!same) compute(body);
  return &columns_[static_cast<std::size_t>(dof) * (6 + n)];
}

void JointSpaceInertia::compute(const btMultiBody& body) {
  const int links = body.getNumLinks(), n = body.getNumDofs();
  q_.clear();
  for (int i = 0; i < links; ++i) {
    const btScalar* q = body.getJointPosMultiDof(i);
    q_.insert(q_.end(), q, q + body.getLink(i).m_posVarCount);
  }
  // Composite inertias about each link's centre of mass, in its frame: the link's own (Bullet's
  // local frames sit at the centres of mass, so the inertia is diagonal and uncoupled), plus
  // its children's, carried up by the same parent-to-child transforms Bullet's passes use.
  std::vector<btSymmetricSpatialDyad> composite(links);
  std::vector<btSpatialTransformationMatrix> from_parent(links);
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& l = body.getLink(i);
    const btScalar m = l.m_mass;
    composite[i].setMatrix(btMatrix3x3(0, 0, 0, 0, 0, 0, 0, 0, 0), btMatrix3x3(m, 0, 0, 0, m, 0, 0, 0, m),
                           btMatrix3x3(l.m_inertiaLocal[0], 0, 0, 0, l.m_inertiaLocal[1], 0, 0, 0, l.m_inertiaLocal[2]));
    from_parent[i].m_rotMat = btMatrix3x3(l.m_cachedRotParentToThis);
    from_parent[i].m_trnVec = l.m_cachedRVector;
  }
  for (int i = links - 1; i >= 0; --i) {
    const int p = body.getLink(i).m_parent;
    if (p >= 0) from_parent[i].transformInverse(composite[i], composite[p], btSpatialTransformationMatrix::Add);
  }
  // M(a, b) = S_a . (force that moving dof b alone needs), walking the force up to the root.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& li = body.getLink(i);
    for (int a = 0; a < li.m_dofCount; ++a) {
      const int col = li.m_dofOffset + a;
      btSpatialForceVector f = composite[i] * li.m_axes[a];
      for (int j = i;;) {
        const btMultibodyLink& lj = body.getLink(j);
        for (int b = 0; b < lj.m_dofCount; ++b) {
          const double v = lj.m_axes[b].dot(f);
          M(lj.m_dofOffset + b, col) = v;
          M(col, lj.m_dofOffset + b) = v;
        }
        const int p = lj.m_parent;
        if (p < 0) break;
        btSpatialForceVector up;
        from_parent[j].transformInverse(f, up);
        f = up;
        j = p;
      }
    }
  }
  const Eigen::MatrixXd inverse = M.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  columns_.assign(static_cast<std::size_t>(6 + n) * n, 0.0);
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) columns_[static_cast<std::size_t>(c) * (6 + n) + 6 + r] = inverse(r, c);
  valid_ = true;
}

btScalar fillJointRow(btMultiBodySolverConstraint& row, btMultiBodyJacobianData& data, btMultiBody& body, int link,
                      btScalar sign, JointSpaceInertia& inertia) {
  row.m_multiBodyA = &body;
  row.m_multiBodyB = nullptr;
  row.m_linkA = link;
  row.m_linkB = -1;
  row.m_solverBodyIdA = -1;  // body A is the multibody
  row.m_solverBodyIdB = -1;  // no body B
  const int n = body.getNumDofs() + 6;
  const int dof = body.getLink(link).m_dofOffset;
  row.m_deltaVelAindex = body.getCompanionId();
  if (row.m_deltaVelAindex < 0) {  // the body's first row in this solve: its velocity-change slot
    row.m_deltaVelAindex = data.m_deltaVelocities.size();
    body.setCompanionId(row.m_deltaVelAindex);
    data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + n);
  }
  row.m_jacAindex = data.m_jacobians.size();
  data.m_jacobians.resize(data.m_jacobians.size() + n);
  data.m_deltaVelocitiesUnitImpulse.resize(data.m_deltaVelocitiesUnitImpulse.size() + n);
  const btScalar* response = inertia.response(body, dof);
  for (int i = 0; i < n; ++i) {
    data.m_jacobians[row.m_jacAindex + i] = 0;
    data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex + i] = sign * response[i];
  }
  data.m_jacobians[row.m_jacAindex + 6 + dof] = sign;
  const btScalar denom = response[6 + dof];  // J M^-1 J^T for J = +-e_dof
  row.m_jacDiagABInv = denom > SIMD_EPSILON ? 1 / denom : 0;
  row.m_friction = 0;
  row.m_appliedImpulse = 0;
  row.m_appliedPushImpulse = 0;
  row.m_rhsPenetration = 0;
  row.m_cfm = 0;
  const btMultibodyLink& l = body.getLink(link);
  const btQuaternion R = l.m_cachedWorldTransform.getRotation();
  row.m_contactNormal2.setZero();
  row.m_relpos2CrossNormal.setZero();
  if (l.m_jointType == btMultibodyLink::ePrismatic) {
    row.m_contactNormal1 = sign * quatRotate(R, l.m_axes[0].m_bottomVec);
    row.m_relpos1CrossNormal.setZero();
  } else {
    row.m_contactNormal1.setZero();
    row.m_relpos1CrossNormal = sign * quatRotate(R, l.m_axes[0].m_topVec);
  }
  return sign * body.getVelocityVector()[6 + dof];
}

}  // namespace graspsim
