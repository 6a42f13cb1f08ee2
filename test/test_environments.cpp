#define BOOST_TEST_MODULE environments
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>

#include "environments/double_integrator.h"
#include "environments/pendulum.h"

namespace tt = boost::test_tools;

namespace {
const rli::RealVector& state_of(const std::unique_ptr<rli::Sensation>& s) { return rli::real_state(*s, 2); }
rli::RealAction action(double a) { return rli::RealAction(rli::RealVector{a}); }
}  // namespace

// Semi-implicit Euler with a constant action has a closed form: after k
// integration steps v_k = v0 + k a dt and p_k = p0 + k dt v0 + a dt^2 k(k+1)/2
// (each p step uses the new v); the decision step's cost is the left Riemann
// sum of p^2 + a^2 over p_0 .. p_{n-1} (doc/DECISIONS.md).
BOOST_AUTO_TEST_CASE(double_integrator_follows_the_semi_implicit_euler_closed_form) {
  for (const auto& [p0, v0, a] : {std::tuple{1.0, 0.0, -0.5}, {-0.3, 0.4, 1.0}, {0.2, -0.1, 0.25}}) {
    rli::DoubleIntegratorParameters P;
    P.p0 = p0;
    P.v0 = v0;
    rli::DoubleIntegrator env(P);
    env.start_trial();
    std::unique_ptr<rli::Sensation> next;
    double r = 0.0;
    env.step(action(a), next, r);
    const double dt = P.dt;
    auto p = [&](int k) { return p0 + k * dt * v0 + a * dt * dt * k * (k + 1) / 2.0; };
    double cost = 0.0;
    for (int k = 0; k < P.substeps; ++k) cost += (p(k) * p(k) + a * a) * dt;
    BOOST_TEST_CONTEXT("p0 " << p0 << ", v0 " << v0 << ", a " << a) {
      BOOST_TEST(state_of(next)[0] == p(P.substeps), tt::tolerance(1e-13));
      BOOST_TEST(state_of(next)[1] == v0 + P.substeps * a * dt, tt::tolerance(1e-13));
      BOOST_TEST(-r == cost, tt::tolerance(1e-13));
    }
  }
}

