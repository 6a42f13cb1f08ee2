// The published numbers of Santamaria, Sutton & Ram (1997) that the
// reproduction report compares against: Tables 6 and 7, the nine t tests of
// section 6, and section 6's quantitative statements about learning curves.
// Everything here is the *paper's* value and is labelled "paper" wherever the
// report prints it.
//
// Configuration ids are the runner's: "double_integrator/lqr",
// "<environment>/<approximator>/<skewing>" with environment in
// {double_integrator, pendulum}, approximator in {cmac, instance_based,
// case_based} and skewing in {uniform, nonuniform}.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rli::report {

// Replications behind every cell of Tables 6 and 7 (sections 4.1 and 5.1).
inline constexpr std::size_t kPaperReplications = 36;
// Trial at which Table 6 (double integrator) and Table 7 (pendulum) report.
inline constexpr int kPaperReportTrialDoubleIntegrator = 50;
inline constexpr int kPaperReportTrialPendulum = 100;
// Half a unit of the last printed digit of the tables' four-decimal values.
inline constexpr double kPaperTableHalfUnit = 0.00005;

// One cell of Table 6 or 7. cost_se is the column the paper labels
// "std. dev.": it is the standard error of the mean (the printed t0 values of
// section 6 are reproduced only with that reading; see statistics.h).
struct PaperCell {
  double cost_mean = 0.0;
  double cost_se = 0.0;
  double steps_mean = 0.0;
};

// The paper's cell for a configuration id, or nullopt when the paper has none
// (pendulum instance-based is "N/A" in Table 7; unknown ids).
std::optional<PaperCell> paper_cell(std::string_view configuration_id);

struct PaperTableRow {
  std::string_view id;
  std::optional<PaperCell> cell;  // nullopt: printed as N/A
};

// Rows in the paper's order. Table 6: double integrator at trial 50
// (including the optimal controller, our "double_integrator/lqr").
// Table 7: pendulum swing-up at trial 100.
std::span<const PaperTableRow> paper_table6();
std::span<const PaperTableRow> paper_table7();

// One of the nine tests of section 6 (footnote 12), on cumulative cost at the
// report trial. t0 = (X1 - X2)/..., X1 the mean of first_id: the order is the
// one that reproduces the printed sign.
struct PaperTTest {
  std::string_view section;      // "6.1" or "6.2"
  std::string_view description;  // what is compared
  std::string_view first_id;     // X1
  std::string_view second_id;    // X2
  double t0 = 0.0;               // as printed
  double p_value = 0.0;          // as printed (three decimals; 0.000 means < 0.0005)
  std::string_view note;         // sign convention remarks, empty if none
};
std::span<const PaperTTest> paper_t_tests();

// Kinds of quantitative statement in section 6 and how the report checks
// them against our data (the rules are documented in REPORT.md).
enum class ClaimKind {
  kFirstAllInBounds,          // first trial at which every replication stays in bounds ~ paper_trial
  kStabilisation,             // trial at which learning stabilises ~ paper_trial
  kEarlierAllInBounds,        // subjects reach "all in bounds" before each of others
  kEarlierStabilisation,      // subjects stabilise before each of others
  kAllInBoundsAfter,          // every replication in bounds in every trial after paper_trial
  kNotAllInBoundsAfter,       // some replication out of bounds in some trial after paper_trial
  kSmallerVariance,           // subject's cost variance at the report trial smaller than other's
  kSimilarVariance,           // no significant difference of cost variance
  kLowerCost,                 // every subject's mean cost below every other's (report trial)
  kLowestCost,                // the environment's lowest mean cost belongs to a subject
  kAllInBoundsAtReportTrial,  // every replication of every subject in bounds at the report trial
};

struct PaperClaim {
  std::string section;             // "6", "6.1", "6.2"
  std::string statement;           // the paper's statement, paraphrased
  ClaimKind kind;
  std::vector<std::string> subjects;  // configuration ids the claim is about
  std::vector<std::string> others;    // configurations compared against (may be empty)
  std::optional<int> paper_trial;     // the trial the paper gives, if any
  std::string paper_figure;           // the paper's figure, as printed in the report
};
std::span<const PaperClaim> paper_claims();

}  // namespace rli::report
