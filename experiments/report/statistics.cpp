#include "experiments/report/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace rli::report {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require_sample(double spread, std::size_t n, const char* what) {
  if (n < 2) {
    throw std::invalid_argument(std::string("welch_test: ") + what + " needs n >= 2, got n = " +
                                std::to_string(n));
  }
  if (!(spread >= 0.0) || !std::isfinite(spread)) {
    throw std::invalid_argument(std::string("welch_test: ") + what +
                                " needs a finite, non-negative spread, got " +
                                std::to_string(spread));
  }
}

// Footnote 12 in terms of the squared standard errors v_i = S_i^2 / n_i.
WelchResult welch_from_variances_of_means(double mean1, double v1, std::size_t n1, double mean2,
                                          double v2, std::size_t n2) {
  const double diff = mean1 - mean2;
  const double v = v1 + v2;
  WelchResult result;
  if (v == 0.0) {
    // Degenerate: no spread at all. Decide by the means alone.
    result.t0 = diff == 0.0 ? 0.0 : std::copysign(kInfinity, diff);
    result.nu = kInfinity;
    result.p_value = diff == 0.0 ? 1.0 : 0.0;
    return result;
  }
  result.t0 = diff / std::sqrt(v);  // footnote 12, t0*
  const double denominator = v1 * v1 / static_cast<double>(n1 + 1) +
                             v2 * v2 / static_cast<double>(n2 + 1);
  result.nu = v * v / denominator - 2.0;  // footnote 12, nu
  if (!(result.nu > 0.0)) {
    throw std::domain_error("welch_test: non-positive degrees of freedom " +
                            std::to_string(result.nu));
  }
  const boost::math::students_t distribution(result.nu);
  result.p_value = 2.0 * boost::math::cdf(boost::math::complement(distribution, std::abs(result.t0)));
  return result;
}

}  // namespace

Summary summarize(std::span<const double> xs) {
  if (xs.empty()) {
    throw std::invalid_argument("summarize: empty sample");
  }
  Summary s;
  s.n = xs.size();
  const auto n = static_cast<double>(s.n);
  double sum = 0.0;
  for (const double x : xs) sum += x;
  s.mean = sum / n;
  if (s.n < 2) {
    s.sd = kNaN;
    s.se = kNaN;
    return s;
  }
  // Two-pass variance: accurate for the nearly-constant samples we get once
  // learning has converged.
  double squares = 0.0;
  for (const double x : xs) squares += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(squares / (n - 1.0));
  s.se = s.sd / std::sqrt(n);
  return s;
}

WelchResult welch_test(const MeanSd& first, const MeanSd& second) {
  require_sample(first.sd, first.n, "first sample");
  require_sample(second.sd, second.n, "second sample");
  return welch_from_variances_of_means(first.mean, first.sd * first.sd / static_cast<double>(first.n),
                                       first.n, second.mean,
                                       second.sd * second.sd / static_cast<double>(second.n),
                                       second.n);
}

WelchResult welch_test(const MeanSe& first, const MeanSe& second) {
  require_sample(first.se, first.n, "first sample");
  require_sample(second.se, second.n, "second sample");
  return welch_from_variances_of_means(first.mean, first.se * first.se, first.n, second.mean,
                                       second.se * second.se, second.n);
}

WelchResult welch_test(std::span<const double> first, std::span<const double> second) {
  const Summary a = summarize(first);
  const Summary b = summarize(second);
  return welch_test(MeanSd{.mean = a.mean, .sd = a.sd, .n = a.n},
                    MeanSd{.mean = b.mean, .sd = b.sd, .n = b.n});
}

VarianceRatioResult variance_ratio_test(const MeanSd& first, const MeanSd& second) {
  require_sample(first.sd, first.n, "first sample");
  require_sample(second.sd, second.n, "second sample");
  VarianceRatioResult result;
  const double var1 = first.sd * first.sd;
  const double var2 = second.sd * second.sd;
  if (var1 == 0.0 || var2 == 0.0) {
    // Degenerate: equal only if both are zero.
    result.f = (var1 == var2) ? 1.0 : (var2 == 0.0 ? kInfinity : 0.0);
    result.p_value = (var1 == var2) ? 1.0 : 0.0;
    return result;
  }
  result.f = var1 / var2;
  const boost::math::fisher_f distribution(static_cast<double>(first.n - 1),
                                           static_cast<double>(second.n - 1));
  const double lower = boost::math::cdf(distribution, result.f);
  const double upper = boost::math::cdf(boost::math::complement(distribution, result.f));
  result.p_value = std::min(1.0, 2.0 * std::min(lower, upper));
  return result;
}

WelchRange welch_rounding_range(const MeanSe& first, const MeanSe& second, double half_unit,
                                int grid) {
  if (grid < 2) throw std::invalid_argument("welch_rounding_range: grid must be >= 2");
  WelchRange range{.t0_min = kInfinity, .t0_max = -kInfinity, .p_min = kInfinity, .p_max = -kInfinity};
  const auto offset = [&](int i) { return half_unit * (-1.0 + 2.0 * i / (grid - 1)); };
  for (int a = 0; a < grid; ++a)
    for (int b = 0; b < grid; ++b)
      for (int c = 0; c < grid; ++c)
        for (int d = 0; d < grid; ++d) {
          const MeanSe x{.mean = first.mean + offset(a),
                         .se = std::max(0.0, first.se + offset(b)),
                         .n = first.n};
          const MeanSe y{.mean = second.mean + offset(c),
                         .se = std::max(0.0, second.se + offset(d)),
                         .n = second.n};
          const WelchResult r = welch_test(x, y);
          range.t0_min = std::min(range.t0_min, r.t0);
          range.t0_max = std::max(range.t0_max, r.t0);
          range.p_min = std::min(range.p_min, r.p_value);
          range.p_max = std::max(range.p_max, r.p_value);
        }
  return range;
}

double combined_se_distance(double mean_a, double se_a, double mean_b, double se_b) {
  const double diff = std::abs(mean_a - mean_b);
  const double combined = std::sqrt(se_a * se_a + se_b * se_b);
  if (combined == 0.0) return diff == 0.0 ? 0.0 : kInfinity;
  return diff / combined;
}

}  // namespace rli::report
