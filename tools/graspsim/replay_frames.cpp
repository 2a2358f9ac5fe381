#include "replay_frames.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli_util.h"
#include "core/error.h"
#include "render/draw_list.h"
#include "render/image.h"
#include "render/renderer.h"

namespace graspsim::cli {

void addSqueezeOption(CLI::App& sub, std::string& squeeze) {
  sub.add_option("--squeeze", squeeze,
                 "How the fingers press once they touch: balanced (contact forces that cancel on the object, as large as "
                 "the grip allows) or saturated (every finger joint at its full grip effort)")
      ->capture_default_str();
}

void addLoadCouplingOption(CLI::App& sub, double& load_coupling) {
  sub.add_option("--load-coupling", load_coupling,
                 "From the lift start each finger presses with its squeeze plus this times the load's share of its grip "
                 "(the effort fraction at which the planned contacts hold the lifted weight); 0: the squeeze alone")
      ->capture_default_str();
}

void addFullHoldOption(CLI::App& sub, bool& full_hold) {
  sub.add_flag("--full-hold", full_hold,
               "Simulate the whole hold even when its outcome is settled (the object still in the hand, or dropped) "
               "before it ends");
}

void addFrameOptions(CLI::App& sub, FrameOutput& f) {
  sub.add_option("--frames", f.dir, "Render the replay into DIR/frame_00000.png ...");
  sub.add_option("--fps", f.fps, "Frames per simulated second for --frames")->capture_default_str();
  sub.add_option("--camera", f.camera, "Scene camera for the pictures")->capture_default_str();
  sub.add_option("--video", f.video, "Encode the frames as FILE.mp4 with ffmpeg (when installed)");
}

const Camera& requireCamera(const Scene& scene, const std::string& name) {
  const Camera* cam = scene.findCamera(name);
  if (!cam) throw Error("--camera", "scene '" + scene.name + "' has no camera '" + name + "'");
  return *cam;
}

void checkFrameOutput(const FrameOutput& f) {
  if (!(f.fps > 0.0 && f.fps <= 240.0)) throw Error("--fps", "must lie in (0, 240]");
  if (!f.video.empty() && f.dir.empty()) throw Error("--video", "needs --frames DIR for the images");
}

void prepareFrameDirectory(const FrameOutput& f) {
  namespace fs = std::filesystem;
  makeOutputDirectory("--frames", f.dir);
  std::error_code ec;
  for (fs::directory_iterator it(f.dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind("frame_", 0) == 0 && it->path().extension() == ".png") fs::remove(it->path(), ec);
  }
  if (ec) throw Error("--frames", "cannot clear the old frames in '" + f.dir + "': " + ec.message());
}

void writeReplayFrames(const Scene& scene, const std::vector<LiftFrame>& frames, const FrameOutput& f, const std::string& command) {
  const Camera& cam = requireCamera(scene, f.camera);
  prepareFrameDirectory(f);
  render::Renderer renderer;
  render::SceneStyle style;
  style.use_sim_mesh = true;  // the solid the simulator moves
  for (std::size_t i = 0; i < frames.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", i);
    // Dynamic environment bodies (the ketchup bottle) where the simulator had them; the draw
    // list keeps environment body i at solids[i].
    render::DrawList list = render::describeScene(scene, frames[i].q, frames[i].X_WO, style);
    for (std::size_t b = 0, d = 0; b < scene.environment.size(); ++b)
      if (scene.environment[b].dynamic && d < frames[i].X_W_bodies.size()) list.solids[b].X_WS = frames[i].X_W_bodies[d++];
    render::writePng(renderer.render(list, cam), (std::filesystem::path(f.dir) / name).string());
  }
  std::fprintf(stderr, "wrote %zu frames to %s\n", frames.size(), f.dir.c_str());
  if (f.video.empty()) return;
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "graspsim %s: --video needs ffmpeg, which is not installed (apt-get install ffmpeg); the frames are in %s\n",
                 command.c_str(), f.dir.c_str());
    return;
  }
  const std::string cmd = "ffmpeg -loglevel error -y -framerate " + std::to_string(f.fps) + " -i '" + f.dir +
                          "/frame_%05d.png' -pix_fmt yuv420p '" + f.video + "'";
  if (std::system(cmd.c_str()) != 0) throw Error("--video", "ffmpeg failed to write " + f.video);
  std::fprintf(stderr, "wrote %s\n", f.video.c_str());
}

}  // namespace graspsim::cli
