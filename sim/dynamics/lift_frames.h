#pragma once
// A replay's recording: frames at fixed intervals of simulated time, taken by an observer of the
// lift trial (LiftTestOptions::observer), so that the verdict holds the judgement and nothing
// else. `graspsim simulate --out` writes them to replay.json, `--frames` renders them, the
// Python bindings' simulate(record=True) returns them as arrays.
//
//   LiftFrameRecorder recorder(scene, 1.0 / 30.0);
//   LiftTestOptions options;
//   recorder.attach(options);
//   const LiftVerdict v = runLiftTest(scene, plan, options);
//   use(recorder.frames());

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "dynamics/lift_trial.h"

namespace graspsim {

/// A recorded instant of a replay.
struct LiftFrame {
  double t = 0.0;                   ///< simulated time, s
  std::string phase;                ///< the lift trial's phase ("approach", "close", ...)
  Eigen::VectorXd q;                ///< full measured configuration
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> X_W_bodies;  ///< dynamic environment bodies, scene order
};

class LiftFrameRecorder {
 public:
  /// `interval`: simulated seconds between frames (> 0); the first frame is the first step's.
  LiftFrameRecorder(const Scene& scene, double interval);

  /// Records a frame when one is due (the observer's signature).
  void operator()(const Simulation& sim, const std::string& phase);

  /// Makes this recorder options.observer; an observer already there is called after it. The
  /// recorder must outlive the runs made with these options.
  void attach(LiftTestOptions& options);

  const std::vector<LiftFrame>& frames() const { return frames_; }

 private:
  const Scene& scene_;
  double interval_;
  double next_ = 0.0;
  std::vector<LiftFrame> frames_;
};

/// The frames as a JSON array: t, phase, q and the object's pose (x y z qw qx qy qz) each.
std::string framesToJson(const std::vector<LiftFrame>& frames);

}  // namespace graspsim
