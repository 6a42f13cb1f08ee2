#define BOOST_TEST_MODULE environments
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>

#include "environments/double_integrator.h"
#include "environments/pendulum.h"

namespace tt = boost::test_tools;

namespace {
const rli::RealVector& state_of(const std::unique_ptr<rli::Sensation>& s) { return rli::real_state(*s, 2); }
rli::RealAction action(double a) { return rli::RealAction(rli::RealVector{a}); }
}  // namespace

BOOST_AUTO_TEST_CASE(double_integrator_one_decision_step_by_hand) {
  rli::DoubleIntegrator env;
  auto s = env.start_trial();
  BOOST_TEST(state_of(s)[0] == 1.0);
  BOOST_TEST(state_of(s)[1] == 0.0);
  std::unique_ptr<rli::Sensation> next;
  double r = 0.0;
  env.step(action(-0.5), next, r);
  // Four semi-implicit Euler steps of 0.05 s with a = -0.5, cost at the left end.
  double p = 1.0, v = 0.0, cost = 0.0;
  for (int i = 0; i < 4; ++i) {
    cost += (p * p + 0.25) * 0.05;
    v += -0.5 * 0.05;
    p += v * 0.05;
  }
  BOOST_TEST(state_of(next)[0] == p, tt::tolerance(1e-15));
  BOOST_TEST(state_of(next)[1] == v, tt::tolerance(1e-15));
  BOOST_TEST(r == -cost, tt::tolerance(1e-15));
  BOOST_TEST(state_of(next)[1] == -0.1, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(double_integrator_clips_the_action) {
  rli::DoubleIntegrator a, b;
  a.start_trial();
  b.start_trial();
  std::unique_ptr<rli::Sensation> na, nb;
  double ra = 0, rb = 0;
  a.step(action(-7.0), na, ra);
  b.step(action(-1.0), nb, rb);
  BOOST_TEST(state_of(na)[1] == state_of(nb)[1]);
  BOOST_TEST(ra == rb);
}

BOOST_AUTO_TEST_CASE(double_integrator_leaving_the_bounds_is_terminal_and_costs_50) {
  rli::DoubleIntegratorParameters P;
  P.p0 = 0.99;
  P.v0 = 0.9;  // moving out through p = 1
  rli::DoubleIntegrator env(P);
  env.start_trial();
  std::unique_ptr<rli::Sensation> next;
  double r = 0.0;
  env.step(action(1.0), next, r);
  BOOST_TEST(!next);  // TERMINAL_STATE
  rli::RealVector x{0.99, 0.9};
  bool out = false;
  const double cost = env.advance(x, 1.0, out);
  BOOST_TEST(out);
  BOOST_TEST(r == -(cost + 50.0), tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(pendulum_one_decision_step_by_hand) {
  rli::Pendulum env;
  auto s = env.start_trial();
  BOOST_TEST(state_of(s)[0] == -std::numbers::pi);
  std::unique_ptr<rli::Sensation> next;
  double r = 0.0;
  env.step(action(2.0), next, r);
  double th = -std::numbers::pi, w = 0.0, cost = 0.0;
  for (int i = 0; i < 4; ++i) {
    double d = rli::Pendulum::wrap_angle(th);
    cost += (d * d + w * w + 4.0) * 0.05;
    // 3/4 * 1/(m l^2) = 1 and m l g = 4.9 for m = 1/3, l = 3/2, g = 9.8.
    w += (2.0 + 4.9 * std::sin(th)) * 0.05;
    th = rli::Pendulum::wrap_angle(th + w * 0.05);
  }
  BOOST_TEST(state_of(next)[0] == th, tt::tolerance(1e-12));
  BOOST_TEST(state_of(next)[1] == w, tt::tolerance(1e-12));
  BOOST_TEST(r == -cost, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(pendulum_angle_wraps_around) {
  BOOST_TEST(rli::Pendulum::wrap_angle(std::numbers::pi + 0.1) == -std::numbers::pi + 0.1, tt::tolerance(1e-12));
  BOOST_TEST(rli::Pendulum::wrap_angle(-std::numbers::pi - 0.1) == std::numbers::pi - 0.1, tt::tolerance(1e-12));
  BOOST_TEST(rli::Pendulum::wrap_angle(5 * std::numbers::pi) == -std::numbers::pi, tt::tolerance(1e-12));
  // Near the top a fast pendulum crosses theta = pi and comes back at -pi.
  rli::PendulumParameters P;
  P.theta0 = std::numbers::pi - 0.01;
  P.omega0 = 2.0;
  rli::Pendulum env(P);
  env.start_trial();
  std::unique_ptr<rli::Sensation> next;
  double r = 0.0;
  env.step(action(0.0), next, r);
  BOOST_TEST(state_of(next)[0] < 0.0);
  BOOST_TEST(state_of(next)[0] >= -std::numbers::pi);
  // The cost uses the modulo-2pi difference: near theta = +-pi it is about pi^2.
  BOOST_TEST(-r / 0.2 < std::pow(std::numbers::pi, 2) + 4.0 + 1.0);
}

BOOST_AUTO_TEST_CASE(pendulum_fails_beyond_the_velocity_bound) {
  rli::PendulumParameters P;
  P.theta0 = 0.5;
  P.omega0 = 2 * std::numbers::pi - 0.01;
  P.failure_penalty = 7.0;
  rli::Pendulum env(P);
  env.start_trial();
  std::unique_ptr<rli::Sensation> next;
  double r = 0.0;
  env.step(action(3.0), next, r);
  BOOST_TEST(!next);
  rli::RealVector x{0.5, P.omega0};
  bool out = false;
  BOOST_TEST(r == -(env.advance(x, 3.0, out) + 7.0), tt::tolerance(1e-12));
  // |omega| by default: a fast negative spin fails too; the signed reading does not.
  P.theta0 = -0.5;
  P.omega0 = -(2 * std::numbers::pi - 0.01);
  rli::Pendulum both(P);
  both.start_trial();
  both.step(action(-3.0), next, r);
  BOOST_TEST(!next);
  P.signed_bound = true;
  rli::Pendulum signed_only(P);
  signed_only.start_trial();
  signed_only.step(action(-3.0), next, r);
  BOOST_TEST(static_cast<bool>(next));
}

BOOST_AUTO_TEST_CASE(parameters_are_validated) {
  rli::DoubleIntegratorParameters d;
  d.a_min = 1.0;
  BOOST_CHECK_THROW(rli::DoubleIntegrator{d}, std::invalid_argument);
  rli::PendulumParameters p;
  p.dt = 0.0;
  BOOST_CHECK_THROW(rli::Pendulum{p}, std::invalid_argument);
}
