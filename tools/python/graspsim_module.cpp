// graspsim._graspsim: the Python bindings (pybind11), thin over the C++ API. Every call here is
// one the command line (tools/graspsim/cmd_*.cpp) makes too: loadScene, planRequest,
// planProblems, runLiftTest / judgeRobustness, render::renderPicture, contactQualityJson, the
// kinematics helpers; this file only converts arguments and results (numpy arrays, Python
// types). The package's __init__.py adds the Python-side conveniences.
//
// Errors: graspsim::Error (bad input: the message names file and field) becomes graspsim.Error;
// a std::filesystem::filesystem_error (a path that cannot be read or written) too, naming the
// path, as the command line reports it. Anything else is a bug and stays a RuntimeError.
//
// Threads: the long calls (Scene.load, plan, validate, simulate, render, quality) release the
// GIL, so that a thread pool can run several at once:
//  - planning: every planner owns its collision world and generator; the Scene is read-only and
//    shared (planner/planners/grasp_rrt.h); GLPK (lift criterion) has a per-thread environment.
//  - simulate: each lift test builds its own Bullet world; the simulator sets none of Bullet's
//    global callbacks or thresholds, and Bullet's remaining globals are allocation counters.
//    Two replays on two threads give the verdicts they give one after the other
//    (tests/python/test_threads.py), so simulate is not serialized.
//  - render: serialized by a process-wide mutex. Each call has its own OSMesa context, but
//    Mesa's OSMesa front end creates its shared state on first use without a lock, and llvmpipe
//    already rasterizes on its own threads, so parallel renders would gain little.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "core/arguments.h"
#include "core/error.h"
#include "../graspsim/option_names.h"
#include "dynamics/decomposition_cache.h"
#include "dynamics/lift_frames.h"
#include "dynamics/lift_trial.h"
#include "grasp/contact_quality.h"
#include "plan/plan.h"
#include "plan/plan_validation.h"
#include "planners/plan_request.h"
#include "render/image.h"
#include "render/plan_picture.h"
#include "robot/kinematics.h"
#include "robot/robot.h"
#include "scene/scene.h"

namespace py = pybind11;
using namespace graspsim;

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::mutex g_render_mutex;  // see the header comment

/// A path (start first, one configuration per waypoint) as an N x n array.
RowMatrix pathArray(const std::vector<Eigen::VectorXd>& path, std::size_t width) {
  RowMatrix a(static_cast<Eigen::Index>(path.size()), static_cast<Eigen::Index>(width));
  for (std::size_t i = 0; i < path.size(); ++i) a.row(static_cast<Eigen::Index>(i)) = path[i].transpose();
  return a;
}

/// Poses as an N x 4 x 4 array.
py::array_t<double> poseArray(const std::vector<Eigen::Isometry3d>& poses) {
  py::array_t<double> a({static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}, py::ssize_t{4}});
  auto m = a.mutable_unchecked<3>();
  for (std::size_t i = 0; i < poses.size(); ++i)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(static_cast<py::ssize_t>(i), r, c) = poses[i].matrix()(r, c);
  return a;
}

Eigen::Matrix4d poseMatrix(const Eigen::Isometry3d& X) { return X.matrix(); }

const JointGroup& groupOf(const Robot& robot, const std::string& group) { return robot.requireGroup(group, "group"); }

/// The frame of a kinematics query: the named one, else the GCP of the hand that owns the group.
int queryFrame(const Robot& robot, const std::string& group, const std::optional<std::string>& frame) {
  return frame ? requireFrame(robot.model, *frame, "--frame") : groupGcpFrame(robot, group, "--frame");
}

struct Contacts {
  RowMatrix points, normals;  ///< N x 3, world (plan contacts) or the caller's frame
  std::vector<std::string> links;
};

