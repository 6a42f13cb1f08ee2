#include "agents/candidate_actions.h"

#include <stdexcept>

namespace rli {

std::string to_string(ActionPlacement placement) {
  return placement == ActionPlacement::midpoints ? "midpoints" : "endpoints";
}

std::optional<ActionPlacement> parse_action_placement(const std::string& name) {
  if (name == "midpoints") return ActionPlacement::midpoints;
  if (name == "endpoints") return ActionPlacement::endpoints;
  return std::nullopt;
}

std::vector<double> candidate_actions(int levels, double lo, double hi, ActionPlacement placement) {
  if (levels < 1) throw std::invalid_argument("action levels must be >= 1");
  if (!(lo < hi)) throw std::invalid_argument("action bounds: a_min must be < a_max");
  std::vector<double> u(static_cast<std::size_t>(levels));
  if (placement == ActionPlacement::endpoints) {
    if (levels == 1) return {0.5 * (lo + hi)};
    const double du = (hi - lo) / (levels - 1);
    for (int i = 0; i < levels; ++i) u[static_cast<std::size_t>(i)] = lo + i * du;
    u.back() = hi;
  } else {
    const double du = (hi - lo) / levels;
    for (int i = 0; i < levels; ++i) u[static_cast<std::size_t>(i)] = lo + (i + 0.5) * du;
  }
  return u;
}

}  // namespace rli
