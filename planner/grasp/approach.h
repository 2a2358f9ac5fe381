#pragma once
// The approach movement (Vahrenkamp et al., Alg. 3, Sec. III-C): from a tree node, move the
// hand's grasp centre point (GCP) toward a target pose with small Cartesian steps mapped to
// joint space by the Jacobian pseudo-inverse, until the hand touches something.
//
// Step: e = [p_goal - p; rotation vector of R_goal R^T] (world frame), scaled by one common
// factor so that |translation| <= max_translation and |rotation| <= max_rotation; then
// dq = J^+ e with J the GCP's 6 x n geometric Jacobian and J^+ its damped SVD pseudo-inverse
// (singular values s -> s / (s^2 + damping^2)). The new configuration must be valid, and so
// must the edge to it (MotionValidator), else the movement stops. It also stops when the pose
// error stops shrinking or after max_steps.
//
// Joint limits: the authors' step ends the whole movement as soon as one joint would leave its
// range. Uniform C-space sampling puts many tree nodes near some limit, so most approaches then
// end after a few steps, far from the object (measured on an open scene: 3 in 4 approaches).
// With clamp_joint_limits (default) the joints that would cross a limit stop at it and the
// remaining joints solve the rest of the step again (the clamping loop of joint-limit-aware
// differential IK); the movement ends with JointLimit only when the clamped step no longer
// reduces the pose error.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "motion/motion_validator.h"

namespace graspsim {

struct ApproachOptions {
  double max_translation = 0.010;             ///< m per step (the authors' 10 mm)
  double max_rotation = 10.0 * M_PI / 180.0;  ///< rad per step (the authors' 10 deg)
  int max_steps = 300;                        ///< the authors' 300
  double damping = 1e-3;                      ///< of the pseudo-inverse (m, rad)
  double reached_position = 0.001;            ///< m: target reached
  double reached_rotation = 2.0 * M_PI / 180.0;  ///< rad: target reached
  double max_error_growth = 0.02;             ///< m: stop if the position error grows this much over its best
  bool clamp_joint_limits = true;             ///< false: the authors' rule, any limit crossing ends the movement
  /// false: the authors' rule, the least-squares step of smallest joint-space norm. true: of
  /// smallest kinetic energy as far as each joint alone counts (the step's norm weighted by the
  /// diagonal of the joint-space inertia matrix): the arm moves the hand, and a hip joint, which
  /// carries the torso and the other arm with it, only does what the arm cannot. Behind an
  /// obstacle the hip's share of the steps is what swings the other, idle arm into the robot's
  /// own base (grasp_rrt.h, ApproachRule::kLearned).
  bool inertia_weighted = false;
};

enum class ApproachStatus {
  Reached,     ///< the GCP reached the target pose without contact
  Collision,   ///< the next step would collide (the hand touched the object or an obstacle)
  JointLimit,  ///< the next step leaves the joint limits (with clamping: no joint left that helps)
  Stuck,       ///< the pose error stopped shrinking (singularity, local minimum)
  MaxSteps,
};
const char* toString(ApproachStatus s);

struct ApproachResult {
  ApproachStatus status = ApproachStatus::MaxSteps;
  std::vector<Eigen::VectorXd> path;  ///< the valid configurations reached, in order (start excluded)
};

/// Runs the approach from q_start (group values, assumed valid) toward X_WT (target GCP pose).
ApproachResult approachTarget(MotionValidator& validator, int gcp_frame, const Eigen::VectorXd& q_start,
                              const Eigen::Isometry3d& X_WT, const ApproachOptions& options = {});

/// ComputeGraspingPose's target: the orientation of X_WG turned by the smallest rotation that
/// points its approach axis (approach_G, GCP frame) at p_target_W, and the position p_target_W
/// (the GCP is driven onto the surface point; the motion normally stops earlier on contact).
Eigen::Isometry3d graspingPose(const Eigen::Isometry3d& X_WG, const Eigen::Vector3d& approach_G, const Eigen::Vector3d& p_target_W);

}  // namespace graspsim
