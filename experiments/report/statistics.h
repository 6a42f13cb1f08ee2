// Descriptive statistics and the two-sample tests used by the reproduction
// report.
//
// The paper (Santamaria, Sutton & Ram 1997, section 6, footnote 12) compares
// configurations with a two-sample t test assuming unknown and unequal
// variances:
//
//   t0 = (X1 - X2) / sqrt(S1^2/n1 + S2^2/n2)
//   nu = (S1^2/n1 + S2^2/n2)^2
//        / ((S1^2/n1)^2/(n1+1) + (S2^2/n2)^2/(n2+1))  -  2
//
// This is Welch's (1947) form of the degrees of freedom (n+1 and -2), not the
// more common Welch-Satterthwaite (n-1, no -2). We implement the footnote
// exactly; the two-sided P-value comes from Student's t with nu degrees of
// freedom (boost::math::students_t, non-integer nu allowed).
//
// The paper's Tables 6 and 7 print the *standard error of the mean* in the
// column labelled "std. dev.": the printed t0 values are reproduced only when
// that column is read as S/sqrt(n), e.g.
// (3.5100 - 3.0870) / sqrt(0.1485^2 + 0.0909^2) = 2.429. Hence the two entry
// points below, one for (mean, sd, n) and one for (mean, se, n).
#pragma once

#include <cstddef>
#include <span>

namespace rli::report {

// Sample size, mean, standard deviation (divisor n-1) and standard error of
// the mean (sd / sqrt(n)). For n == 1, sd and se are NaN (undefined).
struct Summary {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;
  double se = 0.0;
};

// Throws std::invalid_argument on an empty sample.
Summary summarize(std::span<const double> xs);

// One sample described by its mean, plain standard deviation and size.
struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;
  std::size_t n = 0;
};

// One sample described by its mean, standard error of the mean and size
// (the form of the paper's tables, see the file comment).
struct MeanSe {
  double mean = 0.0;
  double se = 0.0;
  std::size_t n = 0;
};

// Result of the footnote-12 test of H0: mu1 == mu2 against mu1 != mu2.
struct WelchResult {
  double t0 = 0.0;       // (X1 - X2) / sqrt(S1^2/n1 + S2^2/n2); sign follows argument order
  double nu = 0.0;       // footnote-12 degrees of freedom
  double p_value = 1.0;  // two-sided, 2 * P(T_nu > |t0|)
};

// Footnote 12 from plain standard deviations. Requires n >= 2 and sd >= 0.
// When both variances are zero the test is degenerate: t0 is 0 (equal means,
// P = 1) or +-infinity (different means, P = 0), and nu is infinity.
WelchResult welch_test(const MeanSd& first, const MeanSd& second);

// Footnote 12 from standard errors: S^2/n is se^2. Requires n >= 2, se >= 0.
WelchResult welch_test(const MeanSe& first, const MeanSe& second);

// Footnote 12 from raw samples (each of size >= 2).
WelchResult welch_test(std::span<const double> first, std::span<const double> second);

// Two-sided F test of H0: sigma1^2 == sigma2^2 (F = S1^2 / S2^2 with n1-1 and
// n2-1 degrees of freedom). The paper states its consistency claims
// ("smaller variance", "about the same") without a test; the report uses this
// one to decide them.
struct VarianceRatioResult {
  double f = 1.0;        // S1^2 / S2^2
  double p_value = 1.0;  // two-sided
};
VarianceRatioResult variance_ratio_test(const MeanSd& first, const MeanSd& second);

// The range of t0 and of the P-value over all inputs that round to the given
// ones: each mean and se may lie anywhere within +-half_unit of its printed
// value (half_unit = 0.00005 for the paper's four-decimal tables). Evaluated on
// a grid of `grid` points per input (corners included). A printed statistic
// computed from unrounded data must fall inside this range.
struct WelchRange {
  double t0_min = 0.0;
  double t0_max = 0.0;
  double p_min = 1.0;
  double p_max = 0.0;
};
WelchRange welch_rounding_range(const MeanSe& first, const MeanSe& second, double half_unit,
                                int grid = 5);

// |a - b| / sqrt(se_a^2 + se_b^2): the distance between two estimates in
// units of their combined standard error. Infinity when both se are zero
// and the means differ, 0 when they are equal.
double combined_se_distance(double mean_a, double se_a, double mean_b, double se_b);

}  // namespace rli::report