// (x, v, a) and (-x, -v, -a) give mirrored trajectories and the same cost
// (exactly for the double integrator: IEEE rounding is symmetric).
BOOST_AUTO_TEST_CASE(environments_are_mirror_symmetric) {
  rli::DoubleIntegratorParameters d;
  d.p0 = 0.3;
  d.v0 = -0.2;
  rli::DoubleIntegratorParameters dm = d;
  dm.p0 = -d.p0;
  dm.v0 = -d.v0;
  rli::PendulumParameters p;
  p.theta0 = 1.0;
  p.omega0 = 0.5;
  rli::PendulumParameters pm = p;
  pm.theta0 = -p.theta0;
  pm.omega0 = -p.omega0;
  rli::DoubleIntegrator a(d), am(dm);
  rli::Pendulum b(p), bm(pm);
  rli::RealVector xa{d.p0, d.v0}, xam{dm.p0, dm.v0}, xb{p.theta0, p.omega0}, xbm{pm.theta0, pm.omega0};
  bool out = false;
  for (int t = 0; t < 20; ++t) {
    const double u = 0.7 * std::sin(t);
    BOOST_TEST(a.advance(xa, u, out) == am.advance(xam, -u, out));
    BOOST_TEST(xa[0] == -xam[0]);
    BOOST_TEST(xa[1] == -xam[1]);
    // The angle's wrapping rounds (theta + pi) - pi, so the pendulum mirrors to rounding.
    BOOST_TEST(b.advance(xb, 2.0 * u, out) == bm.advance(xbm, -2.0 * u, out), tt::tolerance(1e-12));
    BOOST_TEST(xb[0] == -xbm[0], tt::tolerance(1e-12));
    BOOST_TEST(xb[1] == -xbm[1], tt::tolerance(1e-12));
  }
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

// Without gravity and torque the bar turns at constant angular velocity:
// omega never changes and theta advances by omega dt per integration step.
BOOST_AUTO_TEST_CASE(pendulum_without_gravity_or_torque_turns_at_constant_speed) {
  rli::PendulumParameters P;
  P.gravity = 0.0;
  P.theta0 = 0.5;
  P.omega0 = 1.3;
  rli::Pendulum env(P);
  rli::RealVector x{P.theta0, P.omega0};
  bool out = false;
  for (int t = 1; t <= 25; ++t) {
    const double cost = env.advance(x, 0.0, out);
    BOOST_TEST(!out);
    BOOST_TEST(x[1] == P.omega0);
    const double theta = rli::Pendulum::wrap_angle(P.theta0 + t * P.substeps * P.dt * P.omega0);
    BOOST_TEST(x[0] == theta, tt::tolerance(1e-12));
    BOOST_TEST(cost >= P.omega0 * P.omega0 * P.substeps * P.dt);  // omega^2 plus the angle's share
  }
}

// With gravity and no torque E = omega^2/2 + k cos(theta), k = 3 g / (4 l),
// is conserved by the dynamics (eq. 29). Semi-implicit Euler is symplectic:
// the energy error is of first order in dt and does not drift.
BOOST_AUTO_TEST_CASE(pendulum_energy_error_is_first_order_and_does_not_drift) {
  double first_error[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    rli::PendulumParameters P;
    P.dt = i == 0 ? 0.05 : 0.025;
    P.substeps = 1;
    P.omega_bound = 100.0;
    rli::Pendulum env(P);
    const double k = 0.75 * P.gravity / P.length;
    rli::RealVector x{2.0, 0.0};
    const double e0 = k * std::cos(2.0);
    const int n = static_cast<int>(400.0 / P.dt);  // 400 s, about 130 swings
    double early = 0.0, late = 0.0;
    bool out = false;
    for (int s = 0; s < n; ++s) {
      env.advance(x, 0.0, out);
      const double e = std::abs(x[1] * x[1] / 2.0 + k * std::cos(x[0]) - e0);
      if (s < n / 4) early = std::max(early, e);
      if (s >= 3 * n / 4) late = std::max(late, e);
    }
    BOOST_TEST_CONTEXT("dt " << P.dt) {
      BOOST_TEST(early < 4.0 * P.dt);  // 0.15 at dt = 0.05, against |E| ~ 2
      BOOST_TEST(late < 1.05 * early);  // no drift
    }
    first_error[i] = early;
  }
  BOOST_TEST(first_error[0] / first_error[1] > 1.8);  // halving dt halves the error
  BOOST_TEST(first_error[0] / first_error[1] < 2.2);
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
  // The cost takes the angle modulo 2 pi (footnote 11): a state given as
  // 3 pi / 2 costs as -pi / 2, (pi/2)^2 per second, not (3 pi / 2)^2.
  rli::Pendulum still;
  rli::RealVector x{1.5 * std::numbers::pi, 0.0};
  bool out = false;
  const double cost = still.advance(x, 0.0, out) / 0.2;
  const double quarter = 0.5 * std::numbers::pi;
  BOOST_TEST(cost > (quarter - 0.1) * (quarter - 0.1));
  BOOST_TEST(cost < (quarter + 0.1) * (quarter + 0.1) + 0.5);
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
  // Every value must be finite: an infinite bound or step is refused, not run.
  const double inf = std::numeric_limits<double>::infinity();
  for (double rli::DoubleIntegratorParameters::*f :
       {&rli::DoubleIntegratorParameters::dt, &rli::DoubleIntegratorParameters::a_max,
        &rli::DoubleIntegratorParameters::p_bound, &rli::DoubleIntegratorParameters::v_bound,
        &rli::DoubleIntegratorParameters::failure_penalty}) {
    rli::DoubleIntegratorParameters q;
    q.*f = inf;
    BOOST_CHECK_THROW(q.validate(), std::invalid_argument);
  }
  for (double rli::PendulumParameters::*f :
       {&rli::PendulumParameters::dt, &rli::PendulumParameters::alpha_max, &rli::PendulumParameters::mass,
        &rli::PendulumParameters::length, &rli::PendulumParameters::gravity, &rli::PendulumParameters::omega_bound,
        &rli::PendulumParameters::failure_penalty}) {
    rli::PendulumParameters q;
    q.*f = inf;
    BOOST_CHECK_THROW(q.validate(), std::invalid_argument);
  }
  try {
    p = {};
    p.mass = inf;
    p.validate();
    BOOST_ERROR("an infinite mass was accepted");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()) == "mass = inf is out of range; accepted: a finite number");
  }
}
