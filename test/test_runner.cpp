#define BOOST_TEST_MODULE runner
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/lib/config.h"
#include "experiments/lib/results_io.h"
#include "experiments/lib/runner.h"

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("rli_test_runner_" + name + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}
}  // namespace

BOOST_AUTO_TEST_CASE(cmac_agent_learns_the_double_integrator) {
  // 8 replications of Table 1's uniform CMAC. The full 36- and 144-replication
  // runs give 3.36 +- 0.14 and all replications in bounds from trial 22 on
  // (doc/DECISIONS.md); the bound 4.5 is about four standard errors of an
  // 8-replication mean above that, and far below the ~50+ of a failing agent.
  auto c = rli::config_from_file(rli::config_dir() + "/double_integrator_cmac.ini", {"--replications", "8"});
  const auto run = rli::run_experiment(c);
  double sum = 0.0;
  for (const auto& rep : run.replications) {
    BOOST_REQUIRE(rep.finished);
    BOOST_TEST(rep.trials.size() == 50u);
    BOOST_TEST(rep.trials.back().in_bounds);
    BOOST_TEST(rep.trials.back().steps == 200);
    BOOST_TEST(rep.trials.front().cost > rep.trials.back().cost);
    sum += rep.trials.back().cost;
  }
  BOOST_TEST(sum / 8 < 4.5);
  BOOST_TEST(sum / 8 > 1.4293);  // never better than the optimal controller
}

BOOST_AUTO_TEST_CASE(cmac_agent_learns_the_pendulum_swing_up) {
  // 8 replications of Table 4's non-uniform CMAC, 100 trials. The
  // 36-replication run gives 93.7 +- 5.4 (sd 32) at trial 100
  // (doc/REPRODUCTION.md); the bound 160 is about six standard errors of an
  // 8-replication mean above it. A pendulum that never swings up costs more
  // than 1,000 per trial (it hangs at pi^2 per second for 40 s), one that
  // falls over pays the failure penalty of 2,000.
  auto c = rli::config_from_file(rli::config_dir() + "/pendulum_cmac.ini",
                                 {"--replications", "8", "--skewing", "nonuniform"});
  const auto run = rli::run_experiment(c);
  double first = 0.0, last = 0.0;
  for (const auto& rep : run.replications) {
    BOOST_REQUIRE(rep.finished);
    BOOST_TEST_REQUIRE(rep.trials.size() == 100u);
    BOOST_TEST(rep.trials.back().in_bounds);
    BOOST_TEST(rep.trials.back().steps == 200);
    first += rep.trials.front().cost / 8;
    last += rep.trials.back().cost / 8;
  }
  BOOST_TEST(last < 160.0);
  BOOST_TEST(last < first / 3.0);
}

BOOST_AUTO_TEST_CASE(output_is_identical_for_any_thread_count) {
  const auto dir = temp_dir("threads");
  for (const char* skewing : {"uniform", "nonuniform"}) {
    std::string files[2];
    for (int threads = 1; threads <= 2; ++threads) {
      auto c = rli::config_from_file(rli::config_dir() + "/double_integrator_cmac.ini",
                                     {"--replications", "4", "--trials", "12", "--threads", std::to_string(threads),
                                      "--skewing", skewing, "--seed", "11"});
      const auto path = dir / (std::to_string(threads).append(".csv"));
      rli::write_trials_csv(path, c, rli::run_experiment(c));
      files[threads - 1] = slurp(path);
    }
    BOOST_TEST(files[0].size() > 100u);
    BOOST_TEST(files[0] == files[1]);
  }
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(different_seeds_give_different_runs) {
  auto a = rli::config_from_file(rli::config_dir() + "/double_integrator_cmac.ini",
                                 {"--replications", "2", "--trials", "5", "--seed", "1"});
  auto b = rli::config_from_file(rli::config_dir() + "/double_integrator_cmac.ini",
                                 {"--replications", "2", "--trials", "5", "--seed", "2"});
  BOOST_TEST(rli::run_experiment(a).replications[0].trials[0].cost !=
             rli::run_experiment(b).replications[0].trials[0].cost);
}

BOOST_AUTO_TEST_CASE(lqr_configuration_reproduces_the_optimal_row) {
  auto c = rli::config_from_file(rli::config_dir() + "/double_integrator_lqr.ini", {"--replications", "2"});
  const auto run = rli::run_experiment(c);
  BOOST_TEST(run.replications[0].trials.size() == 1u);
  BOOST_TEST(std::round(run.replications[0].trials[0].cost * 1e4) == 14293.0);
  const auto entry = rli::summary_entry(c, run, "x.csv");
  BOOST_TEST(entry["first_all_in_bounds_trial"].get<int>() == 1);
  BOOST_TEST(entry["paper"]["cost_mean"].get<double>() == 1.4293);  // the paper's value, labelled as such
}
