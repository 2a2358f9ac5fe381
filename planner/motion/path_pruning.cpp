#include "motion/path_pruning.h"

#include <set>
#include <utility>

namespace graspsim {

double pathLength(const std::vector<Eigen::VectorXd>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

std::vector<Eigen::VectorXd> prunePath(const std::vector<Eigen::VectorXd>& input, const EdgeValidator& edge_valid,
                                       std::mt19937_64& rng, const PruningOptions& options) {
  std::vector<Eigen::VectorXd> path = input;
  // Each point keeps its input index, so a shortcut found invalid is never checked again: once
  // the path is short, most random tries draw the same few pairs, and a valid-looking edge can
  // cost hundreds of checks before its collision shows.
  std::vector<int> id(input.size());
  for (std::size_t k = 0; k < id.size(); ++k) id[k] = static_cast<int>(k);
  std::set<std::pair<int, int>> invalid;
  auto shortcutValid = [&](std::size_t i, std::size_t j) {
    if (invalid.count({id[i], id[j]})) return false;
    if (edge_valid(path[i], path[j])) return true;
    invalid.insert({id[i], id[j]});
    return false;
  };
  auto erase = [&](std::size_t i, std::size_t j) {  // drops the points strictly between i and j
    path.erase(path.begin() + static_cast<long>(i) + 1, path.begin() + static_cast<long>(j));
    id.erase(id.begin() + static_cast<long>(i) + 1, id.begin() + static_cast<long>(j));
  };
  // 1. Random shortcuts: join path[i] and path[j] directly when that is shorter and valid.
  for (int attempt = 0; attempt < options.shortcut_attempts && path.size() > 2; ++attempt) {
    const int n = static_cast<int>(path.size());
    const int i = std::uniform_int_distribution<int>(0, n - 3)(rng);
    const int j = i + 2 + std::uniform_int_distribution<int>(0, std::min(options.max_window, n - 1 - i) - 2)(rng);
    double along = 0.0;
    for (int k = i + 1; k <= j; ++k) along += (path[k] - path[k - 1]).norm();
    if ((path[j] - path[i]).norm() >= 0.99 * along) continue;
    if (!shortcutValid(i, j)) continue;
    erase(i, j);
  }
  // 2. Deterministic pass: drop every point whose neighbours see each other.
  for (std::size_t i = 0; i + 2 < path.size();) {
    if (shortcutValid(i, i + 2)) {
      erase(i, i + 2);
      if (i > 0) --i;
    } else {
      ++i;
    }
  }
  return path;
}

}  // namespace graspsim
