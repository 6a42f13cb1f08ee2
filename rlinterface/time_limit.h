#pragma once
/// \file
/// A step limit that ends the trial with TERMINAL_STATE.
///
/// The 1996 protocol offers two ways to bound a trial, and they differ in
/// what the agent is told:
///  - Simulation::trials(n, max_steps) cuts a trial after max_steps steps.
///    The agent is NOT told: its last step() got an ordinary sensation, so a
///    learning agent bootstraps from Q(x', u') as after any other step, and the
///    next trial simply starts.
///  - TimeLimit wraps an environment so that the step that reaches the limit
///    returns TERMINAL_STATE (its reward is the inner environment's). The agent
///    IS told: step(TERMINAL_STATE, r) is its final update, with zero future
///    value, exactly as after a failure. timed_out() tells the caller whether
///    the last trial ended at the limit or by the inner environment's own
///    terminal state (a failure, a goal).
///
/// The wrapper observes the inner environment (non-owning); the inner one must
/// outlive it. It describes itself as the inner environment does.

#include <cstdint>
#include <memory>
#include <stdexcept>

#include "rlinterface/environment_description.h"

namespace rli {

/// An environment wrapper whose trials end with TERMINAL_STATE after a fixed
/// number of steps, so the agent is told (see time_limit.h for how this differs
/// from the cut of Simulation::trials).
class TimeLimit final : public DescribedEnvironment {
 public:
  /// limit > 0: the number of steps after which a trial is terminal.
  TimeLimit(Environment& inner, std::int64_t limit) : inner_(inner), limit_(limit) {
    if (limit <= 0) throw std::invalid_argument("TimeLimit: the step limit must be > 0");
  }

  /// Passes init on to the inner environment.
  void init(int argc, char* argv[]) override { inner_.init(argc, argv); }

  /// The inner environment's first sensation; restarts the step count.
  std::unique_ptr<Sensation> start_trial() override {
    steps_ = 0;
    timed_out_ = false;
    return inner_.start_trial();
  }

  /// The inner environment's step, with next_s set to TERMINAL_STATE at the
  /// limit-th step of the trial (the reward stays the inner environment's).
  void step(const Action& a, std::unique_ptr<Sensation>& next_s, double& reward) override {
    inner_.step(a, next_s, reward);
    if (++steps_ >= limit_ && next_s) {
      next_s.reset();  // TERMINAL_STATE: the agent is told
      timed_out_ = true;
    }
  }

  /// Throws std::logic_error when the inner environment has no description.
  EnvironmentDescription description() const override {
    auto d = describe(inner_);
    if (!d) throw std::logic_error("TimeLimit: the wrapped environment has no description");
    return *d;
  }

  /// The last trial ended because it reached the limit (not by the inner
  /// environment's own terminal state).
  bool timed_out() const { return timed_out_; }
  /// The step limit given at construction.
  std::int64_t limit() const { return limit_; }
  std::int64_t steps() const { return steps_; }  ///< steps of the current trial
  /// The wrapped environment.
  Environment& inner() { return inner_; }

 private:
  Environment& inner_;
  std::int64_t limit_;
  std::int64_t steps_ = 0;
  bool timed_out_ = false;
};

}  // namespace rli
