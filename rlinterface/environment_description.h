#pragma once
/// \file
/// What an environment can say about itself: the variables of its
/// sensations and actions (name, operating range, periodic or not). It is an
/// optional interface beside the 1996 protocol: an Environment that also
/// derives from DescribedEnvironment can be handed to code that builds agents
/// from the description (agents/state_action_space.h) or checks it
/// (rlinterface/testing/conformance.h); start_trial / step are unchanged.
/// doc/INTERFACE.md, "Environment descriptions".

#include <cstddef>
#include <optional>
#include <vector>

#include "rlinterface/environment.h"
#include "rlinterface/variable_range.h"

namespace rli {

/// The variables of a RealSensation (state) and of a RealAction (action), in
/// order. A state variable's range is where non-terminal sensations lie; an
/// action variable's range is what the environment accepts (it clips or
/// refuses anything else).
struct EnvironmentDescription {
  /// The sensation's variables, in the order of RealSensation::x.
  std::vector<VariableRange> state;
  /// The action's variables, in the order of RealAction::u.
  std::vector<VariableRange> action;

  /// Number of state variables.
  std::size_t state_size() const { return state.size(); }
  /// Number of action variables.
  std::size_t action_size() const { return action.size(); }
  /// State variables, then action variables: the joint state-action point.
  std::vector<VariableRange> variables() const {
    std::vector<VariableRange> all = state;
    all.insert(all.end(), action.begin(), action.end());
    return all;
  }
  /// Throws std::invalid_argument when a variable has no name, a range that
  /// is empty or not finite, or when a sensation or action would not fit a
  /// RealVector.
  void validate() const;
};

/// An Environment that describes its variables.
class DescribedEnvironment : public Environment {
 public:
  /// The description in force: it may depend on the environment's parameters
  /// but not on its state, and it never changes during a trial.
  virtual EnvironmentDescription description() const = 0;
};

/// The description of `e` when it provides one.
inline std::optional<EnvironmentDescription> describe(const Environment& e) {
  if (const auto* d = dynamic_cast<const DescribedEnvironment*>(&e)) return d->description();
  return std::nullopt;
}

}  // namespace rli