Contacts planContacts(const PlanGrasp& g) {
  Contacts c;
  const auto n = static_cast<Eigen::Index>(g.contacts.size());
  c.points.resize(n, 3);
  c.normals.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    c.points.row(i) = g.contacts[i].p.transpose();
    c.normals.row(i) = g.contacts[i].n.transpose();
    c.links.push_back(g.contacts[i].link);
  }
  return c;
}

/// What simulate() returns: the verdict, the robustness answer when asked, and with record=True
/// the recorded instants as arrays.
struct SimulationResult {
  LiftVerdict verdict;
  std::optional<RobustnessVerdict> robust;
  std::vector<double> times;
  std::vector<std::string> phases;
  RowMatrix q;
  std::vector<Eigen::Isometry3d> object_poses;
  std::map<std::string, std::vector<Eigen::Isometry3d>> hand_poses;  ///< GCP poses by hand
};

/// The hands' GCP poses at the recorded configurations (forward kinematics at the scene's root).
void recordPoses(const Scene& scene, const Plan& plan, const std::vector<LiftFrame>& frames, SimulationResult& r) {
  const RobotModel& m = scene.robot->model;
  r.q.resize(static_cast<Eigen::Index>(frames.size()), m.nq());
  RobotState state;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    r.times.push_back(frames[i].t);
    r.phases.push_back(frames[i].phase);
    r.q.row(static_cast<Eigen::Index>(i)) = frames[i].q.transpose();
    r.object_poses.push_back(frames[i].X_WO);
    state.q = frames[i].q;
    updateKinematics(m, scene.X_WR, state);
    for (const PlanArm& arm : plan.arms) {
      const HandSpec* hand = scene.robot->findHand(arm.hand);
      if (hand) r.hand_poses[arm.hand].push_back(framePose(m, state, hand->gcp_frame));
    }
  }
}

/// Raises graspsim.Error with the message and, as attributes, `where` (the file, or the
/// argument, the message names first; empty when it names none) and `problem` (the rest, which
/// starts with the field when the file has fields), so that a script can tell which file failed
/// without parsing the message.
void raiseError(const py::exception<Error>& type, const std::string& message, const std::string& where,
                const std::string& problem) {
  py::object instance = py::reinterpret_borrow<py::object>(type.ptr())(message);
  instance.attr("where") = where;
  instance.attr("problem") = problem;
  PyErr_SetObject(type.ptr(), instance.ptr());
}

}  // namespace

