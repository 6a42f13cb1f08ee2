// experiments/optimal: the optimal baseline of a task by finite-horizon
// dynamic programming (experiments/lib/optimal_baseline.h): the minimum
// cumulative cost of a trial from the paper's start state, with the one-step
// search's candidate actions or any finer set, on one or more grids (a
// refinement table), the greedy policy on the DP value simulated in the real
// environment. Prints one row per grid; writes the trajectory of the last
// (time, state, action, cumulative cost) as CSV, the data of a plot like
// the paper's Figures 10-11.

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "agents/candidate_actions.h"
#include "experiments/lib/cli.h"
#include "experiments/lib/factory.h"
#include "experiments/lib/optimal_baseline.h"
#include "experiments/lib/optimal_results.h"
#include "experiments/lib/output_file.h"
#include "rlinterface/format_number.h"

namespace po = boost::program_options;

namespace {

// "N" or "N0xN1", comma-separated.
std::vector<std::pair<int, int>> parse_grids(const std::string& text) {
  const std::string accepted = "; accepted: N or N0xN1 with 3 to 100000 nodes per variable, comma-separated";
  std::vector<std::pair<int, int>> grids;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    long a = 0, b = 0;
    std::size_t used = 0;
    try {
      a = std::stol(item, &used);
      if (used < item.size() && item[used] == 'x') {
        const std::string rest = item.substr(used + 1);
        std::size_t used_b = 0;
        b = std::stol(rest, &used_b);
        used = used_b == rest.size() ? item.size() : 0;
      } else {
        b = a;
      }
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || a < 3 || a > 100000 || b < 3 || b > 100000)
      throw rli::cli::UsageError("--grid: '" + item + "' is not accepted" + accepted);
    grids.emplace_back(static_cast<int>(a), static_cast<int>(b));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return grids;
}

}  // namespace

