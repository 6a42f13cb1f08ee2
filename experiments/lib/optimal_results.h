#pragma once
// The result files of an optimal baseline (optimal_baseline.h) in the shapes
// of a learning run's: the per-trial CSV (one replication, one trial), the
// summary.json entry ("approximator": "optimal", id "<environment>/optimal",
// the grid and the action set in its config) and the trajectory CSV; and the
// cost ratio of every learning configuration to the optimum of its task.

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <nlohmann/json.hpp>

#include "experiments/lib/optimal_baseline.h"

namespace rli {

// "<environment>/optimal".
std::string optimal_id(const std::string& environment);

// time,<state names>,<action name>,cumulative_cost; the final state's row has no action.
void write_trajectory_csv(std::ostream& out, const OptimalResult& r);

// The optimum's configuration record: its environment's settings and
// max_steps (from the task's config), "optimal.grid" (N0xN1) and
// "optimal.action_levels" / "optimal.action_placement".
std::map<std::string, std::string> optimal_config(const OptimalTask& task);

// "# key = value" lines of optimal_config, then the header and the row of the one simulated trial.
void write_optimal_trials_csv(const std::filesystem::path& path, const OptimalTask& task, const OptimalResult& r);

// The summary.json entry: the keys of a learning configuration's (results_io.h),
// cost.mean the simulated cost (sd and se 0: the policy is deterministic),
// plus "trajectory_csv" and "optimal" (DP value at the start, grid, actions, timings).
nlohmann::json optimal_summary_entry(const OptimalTask& task, const OptimalResult& r, const std::string& trials_csv,
                                     const std::string& trajectory_csv);

// Sets "cost_ratio_to_optimal" on every learning entry (skewing not null):
// its cost.mean over the cost.mean of the optimal entry of the same task
// (environment settings, max_steps and action set equal), else null.
void add_cost_ratios(nlohmann::json& configurations);

}  // namespace rli