PYBIND11_MODULE(_graspsim, m) {
  m.doc() = "graspsim: simultaneous grasp and motion planning (Grasp-RRT), Bullet lift test, OSMesa rendering";
  // The same decomposition cache directory as the command line (dynamics/decomposition_cache.h).
  setDecompositionCacheDirectory(defaultDecompositionCacheDirectory());

  static py::exception<Error> error(m, "Error", PyExc_Exception);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      raiseError(error, e.what(), e.where(), e.problem());
    } catch (const std::filesystem::filesystem_error& e) {
      raiseError(error, e.path1().string() + ": " + e.code().message(), e.path1().string(), e.code().message());
    }
  });

  // ---- Robot -------------------------------------------------------------------------------
  py::class_<Robot, std::shared_ptr<Robot>>(m, "Robot", "A robot: URDF model and hand description (read-only)")
      .def_static(
          "load",
          [](const std::string& urdf, const std::optional<std::string>& hands) {
            py::gil_scoped_release release;
            return std::const_pointer_cast<Robot>(loadRobot(urdf, hands ? *hands : defaultHandsPath(urdf)));
          },
          py::arg("urdf"), py::arg("hands") = py::none(),
          "Loads a URDF and its hand description (default: <stem>.hands.yaml next to it)")
      .def_property_readonly("name", [](const Robot& r) { return r.model.name; })
      .def_property_readonly("source", [](const Robot& r) { return r.model.source; })
      .def_property_readonly("nq", [](const Robot& r) { return r.model.nq(); })
      .def_property_readonly("joint_names", [](const Robot& r) { return r.model.jointNames(); },
                             "Movable joints in configuration order")
      .def_property_readonly("lower", [](const Robot& r) { return Eigen::VectorXd(r.model.lowerLimits()); })
      .def_property_readonly("upper", [](const Robot& r) { return Eigen::VectorXd(r.model.upperLimits()); })
      .def_property_readonly("links", [](const Robot& r) {
        std::vector<std::string> names;
        for (const Link& l : r.model.links) names.push_back(l.name);
        return names;
      })
      .def_property_readonly("frames", [](const Robot& r) {
        std::vector<std::string> names;
        for (const Frame& f : r.model.frames) names.push_back(f.name);
        return names;
      })
      .def_property_readonly(
          "groups",
          [](const Robot& r) {
            std::map<std::string, std::vector<std::string>> out;
            for (const auto& [name, g] : r.groups)
              for (int j : g.joints) out[name].push_back(r.model.joints[j].name);
            return out;
          },
          "Planning groups: name -> joint names in group order")
      .def_property_readonly(
          "hands",
          [](const Robot& r) {
            std::vector<std::string> names;
            for (const HandSpec& h : r.hands) names.push_back(h.name);
            return names;
          },
          "Hand names")
      .def(
          "fk",
          [](const Robot& r, const std::string& group, const std::vector<double>& q, const std::optional<std::string>& frame) {
            const JointGroup& g = groupOf(r, group);
            RobotState state;
            state.q = groupQueryConfiguration(r, g, q, "q");
            const int f = queryFrame(r, group, frame);
            updateKinematics(r.model, Eigen::Isometry3d::Identity(), state);
            return poseMatrix(framePose(r.model, state, f));
          },
          py::arg("group"), py::arg("q"), py::arg("frame") = py::none(),
          "World pose (4 x 4) of a frame (default: the GCP of the hand that owns the group) with the group's joints at q "
          "and the others at 0, robot root at the origin (as `graspsim kinematics`)")
      .def(
          "jacobian",
          [](const Robot& r, const std::string& group, const std::vector<double>& q, const std::optional<std::string>& frame) {
            const JointGroup& g = groupOf(r, group);
            RobotState state;
            state.q = groupQueryConfiguration(r, g, q, "q");
            const int f = queryFrame(r, group, frame);
            updateKinematics(r.model, Eigen::Isometry3d::Identity(), state);
            return Eigen::MatrixXd(frameJacobian(r.model, state, g, f));
          },
          py::arg("group"), py::arg("q"), py::arg("frame") = py::none(),
          "The group's 6 x n geometric Jacobian for the frame (rows linear then angular, world frame), at the "
          "configuration fk() uses");

  // ---- Scene -------------------------------------------------------------------------------
  py::class_<TargetObject>(m, "Object", "The scene's target object")
      .def_readonly("name", &TargetObject::name)
      .def_readonly("mesh_path", &TargetObject::mesh_path)
      .def_readonly("mass", &TargetObject::mass, "kg")
      .def_readonly("friction", &TargetObject::friction)
      .def_property_readonly("pose", [](const TargetObject& o) { return poseMatrix(o.X_WO); }, "X_WO, 4 x 4")
      .def_property_readonly("com", [](const TargetObject& o) { return Eigen::Vector3d(o.com_O); }, "object frame, m");

  py::class_<CollisionReport>(m, "CheckResult", "The outcome of a configuration check")
      .def_readonly("valid", &CollisionReport::valid)
      .def_property_readonly("kind", [](const CollisionReport& r) { return std::string(toString(r.kind)); })
      .def_property_readonly("pair", [](const CollisionReport& r) { return std::make_pair(r.first, r.second); })
      .def_property_readonly("detail", &CollisionReport::describe)
      .def("__bool__", [](const CollisionReport& r) { return r.valid; })
      .def("__repr__", [](const CollisionReport& r) { return "CheckResult(" + r.describe() + ")"; });

  py::class_<Scene, std::shared_ptr<Scene>>(m, "Scene", "A scene: robot, environment, object, task (read-only)")
      .def_static(
          "load",
          [](const std::string& path) {
            py::gil_scoped_release release;
            return std::const_pointer_cast<Scene>(loadScene(path));
          },
          py::arg("path"), "Loads a scene file (and the robot it names)")
      .def_readonly("name", &Scene::name)
      .def_readonly("description", &Scene::description)
      .def_readonly("source", &Scene::source)
      .def_property_readonly("robot", [](const Scene& s) { return std::const_pointer_cast<Robot>(s.robot); })
      .def_property_readonly("start", [](const Scene& s) { return Eigen::VectorXd(s.q_start); },
                             "Full start configuration (robot.joint_names order)")
      .def_property_readonly("robot_pose", [](const Scene& s) { return poseMatrix(s.X_WR); })
      .def_readonly("object", &Scene::object)
      .def_property_readonly("hands", [](const Scene& s) { return s.task.hands; }, "The task's hands")
      .def_property_readonly(
          "groups",
          [](const Scene& s) {
            std::map<std::string, std::string> out;
            for (const auto& h : s.task.hands) out[h] = s.groupForHand(h).name;
            return out;
          },
          "The task's planning group per hand")
      .def_property_readonly("lift_height", [](const Scene& s) { return s.task.lift_height; })
      .def_property_readonly("cameras", [](const Scene& s) {
        std::vector<std::string> names;
        for (const Camera& c : s.cameras) names.push_back(c.name);
        return names;
      })
      .def_property_readonly("bimanual", [](const Scene& s) { return useBimanualPlanner("grasp-rrt", s, ""); })
      .def(
          "check",
          [](std::shared_ptr<Scene> s, const std::optional<std::vector<double>>& q, const std::optional<std::string>& group) {
            Eigen::VectorXd full = s->q_start;
            if (group) {
              if (!q) throw Error("q", "give the group's joint values");
              full = startWithGroupValues(*s, s->robot->requireGroup(*group, "group"), *q, "q");
            } else if (q) {
              if (static_cast<int>(q->size()) != s->robot->model.nq())
                throw Error("q", "the robot has " + std::to_string(s->robot->model.nq()) + " joints, got " +
                                     std::to_string(q->size()) + " values (or name the group)");
              full = Eigen::Map<const Eigen::VectorXd>(q->data(), static_cast<Eigen::Index>(q->size()));
            }
            py::gil_scoped_release release;
            CollisionWorld world(s);
            return world.check(full);
          },
          py::arg("q") = py::none(), py::arg("group") = py::none(),
          "Is a configuration valid (joint limits, environment, object, self)? q: the group's values with group=, "
          "else a full configuration; none: the start. Joints outside the group keep the start values");

  // ---- Plan --------------------------------------------------------------------------------
  py::class_<Contacts>(m, "Contacts", "Grasp contacts: points and outward normals (N x 3, world), finger links")
      .def_readonly("points", &Contacts::points)
      .def_readonly("normals", &Contacts::normals)
      .def_readonly("links", &Contacts::links)
      .def("__len__", [](const Contacts& c) { return c.links.size(); });

  py::class_<PlanGrasp>(m, "Grasp")
      .def_readonly("hand", &PlanGrasp::hand)
      .def_readonly("preshape", &PlanGrasp::preshape)
      .def_readonly("hand_joint_values", &PlanGrasp::hand_joint_values, "closed finger joints (rad)")
      .def_property_readonly("contacts", &planContacts)
      .def_readonly("epsilon", &PlanGrasp::epsilon)
      .def_readonly("quality", &PlanGrasp::quality)
      .def_readonly("force_closure", &PlanGrasp::force_closure)
      .def_readonly("lift_margin", &PlanGrasp::lift_margin);

  py::class_<PlanArm>(m, "Arm")
      .def_readonly("hand", &PlanArm::hand)
      .def_readonly("group", &PlanArm::group)
      .def_readonly("joint_names", &PlanArm::joint_names)
      .def_property_readonly("path", [](const PlanArm& a) { return pathArray(a.path, a.joint_names.size()); },
                             "raw solution, N x n, start first (rad / m)")
      .def_property_readonly("pruned_path", [](const PlanArm& a) { return pathArray(a.pruned_path, a.joint_names.size()); })
      .def_readonly("grasp", &PlanArm::grasp);

  py::class_<Plan>(m, "Plan", "A plan, as `graspsim plan` writes it")
      .def_static(
          "from_json", [](const std::string& text, const std::string& where) { return planFromJson(text, where); },
          py::arg("text"), py::arg("where") = "plan", "Parses plan JSON (the CLI's format); errors name `where`")
      .def_static(
          "load",
          [](const std::string& path) {
            py::gil_scoped_release release;
            return loadPlan(path);
          },
          py::arg("path"))
      .def("to_json", &planToJson, "The plan's JSON text, as `graspsim plan --out` writes it (without the final newline)")
      .def(
          "save",
          [](const Plan& p, const std::string& path) {
            py::gil_scoped_release release;
            savePlan(p, path);
          },
          py::arg("path"))
      .def_property_readonly("status", [](const Plan& p) { return std::string(toString(p.status)); })
      .def_property_readonly("success", &Plan::success)
      .def_readonly("scene", &Plan::scene)
      .def_readonly("planner", &Plan::planner)
      .def_readonly("seed", &Plan::seed)
      .def_readonly("options", &Plan::options)
      .def_readonly("arms", &Plan::arms)
      .def_readonly("grasp", &Plan::grasp)
      .def_property_readonly("joint_names",
                             [](const Plan& p) { return p.arms.empty() ? std::vector<std::string>{} : p.arms[0].joint_names; })
      .def_property_readonly(
          "path", [](const Plan& p) { return p.arms.empty() ? RowMatrix(0, 0) : pathArray(p.arms[0].path, p.arms[0].joint_names.size()); },
          "the first arm's raw path, N x n")
      .def_property_readonly(
          "pruned_path",
          [](const Plan& p) { return p.arms.empty() ? RowMatrix(0, 0) : pathArray(p.arms[0].pruned_path, p.arms[0].joint_names.size()); },
          "the first arm's pruned path, N x n")
      .def("__repr__", [](const Plan& p) {
        return "Plan(" + p.planner + ", seed " + std::to_string(p.seed) + ", " + toString(p.status) + ", " +
               std::to_string(p.grasp.contacts.size()) + " contacts)";
      });

  m.def(
      "_plan",
      [](std::shared_ptr<Scene> scene, const std::string& planner, std::uint64_t seed, double timeout, long iterations,
         const std::string& criterion, double min_quality, const std::string& hand, const std::string& group,
         const std::string& preshape, double anytime, double grasp_probability, double edge_resolution,
         std::optional<int> min_contacts, bool save_search, bool deterministic, bool single_hand_force_closure,
         int min_contacts_per_hand, const std::string& grasps, const std::string& reachability, int grasp_count,
         double ik_probability, const std::string& approach, double min_lift_margin) {
        PlanRequest r;
        r.rrt.approach_rule = approachRuleFromName(approach, "--approach");
        r.planner = planner;
        r.seed = seed;
        r.rrt.termination.timeout_s = timeout;
        r.rrt.termination.max_iterations = iterations;
        r.rrt.evaluation.criterion = parseGraspCriterion(criterion, "--criterion");
        r.rrt.evaluation.min_quality = min_quality;
        r.rrt.evaluation.lift.min_margin = min_lift_margin;
        if (min_contacts) r.rrt.evaluation.min_contacts = *min_contacts;
        r.rrt.hand = hand;
        r.rrt.group = group;
        r.rrt.preshape = preshape;
        r.rrt.anytime_s = anytime;
        r.rrt.grasp_probability = grasp_probability;
        r.rrt.edge_resolution_m = edge_resolution;
        r.rrt.record_search = save_search;
        r.bimanual.deterministic = deterministic;
        r.bimanual.single_hand_force_closure = single_hand_force_closure;
        r.bimanual.min_contacts_per_hand = min_contacts_per_hand;
        r.baseline.grasps_file = grasps;
        r.baseline.reachability_file = reachability;
        r.baseline.grasp_count = grasp_count;
        r.baseline.ik_probability = ik_probability;
        py::gil_scoped_release release;
        try {
          return planRequest(scene, r);
        } catch (const Error& e) {
          throw cli::commandLineError(e);  // the keyword arguments are the CLI's flags: the same words
        }
      },
      py::arg("scene"), py::arg("planner"), py::arg("seed"), py::arg("timeout"), py::arg("iterations"), py::arg("criterion"),
      py::arg("min_quality"), py::arg("hand"), py::arg("group"), py::arg("preshape"), py::arg("anytime"),
      py::arg("grasp_probability"), py::arg("edge_resolution"), py::arg("min_contacts"), py::arg("save_search"),
      py::arg("deterministic"), py::arg("single_hand_force_closure"), py::arg("min_contacts_per_hand"), py::arg("grasps"),
      py::arg("reachability"), py::arg("grasp_count"), py::arg("ik_probability"), py::arg("approach"),
      py::arg("min_lift_margin"));

  m.def(
      "validate",
      [](std::shared_ptr<Scene> scene, const Plan& plan, double resolution, const std::string& where) {
        requireInRange("--resolution", resolution, 1e-4, 1.0);
        py::gil_scoped_release release;
        return planProblems(scene, plan, resolution, where);
      },
      py::arg("scene"), py::arg("plan"), py::arg("resolution") = 0.002, py::arg("where") = "plan",
      "What is wrong with the plan (as `graspsim validate`): an empty list when it is valid");

  // ---- Simulation --------------------------------------------------------------------------
  py::class_<SimulationResult>(m, "Verdict", "The lift test's verdict (as `graspsim simulate --json`)")
      .def_property_readonly("held", [](const SimulationResult& r) { return r.verdict.held; })
      .def_property_readonly("failure", [](const SimulationResult& r) { return std::string(toString(r.verdict.failure)); })
      .def_property_readonly("failed_phase", [](const SimulationResult& r) { return r.verdict.failed_phase; })
      .def_property_readonly("reason", [](const SimulationResult& r) { return r.verdict.reason; })
      .def_property_readonly("rise_m", [](const SimulationResult& r) { return r.verdict.rise_m; })
      .def_property_readonly("slip_m", [](const SimulationResult& r) { return r.verdict.slip_m; })
      .def_property_readonly("rotation_deg", [](const SimulationResult& r) { return r.verdict.rotation_deg; })
      .def_property_readonly("drop_time_s", [](const SimulationResult& r) { return r.verdict.drop_time_s; })
      .def_property_readonly("lift_slip_m", [](const SimulationResult& r) { return r.verdict.lift_slip_m; })
      .def_property_readonly("grip_force_n", [](const SimulationResult& r) { return r.verdict.grip_force_n; })
      .def_property_readonly("hand_contacts", [](const SimulationResult& r) { return r.verdict.hand_contacts; })
      .def_property_readonly("planned_contacts", [](const SimulationResult& r) { return r.verdict.planned_contacts; })
      .def_property_readonly("max_penetration_m", [](const SimulationResult& r) { return r.verdict.max_penetration_m; })
      .def_property_readonly("sim_time_s", [](const SimulationResult& r) { return r.verdict.sim_time_s; })
      .def_property_readonly("wall_time_s", [](const SimulationResult& r) { return r.verdict.wall_time_s; })
      .def_property_readonly("final_object_pose", [](const SimulationResult& r) { return poseMatrix(r.verdict.final_object_pose); })
      .def_property_readonly(
          "robustness",
          [](const SimulationResult& r) -> std::optional<std::string> {
            if (!r.robust) return std::nullopt;
            return std::string(toString(r.robust->robustness));
          },
          "held / marginal / dropped with robustness=True, else None")
      .def_readonly("times", &SimulationResult::times, "record=True: the recorded instants (s)")
      .def_readonly("phases", &SimulationResult::phases, "record=True: the phase of each instant")
      .def_readonly("q", &SimulationResult::q, "record=True: measured full configurations, N x nq")
      .def_property_readonly("object_poses", [](const SimulationResult& r) { return poseArray(r.object_poses); },
                             "record=True: the object's world poses, N x 4 x 4")
      .def_property_readonly(
          "hand_poses",
          [](const SimulationResult& r) {
            py::dict d;
            for (const auto& [hand, poses] : r.hand_poses) d[py::str(hand)] = poseArray(poses);
            return d;
          },
          "record=True: each plan hand's GCP world pose, hand -> N x 4 x 4")
      .def(
          "to_json",
          [](const SimulationResult& r) { return r.robust ? robustnessToJson(*r.robust) : verdictToJson(r.verdict); },
          "The verdict JSON `graspsim simulate --json` prints (without the plan record of --out)")
      .def("__bool__", [](const SimulationResult& r) { return r.verdict.held; })
      .def("__repr__", [](const SimulationResult& r) {
        return std::string("Verdict(") + (r.verdict.held ? "held" : "dropped") + ": " + r.verdict.reason + ")";
      });

  m.def(
      "simulate",
      [](std::shared_ptr<Scene> scene, const Plan& plan, bool shake, std::optional<double> grip_effort, double dt, double hold,
         const std::string& preshape, bool robustness, bool record, double record_interval, const std::string& squeeze,
         bool full_hold, const std::string& where, double load_coupling) {
        LiftTestOptions lo;
        lo.load_coupling = load_coupling;
        lo.end_hold_when_settled = !full_hold;
        lo.squeeze = squeezeModeFromName(squeeze, "squeeze");
        lo.shake = shake;
        lo.grip_effort = grip_effort;
        lo.sim.time_step = dt;
        lo.hold_time = hold;
        lo.preshape = preshape;
        if (record && !(record_interval > 0.0 && record_interval <= 1.0))
          throw Error("record_interval", "must lie in (0, 1] s");
        checkLiftTestArguments(lo);
        std::optional<LiftFrameRecorder> recorder;
        if (record) {
          recorder.emplace(*scene, record_interval);
          recorder->attach(lo);
        }
        SimulationResult r;
        {
          py::gil_scoped_release release;
          if (robustness) {
            r.robust = judgeRobustness(*scene, plan, lo, where);
            r.verdict = r.robust->variants.front().second;
          } else {
            r.verdict = runLiftTest(*scene, plan, lo, where);
          }
          if (recorder) recordPoses(*scene, plan, recorder->frames(), r);
        }
        return r;
      },
      py::arg("scene"), py::arg("plan"), py::arg("shake") = false, py::arg("grip_effort") = py::none(),
      py::arg("dt") = LiftTestOptions{}.sim.time_step, py::arg("hold") = LiftTestOptions{}.hold_time, py::arg("preshape") = "",
      py::arg("robustness") = false, py::arg("record") = false, py::arg("record_interval") = 1.0 / 30.0,
      py::arg("squeeze") = toString(LiftTestOptions{}.squeeze), py::arg("full_hold") = false, py::arg("where") = "plan",
      py::arg("load_coupling") = LiftTestOptions{}.load_coupling,
      "Replays the plan in Bullet (as `graspsim simulate`): approach, close, settle, lift, hold; returns the Verdict");

  // ---- Rendering ---------------------------------------------------------------------------
  m.def(
      "render",
      [](std::shared_ptr<Scene> scene, const Plan* plan, const std::optional<std::string>& state, const std::string& camera,
         const std::vector<std::string>& overlays, std::optional<int> width, std::optional<int> height,
         std::optional<Eigen::Vector3d> eye, std::optional<Eigen::Vector3d> target, std::optional<Eigen::Vector3d> up,
         std::optional<double> fov, int samples, bool floor, const std::string& where) {
        render::PictureRequest r;
        for (const auto& o : overlays) r.overlays.push_back(render::overlayFromName(o, "--overlay"));
        if (state) r.state = render::planStateFromName(*state, "--state");
        r.samples = samples;
        r.floor = floor;
        r.camera.name = camera;
        r.camera.eye = eye;
        r.camera.target = target;
        r.camera.up = up;
        r.camera.fov_deg = fov;
        r.camera.width = width;
        r.camera.height = height;
        render::Image img;
        {
          py::gil_scoped_release release;
          std::lock_guard<std::mutex> lock(g_render_mutex);
          img = render::renderPicture(*scene, plan, where, r).image;
        }
        py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(img.height), static_cast<py::ssize_t>(img.width), py::ssize_t{3}});
        auto px = a.mutable_unchecked<3>();
        for (int y = 0; y < img.height; ++y)
          for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c) px(y, x, c) = img.rgba[4 * (static_cast<std::size_t>(y) * img.width + x) + c];
        return a;
      },
      py::arg("scene"), py::arg("plan") = nullptr, py::arg("state") = py::none(), py::arg("camera") = "",
      py::arg("overlays") = std::vector<std::string>{}, py::arg("width") = py::none(), py::arg("height") = py::none(),
      py::arg("eye") = py::none(), py::arg("target") = py::none(), py::arg("up") = py::none(), py::arg("fov") = py::none(),
      py::arg("samples") = 4, py::arg("floor") = true, py::arg("where") = "plan",
      "Off-screen picture (as `graspsim render`), an H x W x 3 uint8 array");

  m.def(
      "read_png",
      [](const std::string& path) {
        render::Image img;
        {
          py::gil_scoped_release release;
          img = render::readPng(path);
        }
        py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(img.height), static_cast<py::ssize_t>(img.width), py::ssize_t{4}});
        std::memcpy(a.mutable_data(), img.rgba.data(), img.rgba.size());
        return a;
      },
      py::arg("path"), "Reads a PNG (libpng) as an H x W x 4 uint8 array (RGBA)");

  // ---- Grasp quality -----------------------------------------------------------------------
  m.def(
      "_quality",
      [](const RowMatrix& points, const RowMatrix& normals, const std::optional<RowMatrix>& tangents, double mu, int sides,
         std::optional<Eigen::Vector3d> com, std::optional<double> length, const std::string& object, const std::string& where) {
        if (points.cols() != 3 || normals.cols() != 3 || points.rows() != normals.rows())
          throw Error(where, "points and normals must be N x 3 arrays of the same N");
        if (tangents && (tangents->cols() != 3 || tangents->rows() != points.rows()))
          throw Error(where, "tangents must be an N x 3 array like the points");
        std::vector<Contact> contacts(static_cast<std::size_t>(points.rows()));
        for (Eigen::Index i = 0; i < points.rows(); ++i) {
          contacts[i].p = points.row(i).transpose();
          contacts[i].n = normals.row(i).transpose();
          if (tangents) contacts[i].t = tangents->row(i).transpose();
        }
        ContactQualityOptions o;
        o.mu = mu;
        o.sides = sides;
        o.com = com;
        o.length = length;
        o.object = object;
        py::gil_scoped_release release;
        try {
          return contactQualityJson(contacts, o, where);
        } catch (const Error& e) {
          throw cli::commandLineError(e);  // as `graspsim quality` says it
        }
      },
      py::arg("points"), py::arg("normals"), py::arg("tangents"), py::arg("mu"), py::arg("sides"), py::arg("com"),
      py::arg("length"), py::arg("object"), py::arg("where"));
}
