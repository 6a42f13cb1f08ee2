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
#include "experiments/lib/agent_factory.h"
#include "experiments/lib/config.h"
#include "experiments/lib/factory.h"
#include "rlinterface/environment.h"
#include "rlinterface/simulation.h"

#if __has_include("agents/instance_based.h") && __has_include("agents/case_based.h")
#define RLI_BENCH_MEMORY 1
#include "agents/case_based.h"
#include "agents/instance_based.h"
#endif

namespace rli::bench {

#ifdef RLI_BENCH_MEMORY
// The naive memory-based approximator: built with the brute-force neighbour
// search (a scan of the whole memory) and evaluating every candidate action
// on its own (evaluate_candidates_naive: value() per candidate).
template <class M>
class NaiveMemory : public M {
 public:
  using M::M;
  void evaluate_candidates(const double* state, double* q) const { M::evaluate_candidates_naive(state, q); }
};

// The configuration's memory-based parameters once ExperimentConfig has
// them (lib/config.h), else the approximators' defaults (Tables 2 and 3).
template <class Config>
InstanceBasedParameters instance_parameters(const Config& c) {
  if constexpr (requires { c.instance; }) return c.instance;
  else return InstanceBasedParameters{};
}
template <class Config>
CaseBasedParameters case_parameters(const Config& c) {
  if constexpr (requires { c.case_based; }) return c.case_based;
  else return CaseBasedParameters{};
}

inline InstanceBased make_instance_based(const ExperimentConfig& c, const AgentContext& ctx) {
  return InstanceBased(instance_parameters(c), ctx.skewed_ranges(), ctx.state_size, ctx.skewed_candidates());
}
inline NaiveMemory<InstanceBased> make_naive_instance_based(const ExperimentConfig& c, const AgentContext& ctx) {
  InstanceBasedParameters p = instance_parameters(c);
  p.search = NeighbourSearch::brute;
  return NaiveMemory<InstanceBased>(p, ctx.skewed_ranges(), ctx.state_size, ctx.skewed_candidates());
}
inline CaseBased make_case_based(const ExperimentConfig& c, const AgentContext& ctx) {
  return CaseBased(case_parameters(c), ctx.skewed_ranges(), ctx.state_size, ctx.skewed_candidates(),
                   ctx.skewing[ctx.state_size]);
}
inline NaiveMemory<CaseBased> make_naive_case_based(const ExperimentConfig& c, const AgentContext& ctx) {
  CaseBasedParameters p = case_parameters(c);
  p.search = NeighbourSearch::brute;
  return NaiveMemory<CaseBased>(p, ctx.skewed_ranges(), ctx.state_size, ctx.skewed_candidates(),
                                ctx.skewing[ctx.state_size]);
}
#endif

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
#ifdef RLI_BENCH_MEMORY
  if (c.approximator == "instance_based") {
    f(std::string("fast"), [&c](const AgentContext& ctx) { return make_instance_based(c, ctx); });
    f(std::string("naive"), [&c](const AgentContext& ctx) { return make_naive_instance_based(c, ctx); });
    return true;
  }
  if (c.approximator == "case_based") {
    f(std::string("fast"), [&c](const AgentContext& ctx) { return make_case_based(c, ctx); });
    f(std::string("naive"), [&c](const AgentContext& ctx) { return make_naive_case_based(c, ctx); });
    return true;
  }
#endif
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
