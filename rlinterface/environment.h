#pragma once
// The 1996 Environment. step() writes the next sensation and the reward
// through its reference arguments, in the order of rli.h's revision log
// (action, next sensation, reward). Setting next_s to nullptr
// (TERMINAL_STATE) ends the trial.

#include <memory>

#include "rlinterface/sensation.h"

namespace rli {

class Environment {
 public:
  Environment() = default;
  virtual ~Environment() = default;
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  virtual void init(int /*argc*/, char* /*argv*/[]) {}

  // The first sensation of a new trial.
  virtual std::unique_ptr<Sensation> start_trial() = 0;

  // Apply `a`; on return next_s holds the next sensation (or nullptr for
  // TERMINAL_STATE) and reward the reward of the transition. next_s may
  // arrive holding a sensation the simulation no longer needs; an
  // environment may reuse it instead of allocating a new one.
  virtual void step(const Action& a, std::unique_ptr<Sensation>& next_s, double& reward) = 0;
};

}  // namespace rli
