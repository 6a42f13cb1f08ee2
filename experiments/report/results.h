// Reading an experiment run's results folder: summary.json and the per-trial
// CSVs it points to (formats written by the experiment runner).
//
// summary.json: {"replications", "seed", "wall_seconds", optional "commit",
// "date", "machine", "configurations": [{"id", "environment", "approximator",
// "skewing" (string or null), "replications", "trials", "report_trial",
// "max_steps", "cost": {"mean","sd","se"}, "steps": {"mean","sd","se"},
// "first_all_in_bounds_trial" (int or null), "paper" (object or null),
// "wall_seconds", "trials_csv", optional "diverged_replications",
// "cost_ratio_to_optimal", "trajectory_csv", "optimal"}, ...]}
//
// Per-trial CSV: optional leading '#' comment lines, then the header
// "replication,trial,steps,cost,cases,in_bounds", then one row per
// (replication, trial); replication 0-based, trial 1-based.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rli::report {

// Mean, plain standard deviation and standard error as written by the runner.
// sd and se are NaN when the JSON has null (a single replication), the mean
// when it has null (no replication to average); n is the
// number of replications behind the statistics when the runner records it
// (diverged replications are left out of it).
struct StatBlock {
  double mean = 0.0;
  double sd = 0.0;
  double se = 0.0;
  std::optional<std::size_t> n;
};

struct TrialRow {
  int replication = 0;  // 0-based
  int trial = 0;        // 1-based
  int steps = 0;        // decision steps in the trial
  double cost = 0.0;    // cumulative cost of the trial
  int cases = 0;        // memory size (memory-based approximators), else 0
  bool in_bounds = false;
};

struct ConfigurationResult {
  std::string id;           // e.g. "double_integrator/cmac/uniform"
  std::string environment;  // "double_integrator" | "pendulum"
  std::string approximator; // "lqr" | "optimal" | "cmac" | "instance_based" | "case_based"
  std::optional<std::string> skewing;  // "uniform" | "nonuniform"; none for lqr
  int replications = 0;
  int trials = 0;
  int report_trial = 0;
  int max_steps = 0;
  StatBlock cost;   // at report_trial, across replications
  StatBlock steps;  // at report_trial, across replications
  std::optional<int> first_all_in_bounds_trial;  // as computed by the runner
  double wall_seconds = 0.0;
  std::optional<int> diverged_replications;
  std::filesystem::path trials_csv;  // resolved against the results folder
  std::vector<TrialRow> rows;        // the CSV's contents
  // A learner's mean cost at the report trial over the optimum of its task
  // (optional key "cost_ratio_to_optimal"; null or absent: no optimum).
  std::optional<double> cost_ratio_to_optimal;
  // An optimal baseline ("approximator": "optimal"): its trajectory CSV
  // (optional key "trajectory_csv", resolved) and "optimal": {"dp_value", "grid"}.
  std::optional<std::filesystem::path> trajectory_csv;
  std::optional<double> dp_value;
  std::optional<std::string> optimal_grid;

  // Replications behind the report-trial cost statistics: cost.n if
  // recorded, else `replications`.
  std::size_t cost_sample_size() const;
};

struct RunResults {
  std::filesystem::path directory;
  int replications = 0;
  std::string seed;  // kept as printed in the JSON (may exceed 2^53)
  double wall_seconds = 0.0;
  std::optional<std::string> commit;
  std::optional<std::string> date;
  std::optional<std::string> machine;
  std::vector<ConfigurationResult> configurations;

  // The configuration with this id, or nullptr.
  const ConfigurationResult* find(const std::string& id) const;
};

// Reads results_dir/summary.json and every CSV it names. Throws
// std::runtime_error with a one-line message naming the file (and line or
// key) on a missing folder or file, malformed JSON, a missing or mistyped key,
// or a malformed CSV row.
RunResults load_results(const std::filesystem::path& results_dir);

// Parses one per-trial CSV (see the file comment). Throws std::runtime_error.
std::vector<TrialRow> read_trials_csv(const std::filesystem::path& csv);

}  // namespace rli::report
