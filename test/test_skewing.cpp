#define BOOST_TEST_MODULE skewing
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>

#include "agents/candidate_actions.h"
#include "agents/skewing.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(signed_roots_are_monotone_odd_and_fix_the_range) {
  for (const double k : {2.0, 3.0, 0.5}) {
    for (const double h : {1.0, std::numbers::pi, 2 * std::numbers::pi}) {
      const rli::VariableRange r{"x", -h, h, false};
      const auto s = rli::SkewingFunction::root(k, r);
      BOOST_TEST(s(0.0) == 0.0);
      BOOST_TEST(s(h) == h, tt::tolerance(1e-12));
      BOOST_TEST(s(-h) == -h, tt::tolerance(1e-12));
      double prev = s(-h);
      for (int i = 1; i <= 100; ++i) {
        const double x = -h + 2 * h * i / 100.0;
        BOOST_TEST(s(x) > prev);                          // monotone
        BOOST_TEST(s(-x) == -s(x), tt::tolerance(1e-12)); // odd
        BOOST_TEST(s.inverse(s(x)) == x, tt::tolerance(1e-9));
        prev = s(x);
      }
    }
  }
  // Table 1: p^(1/3) expands the region near 0.
  const auto cube = rli::SkewingFunction::root(3.0, {"p", -1, 1, false});
  BOOST_TEST(cube(0.001) == 0.1, tt::tolerance(1e-9));
  // Range-normalised vs raw on omega in [-2pi, 2pi].
  const rli::VariableRange w{"omega", -2 * std::numbers::pi, 2 * std::numbers::pi, false};
  const auto n = rli::SkewingFunction::root(2.0, w);
  const auto raw = rli::SkewingFunction::root(2.0, w, rli::SkewingFunction::Normalisation::raw);
  BOOST_TEST(n(std::numbers::pi) == 2 * std::numbers::pi * std::sqrt(0.5), tt::tolerance(1e-12));
  BOOST_TEST(raw(4.0) == 2.0, tt::tolerance(1e-12));
  BOOST_TEST(raw.skewed_range(w).hi == std::sqrt(2 * std::numbers::pi), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(identity_custom_and_bad_exponents) {
  const auto id = rli::SkewingFunction::identity();
  BOOST_TEST(id(0.37) == 0.37);
  BOOST_TEST(id.is_identity());
  const auto c = rli::SkewingFunction::custom([](double x) { return std::tanh(x); },
                                              [](double y) { return std::atanh(y); });
  BOOST_TEST(c(0.5) == std::tanh(0.5));
  BOOST_TEST(c.inverse(c(0.5)) == 0.5, tt::tolerance(1e-12));
  BOOST_CHECK_THROW(rli::SkewingFunction::custom([](double x) { return x; }).inverse(1.0), std::logic_error);
  BOOST_CHECK_THROW(rli::SkewingFunction::root(0.0, {"x", -1, 1, false}), std::invalid_argument);
  BOOST_CHECK_THROW(rli::SkewingFunction::root(-2.0, {"x", -1, 1, false}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(candidate_actions_midpoints_and_endpoints) {
  const auto m = rli::candidate_actions(25, -1.0, 1.0, rli::ActionPlacement::midpoints);
  BOOST_TEST(m.size() == 25u);
  BOOST_TEST(m.front() == -0.96, tt::tolerance(1e-12));
  BOOST_TEST(m[12] == 0.0, tt::tolerance(1e-12));
  BOOST_TEST(m[1] - m[0] == 0.08, tt::tolerance(1e-9));  // Delta_u of Table 1
  const auto e = rli::candidate_actions(24, -3.0, 3.0, rli::ActionPlacement::endpoints);
  BOOST_TEST(e.front() == -3.0);
  BOOST_TEST(e.back() == 3.0);
  const auto p = rli::candidate_actions(24, -3.0, 3.0, rli::ActionPlacement::midpoints);
  BOOST_TEST(p[1] - p[0] == 0.25, tt::tolerance(1e-9));  // Delta_u of Table 4
  BOOST_CHECK_THROW(rli::candidate_actions(0, -1, 1, rli::ActionPlacement::midpoints), std::invalid_argument);
  BOOST_CHECK_THROW(rli::candidate_actions(5, 1, 1, rli::ActionPlacement::midpoints), std::invalid_argument);
}
