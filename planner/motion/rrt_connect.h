#pragma once
// RRT-Connect (Kuffner and LaValle 2000): a start tree and a goal tree grow toward each other.
// Each iteration extends one tree toward a uniform sample (at most max_extend, keeping the
// valid part, nodes every extend_step) and then CONNECTs the other tree toward the new node
// (as far as it stays valid); the trees swap roles every iteration. Edges are checked by the
// MotionValidator (metres of robot motion), as in Grasp-RRT.
//
// The goal tree may have several roots: IK-RRT adds IK solutions as new roots while it
// searches. While it has none, iterations only grow the start tree.

#include <Eigen/Core>
#include <chrono>
#include <random>
#include <vector>

#include "core/termination.h"
#include "motion/motion_validator.h"
#include "motion/tree.h"

namespace graspsim {

struct RrtConnectOptions {
  double extend_step = 0.1;  ///< rad: spacing of intermediate tree nodes (Grasp-RRT's)
  double max_extend = 1.0;   ///< rad: longest extension toward one sample (Grasp-RRT's)
  Termination termination;   ///< planRrtConnect's (BiRrt is stepped by its caller)
};

class BiRrt {
 public:
  /// `start` must be valid (it is not checked again).
  BiRrt(MotionValidator& validator, const Eigen::VectorXd& start, const RrtConnectOptions& options);

  /// Adds a (valid) goal configuration as a new root of the goal tree; returns its node id.
  int addGoalRoot(const Eigen::VectorXd& q_goal);
  /// Tries to connect the start tree straight to goal node `goal_node` (CONNECT toward it).
  bool connectStartTreeTo(int goal_node);
  /// One iteration; true once the trees are connected.
  bool iterate(std::mt19937_64& rng);
  bool solved() const { return bridge_start_ >= 0; }
  /// Start first, a goal root last (empty while not solved).
  std::vector<Eigen::VectorXd> solution() const;
  /// The goal-tree root the solution ends at (-1 while not solved).
  int solutionGoalRoot() const;

  int goalRoots() const { return goal_roots_; }
  long iterations() const { return iterations_; }
  int nodes() const { return start_tree_.size() + goal_tree_.size(); }

 private:
  /// Extends `tree` from `from` toward `target` (at most `limit` rad); returns the last node added (or `from`).
  int extend(Tree& tree, int from, const Eigen::VectorXd& target, double limit, bool& reached);
  /// CONNECT: repeated extension of `tree` toward q until reached or blocked.
  bool connect(Tree& tree, const Eigen::VectorXd& q, int& last);

  MotionValidator& validator_;
  RrtConnectOptions o_;
  Tree start_tree_, goal_tree_;
  Eigen::VectorXd lower_, upper_;
  bool grow_start_ = true;
  int goal_roots_ = 0;
  long iterations_ = 0;
  int bridge_start_ = -1, bridge_goal_ = -1;  // the node pair joined by the final connection
};

struct RrtConnectResult {
  bool solved = false;
  std::vector<Eigen::VectorXd> path;  ///< start ... goal
  long iterations = 0;
  int nodes = 0;
};

/// Plans from start to goal (both valid group configurations) within the options' budget.
RrtConnectResult planRrtConnect(MotionValidator& validator, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                std::mt19937_64& rng, const RrtConnectOptions& options = {});

}  // namespace graspsim
