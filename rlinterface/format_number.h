#pragma once
/// @file
/// Numbers in messages and in option texts, as a user would write them back.

#include <cstdio>
#include <string>

namespace rli {

/// Up to 15 significant digits, trailing zeros dropped: 0.06 (not
/// 0.059999999999999998 nor std::to_string's 0.060000), 1e-07, 2000, inf, nan.
inline std::string format_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", v);
  return buffer;
}

}  // namespace rli
