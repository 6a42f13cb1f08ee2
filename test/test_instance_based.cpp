#define BOOST_TEST_MODULE instance_based
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

// The formulas are checked under the text's literal reading (paper_text():
// exp(-d^2/tau^2), d compared with tau, raw variables), where they can be
// computed by hand; the configs' reading changes only those three choices.

#include "agents/candidate_actions.h"
#include "agents/instance_based.h"
#include "rlinterface/random.h"
#include "support/test_support.h"

namespace tt = boost::test_tools;

namespace {

const double kPi = std::numbers::pi;
using rli::test_support::candidates;
using rli::test_support::double_integrator_ranges;
using rli::test_support::pendulum_ranges;

rli::InstanceBased make(rli::InstanceBasedParameters p = rli::InstanceBasedParameters::paper_text()) {
  return rli::InstanceBased(p, double_integrator_ranges(), 2, candidates());
}

double sum_of_traces(const rli::ActiveTraces& t) {
  return std::accumulate(t.values().begin(), t.values().end(), 0.0);
}

// A random memory of n cases near the origin, with random values.
void fill_random(rli::InstanceBased& ib, rli::Random& rng, std::size_t n, double spread) {
  double x[3];
  for (std::size_t i = 0; i < n; ++i) {
    for (double& v : x) v = (rng.uniform() - 0.5) * spread;
    ib.add_case(x, -5.0 * rng.uniform());
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(kernel_weights_sum_to_one) {
  // After one visit the traces are the normalised kernel weights (eq. 16).
  for (auto form : {rli::KernelForm::exp_d2_tau2, rli::KernelForm::exp_d2_tau}) {
    auto p = rli::InstanceBasedParameters::paper_text();
    p.kernel = form;
    auto ib = make(p);
    const double cases[4][3] = {{0, 0, 0}, {0.02, 0, 0}, {0, 0.03, 0.01}, {-0.01, -0.02, 0.03}};
    for (const auto& c : cases) ib.add_case(c, 0.0);
    const double q[3] = {0.005, 0.004, 0.006};
    ib.begin_trial();
    ib.visit(q, 0.7, 1e-6);
    BOOST_TEST(ib.num_cases() == 4u);  // within tau_d of a case: none added
    BOOST_TEST(ib.traces().size() == 4u);
    BOOST_TEST(sum_of_traces(ib.traces()) == 1.0, tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(a_query_on_a_lone_case_returns_its_value) {
  auto ib = make();
  const double c[3] = {0.3, -0.2, 0.5};
  ib.add_case(c, 3.7);
  BOOST_TEST(ib.value(c) == 3.7);
  const double near[3] = {0.3 + 0.03, -0.2 - 0.02, 0.5 + 0.01};  // within tau_k: still the one neighbour
  BOOST_TEST(ib.value(near) == 3.7, tt::tolerance(1e-15));
  const double far[3] = {0.3 + 0.061, -0.2, 0.5};  // beyond tau_k: no neighbour, Q = 0
  BOOST_TEST(ib.value(far) == 0.0);
}

BOOST_AUTO_TEST_CASE(cases_are_created_exactly_beyond_tau_d) {
  for (auto mode : {rli::ThresholdMode::distance, rli::ThresholdMode::squared}) {
    auto p = rli::InstanceBasedParameters::paper_text();
    p.threshold = mode;
    const double r = mode == rli::ThresholdMode::distance ? p.tau_d : std::sqrt(p.tau_d);
    auto ib = make(p);
    const double origin[3] = {0, 0, 0};
    ib.visit(origin, 0.5, 1e-6);
    BOOST_TEST(ib.num_cases() == 1u);  // empty memory: the first visit adds a case
    const double inside[3] = {r - 1e-9, 0, 0};
    ib.visit(inside, 0.5, 1e-6);
    BOOST_TEST(ib.num_cases() == 1u);
    const double at[3] = {0, 0, r};  // exactly tau_d: d > tau_d is false
    if (mode == rli::ThresholdMode::distance) {
      ib.visit(at, 0.5, 1e-6);
      BOOST_TEST(ib.num_cases() == 1u);
    }
    const double beyond[3] = {-(r + 1e-9), 0, 0};
    ib.visit(beyond, 0.5, 1e-6);
    BOOST_TEST(ib.num_cases() == 2u);
    // The new case sits at the visited point and is its only neighbour.
    std::vector<std::uint32_t> nn;
    ib.neighbours(beyond, nn);
    BOOST_TEST(ib.case_coordinates(1)[0] == beyond[0]);
    BOOST_TEST(ib.traces().get(1) > 0.0);
  }
}

BOOST_AUTO_TEST_CASE(queries_never_add_cases) {
  auto ib = make();
  const double x[3] = {0.5, 0.5, 0.5};
  std::vector<double> q(25);
  BOOST_TEST(ib.value(x) == 0.0);
  ib.evaluate_candidates(x, q.data());
  BOOST_TEST(ib.num_cases() == 0u);
  for (double v : q) BOOST_TEST(v == 0.0);
}

BOOST_AUTO_TEST_CASE(one_td_update_by_hand) {
  // Two cases on the p axis; visits at p = 0.02 and then p = 0.1.
  auto p = rli::InstanceBasedParameters::paper_text();  // tau_d = tau_k = 0.06, exp(-d^2/tau^2)
  auto ib = make(p);
  const double a[3] = {0, 0, 0}, b[3] = {0.05, 0, 0};
  ib.add_case(a, -1.0);
  ib.add_case(b, -2.0);
  const double x1[3] = {0.02, 0, 0};
  const double ka = std::exp(-0.02 * 0.02 / (0.06 * 0.06)), kb = std::exp(-0.03 * 0.03 / (0.06 * 0.06));
  BOOST_TEST(ib.value(x1) == (ka * -1.0 + kb * -2.0) / (ka + kb), tt::tolerance(1e-14));  // eq. 14
  ib.begin_trial();
  ib.visit(x1, 0.99 * 0.8, 1e-6);
  const double ea = ka / (ka + kb), eb = kb / (ka + kb);  // eq. 16
  BOOST_TEST(ib.traces().get(0) == ea, tt::tolerance(1e-14));
  BOOST_TEST(ib.traces().get(1) == eb, tt::tolerance(1e-14));
  ib.update(0.5 * 0.3);  // alpha delta, eq. 15
  BOOST_TEST(ib.values()[0] == -1.0 + 0.15 * ea, tt::tolerance(1e-14));
  BOOST_TEST(ib.values()[1] == -2.0 + 0.15 * eb, tt::tolerance(1e-14));
  // p = 0.1: only b is a neighbour (0.05 <= tau_k), so a's trace decays and
  // b's is replaced by 1; no case is added (0.05 <= tau_d).
  const double x2[3] = {0.1, 0, 0};
  ib.visit(x2, 0.99 * 0.8, 1e-6);
  BOOST_TEST(ib.num_cases() == 2u);
  BOOST_TEST(ib.traces().get(0) == 0.792 * ea, tt::tolerance(1e-14));
  BOOST_TEST(ib.traces().get(1) == 1.0);
  ib.update(-0.2);
  BOOST_TEST(ib.values()[0] == -1.0 + 0.15 * ea - 0.2 * 0.792 * ea, tt::tolerance(1e-14));
  BOOST_TEST(ib.values()[1] == -2.0 + 0.15 * eb - 0.2, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(initial_value_and_addition_order) {
  // tau_d < tau_k so that a new case can have neighbours.
  auto p = rli::InstanceBasedParameters::paper_text();
  p.tau_d = 0.02;
  p.tau_k = 0.06;
  for (auto init : {rli::NewCaseValue::zero, rli::NewCaseValue::estimate})
    for (auto order : {rli::CaseAddition::before, rli::CaseAddition::after}) {
      p.initial_value = init;
      p.addition = order;
      auto ib = make(p);
      const double a[3] = {0, 0, 0};
      ib.add_case(a, -4.0);
      const double x[3] = {0.03, 0, 0};
      const double estimate = ib.value(x);
      BOOST_TEST(estimate == -4.0, tt::tolerance(1e-15));
      ib.begin_trial();
      ib.visit(x, 0.5, 1e-6);
      BOOST_REQUIRE(ib.num_cases() == 2u);
      BOOST_TEST(ib.values()[1] == (init == rli::NewCaseValue::zero ? 0.0 : estimate));
      if (order == rli::CaseAddition::before) {
        BOOST_TEST(ib.traces().get(1) > ib.traces().get(0));  // the new case at distance 0 weighs most
        BOOST_TEST(sum_of_traces(ib.traces()) == 1.0, tt::tolerance(1e-14));
      } else {
        BOOST_TEST(ib.traces().get(1) == 0.0);
        BOOST_TEST(ib.traces().get(0) == 1.0);
      }
    }
}

BOOST_AUTO_TEST_CASE(one_step_search_equals_per_action_values_bit_for_bit) {
  for (auto search : {rli::NeighbourSearch::grid, rli::NeighbourSearch::brute})
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      BOOST_TEST_CONTEXT("search " << rli::to_string(search) << ", seed " << seed) {
        rli::Random rng(seed, 3);
        auto p = rli::InstanceBasedParameters::paper_text();
        p.search = search;
        auto ib = make(p);
        fill_random(ib, rng, 2000, 0.6);
        std::vector<double> fast(25), naive(25);
        for (int t = 0; t < 50; ++t) {
          const double x[2] = {(rng.uniform() - 0.5) * 0.6, (rng.uniform() - 0.5) * 0.6};
          ib.evaluate_candidates(x, fast.data());
          ib.evaluate_candidates_naive(x, naive.data());
          for (std::size_t c = 0; c < 25; ++c) BOOST_TEST(fast[c] == naive[c]);
        }
      }
    }
}

BOOST_AUTO_TEST_CASE(grid_and_brute_force_agree_on_neighbours_and_values) {
  // Random memories built by visits (so with case addition), in the raw and
  // normalised pendulum coordinates with the angle wrapped; both searches
  // must find the same neighbour sets and bit-identical values.
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      rli::Random rng(seed, 5);
      auto p = rli::InstanceBasedParameters::paper_text();
      p.wrap_periodic = seed % 3 != 0;
      p.scaling = seed % 2 ? rli::DistanceScaling::raw : rli::DistanceScaling::range;
      p.tau_k = 0.1 + 0.2 * rng.uniform();
      p.tau_d = p.tau_k * (0.5 + rng.uniform());
      if (seed % 5 == 0) p.threshold = rli::ThresholdMode::squared;
      std::vector<rli::InstanceBased> ibs;
      for (auto s : {rli::NeighbourSearch::grid, rli::NeighbourSearch::brute}) {
        p.search = s;
        ibs.emplace_back(p, pendulum_ranges(), 2, candidates(-3.0, 3.0));
      }
      double x[3];
      for (int i = 0; i < 1500; ++i) {
        x[0] = (rng.uniform() - 0.5) * 2.0 * kPi;
        x[1] = (rng.uniform() - 0.5) * 2.0;
        x[2] = (rng.uniform() - 0.5) * 6.0;
        for (auto& ib : ibs) {
          ib.visit(x, 0.5, 1e-4);
          ib.update(-0.1);
        }
      }
      BOOST_TEST(ibs[0].num_cases() == ibs[1].num_cases());
      BOOST_TEST(ibs[0].values() == ibs[1].values());
      std::vector<std::uint32_t> n0, n1;
      std::vector<double> q0(25), q1(25);
      for (int t = 0; t < 200; ++t) {
        x[0] = (rng.uniform() - 0.5) * 2.0 * kPi;
        x[1] = (rng.uniform() - 0.5) * 2.0;
        x[2] = (rng.uniform() - 0.5) * 6.0;
        ibs[0].neighbours(x, n0);
        ibs[1].neighbours(x, n1);
        BOOST_TEST(n0 == n1);
        BOOST_TEST(ibs[0].value(x) == ibs[1].value(x));  // bit for bit
        ibs[0].evaluate_candidates(x, q0.data());
        ibs[1].evaluate_candidates(x, q1.data());
        BOOST_TEST(q0 == q1);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(periodic_variables_wrap_when_asked) {
  for (bool wrap : {false, true}) {
    auto p = rli::InstanceBasedParameters::paper_text();
    p.wrap_periodic = wrap;
    rli::InstanceBased ib(p, pendulum_ranges(), 2, candidates(-3.0, 3.0));
    const double a[3] = {kPi - 0.01, 0.0, 0.0};
    ib.add_case(a, -1.0);
    const double b[3] = {-kPi + 0.01, 0.0, 0.0};
    BOOST_TEST(ib.value(b) == (wrap ? -1.0 : 0.0));
  }
}

BOOST_AUTO_TEST_CASE(range_normalised_distances) {
  auto p = rli::InstanceBasedParameters::paper_text();
  p.scaling = rli::DistanceScaling::range;
  rli::InstanceBased ib(p, pendulum_ranges(), 2, candidates(-3.0, 3.0));
  const double a[3] = {0.0, 0.0, 0.0};
  ib.add_case(a, -1.0);
  // 0.05 pi in theta is 0.05 normalised (<= tau_k), 0.07 pi is not.
  const double b[3] = {0.05 * kPi, 0.0, 0.0}, c[3] = {0.07 * kPi, 0.0, 0.0};
  BOOST_TEST(ib.value(b) == -1.0);
  BOOST_TEST(ib.value(c) == 0.0);
  const double d[3] = {0.0, 0.0, 0.05 * 3.0};  // the action's half-width is 3
  BOOST_TEST(ib.value(d) == -1.0);
}

BOOST_AUTO_TEST_CASE(memory_is_bounded) {
  auto p = rli::InstanceBasedParameters::paper_text();
  p.max_cases = 3;
  auto ib = make(p);
  for (int i = 0; i < 6; ++i) {
    const double x[3] = {-0.9 + 0.3 * i, 0.0, 0.0};
    ib.visit(x, 0.5, 1e-6);
  }
  BOOST_TEST(ib.num_cases() == 3u);
  BOOST_TEST(ib.memory_full());
  BOOST_TEST(ib.cases_refused() == 3u);
  const double x[3] = {0.9, 0.9, 0.9};
  BOOST_CHECK_THROW(ib.add_case(x, 0.0), std::length_error);
}

BOOST_AUTO_TEST_CASE(parameters_are_validated) {
  auto bad = [](auto change) {
    auto p = rli::InstanceBasedParameters::paper_text();
    change(p);
    BOOST_CHECK_THROW(p.validate(), std::invalid_argument);
    BOOST_CHECK_THROW(rli::InstanceBased(p, double_integrator_ranges(), 2, candidates()), std::invalid_argument);
  };
  bad([](auto& p) { p.tau_d = 0.0; });
  bad([](auto& p) { p.tau_d = -0.1; });
  bad([](auto& p) { p.tau_k = 0.0; });
  bad([](auto& p) { p.tau_k = std::nan(""); });
  bad([](auto& p) { p.max_cases = 0; });
  BOOST_CHECK_NO_THROW(rli::InstanceBasedParameters{}.validate());
  BOOST_CHECK_THROW(rli::InstanceBased({}, double_integrator_ranges(), 3, candidates()), std::invalid_argument);
  BOOST_CHECK_THROW(rli::InstanceBased({}, double_integrator_ranges(), 2, {}), std::invalid_argument);
  try {
    auto p = rli::InstanceBasedParameters::paper_text();
    p.tau_k = -1.0;
    p.validate();
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("tau_k = ") != std::string::npos);
  }
}
