#pragma once
// Tree: the configurations an RRT has reached, each with its parent and the pose of the
// hand's grasp centre point (GCP) there, plus a nearest-neighbour index (nanoflann's dynamic
// kd-tree, Euclidean distance in the planning group's joint space) that grows with the tree.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace graspsim {

struct TreeNode {
  Eigen::VectorXd q;  ///< planning-group configuration
  int parent = -1;    ///< -1 for a root
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();  ///< GCP pose in world at q
};

class Tree {
 public:
  explicit Tree(int dimension);
  ~Tree();
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  /// Adds a node and returns its id (ids are 0, 1, 2, ... in insertion order).
  int add(const Eigen::VectorXd& q, int parent, const Eigen::Isometry3d& X_WG);
  /// The node nearest to q (Euclidean in joint space); -1 if the tree is empty.
  int nearest(const Eigen::VectorXd& q) const;
  const TreeNode& node(int id) const { return nodes_[id]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  int dimension() const { return dimension_; }
  /// Configurations from the root to `id`, root first.
  std::vector<Eigen::VectorXd> pathTo(int id) const;

  struct Index;

 private:
  int dimension_;
  std::vector<TreeNode> nodes_;
  std::vector<double> flat_;  // node coordinates, row-major, for the kd-tree adaptor
  std::unique_ptr<Index> index_;
};

}  // namespace graspsim
