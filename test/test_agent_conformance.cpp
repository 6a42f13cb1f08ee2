#define BOOST_TEST_MODULE agent_conformance
// The project's agents pass the public conformance suite
// (rlinterface/testing/conformance.h) on the paper's environments, and the
// agents built from an environment's description refuse a mismatched
// approximator with a clear error.
#include <boost/test/unit_test.hpp>

#include <memory>

#include "agents/case_based.h"
#include "agents/cmac.h"
#include "agents/instance_based.h"
#include "agents/lqr_agent.h"
#include "agents/sarsa_agent.h"
#include "agents/state_action_space.h"
#include "environments/double_integrator.h"
#include "environments/pendulum.h"
#include "rlinterface/testing/conformance.h"
#include "rlinterface/time_limit.h"

namespace {

using rli::testing::ConformanceOptions;

ConformanceOptions options() {
  ConformanceOptions o;
  o.trials = 3;
  o.max_steps = 60;
  return o;
}

rli::StateActionSpace pendulum_space(bool skewed) {
  const auto d = rli::Pendulum::description_of({});
  rli::Skewing s;
  if (skewed) s = rli::Skewing::roots({2.0, 2.0, 2.0}, d.variables());
  return rli::StateActionSpace(d, {/*levels=*/24, rli::ActionPlacement::midpoints}, s);
}

template <class Approximator>
void check_sarsa_on_pendulum(const typename Approximator::Parameters& p, bool skewed) {
  const rli::StateActionSpace space = pendulum_space(skewed);
  rli::SarsaParameters sarsa;
  sarsa.epsilon = 0.1;  // random and greedy choices both
  const auto report = rli::testing::check_agent(
      [&](std::uint64_t seed) { return std::make_unique<rli::SarsaAgent<Approximator>>(sarsa, space, p, rli::Random(seed)); },
      [] { return std::make_unique<rli::Pendulum>(); }, options());
  BOOST_TEST(report.steps > 0);
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_papers_environments_pass) {
  rli::testing::check_environment([] { return std::make_unique<rli::DoubleIntegrator>(); }, options());
  rli::testing::check_environment([] { return std::make_unique<rli::Pendulum>(); }, options());
}

BOOST_AUTO_TEST_CASE(sarsa_agents_pass_on_the_pendulum) {
  for (bool skewed : {false, true}) {
    BOOST_TEST_CONTEXT("skewed " << skewed) {
      check_sarsa_on_pendulum<rli::Cmac>(rli::CmacParameters{}, skewed);
      check_sarsa_on_pendulum<rli::InstanceBased>(rli::InstanceBasedParameters{}, skewed);
      check_sarsa_on_pendulum<rli::CaseBased>(rli::CaseBasedParameters{}, skewed);
    }
  }
}

BOOST_AUTO_TEST_CASE(sarsa_and_lqr_pass_on_the_double_integrator) {
  const rli::StateActionSpace space(rli::DoubleIntegrator::description_of({}));
  rli::testing::check_agent(
      [&](std::uint64_t seed) {
        return std::make_unique<rli::SarsaAgent<rli::Cmac>>(rli::SarsaParameters{}, space, rli::CmacParameters{},
                                                            rli::Random(seed));
      },
      [] { return std::make_unique<rli::DoubleIntegrator>(); }, options());
  rli::testing::check_agent(
      [](std::uint64_t) { return std::make_unique<rli::LqrAgent>(rli::LqrParameters::double_integrator()); },
      [] { return std::make_unique<rli::DoubleIntegrator>(); }, options());
}

BOOST_AUTO_TEST_CASE(a_time_limit_passes_and_tells_the_agent) {
  // The wrapper owns nothing: keep the inner environments alive beside it.
  struct Limited final : rli::DescribedEnvironment {
    rli::DoubleIntegrator inner;
    rli::TimeLimit limit{inner, 7};
    std::unique_ptr<rli::Sensation> start_trial() override { return limit.start_trial(); }
    void step(const rli::Action& a, std::unique_ptr<rli::Sensation>& s, double& r) override { limit.step(a, s, r); }
    rli::EnvironmentDescription description() const override { return limit.description(); }
  };
  const auto report = rli::testing::check_environment([] { return std::make_unique<Limited>(); }, options());
  BOOST_TEST(report.steps > 0);
  rli::DoubleIntegrator inner;
  rli::TimeLimit limit(inner, 3);
  BOOST_TEST(limit.description().state.size() == 2u);
  auto s = limit.start_trial();
  std::unique_ptr<rli::Sensation> next;
  double r = 0.0;
  const rli::RealAction zero(rli::RealVector{0.0});
  for (int i = 0; i < 2; ++i) {
    limit.step(zero, next, r);
    BOOST_TEST_REQUIRE(next != nullptr);
  }
  limit.step(zero, next, r);
  BOOST_TEST(next == nullptr);  // TERMINAL_STATE at the limit
  BOOST_TEST(limit.timed_out());
  BOOST_CHECK_THROW(rli::TimeLimit(inner, 0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_mismatched_approximator_is_refused) {
  const rli::StateActionSpace space(rli::DoubleIntegrator::description_of({}));  // 25 candidates
  const rli::StateActionSpace other(rli::DoubleIntegrator::description_of({}), {/*levels=*/24});
  BOOST_CHECK_THROW(rli::SarsaAgent<rli::Cmac>(rli::SarsaParameters{}, space, rli::Cmac(rli::CmacParameters{}, other),
                                               rli::Random(1)),
                    std::invalid_argument);
  // More than one action variable: the one-step search needs exactly one.
  rli::EnvironmentDescription two{{{"x", -1.0, 1.0}}, {{"u", -1.0, 1.0}, {"w", -1.0, 1.0}}};
  BOOST_CHECK_THROW(rli::StateActionSpace{two}, std::invalid_argument);
  // An empty range, and a skewing of the wrong size.
  BOOST_CHECK_THROW(rli::StateActionSpace(rli::EnvironmentDescription{{{"x", 1.0, 1.0}}, {{"u", -1.0, 1.0}}}),
                    std::invalid_argument);
  BOOST_CHECK_THROW(rli::StateActionSpace(rli::DoubleIntegrator::description_of({}), {}, rli::Skewing::uniform(2)),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(the_space_holds_raw_and_skewed_variables) {
  const auto d = rli::DoubleIntegrator::description_of({});
  const rli::StateActionSpace s(d, {/*levels=*/4, rli::ActionPlacement::midpoints},
                                rli::Skewing::roots({3.0, 2.0, 2.0}, d.variables()));
  BOOST_TEST(s.state_size() == 2u);
  BOOST_TEST((s.candidates() == std::vector<double>{-0.75, -0.25, 0.25, 0.75}));
  for (std::size_t i = 0; i < 4; ++i) BOOST_TEST(s.skewed_candidates()[i] == s.skewing()[2](s.candidates()[i]));
  BOOST_TEST(s.skewed_ranges()[0].lo == -1.0);  // the range's ends are fixed points of the paper's skewing
  BOOST_TEST(s.skewed_ranges()[0].hi == 1.0);
  BOOST_TEST(s.skewed_candidates()[3] > 0.75);  // the root pulls values away from the centre
}
