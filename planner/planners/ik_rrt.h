#pragma once
// IK-RRT (Vahrenkamp et al. 2009; the paper's second baseline): a bidirectional RRT whose goal
// tree is seeded during the search. Each iteration, with probability ik_probability, a random
// grasp of the (reachability-filtered) grasp set is drawn and solved by IK; a collision-free
// solution whose grasp holds on the robot becomes a new root of the goal tree and the start
// tree tries to connect to it at once. Otherwise an ordinary RRT-Connect iteration runs. The
// grasp set is planned per query, as for the stepwise pipeline; IK runs inside the motion
// planning phase (the paper's Table II has no IK column for it), its time is reported apart.

#include <cstdint>
#include <memory>

#include "planners/baseline_common.h"

namespace graspsim {

/// Returns "success" or "timeout". Throws Error for bad options or an invalid start.
Plan planIkRrt(std::shared_ptr<const Scene> scene, const BaselineOptions& options, std::uint64_t seed);

}  // namespace graspsim
