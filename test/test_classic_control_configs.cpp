#define BOOST_TEST_MODULE classic_control_configs
#include <boost/test/unit_test.hpp>
#include <string>
#include <vector>

#include "experiments/lib/config.h"
#include "experiments/lib/runner.h"

// The suite's configurations of the mountain car, the cart-pole and the
// acrobot (experiments/configs/suite/, doc/CLASSIC_CONTROL.md) load, validate
// and run through the experiment layer with both skewings, and the cart-pole's
// LQR, built by `approximator = lqr`, balances the nonlinear system.

namespace {

std::string suite_config(const std::string& name) { return rli::config_dir() + "/suite/" + name + ".ini"; }

}  // namespace

BOOST_AUTO_TEST_CASE(every_suite_configuration_runs_with_both_skewings) {
  for (const char* task : {"mountain_car", "cart_pole", "acrobot"})
    for (const char* approximator : {"cmac", "instance_based", "case_based"})
      for (const char* skewing : {"uniform", "nonuniform"}) {
        const std::string name = std::string(task) + "_" + approximator;
        BOOST_TEST_CONTEXT(name << ", " << skewing) {
          const rli::ExperimentConfig c = rli::config_from_file(
              suite_config(name),
              {"--replications", "1", "--trials", "3", "--max_steps", "100", "--skewing", skewing});
          BOOST_TEST(c.environment == task);
          BOOST_TEST(c.approximator == approximator);
          const rli::ReplicationResult r = rli::run_replication(c, 0);
          BOOST_TEST(r.finished);
          BOOST_TEST(!r.diverged, r.message);
          BOOST_TEST(r.trials.size() == 3u);
        }
      }
}

BOOST_AUTO_TEST_CASE(the_cart_pole_lqr_configuration_balances_from_upright_and_from_a_tilt) {
  const rli::ExperimentConfig upright = rli::config_from_file(suite_config("cart_pole_lqr"), {"--replications", "2"});
  BOOST_TEST(upright.environment == "cart_pole");
  const rli::RunResult run = rli::run_experiment(upright);
  for (const auto& r : run.replications) {
    BOOST_REQUIRE(r.trials.size() == 1u);
    BOOST_TEST(r.trials[0].steps == upright.max_steps);
    BOOST_TEST(r.trials[0].cost == 0.0);
    BOOST_TEST(r.trials[0].in_bounds);
  }
  // From a pole tilted by 0.2 rad (11.5 degrees, the failure is at 12) it must act.
  const rli::ExperimentConfig tilted =
      rli::config_from_file(suite_config("cart_pole_lqr"), {"--replications", "1", "--cart_pole.theta0", "0.2"});
  const rli::ReplicationResult r = rli::run_replication(tilted, 0);
  BOOST_TEST(r.trials[0].steps == tilted.max_steps);
  BOOST_TEST(r.trials[0].in_bounds);
  // Without control (at most 1 mN) the tilted pole falls within a second.
  const rli::ExperimentConfig falls = rli::config_from_file(
      suite_config("cart_pole_lqr"), {"--replications", "1", "--cart_pole.theta0", "0.2", "--cart_pole.force_max", "1e-3"});
  const rli::ReplicationResult f = rli::run_replication(falls, 0);
  BOOST_TEST(f.trials[0].steps < 50);
  BOOST_TEST(!f.trials[0].in_bounds);
}
