#pragma once
// Checks of numeric values: a bad value throws graspsim::Error naming the option or field given
// (an options struct's field, "termination.timeout_s"; a front end's own argument, "--hold").

#include <string>

namespace graspsim {

/// Time budgets and durations are bounded: a finite number of seconds in [0, max] (1e9 s would
/// run until killed, inf or NaN would turn into nonsense counts). Throws Error naming `option`.
inline constexpr double kMaxPlanningSeconds = 86400.0;  ///< one day
inline constexpr double kMaxSimulatedSeconds = 600.0;   ///< ten minutes of simulated time
void requireSeconds(const std::string& option, double value, double max);
/// A finite number in [lo, hi]; throws Error naming `option`.
void requireInRange(const std::string& option, double value, double lo, double hi);

}  // namespace graspsim
