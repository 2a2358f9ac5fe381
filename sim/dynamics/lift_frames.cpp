#include "dynamics/lift_frames.h"

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/math.h"

namespace graspsim {

LiftFrameRecorder::LiftFrameRecorder(const Scene& scene, double interval) : scene_(scene), interval_(interval) {
  if (!(interval > 0.0)) throw Error("record_interval", "must be > 0 s");
}

void LiftFrameRecorder::operator()(const Simulation& sim, const std::string& phase) {
  // The small slack keeps a frame that is due at exactly this step's time from slipping to the
  // next step through rounding of the accumulated time.
  if (sim.time() + 1e-9 < next_) return;
  LiftFrame f;
  f.t = sim.time();
  f.phase = phase;
  f.q = sim.jointPositions();
  f.X_WO = sim.objectPose();
  for (std::size_t b = 0; b < scene_.environment.size(); ++b)
    if (scene_.environment[b].dynamic) f.X_W_bodies.push_back(sim.bodyPose(static_cast<int>(b)));
  frames_.push_back(std::move(f));
  next_ += interval_;
}

void LiftFrameRecorder::attach(LiftTestOptions& options) {
  auto next = std::move(options.observer);
  options.observer = [this, next](const Simulation& sim, const std::string& phase) {
    (*this)(sim, phase);
    if (next) next(sim, phase);
  };
}

std::string framesToJson(const std::vector<LiftFrame>& frames) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& f : frames) {
    const Eigen::Vector4d q = quaternionWxyz(f.X_WO.linear());
    out.push_back({{"t", f.t},
                   {"phase", f.phase},
                   {"q", std::vector<double>(f.q.data(), f.q.data() + f.q.size())},
                   {"object", {f.X_WO.translation().x(), f.X_WO.translation().y(), f.X_WO.translation().z(), q[0], q[1], q[2], q[3]}}});
  }
  return out.dump(1);
}

}  // namespace graspsim
