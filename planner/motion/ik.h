#pragma once
// Inverse kinematics of a planning group for one frame (e.g. the hand's GCP): damped least
// squares from random restarts within the joint limits, with every solution collision-checked.
//
// One attempt iterates dq = J^T (J J^T + λ² I)^-1 e, e = [p_target - p; rotation vector of
// R_target R^T] (world frame), with the step capped at max_step (rad, max-norm) and q clamped
// into the joint limits, until the pose error is within tolerance or max_iterations pass. The
// first attempt starts at the seed configuration, the others at uniform random configurations.
// A converged configuration that is in collision counts as a failed attempt. The budget is
// explicit (attempts x iterations); the caller's rng makes it deterministic.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>

#include "motion/motion_validator.h"

namespace graspsim {

struct IkOptions {
  int max_attempts = 20;             ///< restarts (the first from the seed)
  int max_iterations = 100;          ///< DLS steps per attempt
  double damping = 0.02;             ///< λ (m, rad)
  double max_step = 0.2;             ///< rad: largest joint change per step
  double position_tolerance = 2e-4;  ///< m
  double rotation_tolerance = 2e-3;  ///< rad
  bool check_collision = true;       ///< reject converged configurations that collide
};

enum class IkStatus { Solved, NotReached, InCollision };
const char* toString(IkStatus s);

struct IkResult {
  IkStatus status = IkStatus::NotReached;
  Eigen::VectorXd q;                                            ///< group configuration (valid only when Solved)
  int attempts = 0;                                             ///< restarts used
  int iterations = 0;                                           ///< DLS steps over all attempts
  int collisions = 0;                                           ///< converged attempts rejected as colliding
  double position_error = INFINITY, rotation_error = INFINITY;  ///< of the best attempt (m, rad)
  bool solved() const { return status == IkStatus::Solved; }
};

/// Solves for group values that put `frame` at X_WT. Joints outside the group keep the
/// validator's values.
IkResult solveIk(MotionValidator& validator, int frame, const Eigen::Isometry3d& X_WT, const Eigen::VectorXd& q_seed,
                 std::mt19937_64& rng, const IkOptions& options = {});

}  // namespace graspsim
