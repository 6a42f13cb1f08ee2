#pragma once
// The agents the benchmark suite (bench.cpp) and the fast/naive equivalence
// test (test/test_naive_equivalence.cpp) compare: for each approximator of a
// configuration, the fast implementation the experiments use and the
// straightforward one (agents/naive_cmac.h; for the memory-based
// approximators, neighbours by a scan of the whole memory and every
// candidate evaluated on its own), built from the same AgentContext (space and random stream) so that
// both see the same skewing, candidates and random stream.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agents/cmac.h"
#include "agents/naive_cmac.h"
#include "agents/sarsa_agent.h"
#include "experiments/lib/cmac_options.h"
#include "experiments/lib/config.h"
#include "experiments/lib/factory.h"
#include "rlinterface/environment.h"
#include "rlinterface/simulation.h"

#include "agents/case_based.h"
#include "agents/instance_based.h"

namespace rli::bench {

// What the fast and the naive agent of one replication are built from: the
// same space (skewing, candidates) and the same random stream.
struct AgentContext {
  SarsaParameters sarsa;
  StateActionSpace space;
  Random random;
};

inline AgentContext make_agent_context(const ExperimentConfig& c, std::uint64_t replication) {
  return {c.sarsa, make_space(c), Random(c.seed, replication)};
}

// The naive memory-based approximator: built with the brute-force neighbour
// search (a scan of the whole memory) and evaluating every candidate action
// on its own (evaluate_candidates_naive: value() per candidate).
template <class M>
class NaiveMemory : public M {
 public:
  using M::M;
  void evaluate_candidates(const double* state, double* q) { M::evaluate_candidates_naive(state, q); }
  // Nothing reused either: every visit and visited value searches the memory
  // again (SarsaAgent then calls visit(point) and value(point)).
  void visit_candidate(std::size_t, double, double) = delete;
  double visited_value() = delete;
};

inline InstanceBasedParameters instance_parameters(const ExperimentConfig& c) {
  return c.approximator_parameters<InstanceBasedParameters>("instance_based");
}
inline CaseBasedParameters case_parameters(const ExperimentConfig& c) {
  return c.approximator_parameters<CaseBasedParameters>("case_based");
}

inline InstanceBased make_instance_based(const ExperimentConfig& c, const AgentContext& ctx) {
  return InstanceBased(instance_parameters(c), ctx.space);
}
inline NaiveMemory<InstanceBased> make_naive_instance_based(const ExperimentConfig& c, const AgentContext& ctx) {
  InstanceBasedParameters p = instance_parameters(c);
  p.search = NeighbourSearch::brute;
  return NaiveMemory<InstanceBased>(p, ctx.space);
}
inline CaseBased make_case_based(const ExperimentConfig& c, const AgentContext& ctx) {
  return CaseBased(case_parameters(c), ctx.space);
}
inline NaiveMemory<CaseBased> make_naive_case_based(const ExperimentConfig& c, const AgentContext& ctx) {
  CaseBasedParameters p = case_parameters(c);
  p.search = NeighbourSearch::brute;
  return NaiveMemory<CaseBased>(p, ctx.space);
}

template <class A>
std::unique_ptr<SarsaAgent<A>> make_sarsa(const AgentContext& ctx, A approximator) {
  return std::make_unique<SarsaAgent<A>>(ctx.sarsa, ctx.space, std::move(approximator), ctx.random);
}

inline CmacParameters cmac_parameters(const ExperimentConfig& c, const AgentContext& ctx) {
  return rli::cmac_parameters(c.approximator_parameters<CmacOptions>("cmac"), ctx.space);
}

inline Cmac make_fast_cmac(const ExperimentConfig& c, const AgentContext& ctx) {
  return Cmac(cmac_parameters(c, ctx), ctx.space);
}

inline NaiveCmac make_naive_cmac(const ExperimentConfig& c, const AgentContext& ctx) {
  return NaiveCmac(cmac_parameters(c, ctx), ctx.space);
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
