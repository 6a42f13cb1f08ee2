// The optimal trajectory of a task, drawn like the paper's Figures 10-11
// for the double integrator: each state variable, the action and the
// cumulative cost against time, one panel each, from an optimal baseline's
// trajectory CSV (time,<state...>,<action>,cumulative_cost). Rendered by
// gnuplot to PNG and SVG; the script stays in the results folder.
#pragma once

#include <filesystem>
#include <optional>

#include "experiments/report/figures.h"
#include "experiments/report/results.h"

namespace rli::report {

// fig_optimal_<environment>: nullopt when the configuration has no trajectory
// CSV. Throws std::runtime_error on an unreadable CSV or a gnuplot failure.
std::optional<FigureFile> write_trajectory_figure(const std::filesystem::path& results_dir,
                                                  const ConfigurationResult& optimum, const FigureOptions& options);

}  // namespace rli::report
