// Benchmark: off-screen rendering of the kitchen_drawer_cup scene (robot at its start
// configuration, camera "front", floor, 4x multisampling) at 640x480 and 1280x720:
//   BM_RenderAndPng  - render + PNG write (libpng, compression level 1): one frame of a sequence
//   BM_Render        - render and read-back only
//   BM_WritePng      - PNG write only (of the rendered frame)
// Each iteration moves the right elbow a little so no frame is a copy of the last. Frames are
// written to $TMPDIR (or /tmp)/graspsim_bench_render/. Scene: $GRASPSIM_SCENE or the repository's.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "render/image.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace {

using namespace graspsim;

struct Fixture {
  std::shared_ptr<const Scene> scene;
  std::unique_ptr<render::Renderer> renderer;
  std::filesystem::path dir;
  int elbow = -1;

  Fixture() {
    const char* env = std::getenv("GRASPSIM_SCENE");
    scene = loadScene(env ? env : GRASPSIM_SOURCE_DIR "/scenes/kitchen_drawer_cup.yaml");
    renderer = std::make_unique<render::Renderer>();
    dir = std::filesystem::temp_directory_path() / "graspsim_bench_render";
    std::filesystem::create_directories(dir);
    const auto& m = scene->robot->model;
    elbow = m.joints[m.findJoint("Elbow_R")].q_index;
  }

  Camera camera(int w, int h) const {
    Camera c = scene->findCamera("front") ? *scene->findCamera("front") : scene->cameras.front();
    c.width = w;
    c.height = h;
    return c;
  }

  Eigen::VectorXd pose(long i) const {
    Eigen::VectorXd q = scene->q_start;
    q[elbow] += 0.01 * static_cast<double>(i % 50);
    return q;
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_RenderAndPng(benchmark::State& state) {
  Fixture& f = fixture();
  const Camera cam = f.camera(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const std::string path = (f.dir / ("frame_" + std::to_string(cam.width) + ".png")).string();
  long i = 0;
  for (auto _ : state) {
    const render::Image img = f.renderer->renderFrame(*f.scene, f.pose(i++), f.scene->object.X_WO, cam);
    render::writePng(img, path);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["png_kB"] = static_cast<double>(std::filesystem::file_size(path)) / 1024.0;
}

void BM_Render(benchmark::State& state) {
  Fixture& f = fixture();
  const Camera cam = f.camera(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  long i = 0;
  for (auto _ : state) {
    render::Image img = f.renderer->renderFrame(*f.scene, f.pose(i++), f.scene->object.X_WO, cam);
    benchmark::DoNotOptimize(img.rgba.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_WritePng(benchmark::State& state) {
  Fixture& f = fixture();
  const Camera cam = f.camera(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const render::Image img = f.renderer->renderFrame(*f.scene, f.scene->q_start, f.scene->object.X_WO, cam);
  const std::string path = (f.dir / ("png_" + std::to_string(cam.width) + ".png")).string();
  for (auto _ : state) render::writePng(img, path);
}

BENCHMARK(BM_RenderAndPng)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Render)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WritePng)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
