#pragma once
// When a search stops: a wall-clock time-out, an iteration budget and an external stop, in one
// struct for every planner (Grasp-RRT, the bimanual planner, the baselines, RRT-Connect), with
// one check of its values and one clock that answers "is it over?" and "what is left?".
//
// An iteration budget alone (no time-out) makes a search depend only on its seed: the same
// seed gives the same plan. An external stop (std::stop_source::request_stop from any thread)
// ends the search at its next iteration, as a time-out would; it is not a budget by itself.

#include <chrono>
#include <optional>
#include <stop_token>
#include <string>

namespace graspsim {

struct Termination {
  double timeout_s = 10.0;  ///< wall clock; <= 0: none
  long max_iterations = 0;  ///< 0: unlimited
  std::stop_token stop;     ///< an external stop; default: none

  bool bounded() const { return timeout_s > 0.0 || max_iterations > 0; }
  /// Throws Error naming the field ("termination.timeout_s", "termination.max_iterations") for a
  /// time-out that is not a finite number of seconds in [0, kMaxPlanningSeconds] or a negative
  /// iteration budget, and naming "termination" for neither a time-out nor an iteration budget
  /// (an unbounded search may never end).
  void validate() const;
};

/// A Termination started now.
class TerminationClock {
 public:
  using Clock = std::chrono::steady_clock;
  explicit TerminationClock(const Termination& termination);

  /// The time-out has passed, `iterations` reached the budget, or a stop was requested.
  bool exhausted(long iterations) const { return iterationsDone(iterations) || timeUp() || stopRequested(); }
  bool iterationsDone(long iterations) const {
    return termination_.max_iterations > 0 && iterations >= termination_.max_iterations;
  }
  bool timeUp() const;
  bool stopRequested() const { return termination_.stop.stop_requested(); }
  /// The time-out passed or a stop was requested (whatever the iterations).
  bool outOfTime() const { return timeUp() || stopRequested(); }
  /// Seconds since the start, and left of the time-out (infinity without one).
  double elapsedSeconds() const;
  double remainingSeconds() const;
  std::optional<Clock::time_point> deadline() const { return deadline_; }
  /// What is left after `iterations` (while not exhausted) for a search run inside this one: the
  /// time left (at least a nanosecond, so that a time-out stays a time-out), the iterations
  /// left, the same stop.
  Termination remaining(long iterations) const;
  const Termination& termination() const { return termination_; }

 private:
  Termination termination_;
  Clock::time_point start_;
  std::optional<Clock::time_point> deadline_;
};

}  // namespace graspsim
