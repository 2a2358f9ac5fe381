#pragma once
// The command line's words for the library's option fields. The library names the field of an
// options struct in its errors ("termination.timeout_s: must be ..."); the user typed a flag,
// so the program (main.cpp) and the Python bindings, whose messages match the program's, say
// the flag ("--timeout: must be ..."). One table for every command: a field has the same flag
// wherever it appears (`plan`, `run`, `bench`, `grasps`, `reachability`, `quality`).

#include <map>
#include <string>

#include "core/error.h"

namespace graspsim::cli {

inline const std::map<std::string, std::string>& optionFlags() {
  static const std::map<std::string, std::string> flags = {
      // Termination (every planner).
      {"termination", "--timeout"},
      {"termination.timeout_s", "--timeout"},
      {"termination.max_iterations", "--iterations"},
      // PlanRequest and its Grasp-RRT settings, shared by all planners.
      {"planner", "--planner"},
      {"hand", "--hand"},
      {"hands", "--hand"},
      {"group", "--group"},
      {"groups", "--group"},
      {"preshape", "--preshape"},
      {"anytime_s", "--anytime"},
      {"grasp_probability", "--grasp-probability"},
      {"edge_resolution_m", "--edge-resolution"},
      {"record_search", "--save-search"},
      {"evaluation.min_quality", "--min-quality"},
      {"evaluation.min_contacts", "--min-contacts"},
      {"evaluation.criterion", "--criterion"},
      {"evaluation.lift.min_margin", "--min-lift-margin"},
      // Bimanual and baseline settings.
      {"bimanual.min_contacts_per_hand", "--min-contacts-per-hand"},
      {"evaluation.min_contacts_per_hand", "--min-contacts-per-hand"},
      {"baseline.grasp_count", "--grasp-count"},
      {"grasp_planner.count", "--grasp-count"},
      {"baseline.ik_probability", "--ik-probability"},
      {"ik_probability", "--ik-probability"},
      {"grasps", "--grasps"},
      {"reachability", "--reachability"},
      // `graspsim grasps` (GraspPlannerOptions).
      {"count", "--count"},
      {"max_trials", "--trials"},
      {"timeout_s", "--timeout"},
      // `graspsim reachability` (ReachabilityOptions).
      {"samples", "--samples"},
      {"voxel_size", "--voxel"},
      {"direction_subdivisions", "--direction-subdivisions"},
      {"roll_bins", "--roll-bins"},
      // `graspsim quality` (ContactQualityOptions).
      {"mu", "--mu"},
      {"sides", "--sides"},
      {"com", "--com"},
      {"length", "--length"},
      {"object", "--object"},
  };
  return flags;
}

/// `e` in the command line's words: the field it is about, and any field the text quotes in
/// backticks, replaced by its flag. Errors about other things (files, the program's own
/// arguments) are unchanged.
inline Error commandLineError(const Error& e) {
  const auto& flags = optionFlags();
  std::string problem = e.problem();
  for (std::size_t a = problem.find('`'); a != std::string::npos; a = problem.find('`', a)) {
    const std::size_t b = problem.find('`', a + 1);
    if (b == std::string::npos) break;
    const auto quoted = flags.find(problem.substr(a + 1, b - a - 1));
    const std::string with = quoted == flags.end() ? problem.substr(a, b - a + 1) : quoted->second;
    problem.replace(a, b - a + 1, with);
    a += with.size();
  }
  const auto field = flags.find(e.where());
  if (field == flags.end() && problem == e.problem()) return e;
  return Error(field == flags.end() ? e.where() : field->second, problem);
}

/// The message of commandLineError(e).
inline std::string commandLineMessage(const Error& e) { return commandLineError(e).what(); }

}  // namespace graspsim::cli
