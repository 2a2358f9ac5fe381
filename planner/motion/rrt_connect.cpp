#include "motion/rrt_connect.h"

#include <cmath>

namespace graspsim {

BiRrt::BiRrt(MotionValidator& validator, const Eigen::VectorXd& start, const RrtConnectOptions& options)
    : validator_(validator), o_(options), start_tree_(validator.group().size()), goal_tree_(validator.group().size()) {
  const RobotModel& m = validator.world().model();
  const Eigen::VectorXd q_ref = validator.fullConfiguration(start);
  lower_ = validator.group().gather(m.samplingLower(q_ref));
  upper_ = validator.group().gather(m.samplingUpper(q_ref));
  start_tree_.add(start, -1, Eigen::Isometry3d::Identity());
}

int BiRrt::addGoalRoot(const Eigen::VectorXd& q_goal) {
  ++goal_roots_;
  return goal_tree_.add(q_goal, -1, Eigen::Isometry3d::Identity());
}

int BiRrt::extend(Tree& tree, int from, const Eigen::VectorXd& target, double limit, bool& reached) {
  reached = false;
  const Eigen::VectorXd q_from = tree.node(from).q;
  Eigen::VectorXd dir = target - q_from;
  const double dist = dir.norm();
  if (dist < 1e-12) {
    reached = true;
    return from;
  }
  const double reach = std::min(dist, limit);
  dir /= dist;
  const int steps = std::max(1, static_cast<int>(std::ceil(reach / o_.extend_step)));
  Eigen::VectorXd q_prev = q_from;
  int last = from;
  for (int k = 1; k <= steps; ++k) {
    const Eigen::VectorXd q =
        (k == steps && reach == dist) ? target : Eigen::VectorXd(q_from + dir * (reach * k / steps));
    if (!validator_.isEdgeValid(q_prev, q)) return last;
    last = tree.add(q, last, Eigen::Isometry3d::Identity());
    q_prev = q;
  }
  reached = reach == dist;
  return last;
}

bool BiRrt::connect(Tree& tree, const Eigen::VectorXd& q, int& last) {
  bool reached = false;
  last = extend(tree, tree.nearest(q), q, INFINITY, reached);
  return reached;
}

bool BiRrt::connectStartTreeTo(int goal_node) {
  if (solved()) return true;
  int last = -1;
  if (connect(start_tree_, goal_tree_.node(goal_node).q, last)) {
    bridge_start_ = last;
    bridge_goal_ = goal_node;
  }
  return solved();
}

bool BiRrt::iterate(std::mt19937_64& rng) {
  if (solved()) return true;
  ++iterations_;
  Eigen::VectorXd sample(lower_.size());
  for (int i = 0; i < sample.size(); ++i) sample[i] = std::uniform_real_distribution<double>(lower_[i], upper_[i])(rng);
  const bool grow_start = grow_start_ || goal_tree_.size() == 0;
  grow_start_ = !grow_start_;
  Tree& a = grow_start ? start_tree_ : goal_tree_;
  Tree& b = grow_start ? goal_tree_ : start_tree_;
  bool reached = false;
  const int nearest = a.nearest(sample);
  const int added = extend(a, nearest, sample, o_.max_extend, reached);
  if (added == nearest || b.size() == 0) return false;
  int last = -1;
  if (connect(b, a.node(added).q, last)) {
    bridge_start_ = grow_start ? added : last;
    bridge_goal_ = grow_start ? last : added;
  }
  return solved();
}

std::vector<Eigen::VectorXd> BiRrt::solution() const {
  if (!solved()) return {};
  std::vector<Eigen::VectorXd> path = start_tree_.pathTo(bridge_start_);
  // The bridge nodes hold the same configuration: continue from the goal side's parent.
  for (int id = goal_tree_.node(bridge_goal_).parent; id >= 0; id = goal_tree_.node(id).parent)
    path.push_back(goal_tree_.node(id).q);
  return path;
}

int BiRrt::solutionGoalRoot() const {
  if (!solved()) return -1;
  int id = bridge_goal_;
  while (goal_tree_.node(id).parent >= 0) id = goal_tree_.node(id).parent;
  return id;
}

RrtConnectResult planRrtConnect(MotionValidator& validator, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                std::mt19937_64& rng, const RrtConnectOptions& options) {
  const TerminationClock clock(options.termination);
  BiRrt rrt(validator, start, options);
  const int root = rrt.addGoalRoot(goal);
  rrt.connectStartTreeTo(root);
  while (!rrt.solved() && !clock.exhausted(rrt.iterations())) rrt.iterate(rng);
  return {rrt.solved(), rrt.solution(), rrt.iterations(), rrt.nodes()};
}

}  // namespace graspsim
