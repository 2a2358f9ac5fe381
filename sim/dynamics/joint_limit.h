#pragma once
// JointLimit: the lower and upper limit of a one-dof joint as one-sided solver rows.
//
// Bullet's btMultiBodyJointLimitConstraint has the motor's shape (joint_motor.h): a constraint
// between the multibody and itself, each active row filled by an articulated-body pass. ARMAR-III's
// open fingers rest at their limits through the whole approach, so about ten such rows are
// active in every step. This one makes the same rows (a row only when the joint is at or past
// the limit, the same bounds and right-hand side) with no body B, and takes their responses
// from the JointSpaceInertia shared with the motors. Needs a body JointSpaceInertia supports.
//
// Bullet-level helper for Simulation (simulation.cpp); nothing outside sim/dynamics uses it.

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include "dynamics/joint_space_inertia.h"

namespace graspsim {

class JointLimit : public btMultiBodyConstraint {
 public:
  /// Limits [lower, upper] (rad or m) of `link`'s joint; `inertia` must outlive this.
  JointLimit(btMultiBody* body, int link, btScalar lower, btScalar upper, JointSpaceInertia* inertia);

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  btScalar lower_, upper_;
  JointSpaceInertia* inertia_;
};

}  // namespace graspsim
