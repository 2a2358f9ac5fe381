#include "bimanual_cli.h"

namespace graspsim::cli {

void addBimanualOptions(CLI::App& sub, BimanualPlanArgs& o) {
  sub.add_flag("--single-hand-force-closure", o.single_hand_force_closure,
               "Bimanual: each hand's grasp must be force closure on its own (not only both together)");
  sub.add_option("--min-contacts-per-hand", o.min_contacts_per_hand,
                 "Bimanual: contacts each hand needs on the object (0: the number of fingers)")
      ->capture_default_str();
  sub.add_flag("--deterministic", o.deterministic,
               "Bimanual: step both searches alternately on one thread (same seed and budget, same plan)");
}

std::string bimanualSettings(const Scene& scene, const BimanualPlanArgs& o) {
  std::string hands;
  for (const auto& h : scene.task.hands) hands += (hands.empty() ? "" : "+") + h;
  return "bimanual settings: hands " + hands + ", n_contact " +
         (o.min_contacts_per_hand > 0 ? std::to_string(o.min_contacts_per_hand) : std::string("= fingers")) +
         (o.single_hand_force_closure ? ", single-hand force closure" : ", force closure of the union") +
         (o.deterministic ? ", deterministic: one thread" : ", two threads") +
         "; RRT, approach and scoring times are summed over both sides";
}

}  // namespace graspsim::cli
