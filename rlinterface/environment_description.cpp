#include "rlinterface/environment_description.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "rlinterface/real_vector.h"
#include "rlinterface/format_number.h"

namespace rli {

namespace {

void check(const std::vector<VariableRange>& variables, const char* kind) {
  if (variables.size() > RealVector::kCapacity)
    throw std::invalid_argument(std::string("environment description: ") + std::to_string(variables.size()) + " " +
                                kind + " variables; accepted: at most " + std::to_string(RealVector::kCapacity));
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const VariableRange& v = variables[i];
    const std::string which = std::string(kind) + " variable " + std::to_string(i);
    if (v.name.empty()) throw std::invalid_argument("environment description: " + which + " has no name");
    if (!std::isfinite(v.lo) || !std::isfinite(v.hi) || !(v.lo < v.hi))
      throw std::invalid_argument("environment description: " + which + " '" + v.name +
                                  "' has the range [" + format_number(v.lo) + ", " + format_number(v.hi) +
                                  "]; accepted: finite lo < hi");
  }
}

}  // namespace

void EnvironmentDescription::validate() const {
  if (state.empty()) throw std::invalid_argument("environment description: no state variable");
  if (action.empty()) throw std::invalid_argument("environment description: no action variable");
  check(state, "state");
  check(action, "action");
  auto all = variables();
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j)
      if (all[i].name == all[j].name)
        throw std::invalid_argument("environment description: two variables are named '" + all[i].name + "'");
}

}  // namespace rli
