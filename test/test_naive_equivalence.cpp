// The fast approximators give the same per-trial results as the naive ones:
// SarsaAgent<Cmac> and SarsaAgent<NaiveCmac>, built from the
// paper's configurations, agree bit for bit on every trial's cost and steps,
// for both environments and both skewings, over a few replications. The
// fast agent built here also matches the runner's (run_replication), so
// the comparison is about the agent the experiments use. The same for the
// instance-based and case-based approximators when they are built.
#define BOOST_TEST_MODULE naive_equivalence
#include <boost/test/unit_test.hpp>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/bench/bench_agents.h"
#include "experiments/lib/config.h"
#include "experiments/lib/runner.h"

namespace {

using namespace rli;
using bench::AgentContext;
using bench::make_agent_context;

constexpr int kReplications = 3;
constexpr int kTrials = 12;

ExperimentConfig load(const std::string& environment, const std::string& approximator, const std::string& skewing,
                      const std::vector<std::string>& more = {}) {
  std::vector<std::string> options{"--skewing", skewing, "--trials", std::to_string(kTrials)};
  options.insert(options.end(), more.begin(), more.end());
  return config_from_file(config_dir() + "/" + environment + "_" + approximator + ".ini", options);
}

// The fast memory-based approximators reuse the one-step search's neighbours
// for the visit and the visit's for Q(x, u); the naive ones search again.
static_assert(ReusesSearch<InstanceBased> && ReusesSearch<CaseBased>);
static_assert(!ReusesSearch<bench::NaiveMemory<InstanceBased>> && !ReusesSearch<bench::NaiveMemory<CaseBased>>);

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void check_same(const std::vector<bench::TrialOutcome>& fast, const std::vector<bench::TrialOutcome>& naive,
                const std::string& what) {
  BOOST_TEST_REQUIRE(fast.size() == naive.size());
  for (std::size_t t = 0; t < fast.size(); ++t) {
    BOOST_TEST_CONTEXT(what << ", trial " << t + 1) {
      BOOST_TEST(fast[t].steps == naive[t].steps);
      BOOST_TEST(same_bits(fast[t].cost, naive[t].cost), "cost " << fast[t].cost << " vs " << naive[t].cost);
      BOOST_TEST(fast[t].terminal == naive[t].terminal);
    }
  }
}

void check_cmac(const std::string& environment, const std::string& skewing) {
  const ExperimentConfig c = load(environment, "cmac", skewing);
  for (int r = 0; r < kReplications; ++r) {
    const AgentContext ctx = make_agent_context(c, static_cast<std::uint64_t>(r));
    auto fast = bench::make_sarsa(ctx, bench::make_fast_cmac(c, ctx));
    auto naive = bench::make_sarsa(ctx, bench::make_naive_cmac(c, ctx));
    const auto f = bench::run_trials(c, *fast, c.trials);
    const auto n = bench::run_trials(c, *naive, c.trials);
    const std::string what = c.id() + ", replication " + std::to_string(r);
    check_same(f, n, what);
    // The learnt weights too, bit for bit.
    const auto& wf = fast->approximator().weights();
    const auto& wn = naive->approximator().weights();
    BOOST_TEST_REQUIRE(wf.size() == wn.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < wf.size(); ++i) differing += same_bits(wf[i], wn[i]) ? 0 : 1;
    BOOST_TEST(differing == 0u, what << ": " << differing << " weights differ");
    // And the runner's agent is the one compared here.
    const ReplicationResult run = run_replication(c, r);
    BOOST_TEST_REQUIRE(run.trials.size() == f.size());
    for (std::size_t t = 0; t < f.size(); ++t) {
      BOOST_TEST(run.trials[t].steps == f[t].steps);
      BOOST_TEST(same_bits(run.trials[t].cost, f[t].cost));
    }
  }
}

// The memory-based approximators: the grid search and the one-step search
// that finds the state's neighbours once against a scan of the whole memory
// and value() per candidate (bench::NaiveMemory).
template <class MakeFast, class MakeNaive>
void check_memory(const std::string& environment, const std::string& approximator, const std::string& skewing,
                  MakeFast make_fast, MakeNaive make_naive, const std::vector<std::string>& more = {}) {
  const std::string file = config_dir() + "/" + environment + "_" + approximator + ".ini";
  if (!std::filesystem::exists(file)) {
    BOOST_TEST_MESSAGE("skipped: no " << file);
    return;
  }
  const ExperimentConfig c = load(environment, approximator, skewing, more);
  for (int r = 0; r < kReplications; ++r) {
    const AgentContext ctx = make_agent_context(c, static_cast<std::uint64_t>(r));
    auto fast = bench::make_sarsa(ctx, make_fast(c, ctx));
    auto naive = bench::make_sarsa(ctx, make_naive(c, ctx));
    const auto f = bench::run_trials(c, *fast, c.trials);
    const auto n = bench::run_trials(c, *naive, c.trials);
    const std::string what = c.id() + ", replication " + std::to_string(r);
    check_same(f, n, what);
    BOOST_TEST(fast->num_cases() == naive->num_cases(), what);
    const auto& vf = fast->approximator().values();
    const auto& vn = naive->approximator().values();
    BOOST_TEST_REQUIRE(vf.size() == vn.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < vf.size(); ++i) differing += same_bits(vf[i], vn[i]) ? 0 : 1;
    BOOST_TEST(differing == 0u, what << ": " << differing << " case values differ");
    const ReplicationResult run = run_replication(c, r);
    BOOST_TEST_REQUIRE(run.trials.size() == f.size());
    for (std::size_t t = 0; t < f.size(); ++t) {
      BOOST_TEST(run.trials[t].steps == f[t].steps);
      BOOST_TEST(same_bits(run.trials[t].cost, f[t].cost));
    }
  }
}

void check_instance_based(const std::string& environment, const std::string& skewing,
                          const std::vector<std::string>& more = {}) {
  check_memory(environment, "instance_based", skewing, bench::make_instance_based, bench::make_naive_instance_based,
               more);
}
void check_case_based(const std::string& environment, const std::string& skewing,
                      const std::vector<std::string>& more = {}) {
  check_memory(environment, "case_based", skewing, bench::make_case_based, bench::make_naive_case_based, more);
}

}  // namespace

