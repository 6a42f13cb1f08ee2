#pragma once
/// \file
/// What an experiment asks of an agent beyond the 1996 protocol: the size of
/// its memory, whether the memory bound was reached, and its learned
/// parameters, saved and loaded exactly (--save-agent / --load-agent). The
/// calls are made between trials, never on the hot path.
/// SarsaAgent implements it for any approximator; an agent that learns
/// nothing (LqrAgent) keeps the defaults.

#include <cstddef>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "rlinterface/agent.h"

namespace rli {

/// An Agent that also reports its memory and saves and loads what it learned
/// (see learning_agent.h); the defaults suit an agent that learns nothing.
class LearningAgent : public Agent {
 public:
  /// Cases in memory (0 for a CMAC or an agent without a memory).
  virtual std::size_t num_cases() const { return 0; }
  /// Visits that wanted a new case after the memory bound was reached.
  virtual std::size_t cases_refused() const { return 0; }
  /// The memory bound was reached: no case will be added.
  virtual bool memory_full() const { return false; }

  /// Whether save() and load() are available.
  virtual bool savable() const { return false; }
  /// The learned parameters, exactly (agents/learned_state.h).
  virtual void save(std::ostream& /*out*/) const {
    throw std::logic_error("this agent has no learned parameters to save");
  }
  /// Replaces the learned parameters; throws std::runtime_error on a
  /// malformed or mismatched block.
  virtual void load(std::istream& /*in*/) { throw std::logic_error("this agent has no learned parameters to load"); }
};

}  // namespace rli