int main(int argc, char* argv[]) {
  return rli::cli::guarded_main("optimal", [&]() -> int {
    std::string environment = "pendulum", config, grids_text, placement, output;
    int levels = 0, max_steps = 0, threads = 1;
    double tolerance = 0.005;
    po::options_description options(
        "optimal: the minimum cumulative cost of a trial by finite-horizon dynamic programming on a state grid\n"
        "with bilinear interpolation; the greedy policy on the DP value (one-step lookahead) is simulated in\n"
        "the real environment and its cost is the reported optimum. Several grids give a refinement table.\n\n"
        "Usage: optimal [--environment NAME] [--grid LIST] [--action-levels N] [options]\n\nOptions");
    options.add_options()
        ("help,h", "print this help and exit")
        ("environment", po::value(&environment)->default_value(environment),
         "double_integrator or pendulum; picks the default --config")
        ("config", po::value(&config)->default_value(""),
         "INI file whose environment parameters, max_steps and one-step search (sarsa.action_levels, "
         "sarsa.action_placement) define the task; default experiments/configs/<environment>_cmac.ini")
        ("grid", po::value(&grids_text)->default_value(""),
         "grid nodes per state variable: N, N0xN1, or a comma-separated list of them for a refinement "
         "table (3 to 100000 each; a periodic angle has N cells around the circle); default 129x129, the one "
         "make run uses")
        ("action-levels", po::value(&levels)->default_value(0),
         "number of actions (1 to 100000); 0 = the config's sarsa.action_levels (the agents' candidates)")
        ("action-placement", po::value(&placement)->default_value(""),
         "midpoints or endpoints (agents/candidate_actions.h); empty = the config's sarsa.action_placement")
        ("max-steps", po::value(&max_steps)->default_value(0),
         "decision steps of the trial, the DP horizon (1 to 100000); 0 = the config's max_steps")
        ("threads", po::value(&threads)->default_value(threads),
         "worker threads (1 to 64; the results do not depend on it)")
        ("tolerance", po::value(&tolerance)->default_value(tolerance, "0.005"),
         "relative change between successive grids below which the table says converged (0 to 1)")
        ("output,o", po::value(&output)->default_value(""),
         "trajectory CSV of the last grid (time, state, action, cumulative_cost); '-' for none; "
         "default results/optimal_<environment>_trajectory.csv");
    po::variables_map vm;
    if (!rli::cli::parse_command_line(argc, argv, options, vm)) return 0;
    if (!rli::has_optimal_baseline(environment))
      throw rli::cli::UsageError("--environment = " + environment + " is not accepted; accepted: double_integrator, pendulum");
    rli::cli::require_range("--action-levels", levels, 0, 100000);
    rli::cli::require_range("--max-steps", max_steps, 0, 100000);
    rli::cli::require_range("--threads", threads, 1, 64);
    if (!(tolerance >= 0.0 && tolerance <= 1.0))
      throw rli::cli::UsageError("--tolerance = " + rli::format_number(tolerance) + " is out of range; accepted: [0, 1]");
    if (!placement.empty() && !rli::parse_action_placement(placement))
      throw rli::cli::UsageError("--action-placement = " + placement + " is not accepted; accepted: midpoints, endpoints");

    if (config.empty()) config = rli::config_dir() + "/" + environment + "_cmac.ini";
    rli::OptimalTask task;
    task.config = rli::config_from_file(config);
    if (!vm["config"].defaulted() && !vm["environment"].defaulted() && task.config.environment != environment)
      throw rli::cli::UsageError("--config " + config + " configures environment " + task.config.environment +
                                 ", not --environment " + environment);
    environment = task.config.environment;
    if (!rli::has_optimal_baseline(environment))
      throw rli::cli::UsageError("--config " + config + ": environment = " + environment +
                                 " has no optimal baseline; accepted: double_integrator, pendulum");
    if (max_steps > 0) task.config.max_steps = max_steps;
    task.actions = task.config.candidates;
    if (levels > 0) task.actions.levels = levels;
    if (!placement.empty())
      task.actions.placement = *rli::parse_action_placement(placement);
    std::vector<std::pair<int, int>> grids;
    if (grids_text.empty()) {
      grids.emplace_back();
      rli::default_grid(environment, grids.back().first, grids.back().second);
    } else {
      grids = parse_grids(grids_text);
    }
    if (output.empty()) output = "results/optimal_" + environment + "_trajectory.csv";
    if (output != "-") {  // refused before the work; written at the end (an interrupt leaves nothing)
      try {
        rli::OutputFile probe(output);
      } catch (const std::runtime_error& e) {
        throw rli::cli::UsageError(std::string("--output: ") + e.what() + "; accepted: a file that can be written");
      }
    }

    std::printf("optimal: %s, %d decision steps, %d actions (%s) in [%g, %g], config %s\n", environment.c_str(),
                task.config.max_steps, task.actions.levels,
                rli::to_string(task.actions.placement).c_str(),
                rli::environment_description(task.config).action[0].lo,
                rli::environment_description(task.config).action[0].hi, config.c_str());
    std::printf("%-28s %12s %12s %6s %9s %10s %8s %8s %8s\n", "grid", "DP value", "simulated", "steps", "in bounds",
                "change", "table s", "sweep s", "total s");
    rli::OptimalResult last;
    double previous = std::nan("");
    for (const auto& [n0, n1] : grids) {
      task.nodes0 = n0;
      task.nodes1 = n1;
      last = rli::compute_optimum(task, threads);
      const double change = std::abs(last.cost - previous) / previous;
      char change_text[32] = "";
      if (std::isfinite(change)) std::snprintf(change_text, sizeof change_text, "%.3f%%", 100.0 * change);
      std::printf("%-28s %12.4f %12.4f %6d %9s %10s %8.2f %8.2f %8.2f\n", last.grid.c_str(), last.dp_value, last.cost,
                  last.steps, last.in_bounds ? "yes" : "no", change_text, last.statistics.table_seconds,
                  last.statistics.sweep_seconds, last.wall_seconds);
      std::fflush(stdout);
      if (grids.size() > 1 && &n0 == &grids.back().first)
        std::printf("%s: the last refinement moved the simulated cost by %s (tolerance %.3f%%)\n",
                    std::isfinite(change) && change < tolerance ? "converged" : "NOT converged", change_text,
                    100.0 * tolerance);
      previous = last.cost;
    }
    std::printf("optimum (simulated greedy policy): %.4f\n", last.cost);
    if (output != "-") {
      rli::OutputFile file(output);
      rli::write_trajectory_csv(file.stream(), last);
      file.commit();
      std::printf("trajectory: %s\n", output.c_str());
    }
    return 0;
  });
}
