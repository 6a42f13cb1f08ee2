#pragma once
/// \file
/// What an environment tells the rest about one of its real variables: a
/// name, the operating range and whether the variable wraps around. Function
/// approximators and skewing functions are normalised by these ranges.

#include <string>

namespace rli {

/// One real variable of a sensation or an action: its name, operating range and
/// whether it wraps around (see variable_range.h).
struct VariableRange {
  /// The name experiments and messages use ("p", "v", "theta", ...).
  std::string name;
  /// Lower end of the operating range, in the variable's units.
  double lo = -1.0;
  /// Upper end of the operating range (hi > lo), in the variable's units.
  double hi = 1.0;
  bool periodic = false;  ///< wraps from hi back to lo (the pendulum's angle)
};

}  // namespace rli
