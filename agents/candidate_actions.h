#pragma once
/// \file
/// The candidate actions of the one-step search (Figure 1): `levels` evenly
/// spaced values of a one-dimensional action in [lo, hi]. The paper writes
/// both "N equally spaced values between a_min and a_max" and
/// Delta_u = (a_max - a_min) / N (Tables 1-5); `midpoints` (the default,
/// doc/DECISIONS.md) takes the N cell midpoints lo + (i + 1/2) Delta_u, which
/// is the reading where both hold; `endpoints` spaces N values from lo to hi
/// inclusive, Delta_u = (hi - lo) / (N - 1).

#include <optional>
#include <string>
#include <vector>

namespace rli {

/// Where the N candidate actions lie in [lo, hi]: the N cell midpoints (the
/// default) or N values from lo to hi inclusive (see candidate_actions.h).
enum class ActionPlacement { midpoints, endpoints };

/// The placement's name, as options and reports write it: "midpoints" or "endpoints".
std::string to_string(ActionPlacement placement);
/// The placement of that name; nothing for any other text.
std::optional<ActionPlacement> parse_action_placement(const std::string& name);

/// The `levels` candidate actions in [lo, hi], ascending. Throws
/// std::invalid_argument unless levels >= 1 and lo < hi.
std::vector<double> candidate_actions(int levels, double lo, double hi, ActionPlacement placement);

}  // namespace rli
