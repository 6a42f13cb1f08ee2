#define BOOST_TEST_MODULE lqr
#include <Eigen/Eigenvalues>
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "agents/lqr_agent.h"
#include "environments/double_integrator.h"
#include "rlinterface/simulation.h"
#include "support/test_support.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(riccati_solution_of_the_double_integrator) {
  const auto p = rli::LqrParameters::double_integrator();
  const auto s = rli::solve_lqr(p.A, p.B, p.Q, p.R);
  const double r2 = std::sqrt(2.0);
  // Section 5.1.1: P = [[sqrt 2, 1], [1, sqrt 2]], u* = -(sqrt 2 v + p).
  BOOST_TEST(s.P(0, 0) == r2, tt::tolerance(1e-10));
  BOOST_TEST(s.P(0, 1) == 1.0, tt::tolerance(1e-10));
  BOOST_TEST(s.P(1, 0) == 1.0, tt::tolerance(1e-10));
  BOOST_TEST(s.P(1, 1) == r2, tt::tolerance(1e-10));
  BOOST_TEST(s.K(0, 0) == 1.0, tt::tolerance(1e-10));  // on p
  BOOST_TEST(s.K(0, 1) == r2, tt::tolerance(1e-10));   // on v
  BOOST_TEST(s.residual < 1e-10);
}

BOOST_AUTO_TEST_CASE(riccati_in_the_papers_state_order_and_a_random_system) {
  // x = [v p]^T as printed in eq. 26.
  Eigen::MatrixXd A{{0, 0}, {1, 0}}, B{{1}, {0}}, Q{{0, 0}, {0, 1}}, R{{1}};
  const auto s = rli::solve_lqr(A, B, Q, R);
  BOOST_TEST(s.K(0, 0) == std::sqrt(2.0), tt::tolerance(1e-10));
  BOOST_TEST(s.K(0, 1) == 1.0, tt::tolerance(1e-10));
  // A 3-state system: the residual vanishes and A - BK is stable.
  Eigen::MatrixXd A3{{0.1, 1, 0}, {0, -0.2, 1}, {0.3, 0, 0.05}}, B3{{0, 0}, {1, 0}, {0, 1}};
  Eigen::MatrixXd Q3 = Eigen::MatrixXd::Identity(3, 3), R3{{2, 0}, {0, 1}};
  const auto s3 = rli::solve_lqr(A3, B3, Q3, R3);
  BOOST_TEST(rli::riccati_residual(A3, B3, Q3, R3, s3.P).cwiseAbs().maxCoeff() < 1e-9);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A3 - B3 * s3.K);
  for (int i = 0; i < 3; ++i) BOOST_TEST(es.eigenvalues()(i).real() < 0.0);
  BOOST_CHECK_THROW(rli::solve_lqr(A3, B, Q3, R3), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(riccati_of_the_cart_pole_and_a_degenerate_weight) {
  // The cart-pole linearised about upright (unstable): the gain stabilises it.
  // Barto, Sutton & Anderson (1983): g, cart and pole masses, half length, 10 N, 2.4 m, 12 degrees.
  const auto p = rli::LqrParameters::cart_pole(9.8, 1.0, 0.1, 0.5, 10.0, 2.4, 12.0 * 3.14159265358979 / 180.0);
  const auto s = rli::solve_lqr(p.A, p.B, p.Q, p.R);
  BOOST_TEST(rli::riccati_residual(p.A, p.B, p.Q, p.R, s.P).cwiseAbs().maxCoeff() < 1e-9);
  Eigen::EigenSolver<Eigen::MatrixXd> es(p.A - p.B * s.K);
  for (int i = 0; i < 4; ++i) BOOST_TEST(es.eigenvalues()(i).real() < 0.0);
  // A control weight of 1e18 leaves the Hamiltonian's eigenvalues on the
  // imaginary axis to working precision: refused, not a meaningless gain.
  BOOST_CHECK_THROW(rli::solve_lqr(p.A, p.B, p.Q, Eigen::MatrixXd{{1e18}}), std::runtime_error);
}

namespace {
using rli::test_support::CostSimulation;
}  // namespace

BOOST_AUTO_TEST_CASE(lqr_trial_costs_1_4293_in_the_simulator) {
  rli::DoubleIntegrator env;
  rli::LqrAgent agent(rli::LqrParameters::double_integrator());
  CostSimulation sim;
  sim.init(agent, env);
  sim.trials(1, 200);
  BOOST_TEST(sim.trial_steps() == 200);
  // Table 6, "Optimal": 1.4293 (to four decimals).
  BOOST_TEST(std::round(sim.cost * 1e4) / 1e4 == 1.4293, tt::tolerance(1e-12));
  BOOST_TEST(sim.cost < std::sqrt(2.0) + 0.05);  // near V(x0) = sqrt 2
}
