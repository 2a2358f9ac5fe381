#pragma once
// MotorRowSolver: Bullet's multibody solver with a short path for single-joint rows.
//
// A joint motor's or joint limit's row has a Jacobian with one non-zero entry (+-1 at the joint's
// dof), but the
// generic row update reads the whole delta-velocity vector to take its dot product, and adds
// the row's response to two copies of the velocity change in every iteration (the solver's
// and, because Bullet updates velocities during the iterations, the multibody's own). Here a
// row with one Jacobian entry and no body B (JointMotor, JointLimit) reads that entry and
// updates the solver's copy only; the multibody's copy gets each such row's total impulse once,
// after the last iteration. Rows, bounds and the iteration count are Bullet's; these rows are
// solved first in each iteration (they used to come right after the rigid-body rows),
// alternating their order between iterations as Bullet does.
//
// Bullet-level helper for Simulation (simulation.cpp); nothing outside sim/dynamics uses it.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

namespace graspsim {

class MotorRowSolver : public btMultiBodyConstraintSolver {
 protected:
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                             int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                             const btContactSolverInfo& info, btIDebugDraw* debug_draw) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* debug_draw) override;

 private:
  btScalar resolveMotorRow(btMultiBodySolverConstraint& row, int dof) const;

  btMultiBodyConstraintArray motor_rows_;  // this step's single-joint rows, out of the non-contact list
  std::vector<int> motor_dof_;             // the non-zero Jacobian entry of each
};

}  // namespace graspsim
