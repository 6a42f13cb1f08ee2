// Statistics of the reproduction report: descriptive statistics, footnote 12's
// two-sample t test, and the check that the paper's own Table 6/7 values
// reproduce the t0 and P-values printed in its section 6.
#define BOOST_TEST_MODULE test_statistics
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/report/paper_values.h"
#include "experiments/report/statistics.h"

namespace tt = boost::test_tools;
using namespace rli::report;

namespace {
// Rounds to three decimals, as the paper prints t0 and P.
long thousandths(double x) { return std::lround(x * 1000.0); }

MeanSe paper_sample(std::string_view id) {
  const PaperCell cell = paper_cell(id).value();
  return MeanSe{.mean = cell.cost_mean, .se = cell.cost_se, .n = kPaperReplications};
}
}  // namespace

BOOST_AUTO_TEST_CASE(summarize_known_data) {
  const std::vector<double> xs{2, 4, 4, 4, 5, 5, 7, 9};
  const Summary s = summarize(xs);
  BOOST_TEST(s.n == 8u);
  BOOST_TEST(s.mean == 5.0, tt::tolerance(1e-12));
  // Sum of squared deviations is 32; divisor n - 1 = 7.
  BOOST_TEST(s.sd == std::sqrt(32.0 / 7.0), tt::tolerance(1e-12));
  BOOST_TEST(s.se == std::sqrt(32.0 / 7.0) / std::sqrt(8.0), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(summarize_edge_cases) {
  BOOST_CHECK_THROW(summarize(std::vector<double>{}), std::invalid_argument);
  const Summary one = summarize(std::vector<double>{3.0});
  BOOST_TEST(one.mean == 3.0);
  BOOST_TEST(std::isnan(one.sd));
  BOOST_TEST(std::isnan(one.se));
  const Summary constant = summarize(std::vector<double>{1.5, 1.5, 1.5});
  BOOST_TEST(constant.sd == 0.0);
}

BOOST_AUTO_TEST_CASE(welch_degrees_of_freedom_hand_computed) {
  // S1 = 2, n1 = 5: S1^2/n1 = 0.8.  S2 = 3, n2 = 10: S2^2/n2 = 0.9.
  // t0 = (10 - 8) / sqrt(1.7); nu = 1.7^2 / (0.8^2/6 + 0.9^2/11) - 2.
  const WelchResult r = welch_test(MeanSd{.mean = 10.0, .sd = 2.0, .n = 5}, MeanSd{.mean = 8.0, .sd = 3.0, .n = 10});
  BOOST_TEST(r.t0 == 2.0 / std::sqrt(1.7), tt::tolerance(1e-12));
  BOOST_TEST(r.nu == 2.89 / (0.64 / 6.0 + 0.81 / 11.0) - 2.0, tt::tolerance(1e-12));
  BOOST_TEST(r.nu == 14.028571428571, tt::tolerance(1e-9));
  BOOST_TEST(r.p_value > 0.0);
  BOOST_TEST(r.p_value < 1.0);

  // Equal spreads and sizes: nu = (2v)^2 / (2 v^2 / (n+1)) - 2 = 2(n+1) - 2 = 2n.
  const WelchResult equal = welch_test(MeanSd{.mean = 1.0, .sd = 0.5, .n = 3}, MeanSd{.mean = 0.0, .sd = 0.5, .n = 3});
  BOOST_TEST(equal.nu == 6.0, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(welch_entry_points_agree) {
  const std::vector<double> a{3.4, 3.5, 3.6, 3.9};
  const std::vector<double> b{3.0, 3.1, 3.2};
  const Summary sa = summarize(a);
  const Summary sb = summarize(b);
  const WelchResult raw = welch_test(a, b);
  const WelchResult from_sd = welch_test(MeanSd{sa.mean, sa.sd, sa.n}, MeanSd{sb.mean, sb.sd, sb.n});
  const WelchResult from_se = welch_test(MeanSe{sa.mean, sa.se, sa.n}, MeanSe{sb.mean, sb.se, sb.n});
  BOOST_TEST(raw.t0 == from_sd.t0, tt::tolerance(1e-12));
  BOOST_TEST(raw.nu == from_se.nu, tt::tolerance(1e-12));
  BOOST_TEST(raw.p_value == from_se.p_value, tt::tolerance(1e-12));
  // Swapping the samples flips t0 only.
  const WelchResult swapped = welch_test(b, a);
  BOOST_TEST(swapped.t0 == -raw.t0, tt::tolerance(1e-12));
  BOOST_TEST(swapped.p_value == raw.p_value, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(welch_rejects_bad_input_and_handles_zero_spread) {
  BOOST_CHECK_THROW(welch_test(MeanSd{1.0, 0.1, 1}, MeanSd{1.0, 0.1, 5}), std::invalid_argument);
  BOOST_CHECK_THROW(welch_test(MeanSd{1.0, -0.1, 5}, MeanSd{1.0, 0.1, 5}), std::invalid_argument);
  const WelchResult same = welch_test(MeanSd{2.0, 0.0, 4}, MeanSd{2.0, 0.0, 4});
  BOOST_TEST(same.t0 == 0.0);
  BOOST_TEST(same.p_value == 1.0);
  const WelchResult different = welch_test(MeanSd{2.0, 0.0, 4}, MeanSd{1.0, 0.0, 4});
  BOOST_TEST(std::isinf(different.t0));
  BOOST_TEST(different.p_value == 0.0);
}

BOOST_AUTO_TEST_CASE(paper_table_column_is_the_standard_error) {
  // Section 6.1's first test, from the Table 6 values read as standard errors.
  const WelchResult r = welch_test(MeanSe{3.5100, 0.1485, 36}, MeanSe{3.0870, 0.0909, 36});
  BOOST_TEST(r.t0 == (3.5100 - 3.0870) / std::sqrt(0.1485 * 0.1485 + 0.0909 * 0.0909), tt::tolerance(1e-12));
  BOOST_TEST(thousandths(r.t0) == 2429);
  // Read as plain standard deviations instead, t0 would be sqrt(36) = 6
  // times larger (14.577), not the printed 2.429.
  const WelchResult as_sd = welch_test(MeanSd{3.5100, 0.1485, 36}, MeanSd{3.0870, 0.0909, 36});
  BOOST_TEST(as_sd.t0 == 6.0 * r.t0, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(paper_t_tests_reproduced_from_paper_tables) {
  BOOST_TEST_REQUIRE(paper_t_tests().size() == 9u);
  int index = 0;
  for (const PaperTTest& test : paper_t_tests()) {
    ++index;
    BOOST_TEST_CONTEXT("test " << index << ": " << test.description) {
      const MeanSe x = paper_sample(test.first_id);
      const MeanSe y = paper_sample(test.second_id);
      const WelchResult r = welch_test(x, y);
      const WelchRange range = welch_rounding_range(x, y, kPaperTableHalfUnit);
      // The printed value (rounded to three decimals) is consistent with the
      // printed, four-decimal table inputs.
      BOOST_TEST(range.t0_min <= test.t0 + 0.0005);
      BOOST_TEST(range.t0_max >= test.t0 - 0.0005);
      BOOST_TEST(range.p_min <= test.p_value + 0.0005);
      BOOST_TEST(range.p_max >= test.p_value - 0.0005);
      BOOST_TEST(std::abs(r.t0 - test.t0) < 0.0015);
      // Same sign as printed: the pair order in paper_values is right.
      BOOST_TEST((r.t0 > 0) == (test.t0 > 0));
      if (test.p_value == 0.0) BOOST_TEST(r.p_value < 0.0005);
      // Exactly to three decimals, except the two cases where the rounding of
      // the table's inputs moves the third decimal: test 7 (3.6808 from the
      // table, printed 3.680) and the P of test 3 (0.7644, printed 0.765).
      if (index != 7) BOOST_TEST(thousandths(r.t0) == thousandths(test.t0));
      if (index != 3) BOOST_TEST(thousandths(r.p_value) == thousandths(test.p_value));
    }
  }
}

BOOST_AUTO_TEST_CASE(paper_non_zero_p_values) {
  // The four non-zero P-values of section 6, from the paper's tables.
  const auto p = [](std::string_view a, std::string_view b) {
    return welch_test(paper_sample(a), paper_sample(b)).p_value;
  };
  BOOST_TEST(p("double_integrator/cmac/uniform", "double_integrator/cmac/nonuniform") == 0.018, tt::tolerance(0.03));
  BOOST_TEST(p("double_integrator/case_based/uniform", "double_integrator/case_based/nonuniform") == 0.765,
             tt::tolerance(0.001));
  BOOST_TEST(p("double_integrator/cmac/uniform", "double_integrator/instance_based/uniform") == 0.872,
             tt::tolerance(0.001));
  BOOST_TEST(p("pendulum/case_based/nonuniform", "pendulum/case_based/uniform") == 0.349, tt::tolerance(0.002));
}

BOOST_AUTO_TEST_CASE(pendulum_case_based_sign_convention) {
  // The paper prints -0.945: non-uniform minus uniform (the other
  // uniform-vs-non-uniform tests are uniform minus non-uniform).
  const WelchResult printed_order =
      welch_test(paper_sample("pendulum/case_based/nonuniform"), paper_sample("pendulum/case_based/uniform"));
  BOOST_TEST(thousandths(printed_order.t0) == -945);
  const WelchResult uniform_first =
      welch_test(paper_sample("pendulum/case_based/uniform"), paper_sample("pendulum/case_based/nonuniform"));
  BOOST_TEST(thousandths(uniform_first.t0) == 945);
}

BOOST_AUTO_TEST_CASE(paper_cells) {
  const auto cmac = paper_cell("double_integrator/cmac/uniform");
  BOOST_TEST_REQUIRE(cmac.has_value());
  BOOST_TEST(cmac->cost_mean == 3.5100);
  BOOST_TEST(cmac->cost_se == 0.1485);
  BOOST_TEST(cmac->steps_mean == 200.0);
  const auto lqr = paper_cell("double_integrator/lqr");
  BOOST_TEST_REQUIRE(lqr.has_value());
  BOOST_TEST(lqr->cost_mean == 1.4293);
  BOOST_TEST(!paper_cell("pendulum/instance_based/uniform").has_value());  // N/A in Table 7
  BOOST_TEST(!paper_cell("pendulum/lqr").has_value());
  BOOST_TEST(paper_cell("pendulum/case_based/nonuniform")->cost_mean == 93.0292);
  BOOST_TEST(paper_table6().size() == 7u);
  BOOST_TEST(paper_table7().size() == 6u);
}

BOOST_AUTO_TEST_CASE(variance_ratio_and_distance) {
  const VarianceRatioResult equal = variance_ratio_test(MeanSd{0.0, 1.0, 10}, MeanSd{5.0, 1.0, 10});
  BOOST_TEST(equal.f == 1.0);
  BOOST_TEST(equal.p_value == 1.0, tt::tolerance(1e-12));
  const VarianceRatioResult ab = variance_ratio_test(MeanSd{0.0, 1.0, 36}, MeanSd{0.0, 2.0, 36});
  const VarianceRatioResult ba = variance_ratio_test(MeanSd{0.0, 2.0, 36}, MeanSd{0.0, 1.0, 36});
  BOOST_TEST(ab.f == 0.25, tt::tolerance(1e-12));
  BOOST_TEST(ab.p_value == ba.p_value, tt::tolerance(1e-9));
  BOOST_TEST(ab.p_value < 0.001);
  BOOST_TEST(combined_se_distance(3.0, 0.3, 3.5, 0.4) == 1.0, tt::tolerance(1e-12));
  BOOST_TEST(combined_se_distance(1.0, 0.0, 1.0, 0.0) == 0.0);
  BOOST_TEST(std::isinf(combined_se_distance(1.0, 0.0, 2.0, 0.0)));
}
