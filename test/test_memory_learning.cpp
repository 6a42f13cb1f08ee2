#define BOOST_TEST_MODULE memory_learning
// A reduced learning run in `make check`: SARSA(lambda) with the
// instance-based (Table 2, uniform) and case-based (Table 3, non-uniform)
// approximators on the double integrator, 4 replications x 50 trials with
// fixed seeds (1997, streams 0-3; RLI_REPS=n runs n replications).
//
// Both use the reading under which the paper's settings learn at all:
// thresholds compared with d^2 and the kernel exp(-d^2/tau) of Table 2
// (doc/MEMORY_BASED.md, "thresholds and kernel"). With d <= tau_k and
// exp(-d^2/tau^2) no replication stays in bounds by trial 50.
//
// Measured with these 4 seeds: trial 50 mean cost 4.08 (instance-based)
// and 2.33 (case-based) against about 51 at trial 1; 0.975 of the last 10
// trials in bounds for both. Over 36 replications: 4.23 +- 0.31 and
// 2.83 +- 0.25 (mean +- se; sd 1.87 and 1.53), every replication in bounds
// at trial 50, 0.978 and 0.992 of the last 10 trials in bounds. Single
// replications relapse now and then (a failed trial among the last ten),
// so the assertions are on the replications together: the last trial's
// mean cost below 6 (about two standard errors of a 4-replication mean
// above the 36-replication mean) and below 1/8 of the first trial's, every
// replication in bounds in its last trial, and at least 80% of the last 10
// trials in bounds.
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "agents/candidate_actions.h"
#include "agents/case_based.h"
#include "agents/instance_based.h"
#include "agents/sarsa_agent.h"
#include "agents/skewing.h"
#include "environments/double_integrator.h"
#include "rlinterface/simulation.h"
#include "support/test_support.h"

namespace {

const int kReplications = std::getenv("RLI_REPS") ? std::atoi(std::getenv("RLI_REPS")) : 4;
constexpr int kTrials = 50;
constexpr int kMaxSteps = 200;
constexpr int kLastTrials = 10;

using rli::test_support::CostSimulation;

struct Run {
  std::vector<double> cost;  // per trial
  std::vector<std::int64_t> steps;
  std::size_t cases = 0;
};

template <class Approximator>
Run run(const rli::SarsaParameters& sarsa, Approximator approximator, const rli::StateActionSpace& space,
        std::uint64_t replication) {
  rli::SarsaAgent<Approximator> agent(sarsa, space, std::move(approximator), rli::Random(1997, replication));
  rli::DoubleIntegrator env;
  CostSimulation sim;
  sim.init(agent, env);
  Run r;
  for (int t = 0; t < kTrials; ++t) {
    sim.cost = 0.0;
    sim.trials(1, kMaxSteps);
    r.cost.push_back(sim.cost);
    r.steps.push_back(sim.trial_steps());
  }
  r.cases = agent.num_cases();
  return r;
}

std::vector<rli::VariableRange> ranges() {
  rli::DoubleIntegratorParameters p;
  return {rli::DoubleIntegrator::state_variable(0, p), rli::DoubleIntegrator::state_variable(1, p),
          rli::DoubleIntegrator::action_variable(p)};
}

// Thresholds compared with d^2 and the kernel exp(-d^2/tau) of Table 2.
template <class P>
P squared_reading() {
  P p;
  p.threshold = rli::ThresholdMode::squared;
  p.kernel = rli::KernelForm::exp_d2_tau;
  return p;
}

// The non-uniform skewing of Tables 2 and 3: p^(1/3), v^(1/2), a^(1/2).
rli::Skewing nonuniform() {
  const auto r = ranges();
  return rli::Skewing(
      {rli::SkewingFunction::root(3.0, r[0]), rli::SkewingFunction::root(2.0, r[1]), rli::SkewingFunction::root(2.0, r[2])});
}

// `make(skewed ranges, skewed candidates)` builds the approximator.
template <class Make>
void check_learning(const char* name, const rli::SarsaParameters& sarsa, const rli::Skewing& skewing, Make make,
                    double last_bound) {
  const rli::StateActionSpace space(rli::DoubleIntegrator::description_of({}),
                                    {/*levels=*/25, rli::ActionPlacement::midpoints}, skewing);
  double first = 0.0, last = 0.0;
  int full_trials = 0;  // trials of the last kLastTrials that ran all 200 steps
  for (int rep = 0; rep < kReplications; ++rep) {
    const Run r = run(sarsa, make(space.skewed_ranges(), space.skewed_candidates()), space,
                      static_cast<std::uint64_t>(rep));
    std::printf("%s replication %d: trial 1 cost %.4f steps %lld; trial %d cost %.4f steps %lld; %zu cases\n", name,
                rep, r.cost.front(), static_cast<long long>(r.steps.front()), kTrials, r.cost.back(),
                static_cast<long long>(r.steps.back()), r.cases);
    BOOST_TEST_CONTEXT(name << ", replication " << rep << " (seed 1997, stream " << rep << ")") {
      BOOST_TEST(r.steps.back() == kMaxSteps);  // in bounds for the whole last trial
      BOOST_TEST(r.cases > 0u);
    }
    for (int t = kTrials - kLastTrials; t < kTrials; ++t) full_trials += r.steps[static_cast<std::size_t>(t)] == kMaxSteps;
    first += r.cost.front() / kReplications;
    last += r.cost.back() / kReplications;
  }
  const double full_fraction = static_cast<double>(full_trials) / (kLastTrials * kReplications);
  std::printf("%s: mean cost trial 1 %.4f, trial %d %.4f; %.3f of the last %d trials in bounds\n", name, first,
              kTrials, last, full_fraction, kLastTrials);
  BOOST_TEST(last < last_bound);
  BOOST_TEST(last < first / 8.0);
  BOOST_TEST(full_fraction >= 0.8);
}

}  // namespace

BOOST_AUTO_TEST_CASE(instance_based_learns_the_double_integrator) {
  rli::SarsaParameters sarsa;  // Table 2
  sarsa.alpha = 0.5;
  sarsa.lambda = 0.8;
  sarsa.gamma = 0.99;
  check_learning(
      "instance-based uniform", sarsa, rli::Skewing::uniform(3),
      [](const std::vector<rli::VariableRange>& r, const std::vector<double>& c) {
        return rli::InstanceBased(squared_reading<rli::InstanceBasedParameters>(), r, 2, c);
      },
      /*last_bound=*/6.0);
}

BOOST_AUTO_TEST_CASE(case_based_learns_the_double_integrator) {
  rli::SarsaParameters sarsa;  // Table 3
  sarsa.alpha = 0.4;
  sarsa.lambda = 0.7;
  sarsa.gamma = 0.99;
  check_learning(
      "case-based non-uniform", sarsa, nonuniform(),
      [](const std::vector<rli::VariableRange>& r, const std::vector<double>& c) {
        return rli::CaseBased(squared_reading<rli::CaseBasedParameters>(), r, 2, c);
      },
      /*last_bound=*/6.0);
}
