#include "experiments/report/paper_values.h"

#include <array>
#include <vector>

namespace rli::report {
namespace {

// Configuration ids, spelled once.
constexpr std::string_view kDiLqr = "double_integrator/lqr";
constexpr std::string_view kDiCmacUni = "double_integrator/cmac/uniform";
constexpr std::string_view kDiCmacNon = "double_integrator/cmac/nonuniform";
constexpr std::string_view kDiIbUni = "double_integrator/instance_based/uniform";
constexpr std::string_view kDiIbNon = "double_integrator/instance_based/nonuniform";
constexpr std::string_view kDiCbUni = "double_integrator/case_based/uniform";
constexpr std::string_view kDiCbNon = "double_integrator/case_based/nonuniform";
constexpr std::string_view kPeCmacUni = "pendulum/cmac/uniform";
constexpr std::string_view kPeCmacNon = "pendulum/cmac/nonuniform";
constexpr std::string_view kPeIbUni = "pendulum/instance_based/uniform";
constexpr std::string_view kPeIbNon = "pendulum/instance_based/nonuniform";
constexpr std::string_view kPeCbUni = "pendulum/case_based/uniform";
constexpr std::string_view kPeCbNon = "pendulum/case_based/nonuniform";

// Table 6: "Summary of results for the double integrator at trial 50".
// Steps are 200 with "std. dev." 0 in every row.
constexpr std::array<PaperTableRow, 7> kTable6{{
    {kDiLqr, PaperCell{.cost_mean = 1.4293, .cost_se = 0.0, .steps_mean = 200.0}},  // "Optimal"
    {kDiCmacUni, PaperCell{.cost_mean = 3.5100, .cost_se = 0.1485, .steps_mean = 200.0}},
    {kDiCmacNon, PaperCell{.cost_mean = 3.0870, .cost_se = 0.0909, .steps_mean = 200.0}},
    {kDiIbUni, PaperCell{.cost_mean = 3.5552, .cost_se = 0.2375, .steps_mean = 200.0}},
    {kDiIbNon, PaperCell{.cost_mean = 2.3660, .cost_se = 0.0944, .steps_mean = 200.0}},
    {kDiCbUni, PaperCell{.cost_mean = 2.4462, .cost_se = 0.1854, .steps_mean = 200.0}},
    {kDiCbNon, PaperCell{.cost_mean = 2.5178, .cost_se = 0.1491, .steps_mean = 200.0}},
}};

// Table 7: "Summary of results for the pendulum swing up at trial 100".
// Instance-based rows are N/A (the agent did not learn to balance, section 6).
constexpr std::array<PaperTableRow, 6> kTable7{{
    {kPeCmacUni, PaperCell{.cost_mean = 175.7926, .cost_se = 7.3259, .steps_mean = 200.0}},
    {kPeCmacNon, PaperCell{.cost_mean = 97.3036, .cost_se = 6.3807, .steps_mean = 200.0}},
    {kPeIbUni, std::nullopt},
    {kPeIbNon, std::nullopt},
    {kPeCbUni, PaperCell{.cost_mean = 102.7438, .cost_se = 9.1446, .steps_mean = 200.0}},
    {kPeCbNon, PaperCell{.cost_mean = 93.0292, .cost_se = 4.7070, .steps_mean = 200.0}},
}};

// Section 6's nine tests, in the order they appear. Each pair is ordered so
// that (X1 - X2) has the printed sign.
constexpr std::array<PaperTTest, 9> kTTests{{
    {"6.1", "double integrator, CMAC: uniform vs non-uniform", kDiCmacUni, kDiCmacNon, 2.429, 0.018, ""},
    {"6.1", "double integrator, instance-based: uniform vs non-uniform", kDiIbUni, kDiIbNon, 4.653,
     0.000, ""},
    {"6.1", "double integrator, case-based: uniform vs non-uniform", kDiCbUni, kDiCbNon, -0.301,
     0.765, ""},
    {"6.1", "double integrator, uniform: CMAC vs instance-based", kDiCmacUni, kDiIbUni, -0.161,
     0.872, ""},
    {"6.1", "double integrator, non-uniform: CMAC vs instance-based", kDiCmacNon, kDiIbNon, 5.502,
     0.000, ""},
    {"6.1", "double integrator, uniform: CMAC vs case-based", kDiCmacUni, kDiCbUni, 4.478, 0.000,
     ""},
    {"6.1", "double integrator, uniform: instance-based vs case-based", kDiIbUni, kDiCbUni, 3.680,
     0.000, ""},
    {"6.2", "pendulum, CMAC: uniform vs non-uniform", kPeCmacUni, kPeCmacNon, 8.079, 0.000, ""},
    {"6.2", "pendulum, case-based: uniform vs non-uniform", kPeCbNon, kPeCbUni, -0.945, 0.349,
     "sign convention differs: the printed negative t0 is (non-uniform - uniform), whereas the "
     "other three uniform-vs-non-uniform tests print (uniform - non-uniform); with that order "
     "this one would read +0.945"},
}};

std::vector<PaperClaim> make_claims() {
  using K = ClaimKind;
  const auto s = [](std::string_view v) { return std::string(v); };
  std::vector<PaperClaim> c;

  // Section 6, opening paragraphs.
  c.push_back({"6", "All the agents were able to control the double integrator", K::kAllInBoundsAtReportTrial,
               {s(kDiCmacUni), s(kDiCmacNon), s(kDiIbUni), s(kDiIbNon), s(kDiCbUni), s(kDiCbNon)}, {},
               std::nullopt, "all six: 200 steps, sd 0 at trial 50 (Table 6)"});
  c.push_back({"6", "In both problems the case-based agent performed best (lowest cumulative cost)",
               K::kLowestCost, {s(kDiCbUni), s(kDiCbNon)},
               {s(kDiCmacUni), s(kDiCmacNon), s(kDiIbUni), s(kDiIbNon)}, std::nullopt,
               "case-based best; but the paper's own Table 6 has instance-based non-uniform lowest "
               "(2.3660 < 2.4462)"});
  c.push_back({"6", "In both problems the case-based agent performed best (lowest cumulative cost)",
               K::kLowestCost, {s(kPeCbUni), s(kPeCbNon)},
               {s(kPeCmacUni), s(kPeCmacNon), s(kPeIbUni), s(kPeIbNon)}, std::nullopt,
               "case-based non-uniform lowest, 93.0292 (Table 7)"});

  // Section 6.1, CMAC.
  c.push_back({"6.1", "Non-uniform CMAC stabilised at approximately trial 17", K::kStabilisation,
               {s(kDiCmacNon)}, {}, 17, "trial 17"});
  c.push_back({"6.1", "Uniform CMAC stabilised at approximately trial 22", K::kStabilisation,
               {s(kDiCmacUni)}, {}, 22, "trial 22"});
  c.push_back({"6.1", "Non-uniform CMAC stabilised faster than uniform CMAC", K::kEarlierStabilisation,
               {s(kDiCmacNon)}, {s(kDiCmacUni)}, std::nullopt, "17 < 22"});
  c.push_back({"6.1", "Non-uniform CMAC first stayed in bounds for the whole trial at trial 17",
               K::kFirstAllInBounds, {s(kDiCmacNon)}, {}, 17, "trial 17"});
  c.push_back({"6.1", "Uniform CMAC first stayed in bounds for the whole trial at trial 22",
               K::kFirstAllInBounds, {s(kDiCmacUni)}, {}, 22, "trial 22"});
  c.push_back({"6.1", "Non-uniform CMAC stayed in bounds earlier than uniform CMAC", K::kEarlierAllInBounds,
               {s(kDiCmacNon)}, {s(kDiCmacUni)}, std::nullopt, "17 < 22"});
  c.push_back({"6.1", "Non-uniform CMAC more consistent (smaller variance) at trial 50", K::kSmallerVariance,
               {s(kDiCmacNon)}, {s(kDiCmacUni)}, std::nullopt,
               "sigma-hat 0.0909 vs 0.1485 (the tables' se column)"});

  // Section 6.1, instance-based.
  c.push_back({"6.1", "Non-uniform instance-based stabilised around trial 26", K::kStabilisation,
               {s(kDiIbNon)}, {}, 26, "trial 26"});
  c.push_back({"6.1", "Uniform instance-based stabilised around trial 43", K::kStabilisation,
               {s(kDiIbUni)}, {}, 43, "trial 43"});
  c.push_back({"6.1", "Non-uniform instance-based stabilised faster than uniform", K::kEarlierStabilisation,
               {s(kDiIbNon)}, {s(kDiIbUni)}, std::nullopt, "26 < 43"});
  c.push_back({"6.1", "Non-uniform instance-based learned to stay in bounds at trial 21",
               K::kFirstAllInBounds, {s(kDiIbNon)}, {}, 21, "trial 21"});
  c.push_back({"6.1", "Uniform instance-based learned to stay in bounds at trial 26", K::kFirstAllInBounds,
               {s(kDiIbUni)}, {}, 26, "trial 26"});
  c.push_back({"6.1", "Non-uniform instance-based stayed in bounds earlier than uniform",
               K::kEarlierAllInBounds, {s(kDiIbNon)}, {s(kDiIbUni)}, std::nullopt, "21 < 26"});
  c.push_back({"6.1", "Non-uniform instance-based more consistent (smaller variance) at trial 50",
               K::kSmallerVariance, {s(kDiIbNon)}, {s(kDiIbUni)}, std::nullopt,
               "sigma-hat 0.0944 vs 0.2375 (the tables' se column)"});

  // Section 6.1, case-based.
  c.push_back({"6.1", "Uniform case-based stabilised around trial 16", K::kStabilisation, {s(kDiCbUni)}, {},
               16, "trial 16"});
  c.push_back({"6.1", "Non-uniform case-based stabilised around trial 16", K::kStabilisation,
               {s(kDiCbNon)}, {}, 16, "trial 16"});
  c.push_back({"6.1", "Uniform case-based learned to stay in bounds at trial 11", K::kFirstAllInBounds,
               {s(kDiCbUni)}, {}, 11, "trial 11"});
  c.push_back({"6.1", "Non-uniform case-based learned to stay in bounds at trial 11", K::kFirstAllInBounds,
               {s(kDiCbNon)}, {}, 11, "trial 11"});
  c.push_back({"6.1", "Case-based: variance of uniform and non-uniform about the same", K::kSimilarVariance,
               {s(kDiCbNon)}, {s(kDiCbUni)}, std::nullopt,
               "sigma-hat 0.1491 vs 0.1854 (the tables' se column)"});
  c.push_back({"6.1",
               "Both case-based versions improve on both CMAC versions and the uniform instance-based",
               K::kLowerCost, {s(kDiCbUni), s(kDiCbNon)}, {s(kDiCmacUni), s(kDiCmacNon), s(kDiIbUni)},
               std::nullopt, "2.4462, 2.5178 < 3.0870, 3.5100, 3.5552 (Table 6)"});

  // Section 6.2, CMAC.
  c.push_back({"6.2", "Non-uniform CMAC stabilised at approximately trial 41", K::kStabilisation,
               {s(kPeCmacNon)}, {}, 41, "trial 41"});
  c.push_back({"6.2", "Uniform CMAC stabilised at approximately trial 52", K::kStabilisation,
               {s(kPeCmacUni)}, {}, 52, "trial 52"});
  c.push_back({"6.2", "Non-uniform CMAC stabilised faster than uniform CMAC", K::kEarlierStabilisation,
               {s(kPeCmacNon)}, {s(kPeCmacUni)}, std::nullopt, "41 < 52"});
  c.push_back({"6.2", "Non-uniform CMAC: all 36 replications first in bounds for the whole trial at trial 35",
               K::kFirstAllInBounds, {s(kPeCmacNon)}, {}, 35, "trial 35"});
  c.push_back({"6.2", "Uniform CMAC: all 36 replications first in bounds for the whole trial at trial 50",
               K::kFirstAllInBounds, {s(kPeCmacUni)}, {}, 50, "trial 50"});
  c.push_back({"6.2", "Non-uniform CMAC stayed in bounds earlier than uniform CMAC", K::kEarlierAllInBounds,
               {s(kPeCmacNon)}, {s(kPeCmacUni)}, std::nullopt, "35 < 50"});
  c.push_back({"6.2", "CMAC: similar consistency of uniform and non-uniform at trial 100", K::kSimilarVariance,
               {s(kPeCmacNon)}, {s(kPeCmacUni)}, std::nullopt,
               "sigma-hat 6.3807 vs 7.3259 (the tables' se column)"});

  // Section 6.2, case-based.
  c.push_back({"6.2", "Uniform case-based takes around 60 trials to stabilise", K::kStabilisation,
               {s(kPeCbUni)}, {}, 60, "trial 60"});
  c.push_back({"6.2", "Non-uniform case-based takes around 60 trials to stabilise", K::kStabilisation,
               {s(kPeCbNon)}, {}, 60, "trial 60"});
  c.push_back({"6.2", "Uniform case-based takes around 35 trials to learn to stay in bounds",
               K::kFirstAllInBounds, {s(kPeCbUni)}, {}, 35, "trial 35"});
  c.push_back({"6.2", "Non-uniform case-based takes around 35 trials to learn to stay in bounds",
               K::kFirstAllInBounds, {s(kPeCbNon)}, {}, 35, "trial 35"});
  c.push_back({"6.2", "Case-based: non-uniform has smaller variance than uniform at trial 100",
               K::kSmallerVariance, {s(kPeCbNon)}, {s(kPeCbUni)}, std::nullopt,
               "sigma-hat 4.7070 vs 9.1446 (the tables' se column)"});
  c.push_back({"6.2", "Uniform case-based stays in bounds across all 36 replications after trial 37",
               K::kAllInBoundsAfter, {s(kPeCbUni)}, {}, 37, "after trial 37"});
  c.push_back({"6.2", "Non-uniform case-based has replications with fewer than 200 steps after trial 37",
               K::kNotAllInBoundsAfter, {s(kPeCbNon)}, {}, 37, "after trial 37"});
  c.push_back({"6.2",
               "Non-uniform CMAC and both case-based agents: cost around 100, uniform CMAC around 175",
               K::kLowerCost, {s(kPeCmacNon), s(kPeCbUni), s(kPeCbNon)}, {s(kPeCmacUni)}, std::nullopt,
               "97.3036, 102.7438, 93.0292 < 175.7926 (Table 7)"});
  c.push_back({"6", "The instance-based agent did not learn to keep the pendulum balanced",
               K::kLowerCost, {s(kPeCmacNon), s(kPeCbUni), s(kPeCbNon)}, {s(kPeIbUni), s(kPeIbNon)},
               std::nullopt, "N/A in Table 7"});
  return c;
}

}  // namespace

std::optional<PaperCell> paper_cell(std::string_view configuration_id) {
  for (const auto& table : {paper_table6(), paper_table7()}) {
    for (const PaperTableRow& row : table) {
      if (row.id == configuration_id) return row.cell;
    }
  }
  return std::nullopt;
}

std::span<const PaperTableRow> paper_table6() { return kTable6; }
std::span<const PaperTableRow> paper_table7() { return kTable7; }
std::span<const PaperTTest> paper_t_tests() { return kTTests; }

std::span<const PaperClaim> paper_claims() {
  static const std::vector<PaperClaim> claims = make_claims();
  return claims;
}

}  // namespace rli::report
