#pragma once
// The order in which the points of a discretised edge are checked: the end point, then the
// midpoints of ever finer halvings of [0, n]. A collision anywhere along the edge is found after
// few checks on average, and every point k/n (k = 1..n) is visited exactly once.

#include <utility>
#include <vector>

namespace graspsim {

/// Calls valid(k) for k = n first, then the midpoints, in that order (n >= 1), and stops at the
/// first false, which it returns.
template <class Valid>
bool allValidInBisectionOrder(int n, Valid&& valid) {
  if (!valid(n)) return false;
  std::vector<std::pair<int, int>> intervals{{0, n}}, next;
  while (!intervals.empty()) {
    next.clear();
    for (const auto& [a, b] : intervals) {
      if (b - a < 2) continue;
      const int mid = (a + b) / 2;
      if (!valid(mid)) return false;
      next.emplace_back(a, mid);
      next.emplace_back(mid, b);
    }
    intervals.swap(next);
  }
  return true;
}

}  // namespace graspsim
