// Neighbour search of the memory-based approximators: uniform grid against
// a brute-force scan, timed on the real workload: whole learning runs of the
// SARSA agent. Both searches sum the same neighbours in the same order, so
// every run makes the same decisions and the timings compare the same work
// (the printed costs and memory sizes are equal).
// Not a test; run build/test/bench_memory_search [replications].
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "agents/candidate_actions.h"
#include "agents/case_based.h"
#include "agents/instance_based.h"
#include "agents/sarsa_agent.h"
#include "environments/double_integrator.h"
#include "environments/pendulum.h"
#include "rlinterface/simulation.h"
#include "support/test_support.h"

namespace {

using rli::test_support::CostSimulation;

struct Workload {
  std::string name;
  bool pendulum;
  int trials;
  int levels;
};

struct Result {
  double seconds = 0.0, cost = 0.0, cases = 0.0;
  long long steps = 0;
};

template <class Approximator>
Result run(const Workload& w, const rli::SarsaParameters& sarsa, const typename Approximator::Parameters& p,
           int replications) {
  Result res;
  const rli::StateActionSpace space(w.pendulum ? rli::Pendulum::description_of({})
                                               : rli::DoubleIntegrator::description_of({}),
                                    {w.levels, rli::ActionPlacement::midpoints});
  for (int rep = 0; rep < replications; ++rep) {
    rli::SarsaAgent<Approximator> agent(sarsa, space, p, rli::Random(1997, static_cast<std::uint64_t>(rep)));
    std::unique_ptr<rli::Environment> env;
    if (w.pendulum) env = std::make_unique<rli::Pendulum>();
    else env = std::make_unique<rli::DoubleIntegrator>();
    CostSimulation sim;
    sim.init(agent, *env);
    const auto t0 = std::chrono::steady_clock::now();
    for (int t = 0; t < w.trials; ++t) {
      sim.cost = 0.0;
      sim.trials(1, 200);
      res.steps += sim.trial_steps();
    }
    res.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    res.cost += sim.cost / replications;
    res.cases += static_cast<double>(agent.num_cases()) / replications;
  }
  return res;
}

void report(const std::string& name, const std::string& search, const Result& r) {
  std::printf("%-46s %-10s %9.0f cases  %8lld steps  %8.3f s  %7.2f us/step  last cost %.6f\n", name.c_str(),
              search.c_str(), r.cases, r.steps, r.seconds, 1e6 * r.seconds / static_cast<double>(r.steps), r.cost);
}

}  // namespace

int main(int argc, char* argv[]) {
  const int replications = argc > 1 ? std::atoi(argv[1]) : 2;
  using rli::NeighbourSearch;
  const std::vector<Workload> workloads{
      {"double integrator, 50 trials", false, 50, 25},
      {"pendulum, 100 trials", true, 100, 24},
  };
  for (const Workload& w : workloads) {
    for (auto threshold : {rli::ThresholdMode::distance, rli::ThresholdMode::squared}) {
      const std::string reading = threshold == rli::ThresholdMode::distance ? "d <= tau" : "d^2 <= tau";
      {
        rli::SarsaParameters sarsa;  // Table 2
        sarsa.alpha = 0.5;
        sarsa.lambda = 0.8;
        for (auto s : {NeighbourSearch::brute, NeighbourSearch::grid}) {
          auto p = rli::InstanceBasedParameters::paper_text();  // the readings compared here
          p.threshold = threshold;
          p.kernel = threshold == rli::ThresholdMode::squared ? rli::KernelForm::exp_d2_tau : p.kernel;
          p.search = s;
          report("instance-based, " + w.name + ", " + reading, rli::to_string(s),
                 run<rli::InstanceBased>(w, sarsa, p, replications));
        }
      }
      {
        rli::SarsaParameters sarsa;  // Tables 3 and 5
        sarsa.alpha = 0.4;
        sarsa.lambda = 0.7;
        for (auto s : {NeighbourSearch::brute, NeighbourSearch::grid}) {
          auto p = rli::CaseBasedParameters::paper_text();
          p.threshold = threshold;
          p.kernel = threshold == rli::ThresholdMode::squared ? rli::KernelForm::exp_d2_tau : p.kernel;
          if (w.pendulum) {  // Table 5
            p.tau_d = 0.06;
            p.tau_kx = 0.05;
          }
          p.search = s;
          report("case-based, " + w.name + ", " + reading, rli::to_string(s),
                 run<rli::CaseBased>(w, sarsa, p, replications));
        }
      }
    }
  }
  return 0;
}
