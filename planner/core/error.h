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
  /// Options are named by their fields ("termination.timeout_s"); front ends that have other
  /// names for them (the command line's "--timeout") rephrase by where() and problem().
  Error(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what), where_(where), problem_(what) {}
  explicit Error(const std::string& message) : std::runtime_error(message), problem_(message) {}

  const std::string& where() const noexcept { return where_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string where_, problem_;
};

/// A number as messages show it: four significant digits ("0.1", "1.234e-05", "inf").
inline std::string messageNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace graspsim
