#pragma once
// The figures of a sweep, rendered by gnuplot to PNG and SVG from data and
// script files kept in the results folder: for one axis, the mean cost at
// the report trial (+-1 standard error) against the swept values; for two, a
// heat map of it over the grid, each cell labelled; for more, one heat map of
// the first two axes per combination of the others (at most max_figures).

#include <filesystem>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "experiments/lib/sweep_grid.h"

namespace rli::sweep {

inline constexpr std::size_t max_figures = 24;

struct FigureRequest {
  std::vector<Axis> axes;
  nlohmann::json entries;  // summary.json's configurations, in grid order
  std::string title;       // first line of every figure's title
  bool render = true;      // false: data and scripts only
  std::string gnuplot = "gnuplot";
};

// Writes sweep_cost[_N].dat / .gp and, with render, .png / .svg; returns the
// figure names (without extension). Throws std::runtime_error when gnuplot
// fails (naming the script and its log).
std::vector<std::string> write_sweep_figures(const std::filesystem::path& dir, const FigureRequest& request);

// Removes every file a sweep's figures may have left in dir.
void remove_sweep_figures(const std::filesystem::path& dir);

}  // namespace rli::sweep
