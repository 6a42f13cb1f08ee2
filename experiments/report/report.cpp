#include "experiments/report/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "experiments/report/figures.h"
#include "experiments/report/format.h"
#include "experiments/report/paper_values.h"
#include "experiments/report/results.h"
#include "experiments/report/statistics.h"
#include "experiments/report/trajectory_figure.h"

namespace rli::report {
namespace {

namespace fs = std::filesystem;

std::string table_row(std::initializer_list<std::string> cells) {
  std::string row = "|";
  for (const std::string& cell : cells) row += " " + cell + " |";
  return row + "\n";
}

std::string table_rule(int columns) {
  std::string rule = "|";
  for (int i = 0; i < columns; ++i) rule += "---|";
  return rule + "\n";
}

std::string mean_se(double mean, double se, int decimals) {
  return fixed(mean, decimals) + " (" + fixed(se, decimals) + ")";
}

// P-values: four decimals, or two significant digits below 0.001.
std::string p_text(double p) {
  if (p >= 0.001 || p == 0.0 || !std::isfinite(p)) return fixed(p, 4);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1e", p);
  return buffer;
}

// "[low, high]". (Appending rather than `"[" + std::string` avoids a GCC 12
// -Wrestrict false positive at -O3.)
std::string interval(const std::string& low, const std::string& high) {
  std::string text;
  text.reserve(low.size() + high.size() + 4);
  text.append("[").append(low).append(", ").append(high).append("]");
  return text;
}

// Rounds to three decimals the way the paper prints t0 and P.
long thousandths(double x) { return std::lround(x * 1000.0); }

std::string conclusion(const WelchResult& r, double alpha) {
  if (!(r.p_value < alpha)) return "not significant";
  return r.t0 > 0 ? "significant, X1 > X2" : "significant, X1 < X2";
}

std::string conclusion_from_printed(double t0, double p, double alpha) {
  return conclusion(WelchResult{.t0 = t0, .nu = 0.0, .p_value = p}, alpha);
}

// Relative gap between summary.json's and the CSV's mean cost that counts as a
// mismatch (the CSV may print costs with only 6 significant digits, and the
// summary leaves diverged replications out).
constexpr double kMeanMismatch = 1e-4;

struct Context {
  const RunResults& run;
  const AnalysisMap& analyses;
  const ReportOptions& options;
  std::vector<std::string> warnings;
};

void collect_warnings(Context& ctx) {
  for (const ConfigurationResult& c : ctx.run.configurations) {
    const CurveAnalysis& a = ctx.analyses.at(c.id);
    if (a.replications != static_cast<std::size_t>(c.replications)) {
      ctx.warnings.push_back(c.id + ": summary says " + std::to_string(c.replications) +
                             " replications, the CSV has " + std::to_string(a.replications));
    }
    if (c.first_all_in_bounds_trial != a.first_all_in_bounds) {
      ctx.warnings.push_back(c.id + ": the runner's first_all_in_bounds_trial (" +
                             trial_or(c.first_all_in_bounds_trial, "null") + ") differs from the CSV's (" +
                             trial_or(a.first_all_in_bounds, "null") + "); the report uses the CSV's");
    }
    const TrialPoint* p = a.at_report_trial();
    if (p == nullptr) {
      ctx.warnings.push_back(c.id + ": the CSV has no rows for report trial " + std::to_string(c.report_trial));
    } else if (std::abs(p->cost.mean - c.cost.mean) > kMeanMismatch * std::max(1.0, std::abs(c.cost.mean))) {
      ctx.warnings.push_back(c.id + ": mean cost at trial " + std::to_string(c.report_trial) + " is " +
                             fixed(c.cost.mean, 6) + " in summary.json but " + fixed(p->cost.mean, 6) +
                             " in the CSV");
    }
    if (c.cost_sample_size() != static_cast<std::size_t>(c.replications)) {
      ctx.warnings.push_back(c.id + ": report-trial statistics use " + std::to_string(c.cost_sample_size()) +
                             " of " + std::to_string(c.replications) + " replications");
    }
    if (c.diverged_replications && *c.diverged_replications > 0) {
      ctx.warnings.push_back(c.id + ": " + std::to_string(*c.diverged_replications) + " diverged replications");
    }
    const int paper_trial = c.environment == "pendulum" ? kPaperReportTrialPendulum
                                                        : kPaperReportTrialDoubleIntegrator;
    if (c.approximator != "lqr" && c.approximator != "optimal" && c.report_trial != paper_trial) {
      ctx.warnings.push_back(c.id + ": reported at trial " + std::to_string(c.report_trial) +
                             ", the paper at trial " + std::to_string(paper_trial));
    }
  }
}

void write_metadata(std::ostream& out, const Context& ctx) {
  const RunResults& run = ctx.run;
  out << "# Reproduction report: Santamaria, Sutton & Ram (1997)\n\n"
      << "Experiments with reinforcement learning in problems with continuous state and action spaces. "
      << "Generated by `make_report` from `summary.json` and the per-trial CSVs in this folder. "
      << "Every number labelled **paper** is copied from the paper; everything else is from this run.\n\n"
      << "## Run\n\n"
      << table_row({"item", "value"}) << table_rule(2)
      << table_row({"base seed", run.seed})
      << table_row({"replications", std::to_string(run.replications)})
      << table_row({"wall time (s)", fixed(run.wall_seconds, 1)})
      << table_row({"commit", run.commit.value_or("(not recorded)")})
      << table_row({"date", run.date.value_or("(not recorded)")})
      << table_row({"machine", run.machine.value_or("(not recorded)")})
      << table_row({"configurations", std::to_string(run.configurations.size())}) << "\n";

  out << "### Configurations\n\n"
      << table_row({"configuration", "replications", "trials", "report trial", "max steps",
                    "first trial all in bounds (ours)", "stabilisation trial (ours)",
                    "stabilisation trial, median rule (ours)",
                    "last trial with a replication out of bounds (ours)", "wall time (s)",
                    "diverged replications"})
      << table_rule(11);
  for (const ConfigurationResult& c : run.configurations) {
    const CurveAnalysis& a = ctx.analyses.at(c.id);
    out << table_row({"`" + c.id + "`", std::to_string(a.replications), std::to_string(c.trials),
                      std::to_string(c.report_trial), std::to_string(c.max_steps),
                      trial_or(a.first_all_in_bounds), trial_or(a.stabilisation),
                      trial_or(a.stabilisation_median), trial_or(a.last_not_all_in_bounds, "none"), fixed(c.wall_seconds, 1),
                      c.diverged_replications ? std::to_string(*c.diverged_replications) : "(not recorded)"});
  }
  out << "\n";
  if (!ctx.warnings.empty()) {
    out << "### Consistency warnings\n\n";
    for (const std::string& w : ctx.warnings) out << "- " << w << "\n";
    out << "\n";
  }
}

void write_results_table(std::ostream& out, const Context& ctx, const char* title, const char* environment,
                         int paper_trial, std::span<const PaperTableRow> paper_rows) {
  out << "## " << title << "\n\n"
      << table_row({"configuration", "paper cost mean (se)", "ours cost mean (se)", "ours cost sd",
                    "paper steps mean", "ours steps mean (se)", "ours steps sd",
                    "abs(ours - paper) / combined se", "ours / optimal"})
      << table_rule(9);
  std::vector<std::string> listed;
  const auto row_for = [&](const std::string& id, const std::optional<PaperCell>& paper, bool in_paper) {
    listed.push_back(id);
    const std::string paper_cost =
        !in_paper ? "(not in paper)" : paper ? mean_se(paper->cost_mean, paper->cost_se, 4) : "N/A";
    const std::string paper_steps = !in_paper ? "(not in paper)" : paper ? fixed(paper->steps_mean, 0) : "N/A";
    const ConfigurationResult* ours = ctx.run.find(id);
    if (ours == nullptr) {
      out << table_row({configuration_label(id), paper_cost, "(not run)", "", paper_steps, "", "", "", ""});
      return;
    }
    std::string distance = "";
    if (paper && paper->cost_se > 0.0) {
      distance = fixed(combined_se_distance(ours->cost.mean, ours->cost.se, paper->cost_mean, paper->cost_se), 2);
    } else if (paper) {
      // The optimal controller: no spread in the paper, so report the gap itself.
      distance = "(paper se 0; abs. difference " + fixed(std::abs(ours->cost.mean - paper->cost_mean), 4) + ")";
    }
    const std::string ratio = ours->approximator == "optimal"  ? "1 (the optimum)"
                              : ours->cost_ratio_to_optimal ? fixed(*ours->cost_ratio_to_optimal, 3)
                                                            : "";
    out << table_row({configuration_label(id), paper_cost, mean_se(ours->cost.mean, ours->cost.se, 4),
                      fixed(ours->cost.sd, 4), paper_steps, mean_se(ours->steps.mean, ours->steps.se, 2),
                      fixed(ours->steps.sd, 2), distance, ratio});
  };
  // Our dynamic-programming optimum follows the paper's optimal row (Table 6)
  // or opens the table (Table 7, which has none).
  const std::string optimal = std::string(environment) + "/optimal";
  const bool has_optimal = ctx.run.find(optimal) != nullptr;
  if (has_optimal && (paper_rows.empty() || paper_rows.front().id.find("/lqr") == std::string_view::npos))
    row_for(optimal, std::nullopt, /*in_paper=*/false);
  for (const PaperTableRow& row : paper_rows) {
    row_for(std::string(row.id), row.cell, /*in_paper=*/true);
    if (has_optimal && row.id.find("/lqr") != std::string_view::npos) row_for(optimal, std::nullopt, false);
  }
  for (const ConfigurationResult& c : ctx.run.configurations) {
    if (c.environment != environment) continue;
    if (std::find(listed.begin(), listed.end(), c.id) != listed.end()) continue;
    row_for(c.id, std::nullopt, /*in_paper=*/false);
  }
  out << "\n";
  // Say so when our learners were summarised at another trial than the paper's.
  std::vector<int> other_trials;
  for (const ConfigurationResult& c : ctx.run.configurations) {
    if (c.environment != environment || c.approximator == "lqr" || c.approximator == "optimal" ||
        c.report_trial == paper_trial)
      continue;
    if (std::find(other_trials.begin(), other_trials.end(), c.report_trial) == other_trials.end()) {
      other_trials.push_back(c.report_trial);
    }
  }
  if (!other_trials.empty()) {
    std::string trials;
    for (const int t : other_trials) trials += (trials.empty() ? "" : ", ") + std::to_string(t);
    out << "**Note:** our values are at trial " << trials << ", the paper's at trial " << paper_trial
        << ", so the two are not directly comparable.\n\n";
  }
}

void write_se_note(std::ostream& out) {
  out << "The paper's Tables 6 and 7 label their second column \"std. dev.\", but it is the **standard "
         "error of the mean**: only with that reading do the tables reproduce the t statistics printed in "
         "section 6, e.g. (3.5100 - 3.0870) / sqrt(0.1485^2 + 0.0909^2) = 2.429 = the printed t0 for CMAC "
         "uniform vs non-uniform. The paper's error bars (\"standard deviations of the mean\") are the same "
         "quantity. We print the paper's column as **paper se**, and give our plain standard deviation "
         "(divisor n - 1) and our standard error (sd / sqrt(n)) separately. The last column is "
         "abs(ours - paper) / sqrt(se_ours^2 + se_paper^2).\n\n";
}

void write_paper_tests(std::ostream& out) {
  out << "### Recomputed from the paper's own table values\n\n"
      << "Footnote 12's statistic and degrees of freedom applied to the **paper**'s Table 6/7 means and "
         "standard errors (n = 36 each). The rounding ranges are the extreme t0 and P over all inputs that "
         "round to the printed four-decimal table values (each mean and se within +-0.00005); a printed "
         "statistic computed from the unrounded data must lie inside them.\n\n"
      << table_row({"#", "section", "comparison (t0 sign: X1 - X2)", "X1", "X2", "paper t0", "paper P",
                    "recomputed t0", "recomputed nu", "recomputed P", "t0 range (input rounding)",
                    "P range (input rounding)", "reproduced"})
      << table_rule(13);
  int index = 0;
  std::vector<std::string> notes;
  for (const PaperTTest& test : paper_t_tests()) {
    ++index;
    const PaperCell a = paper_cell(test.first_id).value();
    const PaperCell b = paper_cell(test.second_id).value();
    const MeanSe x{.mean = a.cost_mean, .se = a.cost_se, .n = kPaperReplications};
    const MeanSe y{.mean = b.cost_mean, .se = b.cost_se, .n = kPaperReplications};
    const WelchResult r = welch_test(x, y);
    const WelchRange range = welch_rounding_range(x, y, kPaperTableHalfUnit);
    const bool exact = thousandths(r.t0) == thousandths(test.t0) && thousandths(r.p_value) == thousandths(test.p_value);
    const bool t_inside = range.t0_max >= test.t0 - 0.0005 && range.t0_min <= test.t0 + 0.0005;
    const bool p_inside = range.p_max >= test.p_value - 0.0005 && range.p_min <= test.p_value + 0.0005;
    const std::string reproduced = exact                    ? "yes, to 3 decimals"
                                   : (t_inside && p_inside) ? "within the rounding of the table's inputs"
                                                            : "NO";
    out << table_row({std::to_string(index), std::string(test.section), std::string(test.description),
                      approximator_label(test.first_id), approximator_label(test.second_id),
                      fixed(test.t0, 3), fixed(test.p_value, 3), fixed(r.t0, 4), fixed(r.nu, 2),
                      p_text(r.p_value), interval(fixed(range.t0_min, 4), fixed(range.t0_max, 4)),
                      interval(p_text(range.p_min), p_text(range.p_max)), reproduced});
    if (!test.note.empty()) notes.push_back("Test " + std::to_string(index) + ": " + std::string(test.note) + ".");
  }
  out << "\n";
  for (const std::string& n : notes) out << n << "\n\n";
}

void write_our_tests(std::ostream& out, const Context& ctx) {
  const double alpha = ctx.options.significance_level;
  out << "### Recomputed on our data\n\n"
      << "The same nine comparisons on our cumulative cost at the report trial (our mean, plain sd and n "
         "from `summary.json`, footnote 12's formula). A conclusion is \"significant\" when P < "
      << fixed(alpha, 2) << "; the paper's conclusion is read from its printed t0 and P the same way.\n\n"
      << table_row({"#", "comparison (X1 - X2)", "ours X1 mean (sd, n)", "ours X2 mean (sd, n)", "ours t0",
                    "ours nu", "ours P", "paper t0 (P)", "paper conclusion", "our conclusion", "agree"})
      << table_rule(11);
  int index = 0;
  for (const PaperTTest& test : paper_t_tests()) {
    ++index;
    const ConfigurationResult* a = ctx.run.find(std::string(test.first_id));
    const ConfigurationResult* b = ctx.run.find(std::string(test.second_id));
    const std::string paper_text = fixed(test.t0, 3) + " (" + fixed(test.p_value, 3) + ")";
    const std::string paper_conclusion = conclusion_from_printed(test.t0, test.p_value, alpha);
    const auto testable = [](const ConfigurationResult* c) {
      return c != nullptr && c->cost_sample_size() >= 2 && std::isfinite(c->cost.sd) && c->cost.sd >= 0.0;
    };
    if (!testable(a) || !testable(b)) {
      const std::string why = (a == nullptr || b == nullptr) ? "(not run)" : "(no sd: fewer than 2 replications)";
      out << table_row({std::to_string(index), std::string(test.description), a ? "" : why, b ? "" : why, "", "",
                        "", paper_text, paper_conclusion, why, "not evaluated"});
      continue;
    }
    const MeanSd x{.mean = a->cost.mean, .sd = a->cost.sd, .n = a->cost_sample_size()};
    const MeanSd y{.mean = b->cost.mean, .sd = b->cost.sd, .n = b->cost_sample_size()};
    const WelchResult r = welch_test(x, y);
    const std::string ours_conclusion = conclusion(r, alpha);
    const auto describe = [](const MeanSd& s) {
      return fixed(s.mean, 4) + " (" + fixed(s.sd, 4) + ", " + std::to_string(s.n) + ")";
    };
    out << table_row({std::to_string(index), std::string(test.description), describe(x), describe(y),
                      fixed(r.t0, 3), fixed(r.nu, 2), p_text(r.p_value), paper_text, paper_conclusion,
                      ours_conclusion, ours_conclusion == paper_conclusion ? "yes" : "no"});
  }
  out << "\n";
}

void write_claims(std::ostream& out, const Context& ctx) {
  const ReportOptions& o = ctx.options;
  out << "## Section 6's statements\n\n"
      << "How our figures are obtained (all from the per-trial CSVs unless stated):\n\n"
      << "- **First trial all in bounds**: the first trial in which every replication has `in_bounds = 1`, "
         "i.e. stayed in bounds for the whole trial, counted from the first trial in which some replication "
         "failed (before it the pendulum merely hangs near the bottom; trial 1 if none ever failed). The paper's double-integrator text says \"the first "
         "time the agent was able to stay in-bounds for the whole trial\", its pendulum text adds \"across "
         "the 36 replications\"; we read both as all replications.\n"
      << "- **Stabilisation trial** (the paper gives no rule; this is ours): let m_t be the mean cost "
         "across replications at trial t and F the average of m_t over the last "
      << o.stabilisation.window << " trials. The stabilisation trial is the first trial s such that "
      << "abs(m_t - F) <= " << fixed(100.0 * o.stabilisation.tolerance, 0)
      << "% of F for every t >= s (\"never\" if the last trial itself is outside that band). "
         "One replication failing late (a cost spike of the failure penalty in the mean) resets it, so the "
         "configurations table also gives the same rule applied to the median cost across replications "
         "(\"median rule\"), which a single replication cannot move; the claims below use the mean rule.\n"
      << "- **\"Approximately trial k\"**: our trial matches if within +-"
      << fixed(100.0 * o.claims.trial_tolerance_fraction, 0)
      << "% of the configuration's number of trials (+-5 of 50, +-10 of 100).\n"
      << "- **\"Faster\" / \"earlier\"**: our trial for the first configuration is strictly smaller "
         "(\"never\" counts as later than any trial).\n"
      << "- **In bounds after trial k**: the last trial in which some replication went out of bounds is "
         "<= k (for the negative statement: > k).\n"
      << "- **Consistency (variance)**: two-sided F test of our cost variances at the report trial, "
         "significant at P < "
      << fixed(o.claims.significance_level, 2)
      << " (the paper states these without a test; its sigma-hat values are its se column).\n"
      << "- **Lower / lowest cost**: ordering of our mean costs at the report trial (significance is in "
         "the t-test tables above). \"Lowest\" compares the learners of that environment that were run.\n"
      << "- **Instance-based fails on the pendulum** (Table 7 N/A): operationalised as both instance-based "
         "pendulum agents having a higher mean cost at trial 100 than non-uniform CMAC and both case-based "
         "agents.\n\n";
  out << table_row({"section", "statement (paper, paraphrased)", "paper", "ours", "verdict"}) << table_rule(5);
  int confirmed = 0;
  int rejected = 0;
  int skipped = 0;
  for (const PaperClaim& claim : paper_claims()) {
    const ClaimCheck check = check_claim(claim, ctx.analyses, o.claims);
    if (check.verdict == Verdict::kConfirmed) ++confirmed;
    if (check.verdict == Verdict::kNotConfirmed) ++rejected;
    if (check.verdict == Verdict::kNotEvaluated) ++skipped;
    std::string verdict = to_string(check.verdict);
    if (check.verdict != Verdict::kNotEvaluated) verdict = "**" + verdict + "**";
    out << table_row({claim.section, claim.statement, claim.paper_figure, check.ours, verdict});
  }
  out << "\n" << confirmed << " confirmed, " << rejected << " not confirmed, " << skipped
      << " not evaluated (configuration not run).\n\n";
}

void write_figure_section(std::ostream& out, const std::vector<FigureFile>& figures) {
  out << "## Figures\n\n"
      << "Our learning curves in the layout of the paper's Figures 13, 14, 16 and 17: mean per trial across "
         "replications with +-1 standard-error bars; uniform left, non-uniform right; one row per "
         "approximator run. The dashed lines on the cost figures are our optima: LQR (double integrator) and "
         "dynamic programming with the agents' candidate actions (both tasks). "
         "Gnuplot scripts (`*.gp`) and data (`plot_data/`) are in this folder.\n\n";
  if (figures.empty()) out << "(no learning-curve configurations in this run)\n\n";
  for (const FigureFile& f : figures) {
    out << "### " << f.caption << "\n\n";
    if (f.rendered) {
      out << "![" << f.caption << "](" << f.name << ".png)\n\n"
          << "[SVG](" << f.name << ".svg), script `" << f.name << ".gp`\n\n";
    } else {
      out << "Not rendered (figures disabled); script `" << f.name << ".gp`.\n\n";
    }
  }
}

}  // namespace

void write_report(const fs::path& results_dir, const ReportOptions& options) {
  const RunResults run = load_results(results_dir);
  AnalysisMap analyses;
  for (const ConfigurationResult& c : run.configurations) {
    if (!analyses.emplace(c.id, analyse_curve(c, options.stabilisation)).second) {
      throw std::runtime_error((results_dir / "summary.json").string() + ": duplicate configuration id " + c.id);
    }
  }
  AnalysisMap learners;
  std::vector<ReferenceLine> references;
  for (const ConfigurationResult& c : run.configurations) {
    if (c.approximator == "lqr" && c.environment == "double_integrator")
      references.push_back({.environment = c.environment, .cost = c.cost.mean, .title = "LQR optimum (ours)"});
  }
  for (const ConfigurationResult& c : run.configurations) {
    if (c.approximator == "optimal")
      references.push_back(
          {.environment = c.environment, .cost = c.cost.mean, .title = "DP optimum (ours)"});
  }
  for (const auto& [id, a] : analyses) {
    if (a.result->approximator != "lqr" && a.result->approximator != "optimal") learners.emplace(id, a);
  }
  const FigureOptions figure_options{.gnuplot = options.gnuplot, .render = options.render_figures};
  std::vector<FigureFile> figures = write_figures(results_dir, learners, references, figure_options);
  for (const ConfigurationResult& c : run.configurations) {
    if (c.approximator != "optimal") continue;
    if (auto f = write_trajectory_figure(results_dir, c, figure_options)) figures.push_back(*f);
  }

  Context ctx{.run = run, .analyses = analyses, .options = options, .warnings = {}};
  collect_warnings(ctx);

  std::ostringstream out;
  write_metadata(out, ctx);
  write_se_note(out);
  write_results_table(out, ctx, "Table 6: double integrator at trial 50", "double_integrator",
                      kPaperReportTrialDoubleIntegrator, paper_table6());
  write_results_table(out, ctx, "Table 7: pendulum swing-up at trial 100", "pendulum", kPaperReportTrialPendulum,
                      paper_table7());
  out << "## Hypothesis tests of section 6 (footnote 12)\n\n"
      << "t0 = (X1 - X2) / sqrt(S1^2/n1 + S2^2/n2), nu = (S1^2/n1 + S2^2/n2)^2 / ((S1^2/n1)^2/(n1+1) + "
         "(S2^2/n2)^2/(n2+1)) - 2, two-sided P from Student's t with nu degrees of freedom. Each pair is "
         "ordered so that the paper's printed sign is reproduced.\n\n";
  write_paper_tests(out);
  write_our_tests(out, ctx);
  write_claims(out, ctx);
  write_figure_section(out, figures);

  const fs::path report_path = results_dir / "REPORT.md";
  std::ofstream file(report_path);
  if (!file) throw std::runtime_error("cannot write " + report_path.string());
  file << out.str();
  if (!file) throw std::runtime_error("error writing " + report_path.string());
}

}  // namespace rli::report
