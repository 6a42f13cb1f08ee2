#pragma once
// Result files of a run: the per-trial CSV (long format) and the JSON
// summary entry of a configuration, in the shape the report reads
// (doc/OUTPUTS.md).

#include <filesystem>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "experiments/lib/config.h"
#include "experiments/lib/runner.h"

namespace rli {

// "# key = value" lines with the effective configuration, then
// replication,trial,steps,cost,cases,in_bounds (replication 0-based, trial 1-based).
void write_trials_csv(const std::filesystem::path& path, const ExperimentConfig& c, const RunResult& run);

// One element of summary.json's "configurations"; trials_csv is stored as given.
nlohmann::json summary_entry(const ExperimentConfig& c, const RunResult& run, const std::string& trials_csv);

// {"replications", "seed", "wall_seconds", "commit", "date", "machine", "configurations": [...]}
nlohmann::json summary_document(int replications, std::uint64_t seed, double wall_seconds,
                                const nlohmann::json& configurations);

// The statistics of a summary entry that are not finite ("cost.mean", ...):
// a mean over at least one replication, an sd or se over at least two.
// summary.json would hold them as null, so a run that has any fails.
std::vector<std::string> non_finite_figures(const nlohmann::json& entry);

void write_json(const std::filesystem::path& path, const nlohmann::json& document);

// The trial reported for c (report_trial, or the last when 0).
int reported_trial(const ExperimentConfig& c);

}  // namespace rli
