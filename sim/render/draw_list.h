#pragma once
// The renderer's scene description: what to draw, in world coordinates, independent of any
// graphics API. describeScene() turns a Scene plus a joint state and an object pose into a
// DrawList; overlays (lines, translucent markers, coloured patches) come on top
// (plan_overlays.h builds the paper's ones from a Plan). The OSMesa backend (renderer.h)
// draws a DrawList and its Overlays through a Camera.
//
// Frames: everything here is in the world frame W (metres); colours are RGBA in [0, 1].

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "geometry/shape.h"
#include "scene/scene.h"

namespace graspsim::render {

/// A lit solid: a shape (in its own frame S) placed at X_WS. rgba.w() < 1 draws it translucent,
/// after every opaque solid, without writing depth.
struct Solid {
  Shape shape;
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
};

/// Unlit straight segments of one colour and width, world frame. Depth-tested against the
/// solids (a segment behind the robot is hidden).
struct LineSet {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments;
  Eigen::Vector4d rgba{0, 0, 0, 1};
  double width_px = 1.0;  ///< line width in pixels (clamped to what the GL supports)
};

/// Lit triangles with one colour each (e.g. the ApproachSphere's faces), world frame. Triangles
/// with alpha < 1 are drawn translucent like translucent solids.
struct ColouredTriangles {
  std::vector<Eigen::Vector3d> vertices;  ///< 3 per triangle
  std::vector<Eigen::Vector4d> colours;   ///< 1 per triangle
};

/// Markers drawn on top of the scene.
struct Overlays {
  std::vector<LineSet> lines;
  std::vector<Solid> solids;
  std::vector<ColouredTriangles> patches;
  bool empty() const { return lines.empty() && solids.empty() && patches.empty(); }
};

/// Everything solid in a frame.
struct DrawList {
  std::vector<Solid> solids;
};

/// Colours and tessellation for describeScene.
struct SceneStyle {
  Eigen::Vector4d static_body_rgba{0.80, 0.72, 0.60, 1.0};   ///< environment bodies (light wood)
  Eigen::Vector4d dynamic_body_rgba{0.55, 0.65, 0.80, 1.0};  ///< free bodies of the environment
  Eigen::Vector4d object_rgba{0.95, 0.95, 0.97, 1.0};        ///< the target object (white, like the cup)
  bool draw_robot = true;
  bool draw_object = true;
  /// Draw the object's sim_mesh (the solid the simulator moves) instead of mesh (what the
  /// planner sees), when it has one.
  bool use_sim_mesh = false;
};

/// The scene's environment bodies, the target object's mesh (scene.object.mesh) at X_WO and
/// the robot's visual link geometry with the full configuration q (scene.robot->model.nq()
/// values, rad / m) and the robot root at scene.X_WR.
/// Order: solids[i] for i < scene.environment.size() is environment body i (a simulator with
/// moving dynamic bodies overwrites their X_WS and calls Renderer::render), then the object,
/// then the robot's links.
/// Throws graspsim::Error if q has the wrong size or is not finite.
DrawList describeScene(const Scene& scene, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WO,
                       const SceneStyle& style = {});

}  // namespace graspsim::render
