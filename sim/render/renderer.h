#pragma once
// Off-screen OpenGL renderer on OSMesa (Mesa's llvmpipe software rasteriser): no X server, no
// GPU. Draws a DrawList (draw_list.h) and Overlays through a Camera (scene.h, camera.h) into
// an Image (image.h); writePng() stores it.
//
// Typical use, e.g. once per simulated frame:
//
//   graspsim::render::Renderer renderer;                  // one OpenGL context, reused
//   const graspsim::Camera& cam = *scene.findCamera("front");
//   graspsim::render::Image img = renderer.renderFrame(scene, q, X_WO, cam);
//   graspsim::render::writePng(img, "frames/frame_00000.png");   // compression level 1
//
// `q` is the robot's full configuration (scene.robot->model.nq() values, rad / m, q order of
// the model), X_WO the target object's pose in world. Geometry is uploaded once and cached by
// shape (primitives by their dimensions, meshes by the mesh object), so a sequence pays only
// for transforms, drawing and the read-back. Measured on the shared 2-core dev machine,
// drawer scene, no multisampling: 4-5 ms per 640x480 frame and 9-10 ms per 1280x720 frame,
// plus 3-5 / 8-12 ms for writePng at compression level 1 (tools/bench/bench_render).
//
// Picture: a light background, a checkered floor at z = 0 (0.5 m squares), solids lit per
// vertex (a key light from above, a headlight along the view, both sides lit), optional
// multisampling. Deterministic: the same input gives a byte-identical image (same machine,
// same Mesa).
//
// Threading: an OpenGL context is current on one thread at a time. Use a Renderer from one
// thread only (each thread may own its own Renderer). Not copyable.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "render/draw_list.h"
#include "render/image.h"
#include "scene/scene.h"

namespace graspsim::render {

struct RenderOptions {
  /// Multisampling per pixel (0 or 1: none). llvmpipe's MSAA triples the rendering time
  /// (640x480: ~6 -> ~20 ms; 1280x720: ~9 -> ~75 ms), so it is off by default; worth it for stills.
  int samples = 0;
  bool floor = true;                                ///< checkered floor in the plane z = 0
  double floor_half_extent_m = 6.0;                 ///< the floor spans [-e, e]^2 around the world origin
  Eigen::Vector3d background{0.93, 0.94, 0.96};     ///< clear colour, RGB in [0, 1]
  double near_m = 0.02, far_m = 60.0;               ///< clipping planes (m from the camera)
  int gl_major = 4, gl_minor = 5;                   ///< requested OpenGL core profile version
};

/// The background colour as the 8-bit RGB values the renderer writes.
Eigen::Vector3i backgroundBytes(const RenderOptions& options);

class Renderer {
 public:
  /// Creates the OSMesa context (OpenGL core profile, options.gl_major.gl_minor) and compiles
  /// the shaders. Throws graspsim::Error ("OSMesa: ...") if the context cannot be created
  /// (e.g. an unsupported version, or GALLIUM_DRIVER naming a driver other than llvmpipe or
  /// softpipe, with which Mesa would crash instead of failing) or a shader does not compile.
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  /// Draws the solids, then the overlays, seen through `camera` (its width x height is the
  /// image size). Throws graspsim::Error naming "camera '<name>'" for a bad camera
  /// (validateCamera), or if a solid's shape has no geometry.
  Image render(const DrawList& list, const Camera& camera, const Overlays& overlays = {});

  /// describeScene(scene, q, X_WO, style) drawn with the overlays: the per-frame call of a
  /// simulator. Throws as describeScene and render do.
  Image renderFrame(const Scene& scene, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WO, const Camera& camera,
                    const Overlays& overlays = {}, const SceneStyle& style = {});

  const RenderOptions& options() const;
  /// GL_VERSION and GL_RENDERER strings of the context (e.g. "4.5 (Core Profile) Mesa 22.3.6",
  /// "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string glVersion() const;
  std::string glRenderer() const;
  /// Number of shapes whose geometry is cached on the GL side (for tests and statistics).
  int cachedMeshes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim::render