BOOST_AUTO_TEST_CASE(instance_based_double_integrator_uniform) { check_instance_based("double_integrator", "uniform"); }
BOOST_AUTO_TEST_CASE(instance_based_double_integrator_nonuniform) {
  check_instance_based("double_integrator", "nonuniform");
}
BOOST_AUTO_TEST_CASE(instance_based_pendulum_uniform) { check_instance_based("pendulum", "uniform"); }
BOOST_AUTO_TEST_CASE(instance_based_pendulum_nonuniform) { check_instance_based("pendulum", "nonuniform"); }
BOOST_AUTO_TEST_CASE(case_based_double_integrator_uniform) { check_case_based("double_integrator", "uniform"); }
BOOST_AUTO_TEST_CASE(case_based_double_integrator_nonuniform) { check_case_based("double_integrator", "nonuniform"); }
BOOST_AUTO_TEST_CASE(case_based_pendulum_uniform) { check_case_based("pendulum", "uniform"); }
BOOST_AUTO_TEST_CASE(case_based_pendulum_nonuniform) { check_case_based("pendulum", "nonuniform"); }

// The readings where the reuse takes its other paths: tau_d beyond the
// smoothing parameter (the visit searches again), a new case outside the
// visit's neighbours but inside Q(x, u)'s, new cases at the estimate.
BOOST_AUTO_TEST_CASE(instance_based_other_readings) {
  check_instance_based("double_integrator", "uniform", {"--instance.tau_d", "0.09"});
  check_instance_based("pendulum", "nonuniform", {"--instance.addition", "after", "--instance.initial_value", "estimate"});
}
BOOST_AUTO_TEST_CASE(case_based_other_readings) {
  check_case_based("double_integrator", "uniform", {"--case.tau_d", "0.1"});
  check_case_based("pendulum", "nonuniform",
                   {"--case.addition", "after", "--case.initial_value", "estimate", "--case.action_trace", "gradient"});
}

BOOST_AUTO_TEST_CASE(cmac_double_integrator_uniform) { check_cmac("double_integrator", "uniform"); }
BOOST_AUTO_TEST_CASE(cmac_double_integrator_nonuniform) { check_cmac("double_integrator", "nonuniform"); }
BOOST_AUTO_TEST_CASE(cmac_pendulum_uniform) { check_cmac("pendulum", "uniform"); }
BOOST_AUTO_TEST_CASE(cmac_pendulum_nonuniform) { check_cmac("pendulum", "nonuniform"); }

// The naive one-step search, the fast one and value() agree at arbitrary
// states after learning (not only along the trajectories above).
BOOST_AUTO_TEST_CASE(cmac_search_after_learning) {
  const ExperimentConfig c = load("double_integrator", "cmac", "nonuniform");
  const AgentContext ctx = make_agent_context(c, 0);
  auto fast = bench::make_sarsa(ctx, bench::make_fast_cmac(c, ctx));
  auto naive = bench::make_sarsa(ctx, bench::make_naive_cmac(c, ctx));
  bench::run_trials(c, *fast, 5);
  bench::run_trials(c, *naive, 5);
  Cmac& f = fast->approximator();
  NaiveCmac& n = naive->approximator();
  const std::size_t C = f.num_candidates();
  BOOST_TEST_REQUIRE(n.num_candidates() == C);
  const auto ranges = ctx.space.skewed_ranges();
  const auto candidates = ctx.space.skewed_candidates();
  Random random(7, 0);
  std::vector<double> qf(C), qn(C);
  for (int k = 0; k < 200; ++k) {
    double x[3];
    for (int i = 0; i < 2; ++i) x[i] = random.uniform(ranges[i].lo, ranges[i].hi);
    f.evaluate_candidates(x, qf.data());
    n.evaluate_candidates(x, qn.data());
    for (std::size_t j = 0; j < C; ++j) {
      x[2] = candidates[j];
      BOOST_TEST(same_bits(qf[j], qn[j]));
      BOOST_TEST(same_bits(qf[j], f.value(x)));
    }
  }
}
