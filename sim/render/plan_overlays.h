#pragma once
// The paper's pictures of a plan and its search (Vahrenkamp et al., ICRA 2010, Figs. 4b, 7, 8,
// 10), as Overlays for the renderer:
//   tree     - the RRT drawn in workspace: GCP positions at both ends of every tree edge (grey)
//   approach - the approach movements toward grasp hypotheses (red)
//   path     - the raw solution (blue) and the pruned one (green): the GCP along the paths,
//              from forward kinematics at configurations interpolated linearly in C-space
//   cones    - friction cones at the grasp contacts: apex at the contact, opening out of the
//              object around the outward normal n with half-angle atan(mu), mu = the object's
//              friction, so the cone points into the object along -n (the forces a finger can push with)
//   sphere   - the ApproachSphere around the object, each face coloured by its node count
//              (light grey-blue for none, to saturated red for the fullest face)
// World frame, metres.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plan/plan.h"
#include "render/draw_list.h"
#include "scene/scene.h"

namespace graspsim::render {

enum class Overlay { Tree, Approach, Path, Cones, Sphere };

/// "tree", "approach", "path", "cones" or "sphere"; throws graspsim::Error naming `where` for
/// anything else.
Overlay overlayFromName(const std::string& name, const std::string& where);
const char* overlayName(Overlay overlay);
/// A comma-separated list of overlay names ("" gives none); throws as overlayFromName.
std::vector<Overlay> parseOverlayList(const std::string& list, const std::string& where);

/// Which configuration of a plan to show.
enum class PlanState {
  Start,  ///< the scene's start configuration
  Grasp   ///< every arm at its path's last configuration, fingers closed at the grasp's values
};
/// "start" or "grasp"; throws graspsim::Error naming `where` otherwise.
PlanState planStateFromName(const std::string& name, const std::string& where);

/// The robot's full configuration in a plan state. Throws graspsim::Error naming `where` (the
/// plan file) and the field if an arm has no path, a joint name is unknown to the scene's
/// robot, or a path configuration has the wrong size.
Eigen::VectorXd planConfiguration(const Scene& scene, const Plan& plan, PlanState state, const std::string& where);

struct OverlayStyle {
  Eigen::Vector4d tree_rgba{0.30, 0.34, 0.42, 0.6};
  double tree_width_px = 1.0;
  Eigen::Vector4d approach_rgba{0.90, 0.08, 0.08, 1.0};
  double approach_width_px = 1.5;
  Eigen::Vector4d path_rgba{0.10, 0.25, 0.95, 1.0};    ///< raw solution
  Eigen::Vector4d pruned_rgba{0.05, 0.70, 0.15, 1.0};  ///< pruned solution
  double path_width_px = 3.0;
  double path_step_rad = 0.02;  ///< C-space interpolation step along the paths (largest joint change, rad / m)
  double cone_height_m = 0.03;
  Eigen::Vector4d cone_rgba{1.0, 0.75, 0.05, 0.75};
  double sphere_radius_m = 0.0;  ///< display radius; 0: 1.6 x the object's bounding radius
  double sphere_alpha = 0.55;    ///< opacity of the fullest face (empty faces: 0.4 x this)
};

/// The requested overlays for a plan in its scene. Throws graspsim::Error naming `where` and
/// the missing field when the plan lacks what an overlay needs: a search record (tree,
/// approach: written by `plan --save-search`), a path, contacts, or approach_sphere_counts
/// (whose length must be 20 * 4^s faces).
Overlays planOverlays(const Scene& scene, const Plan& plan, const std::vector<Overlay>& which, const std::string& where,
                      const OverlayStyle& style = {});

// Building blocks, also usable for simulation data.

/// GCP positions (world) of `arm`'s hand along `path` (configurations of arm.joint_names, the
/// other joints at scene.q_start), with at most `step_rad` joint change between samples.
std::vector<Eigen::Vector3d> gcpTrace(const Scene& scene, const PlanArm& arm, const std::vector<Eigen::VectorXd>& path,
                                      double step_rad, const std::string& where);

/// One friction cone per contact (see the header comment), as translucent solids.
std::vector<Solid> frictionCones(const std::vector<PlanContact>& contacts, double mu, double height_m,
                                 const Eigen::Vector4d& rgba);

/// A geodesic sphere of 20 * 4^subdivisions faces (makeGeodesicSphere, same face order as the
/// planner's ApproachSphere) at `centre_W` with `radius`, coloured by `counts` (one per face).
/// Throws graspsim::Error naming `where` if counts has the wrong length.
ColouredTriangles approachSphereFaces(const Eigen::Vector3d& centre_W, double radius, int subdivisions,
                                      const std::vector<int>& counts, double max_alpha, const std::string& where);

}  // namespace graspsim::render
