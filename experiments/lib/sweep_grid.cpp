#include "experiments/lib/sweep_grid.h"

#include <algorithm>

#include "experiments/lib/cli.h"
#include "experiments/lib/text.h"

namespace rli::sweep {

Axis parse_axis(const std::string& argument) {
  const std::string accepted = "; accepted: KEY=V1,V2,... (values separated by '|' when they hold commas)";
  const auto equals = argument.find('=');
  if (equals == std::string::npos)
    throw cli::UsageError("--grid " + argument + ": no '='" + accepted);
  Axis axis;
  const auto key = text::split(argument.substr(0, equals), '=');  // one item, trimmed
  axis.key = key.empty() ? "" : key.front();
  if (axis.key.rfind("--", 0) == 0) axis.key.erase(0, 2);  // --grid --sarsa.alpha=... means the same
  if (axis.key.empty()) throw cli::UsageError("--grid " + argument + ": no option name before '='" + accepted);
  const std::string list = argument.substr(equals + 1);
  const char separator = list.find('|') != std::string::npos ? '|' : ',';
  for (const auto& value : text::split(list, separator)) {
    if (value.empty()) throw cli::UsageError("--grid " + argument + ": an empty value" + accepted);
    if (std::find(axis.values.begin(), axis.values.end(), value) != axis.values.end())
      throw cli::UsageError("--grid " + argument + ": the value '" + value + "' appears twice" + accepted +
                            ", each value once");
    axis.values.push_back(value);
  }
  if (axis.values.empty()) throw cli::UsageError("--grid " + argument + ": no values after '='" + accepted);
  return axis;
}

std::size_t grid_size(const std::vector<Axis>& axes) {
  std::size_t n = 1;
  for (const auto& a : axes) {
    if (a.values.empty()) throw cli::UsageError("--grid " + a.key + ": no values");
    if (n > max_configurations / a.values.size())
      throw cli::UsageError("--grid: the grid holds more than " + std::to_string(max_configurations) +
                            " configurations; accepted: at most " + std::to_string(max_configurations));
    n *= a.values.size();
  }
  return n;
}

std::vector<std::vector<std::size_t>> expand_grid(const std::vector<Axis>& axes) {
  const std::size_t n = grid_size(axes);
  std::vector<std::vector<std::size_t>> points;
  points.reserve(n);
  std::vector<std::size_t> index(axes.size(), 0);
  for (std::size_t k = 0; k < n; ++k) {
    points.push_back(index);
    // Odometer: the last axis turns fastest.
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++index[a] < axes[a].values.size()) break;
      index[a] = 0;
    }
  }
  return points;
}

std::vector<Job> expand_jobs(std::size_t configurations, int replications) {
  std::vector<Job> jobs;
  if (replications <= 0) return jobs;
  jobs.reserve(configurations * static_cast<std::size_t>(replications));
  for (std::size_t k = 0; k < configurations; ++k)
    for (int r = 0; r < replications; ++r) jobs.push_back({static_cast<int>(k), r});
  return jobs;
}

}  // namespace rli::sweep
