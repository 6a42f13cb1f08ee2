#pragma once
/// \file
/// The 1996 Agent (rli.h revision 1.3). The agent remembers its own last
/// sensation and action; step() gets only the next sensation and the reward.
/// Departures from the 1996 signatures (doc/INTERFACE.md): actions are
/// returned as std::unique_ptr<Action> instead of an owning Action*, and the
/// first sensation is passed by reference since it is never null.

#include <memory>

#include "rlinterface/sensation.h"

namespace rli {

/// The learning side of the 1996 protocol: sensations and rewards in, actions out.
///
/// The Simulation calls init() once, then start_trial() at the start of every
/// trial and step() after every transition; see agent.h for the departures
/// from the 1996 signatures.
class Agent {
 public:
  Agent() = default;
  virtual ~Agent() = default;
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  /// Called once by Simulation::init after the environment's init.
  virtual void init(int /*argc*/, char* /*argv*/[]) {}

  /// First sensation of a trial -> first action.
  virtual std::unique_ptr<Action> start_trial(const Sensation& s) = 0;

  /// Next sensation (TERMINAL_STATE at the end of a trial) and the reward
  /// of the last transition -> next action. On TERMINAL_STATE the agent makes
  /// its final update and the returned action (may be null) is ignored.
  virtual std::unique_ptr<Action> step(const Sensation* next_s, double reward) = 0;
};

}  // namespace rli
