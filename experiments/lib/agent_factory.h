#pragma once
// Builds the agent a configuration asks for: the one place that chooses the
// SarsaAgent<Approximator> instantiation (the hot loop is templated on the
// approximator; the Agent interface is crossed once per step).

#include <cstdint>
#include <functional>
#include <istream>
#include <ostream>
#include <memory>
#include <vector>

#include "agents/sarsa_agent.h"
#include "agents/skewing.h"
#include "rlinterface/agent.h"
#include "rlinterface/random.h"
#include "rlinterface/variable_range.h"

namespace rli {

// What every learning agent is built from, whatever its approximator.
struct AgentContext {
  SarsaParameters sarsa;
  std::vector<VariableRange> ranges;  // raw (unskewed) ranges: state variables, then the action
  std::size_t state_size = 0;
  Skewing skewing;                    // one function per variable of `ranges`
  std::vector<double> candidates;     // raw candidate actions of the one-step search
  double action_min = -1.0, action_max = 1.0;
  Random random;                      // the replication's generator

  // The ranges in skewed coordinates, and the candidates skewed.
  std::vector<VariableRange> skewed_ranges() const { return skewing.skewed_ranges(ranges); }
  std::vector<double> skewed_candidates() const {
    std::vector<double> out;
    for (double u : candidates) out.push_back(skewing[state_size](u));
    return out;
  }
};

// An agent with a view of its memory size (cases; 0 for a CMAC or LQR) and
// access to its learned parameters (empty for agents that learn nothing).
struct BuiltAgent {
  std::unique_ptr<Agent> agent;
  std::function<std::size_t()> num_cases;
  std::function<void(std::ostream&)> save;
  std::function<void(std::istream&)> load;
};

template <class Approximator>
BuiltAgent make_sarsa_agent(const AgentContext& c, Approximator approximator) {
  auto agent = std::make_unique<SarsaAgent<Approximator>>(c.sarsa, std::move(approximator), c.candidates, c.skewing,
                                                          c.state_size, c.action_min, c.action_max, c.random);
  auto* raw = agent.get();
  BuiltAgent built{std::move(agent), [raw] { return raw->num_cases(); }, {}, {}};
  if constexpr (SavableApproximator<Approximator>) {
    built.save = [raw](std::ostream& out) { raw->save(out); };
    built.load = [raw](std::istream& in) { raw->load(in); };
  }
  return built;
}

}  // namespace rli
