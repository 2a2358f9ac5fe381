#include "render/draw_list.h"

#include "core/error.h"
#include "robot/kinematics.h"

namespace graspsim::render {

DrawList describeScene(const Scene& scene, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WO,
                       const SceneStyle& style) {
  DrawList list;
  // Environment bodies at their scene poses.
  for (const Body& b : scene.environment)
    list.solids.push_back({b.shape, b.X_WB, b.dynamic ? style.dynamic_body_rgba : style.static_body_rgba});

  // The target object.
  if (style.draw_object) {
    const auto& mesh = style.use_sim_mesh && scene.object.sim_mesh ? scene.object.sim_mesh : scene.object.mesh;
    if (mesh && !mesh->empty()) {
      Shape s;
      s.type = Shape::Type::Mesh;
      s.mesh = mesh;
      s.convex = false;
      list.solids.push_back({s, X_WO, style.object_rgba});
    }
  }

  // The robot's visual geometry in joint state q.
  if (style.draw_robot && scene.robot) {
    const RobotModel& model = scene.robot->model;
    if (q.size() != model.nq())
      throw Error("render", "joint vector has " + std::to_string(q.size()) + " values, robot '" + model.name + "' has " +
                                std::to_string(model.nq()));
    if (!q.allFinite()) throw Error("render", "joint vector is not finite");
    RobotState state;
    state.q = q;
    updateKinematics(model, scene.X_WR, state);
    for (std::size_t l = 0; l < model.links.size(); ++l)
      for (const PlacedShape& v : model.links[l].visual) list.solids.push_back({v.shape, state.X_WL[l] * v.pose, v.rgba});
  }
  return list;
}

}  // namespace graspsim::render
