#include "motion/tree.h"

#include <nanoflann.hpp>

namespace graspsim {

namespace {

/// nanoflann's view of the flat coordinate array.
struct FlatPoints {
  const std::vector<double>* flat;
  int dim;
  std::size_t kdtree_get_point_count() const { return flat->size() / static_cast<std::size_t>(dim); }
  double kdtree_get_pt(std::size_t idx, std::size_t d) const { return (*flat)[idx * static_cast<std::size_t>(dim) + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, FlatPoints>, FlatPoints, -1>;

}  // namespace

struct Tree::Index {
  FlatPoints points;
  KdTree kd;
  // Up to 2^24 nodes; the dynamic index keeps log2(max) sub-trees.
  Index(const std::vector<double>* flat, int dim)
      : points{flat, dim}, kd(dim, points, nanoflann::KDTreeSingleIndexAdaptorParams(16), std::size_t(1) << 24) {}
};

Tree::Tree(int dimension) : dimension_(dimension), index_(std::make_unique<Index>(&flat_, dimension)) {}
Tree::~Tree() = default;

int Tree::add(const Eigen::VectorXd& q, int parent, const Eigen::Isometry3d& X_WG) {
  nodes_.push_back({q, parent, X_WG});
  for (int i = 0; i < dimension_; ++i) flat_.push_back(q[i]);
  const auto id = static_cast<std::uint32_t>(nodes_.size() - 1);
  index_->kd.addPoints(id, id);
  return static_cast<int>(id);
}

int Tree::nearest(const Eigen::VectorXd& q) const {
  if (nodes_.empty()) return -1;
  std::size_t index = 0;
  double dist2 = 0.0;
  nanoflann::KNNResultSet<double> result(1);
  result.init(&index, &dist2);
  index_->kd.findNeighbors(result, q.data(), nanoflann::SearchParams());
  return static_cast<int>(index);
}

std::vector<Eigen::VectorXd> Tree::pathTo(int id) const {
  std::vector<Eigen::VectorXd> path;
  for (int n = id; n >= 0; n = nodes_[n].parent) path.push_back(nodes_[n].q);
  return {path.rbegin(), path.rend()};
}

}  // namespace graspsim
