#include "core/termination.h"

#include <algorithm>
#include <cmath>

#include "core/arguments.h"
#include "core/error.h"

namespace graspsim {

void Termination::validate() const {
  requireSeconds("termination.timeout_s", timeout_s, kMaxPlanningSeconds);
  if (max_iterations < 0) throw Error("termination.max_iterations", "must be >= 0 (0: unlimited)");
  if (!bounded()) throw Error("termination", "give a time-out or an iteration budget: an unbounded search may never end");
}

TerminationClock::TerminationClock(const Termination& termination) : termination_(termination), start_(Clock::now()) {
  if (termination_.timeout_s > 0.0)
    deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(termination_.timeout_s));
}

bool TerminationClock::timeUp() const { return termination_.timeout_s > 0.0 && elapsedSeconds() >= termination_.timeout_s; }

double TerminationClock::elapsedSeconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

double TerminationClock::remainingSeconds() const {
  if (!(termination_.timeout_s > 0.0)) return INFINITY;
  return termination_.timeout_s - elapsedSeconds();
}

Termination TerminationClock::remaining(long iterations) const {
  Termination t = termination_;
  if (termination_.max_iterations > 0) t.max_iterations = termination_.max_iterations - iterations;
  if (termination_.timeout_s > 0.0) t.timeout_s = std::max(remainingSeconds(), 1e-9);
  return t;
}

}  // namespace graspsim
