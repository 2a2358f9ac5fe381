#pragma once
// Writes a recorded lift-test replay as a PNG sequence (DIR/frame_00000.png ...) and, when
// ffmpeg is installed, as a video. Shared by `graspsim simulate` and `graspsim run`.

#include <CLI/CLI.hpp>
#include <string>

#include "dynamics/lift_frames.h"
#include "scene/scene.h"

namespace graspsim::cli {

struct FrameOutput {
  std::string dir;              ///< where the PNGs go (created)
  std::string video;            ///< "" = none; else an .mp4 encoded with ffmpeg
  std::string camera = "front"; ///< scene camera
  double fps = 30.0;            ///< frames per simulated second (the recording interval is 1 / fps)
};

/// --squeeze (the lift test's SqueezeMode by name) on a subcommand that replays plans.
void addSqueezeOption(CLI::App& sub, std::string& squeeze);
/// --load-coupling (LiftTestOptions::load_coupling).
void addLoadCouplingOption(CLI::App& sub, double& load_coupling);
/// --full-hold: LiftTestOptions::end_hold_when_settled off.
void addFullHoldOption(CLI::App& sub, bool& full_hold);
/// --frames, --fps, --camera, --video on a subcommand.
void addFrameOptions(CLI::App& sub, FrameOutput& f);
/// The scene camera `name`; throws Error naming --camera if the scene has none of that name.
const Camera& requireCamera(const Scene& scene, const std::string& name);
/// Throws Error naming the option for a bad fps or a video without frames.
void checkFrameOutput(const FrameOutput& f);
/// Creates the frame directory (Error naming --frames if it cannot be) and removes the
/// frame_*.png an earlier run left there, so that a shorter replay is not followed by stale frames.
void prepareFrameDirectory(const FrameOutput& f);
/// Renders the frames of a replay (a LiftFrameRecorder at 1 / fps). `command` names the
/// subcommand in messages.
void writeReplayFrames(const Scene& scene, const std::vector<LiftFrame>& frames, const FrameOutput& f, const std::string& command);

}  // namespace graspsim::cli
