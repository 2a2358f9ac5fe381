#pragma once
// Reachability map of a planning group (the filter of the classical pipelines): a voxel grid
// over the workspace of a frame (the hand's GCP), each voxel split into orientation bins (the
// approach axis by geodesic-sphere face, times bins of the roll about it), filled by sampling
// configurations uniformly within the joint limits. A pose is "reachable" when its bin was hit.
// Kinematic only (joint limits, no collisions), in the robot root frame, with the joints outside
// the group at the values given when building. Built once, saved to a file, used to drop
// grasps before IK. A miss is not a proof of unreachability: sampling leaves holes.

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot.h"

namespace graspsim {

struct ReachabilityOptions {
  long samples = 1000000;  ///< configurations sampled
  // Defaults: on compare_obstacle's planned grasps, 1e6 samples with 0.1 m voxels and approach
  // bins only kept 6 of the 7 IK-reachable grasps and dropped 10 of the 13 others; 0.05 m or
  // roll bins lost most reachable grasps to sampling holes.
  double voxel_size = 0.1;         ///< m
  int direction_subdivisions = 0;  ///< approach axis bins: 20 * 4^s geodesic faces
  int roll_bins = 1;               ///< bins of the roll about the approach axis

  /// Throws Error naming the field: samples below 1, voxel_size not positive,
  /// direction_subdivisions outside 0..3, roll_bins outside 1..64.
  void validate() const;
};

class ReachabilityMap {
 public:
  /// Samples `group` (other joints at q_full's values) and records `frame` poses with the
  /// approach axis approach_F (frame coordinates). Deterministic for a given seed.
  static ReachabilityMap build(const Robot& robot, const JointGroup& group, int frame,
                               const Eigen::Vector3d& approach_F, const Eigen::VectorXd& q_full,
                               const ReachabilityOptions& options, std::uint64_t seed);

  /// Whether the bin of X_RF (frame pose in the robot root frame) was reached.
  bool isReachable(const Eigen::Isometry3d& X_RF) const;
  /// Bin index of a pose, or -1 outside the grid.
  long binOf(const Eigen::Isometry3d& X_RF) const;

  const std::string& group() const { return group_; }
  const std::string& frame() const { return frame_; }
  long samples() const { return samples_; }
  long filledBins() const;
  long totalBins() const { return static_cast<long>(bits_.size()); }
  double buildTime() const { return build_time_s_; }

  /// Binary file: "GSRM" magic, format 1, header, one byte per bin. Throws Error naming the file.
  void save(const std::string& path) const;
  static ReachabilityMap load(const std::string& path);

 private:
  int orientationBin(const Eigen::Matrix3d& R) const;
  int orientationBins() const { return static_cast<int>(directions_.size()) * roll_bins_; }
  void makeDirections();

  std::string group_, frame_;
  Eigen::Vector3d approach_F_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // grid corner (robot root frame)
  double voxel_ = 0.05;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  int direction_subdivisions_ = 0, roll_bins_ = 4;
  long samples_ = 0;
  double build_time_s_ = 0.0;
  std::vector<Eigen::Vector3d> directions_;              // geodesic face centres (unit)
  std::vector<Eigen::Matrix<double, 3, 2>> roll_basis_;  // per direction: two unit axes normal to it
  std::vector<std::uint8_t> bits_;                       // 1 = reached
};

}  // namespace graspsim
