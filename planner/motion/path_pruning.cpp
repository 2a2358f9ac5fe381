#include "motion/path_pruning.h"

#include <optional>
#include <set>
#include <utility>

namespace graspsim {

double pathLength(const std::vector<Eigen::VectorXd>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

namespace {

/// prunePath, returning the input indices of the points it keeps.
std::vector<int> prunedIndices(const std::vector<Eigen::VectorXd>& input, const EdgeValidator& edge_valid,
                               std::mt19937_64& rng, const PruningOptions& options) {
  // The path as indices into the input, so a shortcut found invalid is never checked again: once
  // the path is short, most random tries draw the same few pairs, and a valid-looking edge can
  // cost hundreds of checks before its collision shows.
  std::vector<int> id(input.size());
  for (std::size_t k = 0; k < id.size(); ++k) id[k] = static_cast<int>(k);
  auto at = [&](int k) -> const Eigen::VectorXd& { return input[static_cast<std::size_t>(id[static_cast<std::size_t>(k)])]; };
  std::set<std::pair<int, int>> invalid;
  auto shortcutValid = [&](int i, int j) {
    const std::pair<int, int> ends{id[static_cast<std::size_t>(i)], id[static_cast<std::size_t>(j)]};
    if (invalid.count(ends)) return false;
    if (edge_valid(at(i), at(j))) return true;
    invalid.insert(ends);
    return false;
  };
  auto erase = [&](int i, int j) { id.erase(id.begin() + i + 1, id.begin() + j); };  // the points strictly between
  // 1. Random shortcuts: join path[i] and path[j] directly when that is shorter and valid.
  for (int attempt = 0; attempt < options.shortcut_attempts && id.size() > 2; ++attempt) {
    const int n = static_cast<int>(id.size());
    const int i = std::uniform_int_distribution<int>(0, n - 3)(rng);
    const int j = i + 2 + std::uniform_int_distribution<int>(0, std::min(options.max_window, n - 1 - i) - 2)(rng);
    double along = 0.0;
    for (int k = i + 1; k <= j; ++k) along += (at(k) - at(k - 1)).norm();
    if ((at(j) - at(i)).norm() >= 0.99 * along) continue;
    if (shortcutValid(i, j)) erase(i, j);
  }
  // 2. Deterministic pass: drop every point whose neighbours see each other.
  for (int i = 0; i + 2 < static_cast<int>(id.size());) {
    if (shortcutValid(i, i + 2)) {
      erase(i, i + 2);
      if (i > 0) --i;
    } else {
      ++i;
    }
  }
  return id;
}

}  // namespace

std::vector<Eigen::VectorXd> prunePath(const std::vector<Eigen::VectorXd>& input, const EdgeValidator& edge_valid,
                                       std::mt19937_64& rng, const PruningOptions& options) {
  std::vector<Eigen::VectorXd> path;
  for (int i : prunedIndices(input, edge_valid, rng, options)) path.push_back(input[static_cast<std::size_t>(i)]);
  return path;
}

std::optional<std::vector<Eigen::VectorXd>> prunePathVerified(const std::vector<Eigen::VectorXd>& input,
                                                              const EdgeValidator& coarse_valid,
                                                              const EdgeValidator& fine_valid, std::mt19937_64& rng,
                                                              const PruningOptions& options) {
  if (input.empty()) return input;
  const std::vector<int> kept = prunedIndices(input, coarse_valid, rng, options);
  std::vector<Eigen::VectorXd> path{input[static_cast<std::size_t>(kept.front())]};
  for (std::size_t k = 1; k < kept.size(); ++k) {
    const auto a = static_cast<std::size_t>(kept[k - 1]), b = static_cast<std::size_t>(kept[k]);
    if (b == a + 1 || !fine_valid(input[a], input[b])) {
      // The input's own edges over this span (an input edge kept as it is, too).
      for (std::size_t i = a + 1; i <= b; ++i) {
        if (!fine_valid(input[i - 1], input[i])) return std::nullopt;
        path.push_back(input[i]);
      }
    } else {
      path.push_back(input[b]);
    }
  }
  return path;
}

}  // namespace graspsim
