#pragma once
// Path pruning: random shortcuts, then a deterministic pass (Vahrenkamp et al., BuildSolution;
// the authors' ShortcutProcessor and doPathPruning). Every new straight edge is checked by the
// caller's edge validator before it replaces the part of the path it skips.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <random>
#include <vector>

namespace graspsim {

using EdgeValidator = std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)>;

struct PruningOptions {
  int shortcut_attempts = 100;  ///< random shortcut tries (the authors' demo: 100)
  int max_window = 30;          ///< largest index distance a random shortcut spans
};

/// Returns a path with the same end points and every edge valid by `edge_valid` (assumed of the
/// input's edges too). Deterministic for a given rng state.
std::vector<Eigen::VectorXd> prunePath(const std::vector<Eigen::VectorXd>& path, const EdgeValidator& edge_valid,
                                       std::mt19937_64& rng, const PruningOptions& options = {});

/// Pruning for a fine resolution at about a coarse one's cost. Shortcuts are found with
/// `coarse_valid` (which the input's edges are assumed to pass); each edge of the result is then
/// checked with `fine_valid`, and one that fails is replaced by the input points it skipped.
/// Every edge of the returned path passes `fine_valid`; nullopt when an input edge fails it.
std::optional<std::vector<Eigen::VectorXd>> prunePathVerified(const std::vector<Eigen::VectorXd>& path,
                                                              const EdgeValidator& coarse_valid,
                                                              const EdgeValidator& fine_valid, std::mt19937_64& rng,
                                                              const PruningOptions& options = {});

/// Joint-space length (sum of Euclidean segment lengths).
double pathLength(const std::vector<Eigen::VectorXd>& path);

}  // namespace graspsim
