#include "bimanual_cli.h"

#include "core/error.h"

namespace graspsim::cli {

void addBimanualOptions(CLI::App& sub, BimanualCliOptions& o) {
  sub.add_flag("--single-hand-force-closure", o.single_hand_force_closure,
               "Bimanual: each hand's grasp must be force closure on its own (not only both together)");
  sub.add_option("--min-contacts-per-hand", o.min_contacts_per_hand,
                 "Bimanual: contacts each hand needs on the object (0: the number of fingers)")
      ->capture_default_str();
  sub.add_flag("--deterministic", o.deterministic,
               "Bimanual: step both searches alternately on one thread (same seed and budget, same plan)");
}

bool useBimanualPlanner(const std::string& planner, const Scene& scene, const std::string& hand) {
  if (planner == "bimanual") return true;
  return planner == "grasp-rrt" && hand.empty() && isBimanualTask(scene);
}

Plan planBimanual(std::shared_ptr<const Scene> scene, const GraspRrtOptions& rrt, const BimanualCliOptions& o,
                  std::uint64_t seed) {
  if (rrt.anytime_s > 0.0) throw Error("--anytime", "not available with the bimanual planner");
  if (rrt.record_search) throw Error("--save-search", "not available with the bimanual planner");
  if (!rrt.group.empty()) throw Error("--group", "the bimanual planner takes each hand's group from the scene");
  if (!rrt.hand.empty()) throw Error("--hand", "the bimanual planner plans for the scene task's two hands");
  if (rrt.evaluation.min_contacts != GraspEvaluationOptions{}.min_contacts)
    throw Error("--min-contacts", "the bimanual planner uses --min-contacts-per-hand");
  if (o.min_contacts_per_hand < 0) throw Error("--min-contacts-per-hand", "must be >= 0 (0: the number of fingers)");
  BimanualGraspRrtOptions b;
  b.side = rrt;
  b.timeout_s = rrt.timeout_s;
  b.max_iterations = rrt.max_iterations;
  b.deterministic = o.deterministic;
  b.evaluation.min_quality = rrt.evaluation.min_quality;
  b.evaluation.cone_sides = rrt.evaluation.cone_sides;
  b.evaluation.min_contacts_per_hand = o.min_contacts_per_hand;
  b.evaluation.single_hand_force_closure = o.single_hand_force_closure;
  b.evaluation.criterion = rrt.evaluation.criterion;
  b.evaluation.lift = rrt.evaluation.lift;
  b.pair_resolution_m = rrt.edge_resolution_m;
  return planBimanualGraspRrt(std::move(scene), b, seed);
}

std::string bimanualSettings(const Scene& scene, const BimanualCliOptions& o) {
  std::string hands;
  for (const auto& h : scene.task.hands) hands += (hands.empty() ? "" : "+") + h;
  return "bimanual settings: hands " + hands + ", n_contact " +
         (o.min_contacts_per_hand > 0 ? std::to_string(o.min_contacts_per_hand) : std::string("= fingers")) +
         (o.single_hand_force_closure ? ", single-hand force closure" : ", force closure of the union") +
         (o.deterministic ? ", deterministic: one thread" : ", two threads") +
         "; RRT, approach and scoring times are summed over both sides";
}

}  // namespace graspsim::cli
