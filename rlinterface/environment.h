#pragma once
/// \file
/// The 1996 Environment. step() writes the next sensation and the reward
/// through its reference arguments, in the order of rli.h's revision log
/// (action, next sensation, reward). Setting next_s to nullptr
/// (TERMINAL_STATE) ends the trial.

#include <memory>

#include "rlinterface/sensation.h"

namespace rli {

/// The world side of the 1996 protocol: actions in, sensations and rewards out.
///
/// The Simulation calls init() once, then start_trial() at the start of every
/// trial and step() for every action; see environment.h for the argument order.
class Environment {
 public:
  Environment() = default;
  virtual ~Environment() = default;
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  /// Called once by Simulation::init, before the agent's init. The default does nothing.
  virtual void init(int /*argc*/, char* /*argv*/[]) {}

  /// The first sensation of a new trial.
  virtual std::unique_ptr<Sensation> start_trial() = 0;

  /// Apply `a`; on return next_s holds the next sensation (or nullptr for
  /// TERMINAL_STATE) and reward the reward of the transition. next_s may
  /// arrive holding a sensation the simulation no longer needs; an
  /// environment may reuse it instead of allocating a new one.
  virtual void step(const Action& a, std::unique_ptr<Sensation>& next_s, double& reward) = 0;
};

}  // namespace rli
