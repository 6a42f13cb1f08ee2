#pragma once
/// \file
/// The 1996 Simulation: drives an Agent and an Environment through trials and
/// collects data. All member functions are virtual, as in revision 1.2.
///
/// Decisions the surviving sources leave open (doc/INTERFACE.md):
///  - init() wires the objects (environment's init first) and does not start
///    a trial;
///  - the start_trial() that steps() performs when no trial is in progress is
///    not counted as a step;
///  - trials() always begins a fresh trial, abandoning one in progress;
///  - a trial cut at max_steps_per_trial is not terminal: the agent is not
///    told, and the next trial starts afresh.
///
/// The Simulation observes the agent and environment (non-owning); they must
/// outlive it. It owns the current sensation and action.

#include <cstdint>
#include <memory>

#include "rlinterface/agent.h"
#include "rlinterface/environment.h"

namespace rli {

/// The 1996 Simulation: runs an Agent in an Environment, step by step or trial
/// by trial, and hands every transition to collect_data().
///
/// Derive from it and override collect_data() to record what an experiment
/// needs; simulation.h lists the decisions the 1996 sources leave open.
class Simulation {
 public:
  Simulation() = default;
  virtual ~Simulation() = default;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Wires `agent` and `environment` (neither owned; both must outlive the
  /// Simulation) and calls environment.init(argc, argv), then agent.init(argc,
  /// argv). Does not start a trial.
  virtual void init(Agent& agent, Environment& environment, int argc = 0, char* argv[] = nullptr);

  /// environment.start_trial() -> s; agent.start_trial(s) -> a.
  virtual void start_trial();

  /// num_steps steps; a new trial starts (uncounted) whenever none is in
  /// progress, including right after a terminal state.
  virtual void steps(std::int64_t num_steps);

  /// num_trials trials, each ending at a terminal state or after
  /// max_steps_per_trial steps (> 0), whichever comes first.
  virtual void trials(std::int64_t num_trials, std::int64_t max_steps_per_trial);

  /// Called once per step with (s, a, s', r); s' is TERMINAL_STATE at the end
  /// of a trial. The default does nothing.
  virtual void collect_data(const Sensation& s, const Action& a, const Sensation* next_s,
                            double reward);

  /// A trial is in progress (started and not yet terminal or cut).
  bool in_trial() const { return in_trial_; }
  std::int64_t trial_steps() const { return trial_steps_; }  ///< steps of the current/last trial
  /// Steps taken so far, over all trials.
  std::int64_t total_steps() const { return total_steps_; }
  std::int64_t trial_count() const { return trial_count_; }  ///< trials started

 protected:
  /// One step of the current trial; returns true if it reached a terminal state.
  virtual bool step_once();

 private:
  void require_init() const;

  Agent* agent_ = nullptr;
  Environment* environment_ = nullptr;
  std::unique_ptr<Sensation> sensation_;
  std::unique_ptr<Sensation> spare_;  ///< handed back to the environment for reuse
  std::unique_ptr<Action> action_;
  bool in_trial_ = false;
  std::int64_t trial_steps_ = 0;
  std::int64_t total_steps_ = 0;
  std::int64_t trial_count_ = 0;
};

}  // namespace rli
