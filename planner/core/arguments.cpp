#include "core/arguments.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace graspsim {

void requireSeconds(const std::string& option, double value, double max) {
  if (!std::isfinite(value) || value < 0.0 || value > max) {
    std::ostringstream m;
    m << "must be a finite number of seconds in [0, " << max << "]";
    throw Error(option, m.str());
  }
}

void requireInRange(const std::string& option, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream m;
    m << "must be a finite number in [" << lo << ", " << hi << "]";
    throw Error(option, m.str());
  }
}

}  // namespace graspsim
