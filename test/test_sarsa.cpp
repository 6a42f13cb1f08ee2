#define BOOST_TEST_MODULE sarsa
#include <boost/test/unit_test.hpp>
#include <vector>

#include "agents/cmac.h"
#include "agents/sarsa_agent.h"
#include "rlinterface/simulation.h"

namespace tt = boost::test_tools;

namespace {

// Constant state 0.5, reward -1 per step, terminal after two steps.
class TwoSteps final : public rli::Environment {
 public:
  std::unique_ptr<rli::Sensation> start_trial() override {
    t_ = 0;
    return std::make_unique<rli::RealSensation>(rli::RealVector{0.5});
  }
  void step(const rli::Action& a, std::unique_ptr<rli::Sensation>& next, double& r) override {
    actions.push_back(rli::real_action(a, 1)[0]);
    r = -1.0;
    if (++t_ == 2) next.reset();
    else rli::set_real_sensation(next, rli::RealVector{0.5});
  }
  std::vector<double> actions;

 private:
  int t_ = 0;
};

using Agent = rli::SarsaAgent<rli::Cmac>;

Agent make_agent(double epsilon = 0.0, std::uint64_t seed = 3) {
  // One tiling over (x, u): 1 interval on x, 2 on u, so the two candidate
  // actions 0.25 and 0.75 have a tile each.
  rli::CmacParameters p;
  p.groups = {{1, {0, 1}, {1, 2}}};
  // Two candidate actions, the midpoints 0.25 and 0.75 of [0, 1].
  const rli::StateActionSpace space({{{"x", 0.0, 1.0, false}}, {{"u", 0.0, 1.0, false}}},
                                    {/*levels=*/2, rli::ActionPlacement::midpoints});
  rli::SarsaParameters s;
  s.alpha = 0.5;
  s.gamma = 0.9;
  s.lambda = 0.8;
  s.epsilon = epsilon;
  s.trace_cutoff = 0.0;
  return Agent(s, space, p, rli::Random(seed));
}

// The tile of action u at x = 0.5: x has tiles {0, 1}, so u's coordinate has stride 2.
std::uint32_t tile(double u) { return u < 0.5 ? 0u : 2u; }

}  // namespace

BOOST_AUTO_TEST_CASE(one_episode_of_sarsa_lambda_by_hand) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Agent agent = make_agent(0.0, seed);
    TwoSteps env;
    rli::Simulation sim;
    sim.init(agent, env);
    sim.trials(1, 10);
    BOOST_REQUIRE(env.actions.size() == 2u);
    const auto& w = agent.approximator().weights();
    const double a = 0.5, gl = 0.9 * 0.8;
    const std::uint32_t t0 = tile(env.actions[0]), t1 = tile(env.actions[1]);
    // Step 1: delta = -1 + 0.9 * 0 - 0 with e[t0] = 1, so w[t0] = -a.
    // Step 2 (terminal): delta = -1 - Q(x, u1), target without future value.
    if (t0 == t1) {
      BOOST_TEST(w[t0] == -a + a * (-1.0 + a), tt::tolerance(1e-15));
    } else {
      BOOST_TEST(w[t1] == -a, tt::tolerance(1e-15));
      BOOST_TEST(w[t0] == -a - a * gl, tt::tolerance(1e-15));
    }
  }
}

BOOST_AUTO_TEST_CASE(greedy_search_prefers_the_better_action_and_breaks_ties_at_random) {
  int picked_high = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Agent agent = make_agent(0.0, seed);
    rli::RealSensation s(rli::RealVector{0.5});
    auto a = agent.start_trial(s);  // all Q = 0: a tie
    if (rli::real_action(*a, 1)[0] > 0.5) ++picked_high;
  }
  BOOST_TEST(picked_high > 70);
  BOOST_TEST(picked_high < 130);
  Agent agent = make_agent();
  agent.approximator().weights()[tile(0.25)] = -1.0;
  rli::RealSensation s(rli::RealVector{0.5});
  for (int i = 0; i < 20; ++i) BOOST_TEST(rli::real_action(*agent.start_trial(s), 1)[0] == 0.75);
}

BOOST_AUTO_TEST_CASE(epsilon_one_explores_uniformly_over_the_action_range) {
  Agent agent = make_agent(1.0);
  rli::RealSensation s(rli::RealVector{0.5});
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < 500; ++i) {
    const double u = rli::real_action(*agent.start_trial(s), 1)[0];
    BOOST_TEST((u >= 0.0 && u < 1.0));
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  BOOST_TEST(lo < 0.05);
  BOOST_TEST(hi > 0.95);
}

BOOST_AUTO_TEST_CASE(divergence_is_detected) {
  Agent agent = make_agent();
  agent.approximator().weights()[0] = std::numeric_limits<double>::quiet_NaN();
  agent.approximator().weights()[2] = std::numeric_limits<double>::quiet_NaN();
  rli::RealSensation s(rli::RealVector{0.5});
  BOOST_CHECK_THROW(agent.start_trial(s), rli::DivergenceError);
}

BOOST_AUTO_TEST_CASE(parameters_are_validated) {
  rli::SarsaParameters p;
  p.alpha = 0.0;
  BOOST_CHECK_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.gamma = 1.5;
  BOOST_CHECK_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.lambda = -0.1;
  BOOST_CHECK_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.epsilon = 2.0;
  BOOST_CHECK_THROW(p.validate(), std::invalid_argument);
}
