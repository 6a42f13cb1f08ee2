#pragma once
// The agents the benchmark suite (bench.cpp) and the fast/naive equivalence
// test (test/test_naive_equivalence.cpp) compare: for each approximator of a
// configuration, the fast implementation the experiments use and the
// straightforward one (agents/naive_cmac.h; for the memory-based
// approximators, neighbours by a scan of the whole memory and every
// candidate evaluated on its own), built from the same AgentContext so that
// both see the same skewing, candidates and random stream.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agents/cmac.h"
#include "agents/naive_cmac.h"
#include "agents/sarsa_agent.h"
#include "lib/agent_factory.h"
#include "lib/config.h"
#include "lib/factory.h"
#include "rlinterface/environment.h"
#include "rlinterface/simulation.h"

namespace rli::bench {

template <class A>
std::unique_ptr<SarsaAgent<A>> make_sarsa(const AgentContext& ctx, A approximator) {
  return std::make_unique<SarsaAgent<A>>(ctx.sarsa, std::move(approximator), ctx.candidates, ctx.skewing,
                                         ctx.state_size, ctx.action_min, ctx.action_max, ctx.random);
}

inline Cmac make_fast_cmac(const ExperimentConfig& c, const AgentContext& ctx) {
  return Cmac(make_cmac_parameters(c), ctx.skewed_ranges(), ctx.state_size, ctx.skewed_candidates());
}

inline NaiveCmac make_naive_cmac(const ExperimentConfig& c, const AgentContext& ctx) {
  return NaiveCmac(make_cmac_parameters(c), ctx.skewed_ranges(), ctx.state_size, ctx.skewed_candidates());
}

// Calls f(variant, maker) for the fast ("fast") and the naive ("naive")
// implementation of c's approximator, maker(ctx) building the approximator.
// Returns false when the approximator has no implementation here.
template <class F>
bool for_each_variant(const ExperimentConfig& c, F&& f) {
  if (c.approximator == "cmac") {
    f(std::string("fast"), [&c](const AgentContext& ctx) { return make_fast_cmac(c, ctx); });
    f(std::string("naive"), [&c](const AgentContext& ctx) { return make_naive_cmac(c, ctx); });
    return true;
  }
  return false;
}

// One trial's outcome, as the runner records it.
struct TrialOutcome {
  std::int64_t steps = 0;
  double cost = 0.0;
  bool terminal = false;
};

// A Simulation that accumulates each trial's cost (negative sum of rewards)
// and can record the points the agent visits (skewed state + action taken).
class BenchSimulation final : public Simulation {
 public:
  void collect_data(const Sensation& s, const Action& a, const Sensation* next_s, double reward) override {
    cost -= reward;
    if (next_s == TERMINAL_STATE) terminal = true;
    if (recording != nullptr) {
      const RealVector& x = real_state(s, state_size);
      const std::size_t n = state_size + 1;
      std::vector<double> point(n);
      skewing->apply(x.span(), std::span<double>(point.data(), state_size));
      point[state_size] = (*skewing)[state_size](real_action(a, 1)[0]);
      recording->insert(recording->end(), point.begin(), point.end());
    }
  }
  TrialOutcome run_trial(std::int64_t max_steps) {
    cost = 0.0;
    terminal = false;
    trials(1, max_steps);
    return {trial_steps(), cost, terminal};
  }
  double cost = 0.0;
  bool terminal = false;
  // Recording (off when `recording` is null): points appended, state_size + 1 each.
  std::vector<double>* recording = nullptr;
  const Skewing* skewing = nullptr;
  std::size_t state_size = 0;
};

// Runs `trials` trials of `agent` on a fresh environment of c, as
// run_replication does (the step limit is not a terminal state unless c
// says so; the bench configurations never do).
inline std::vector<TrialOutcome> run_trials(const ExperimentConfig& c, Agent& agent, int trials) {
  auto environment = make_environment(c);
  BenchSimulation sim;
  sim.init(agent, *environment);
  std::vector<TrialOutcome> out;
  for (int t = 0; t < trials; ++t) out.push_back(sim.run_trial(c.max_steps));
  return out;
}

}  // namespace rli::bench
