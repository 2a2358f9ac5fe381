#pragma once
// JointMotor: a one-degree-of-freedom joint motor that acts on its multibody once.
//
// Bullet's btMultiBodyJointMotor is built as a constraint between the multibody and itself
// (body A = body B = the robot), with an all-zero Jacobian for B. The solver does not know
// that B's part is zero: every motor row computes B's response to a unit impulse in its setup
// (one articulated-body pass) and then dots and updates B's whole velocity vector in each of
// the 50 iterations. With the robot's ~20 free joints those wasted halves were a large part of a
// lift test's cost (simulation.h). This motor has no body B. Its row has the same Jacobian, the
// same right-hand side and the same impulse bound, so the solver computes the same impulses:
// what is dropped only ever added zeros.
//
// The row's response to a unit impulse (column k of the inverse joint-space inertia) comes
// from a JointSpaceInertia shared by the multibody's motors and limits: one matrix per step for
// all of them instead of one articulated-body pass each.
//
// Bullet-level helper for Simulation (simulation.cpp); nothing outside sim/dynamics uses it.

#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include "dynamics/joint_space_inertia.h"

namespace graspsim {

class JointMotor : public btMultiBodyJointMotor {
 public:
  /// A motor on the single degree of freedom of `link` (revolute or prismatic), starting limp
  /// (impulse bound 0) with zero targets. `inertia` is shared by the body's motors and limits,
  /// must support the body (JointSpaceInertia::supports) and must outlive this one.
  JointMotor(btMultiBody* body, int link, JointSpaceInertia* inertia);

  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  JointSpaceInertia* inertia_;
};

}  // namespace graspsim
