#define BOOST_TEST_MODULE case_based
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

// The formulas are checked under the text's literal reading (paper_text():
// exp(-d^2/tau^2), d compared with tau, raw variables), where they can be
// computed by hand; the configs' reading changes only those three choices.

#include "agents/candidate_actions.h"
#include "agents/case_based.h"
#include "agents/skewing.h"
#include "rlinterface/random.h"
#include "support/test_support.h"

namespace tt = boost::test_tools;

namespace {

const double kPi = std::numbers::pi;
using rli::test_support::candidates;
using rli::test_support::double_integrator_ranges;
using rli::test_support::pendulum_ranges;

rli::CaseBased make(rli::CaseBasedParameters p = rli::CaseBasedParameters::paper_text()) {
  return rli::CaseBased(p, double_integrator_ranges(), 2, candidates());
}

// d^x with the paper's M.
double metric_distance(double dp, double dv) {
  const double y0 = dp + dv, y1 = -1.75 * dp + 1.75 * dv;
  return std::sqrt(y0 * y0 + y1 * y1);
}

void fill_random(rli::CaseBased& cb, rli::Random& rng, std::size_t n, double spread) {
  std::vector<double> qa(cb.num_actions());
  for (std::size_t i = 0; i < n; ++i) {
    const double x[2] = {(rng.uniform() - 0.5) * spread, (rng.uniform() - 0.5) * spread};
    for (double& v : qa) v = -5.0 * rng.uniform();
    cb.add_case(x, -5.0 * rng.uniform(), qa);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(case_actions_are_evenly_spaced) {
  auto cb = make();
  const std::vector<double> expected{-1.0, -0.6, -0.2, 0.2, 0.6, 1.0};
  for (std::size_t j = 0; j < 6; ++j) BOOST_TEST(cb.action_positions()[j] == expected[j], tt::tolerance(1e-15));
  auto p = rli::CaseBasedParameters::paper_text();
  p.action_placement = rli::ActionPlacement::midpoints;
  BOOST_TEST(make(p).action_positions()[0] == -5.0 / 6.0, tt::tolerance(1e-15));
  // Evenly spaced over the raw range, then skewed by the action's sqrt.
  p.action_placement = rli::ActionPlacement::endpoints;
  p.action_spacing = rli::ActionSpacing::raw;
  const auto s = rli::SkewingFunction::root(2.0, double_integrator_ranges()[2]);
  rli::CaseBased cb_raw(p, double_integrator_ranges(), 2, candidates(), s);
  BOOST_TEST(cb_raw.action_positions()[1] == -std::sqrt(0.6), tt::tolerance(1e-15));
  BOOST_TEST(cb_raw.action_positions()[5] == 1.0, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(kernel_weights_sum_to_one) {
  for (auto trace : {rli::ActionTrace::printed, rli::ActionTrace::gradient}) {
    auto p = rli::CaseBasedParameters::paper_text();
    p.action_trace = trace;
    auto cb = make(p);
    const std::vector<double> qa(6, 0.0);
    const double cases[3][2] = {{0, 0}, {0.02, 0.01}, {-0.01, 0.02}};
    for (const auto& c : cases) cb.add_case(c, 0.0, qa);
    const double q[3] = {0.004, 0.006, 0.33};
    cb.begin_trial();
    cb.visit(q, 0.7, 0.0);
    BOOST_TEST(cb.num_cases() == 3u);
    double state_sum = 0.0, action_sum = 0.0;
    for (std::uint32_t i = 0; i < 3; ++i) {
      state_sum += cb.traces().get(i * 7);
      double per_case = 0.0;
      for (std::uint32_t j = 0; j < 6; ++j) per_case += cb.traces().get(i * 7 + 1 + j);
      if (trace == rli::ActionTrace::printed)
        BOOST_TEST(per_case == p.rho, tt::tolerance(1e-14));  // eq. 23: rho per case
      action_sum += per_case;
    }
    BOOST_TEST(state_sum == 1.0 - p.rho, tt::tolerance(1e-14));  // eq. 22
    if (trace == rli::ActionTrace::gradient) BOOST_TEST(action_sum == p.rho, tt::tolerance(1e-14));
    else BOOST_TEST(action_sum == 3.0 * p.rho, tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(a_query_on_a_lone_case_returns_its_value) {
  auto cb = make();
  const double x[2] = {0.3, -0.2};
  const std::vector<double> flat(6, -2.5);
  cb.add_case(x, -2.5, flat);
  const double at[3] = {0.3, -0.2, 0.13};
  BOOST_TEST(cb.value(at) == -2.5, tt::tolerance(1e-15));
  // Eq. 18 by hand with distinct action values, at u = 0.2 (a case action).
  auto cb2 = make();
  const std::vector<double> qa{1, 2, 3, 4, 5, 6};
  cb2.add_case(x, 10.0, qa);
  const double on[3] = {0.3, -0.2, 0.2};
  const auto& u = cb2.action_positions();
  double sw = 0.0, swq = 0.0;
  for (std::size_t j = 0; j < 6; ++j) {
    const double w = std::exp(-(u[j] - 0.2) * (u[j] - 0.2) / (0.2 * 0.2));
    sw += w;
    swq += w * qa[j];
  }
  BOOST_TEST(cb2.value(on) == 0.4 * 10.0 + 0.6 * swq / sw, tt::tolerance(1e-14));
  const double off[3] = {0.3 + 0.09, -0.2, 0.2};  // d^x = 0.09 * |M e_p| > tau_kx
  BOOST_TEST(cb2.value(off) == 0.0);
}

BOOST_AUTO_TEST_CASE(cases_are_created_exactly_beyond_tau_d) {
  // Along (t, t) d^x = 2t, along (t, -t) d^x = 3.5t (M of Table 3).
  for (auto dir : {1.0, -1.0}) {
    auto cb = make();
    const double scale = metric_distance(1.0, dir);
    const double t = cb.parameters().tau_d / scale;
    const double origin[3] = {0, 0, 0};
    cb.visit(origin, 0.5, 1e-6);
    BOOST_TEST(cb.num_cases() == 1u);
    const double inside[3] = {t - 1e-9, dir * (t - 1e-9), 0.7};
    cb.visit(inside, 0.5, 1e-6);
    BOOST_TEST(cb.num_cases() == 1u);
    const double beyond[3] = {t + 1e-9, dir * (t + 1e-9), -0.7};
    cb.visit(beyond, 0.5, 1e-6);
    BOOST_TEST(cb.num_cases() == 2u);
    BOOST_TEST(cb.case_coordinates(1)[0] == beyond[0]);
  }
  // The action does not enter the criterion.
  auto cb = make();
  const double a[3] = {0, 0, -1}, b[3] = {0, 0, 1};
  cb.visit(a, 0.5, 1e-6);
  cb.visit(b, 0.5, 1e-6);
  BOOST_TEST(cb.num_cases() == 1u);
}

BOOST_AUTO_TEST_CASE(one_step_search_equals_per_action_values_bit_for_bit) {
  for (auto search : {rli::NeighbourSearch::grid, rli::NeighbourSearch::brute})
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      BOOST_TEST_CONTEXT("search " << rli::to_string(search) << ", seed " << seed) {
        rli::Random rng(seed, 7);
        auto p = rli::CaseBasedParameters::paper_text();
        p.search = search;
        p.kernel = seed % 2 ? rli::KernelForm::exp_d2_tau2 : rli::KernelForm::exp_d2_tau;
        auto cb = make(p);
        fill_random(cb, rng, 2000, 0.8);
        std::vector<double> fast(25), naive(25);
        for (int t = 0; t < 50; ++t) {
          const double x[2] = {(rng.uniform() - 0.5) * 0.8, (rng.uniform() - 0.5) * 0.8};
          cb.evaluate_candidates(x, fast.data());
          cb.evaluate_candidates_naive(x, naive.data());
          for (std::size_t c = 0; c < 25; ++c) BOOST_TEST(fast[c] == naive[c]);
        }
      }
    }
}

BOOST_AUTO_TEST_CASE(eqs_18_19_as_printed_match_the_factored_evaluation) {
  // The literal double sum of eqs. 18-19 against value().
  rli::Random rng(11, 1);
  auto p = rli::CaseBasedParameters::paper_text();
  auto cb = make(p);
  fill_random(cb, rng, 300, 0.3);
  const auto& u = cb.action_positions();
  for (int t = 0; t < 100; ++t) {
    const double q[3] = {(rng.uniform() - 0.5) * 0.3, (rng.uniform() - 0.5) * 0.3, rng.uniform(-1.0, 1.0)};
    double sx = 0.0, total = 0.0;
    for (std::size_t i = 0; i < cb.num_cases(); ++i) {
      const double* c = cb.case_coordinates(i);
      const double d = metric_distance(c[0] - q[0], c[1] - q[1]);
      if (d > p.tau_kx) continue;
      const double kx = std::exp(-d * d / (p.tau_kx * p.tau_kx));
      const double* v = &cb.values()[i * 7];
      double su = 0.0, suq = 0.0;
      for (std::size_t j = 0; j < 6; ++j) {
        const double ku = std::exp(-(u[j] - q[2]) * (u[j] - q[2]) / (p.tau_ku * p.tau_ku));
        su += ku;
        suq += ku * v[1 + j];
      }
      sx += kx;
      total += kx * ((1.0 - p.rho) * v[0] + p.rho * suq / su);  // eq. 18
    }
    const double expected = sx > 0.0 ? total / sx : 0.0;  // eq. 19
    BOOST_TEST(cb.value(q) == expected, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(one_td_update_by_hand) {
  // Two cases, identity metric, 2 actions at -1 and 1.
  for (auto trace : {rli::ActionTrace::printed, rli::ActionTrace::gradient}) {
    auto p = rli::CaseBasedParameters::paper_text();
    p.metric.clear();
    p.actions = 2;
    p.tau_d = 0.075;
    p.tau_kx = 0.085;
    p.tau_ku = 1.0;
    p.action_trace = trace;
    auto cb = make(p);
    const double a[2] = {0, 0}, b[2] = {0.06, 0};
    const std::vector<double> qa_a{-1.0, -3.0}, qa_b{-2.0, -4.0};
    cb.add_case(a, -0.5, qa_a);
    cb.add_case(b, -1.5, qa_b);
    const double x[3] = {0.02, 0.0, 0.5};
    const double ka = std::exp(-0.0004 / (0.085 * 0.085)), kb = std::exp(-0.0016 / (0.085 * 0.085));
    const double wa = ka / (ka + kb), wb = kb / (ka + kb);
    const double k1 = std::exp(-1.5 * 1.5), k2 = std::exp(-0.5 * 0.5);  // |u - (-1)|, |u - 1|
    const double u1 = k1 / (k1 + k2), u2 = k2 / (k1 + k2);
    const double qa_val = 0.4 * -0.5 + 0.6 * (u1 * -1.0 + u2 * -3.0);  // eq. 18
    const double qb_val = 0.4 * -1.5 + 0.6 * (u1 * -2.0 + u2 * -4.0);
    BOOST_TEST(cb.value(x) == wa * qa_val + wb * qb_val, tt::tolerance(1e-14));  // eq. 19
    cb.begin_trial();
    cb.visit(x, 0.7 * 0.99, 1e-6);
    BOOST_TEST(cb.num_cases() == 2u);
    const bool g = trace == rli::ActionTrace::gradient;
    BOOST_TEST(cb.traces().get(0) == 0.4 * wa, tt::tolerance(1e-14));  // eq. 22
    BOOST_TEST(cb.traces().get(3) == 0.4 * wb, tt::tolerance(1e-14));
    BOOST_TEST(cb.traces().get(1) == 0.6 * u1 * (g ? wa : 1.0), tt::tolerance(1e-14));  // eq. 23
    BOOST_TEST(cb.traces().get(5) == 0.6 * u2 * (g ? wb : 1.0), tt::tolerance(1e-14));
    const double step = 0.4 * 0.25;  // alpha delta
    cb.update(step);  // eqs. 20, 21
    BOOST_TEST(cb.values()[0] == -0.5 + step * 0.4 * wa, tt::tolerance(1e-14));
    BOOST_TEST(cb.values()[2] == -3.0 + step * 0.6 * u2 * (g ? wa : 1.0), tt::tolerance(1e-14));
    BOOST_TEST(cb.values()[4] == -2.0 + step * 0.6 * u1 * (g ? wb : 1.0), tt::tolerance(1e-14));
    // A visit near b only: a's traces decay, b's are replaced.
    const double y[3] = {0.1, 0.0, -1.0};
    cb.visit(y, 0.5, 1e-6);
    BOOST_TEST(cb.num_cases() == 2u);  // 0.04 <= tau_d
    BOOST_TEST(cb.traces().get(0) == 0.5 * 0.4 * wa, tt::tolerance(1e-14));
    BOOST_TEST(cb.traces().get(3) == 0.4, tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(new_case_estimate_reproduces_the_current_value) {
  // Neighbours between tau_d and tau_kx of v: the new case gets Q_i = A,
  // Q_ij = B_j, and alone it predicts what the memory predicted at v.
  auto p = rli::CaseBasedParameters::paper_text();
  p.initial_value = rli::NewCaseValue::estimate;
  p.tau_d = 0.03;
  auto cb = make(p);
  rli::Random rng(5, 5);
  const double v[3] = {0.3, 0.3, 0.1};
  std::vector<double> qa(6);
  while (cb.num_cases() < 8) {
    const double x[2] = {v[0] + (rng.uniform() - 0.5) * 0.1, v[1] + (rng.uniform() - 0.5) * 0.1};
    const double d = metric_distance(x[0] - v[0], x[1] - v[1]);
    if (d <= 0.035 || d > 0.08) continue;
    for (double& q : qa) q = -5.0 * rng.uniform();
    cb.add_case(x, -5.0 * rng.uniform(), qa);
  }
  std::vector<double> before(25), alone(25);
  cb.evaluate_candidates(v, before.data());
  cb.visit(v, 0.5, 1e-6);
  BOOST_REQUIRE(cb.num_cases() == 9u);
  const double* nv = &cb.values()[8 * 7];
  auto single = make(p);
  single.add_case(v, nv[0], std::span<const double>(nv + 1, 6));
  single.evaluate_candidates(v, alone.data());
  for (std::size_t c = 0; c < 25; ++c) BOOST_TEST(alone[c] == before[c], tt::tolerance(1e-12));
  // With `zero` the new case starts at 0.
  p.initial_value = rli::NewCaseValue::zero;
  auto cz = make(p);
  cz.add_case(cb.case_coordinates(0), -1.0, qa);
  cz.visit(v, 0.5, 1e-6);
  BOOST_REQUIRE(cz.num_cases() == 2u);
  for (std::size_t f = 7; f < 14; ++f) BOOST_TEST(cz.values()[f] == 0.0);
}

BOOST_AUTO_TEST_CASE(grid_and_brute_force_agree_on_neighbours_and_values) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      rli::Random rng(seed, 9);
      auto p = rli::CaseBasedParameters::paper_text();
      p.wrap_periodic = seed % 3 != 0;
      p.scaling = seed % 2 ? rli::DistanceScaling::raw : rli::DistanceScaling::range;
      p.tau_d = 0.05 + 0.1 * rng.uniform();
      p.tau_kx = p.tau_d * (0.5 + rng.uniform());
      if (seed % 5 == 0) p.threshold = rli::ThresholdMode::squared;
      std::vector<rli::CaseBased> cbs;
      for (auto s : {rli::NeighbourSearch::grid, rli::NeighbourSearch::brute}) {
        p.search = s;
        cbs.emplace_back(p, pendulum_ranges(), 2, candidates(-3.0, 3.0));
      }
      double x[3];
      for (int i = 0; i < 1500; ++i) {
        x[0] = (rng.uniform() - 0.5) * 2.0 * kPi;
        x[1] = (rng.uniform() - 0.5) * 2.0;
        x[2] = rng.uniform(-3.0, 3.0);
        for (auto& cb : cbs) {
          cb.visit(x, 0.5, 1e-4);
          cb.update(-0.1);
        }
      }
      BOOST_TEST(cbs[0].num_cases() == cbs[1].num_cases());
      BOOST_TEST(cbs[0].values() == cbs[1].values());
      std::vector<std::uint32_t> n0, n1;
      std::vector<double> q0(25), q1(25);
      for (int t = 0; t < 200; ++t) {
        x[0] = (rng.uniform() - 0.5) * 2.0 * kPi;
        x[1] = (rng.uniform() - 0.5) * 2.0;
        x[2] = rng.uniform(-3.0, 3.0);
        cbs[0].neighbours(x, n0);
        cbs[1].neighbours(x, n1);
        BOOST_TEST(n0 == n1);
        BOOST_TEST(cbs[0].value(x) == cbs[1].value(x));  // bit for bit
        cbs[0].evaluate_candidates(x, q0.data());
        cbs[1].evaluate_candidates(x, q1.data());
        BOOST_TEST(q0 == q1);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(memory_is_bounded) {
  auto p = rli::CaseBasedParameters::paper_text();
  p.max_cases = 2;
  auto cb = make(p);
  for (int i = 0; i < 5; ++i) {
    const double x[3] = {-0.9 + 0.4 * i, 0.0, 0.0};
    cb.visit(x, 0.5, 1e-6);
  }
  BOOST_TEST(cb.num_cases() == 2u);
  BOOST_TEST(cb.memory_full());
  BOOST_TEST(cb.cases_refused() == 3u);
}

BOOST_AUTO_TEST_CASE(parameters_are_validated) {
  auto bad = [](auto change) {
    auto p = rli::CaseBasedParameters::paper_text();
    change(p);
    BOOST_CHECK_THROW(rli::CaseBased(p, double_integrator_ranges(), 2, candidates()), std::invalid_argument);
  };
  bad([](auto& p) { p.tau_d = 0.0; });
  bad([](auto& p) { p.tau_kx = -1.0; });
  bad([](auto& p) { p.tau_ku = 0.0; });
  bad([](auto& p) { p.rho = -0.1; });
  bad([](auto& p) { p.rho = 1.1; });
  bad([](auto& p) { p.actions = 0; });
  bad([](auto& p) { p.max_cases = 0; });
  bad([](auto& p) { p.metric = {1.0, 2.0, 3.0}; });          // not 2x2
  bad([](auto& p) { p.metric = {1.0, 1.0, 1.0, 1.0}; });     // singular
  BOOST_CHECK_NO_THROW(rli::CaseBasedParameters{}.validate());
  try {
    auto p = rli::CaseBasedParameters::paper_text();
    p.rho = 2.0;
    p.validate();
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("rho = ") != std::string::npos);
    BOOST_TEST(std::string(e.what()).find("[0, 1]") != std::string::npos);
  }
}
