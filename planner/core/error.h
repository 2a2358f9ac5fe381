#pragma once
// graspsim::Error: the one exception type for bad input (files, fields, arguments).
// Expected search outcomes (timeout, collision, no grasp) are never exceptions: they are
// status values in results. The command line turns an Error into one line on stderr and
// exit code 2.

#include <cstdio>
#include <stdexcept>
#include <string>

namespace graspsim {

class Error : public std::runtime_error {
 public:
  /// `where` names the file (and, after a colon, the field or argument); `what` says what is wrong.
  Error(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what) {}
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A number as messages show it: four significant digits ("0.1", "1.234e-05", "inf").
inline std::string messageNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace graspsim
