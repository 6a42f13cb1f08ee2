#pragma once
// What an environment tells the rest about one of its real variables: a
// name, the operating range and whether the variable wraps around. Function
// approximators and skewing functions are normalised by these ranges.

#include <string>

namespace rli {

struct VariableRange {
  std::string name;
  double lo = -1.0;
  double hi = 1.0;
  bool periodic = false;  // wraps from hi back to lo (the pendulum's angle)
};

}  // namespace rli
