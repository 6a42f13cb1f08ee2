// reproduce: the main job. Runs every configuration of Tables 6 and 7 (the
// LQR row; CMAC, instance-based and case-based, uniform and non-uniform, on
// the double integrator and the pendulum) with 36 replications each, and the
// optimal baseline of each task by dynamic programming (doc/OPTIMAL.md),
// writes the per-trial CSVs and summary.json into the results folder, and
// renders REPORT.md with the figures (experiments/report).

#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "experiments/lib/cli.h"
#include "experiments/lib/config.h"
#include "experiments/lib/interrupt.h"
#include "experiments/lib/optimal_baseline.h"
#include "experiments/lib/optimal_results.h"
#include "experiments/lib/output_file.h"
#include "experiments/lib/paper_configurations.h"
#include "experiments/lib/progress.h"
#include "experiments/lib/results_io.h"
#include "experiments/lib/runner.h"
#include "experiments/report/report.h"

namespace po = boost::program_options;

namespace {

std::string file_name(std::string id) {
  for (char& ch : id)
    if (ch == '/') ch = '_';
  return id;
}

}  // namespace

int main(int argc, char* argv[]) {
  return rli::cli::guarded_main("reproduce", [&]() -> int {
    std::string results = "results", only;
    int replications = 36, threads = 0;
    std::uint64_t seed = 1997;
    bool quick = false, no_figures = false, resume = false;
    po::options_description options(
        "reproduce: runs every configuration of the paper's Tables 6 and 7 and writes the report.\n\n"
        "Usage: reproduce [--results DIR] [--quick] [options]\n\nOptions");
    options.add_options()
        ("help,h", "print this help and exit")
        ("results,r", po::value(&results)->default_value(results),
         "output folder: one <configuration>.csv each, summary.json, REPORT.md, figures")
        ("replications", po::value(&replications)->default_value(replications), "replications per configuration (>= 1)")
        ("seed", po::value(&seed)->default_value(seed), "base seed (replication r uses the stream (seed, r))")
        ("threads", po::value(&threads)->default_value(threads), "worker threads, 0 = all cores (results do not depend on it)")
        ("quick", po::bool_switch(&quick), "smoke run: 2 replications, 10 trials per configuration")
        ("only", po::value(&only)->default_value(only),
         "run only configurations whose id contains this text, and the optimum (<environment>/optimal) of "
         "their environments")
        ("no-figures", po::bool_switch(&no_figures), "write the report without calling gnuplot")
        ("resume", po::bool_switch(&resume),
         "continue an interrupted run: keep the configurations it finished (same options)");
    po::variables_map vm;
    if (!rli::cli::parse_command_line(argc, argv, options, vm)) return 0;
    rli::cli::require_range("--replications", replications, 1, 1000000);
    rli::cli::require_range("--threads", threads, 0, 1024);
    if (quick && vm["replications"].defaulted()) replications = 2;

    const std::filesystem::path dir = results;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    auto unusable = [&](const std::string& why) {
      throw rli::cli::UsageError("results = " + results + ": " + why +
                                 "; accepted: a folder that can be created and written");
    };
    if (ec) unusable("cannot create the folder (" + ec.message() + ")");
    {
      const auto probe = dir / ".write-probe";
      if (!std::ofstream(probe)) unusable("cannot write in the folder");
      std::filesystem::remove(probe, ec);
    }
    // A summary from an earlier run must not survive next to new data.
    std::filesystem::remove(dir / "summary.json", ec);
    // Each finished configuration is kept here until the summary is written,
    // so that an interrupted run can be resumed (--resume).
    const std::filesystem::path kept = dir / "finished";
    if (!resume) std::filesystem::remove_all(kept, ec);

    const auto start = std::chrono::steady_clock::now();
    rli::InterruptGuard interrupt("reproduce");
    nlohmann::json configurations = nlohmann::json::array();
    std::vector<std::string> non_finite;  // reported figures that are not finite: the run fails
    std::vector<rli::ExperimentConfig> plan;
    for (const rli::PaperConfiguration& e : rli::paper_configurations()) {
      if (!only.empty() && e.id().find(only) == std::string::npos) continue;
      std::vector<std::string> overrides{"--replications", std::to_string(replications), "--seed",
                                         std::to_string(seed), "--threads", std::to_string(threads)};
      if (quick) overrides.insert(overrides.end(), {"--trials", "10", "--report_trial", "10"});
      plan.push_back(rli::load_paper_configuration(e, overrides));
    }
    if (plan.empty() && rli::optimal_id("double_integrator").find(only) == std::string::npos &&
        rli::optimal_id("pendulum").find(only) == std::string::npos)
      throw rli::cli::UsageError("--only " + only + " matches no configuration");

    // Only finite numbers are printed; an undefined one is n/a.
    auto number = [](const nlohmann::json& v, const char* format) {
      char buffer[64];
      if (v.is_number() && std::isfinite(v.get<double>())) std::snprintf(buffer, sizeof buffer, format, v.get<double>());
      else std::snprintf(buffer, sizeof buffer, "%s", "n/a");
      return std::string(buffer);
    };
    auto print_line = [&](const nlohmann::json& last) {
      std::printf("%-40s trial %3d: cost %10s (se %s)  steps %6s  all in bounds from %s%s\n",
                  last["id"].get<std::string>().c_str(), last["report_trial"].get<int>(),
                  number(last["cost"]["mean"], "%.4f").c_str(), number(last["cost"]["se"], "%.4f").c_str(),
                  number(last["steps"]["mean"], "%.1f").c_str(),
                  last["first_all_in_bounds_trial"].is_null()
                      ? "never"
                      : std::to_string(last["first_all_in_bounds_trial"].get<int>()).c_str(),
                  last["diverged_replications"].get<int>() > 0 ? "  DIVERGED replications" : "");
      std::fflush(stdout);
    };
    // A kept configuration of an interrupted run, if it is this one's and its CSV is unchanged.
    auto reuse = [&](const rli::ExperimentConfig& c, const std::string& csv) -> std::optional<nlohmann::json> {
      const auto record = kept / (file_name(c.id()) + ".json");
      if (!resume || !std::filesystem::is_regular_file(record, ec)) return std::nullopt;
      nlohmann::json k;
      try {
        std::ifstream in(record);
        k = nlohmann::json::parse(in);
        nlohmann::json there = k.at("entry").at("config"), here = c.effective;
        there.erase("threads");
        here.erase("threads");
        if (there != here)
          throw rli::cli::UsageError("--resume: '" + record.string() +
                                     "' was written with other options; resume with the options of the interrupted "
                                     "run, or run without --resume to start over");
        if (k.at("csv").get<std::string>() != rli::file_digest(dir / csv)) return std::nullopt;  // rerun it
      } catch (const nlohmann::json::exception&) {
        return std::nullopt;
      } catch (const std::runtime_error& e) {
        if (dynamic_cast<const rli::cli::UsageError*>(&e) != nullptr) throw;
        return std::nullopt;
      }
      return k.at("entry");
    };

    int reused = 0;
    for (std::size_t k = 0; k < plan.size(); ++k) {
      const auto& c = plan[k];
      if (auto entry = reuse(c, file_name(c.id()) + ".csv")) {
        configurations.push_back(*entry);
        ++reused;
        for (const auto& f : rli::non_finite_figures(*entry)) non_finite.push_back(c.id() + " " + f);
        print_line(*entry);
        continue;
      }
      std::string label = std::to_string(k + 1);  // appended, not prepended: GCC 12 -Wrestrict false positive
      label.append("/").append(std::to_string(plan.size())).append("] ").append(c.id());
      rli::ProgressLine progress(std::string("[").append(label));
      rli::RunOptions run_options;
      run_options.progress = [&](const rli::Progress& p) { progress(p); };
      run_options.stop = &interrupt.flag();
      rli::RunResult run = rli::run_experiment(c, run_options);
      progress.finish();
      if (run.threads_refused > 0)
        std::fprintf(stderr, "reproduce: note: started %d of %d worker threads (%s); the results do not depend on it\n",
                     run.threads, run.threads + run.threads_refused, run.thread_error.c_str());
      if (run.interrupted) {
        std::fprintf(stderr,
                     "reproduce: interrupted: %zu of %zu configurations finished, kept in %s; summary.json not "
                     "written\nreproduce: to resume: rerun the same command with --resume\n",
                     k, plan.size(), kept.c_str());
        return 130;
      }
      const std::string csv = file_name(c.id()) + ".csv";
      rli::write_trials_csv(dir / csv, c, run);
      configurations.push_back(rli::summary_entry(c, run, csv));
      const auto& last = configurations.back();
      rli::write_json(kept / (file_name(c.id()) + ".json"), {{"entry", last}, {"csv", rli::file_digest(dir / csv)}});
      for (const auto& f : rli::non_finite_figures(last)) non_finite.push_back(c.id() + " " + f);
      print_line(last);
    }
    // The optimal baseline of each environment's task (dynamic programming,
    // doc/OPTIMAL.md), with the agents' candidate actions; recomputed on every
    // run (well under a second each), never resumed.
    for (const char* environment : {"double_integrator", "pendulum"}) {
      bool wanted = only.empty() || rli::optimal_id(environment).find(only) != std::string::npos;
      for (const auto& c : plan) wanted = wanted || c.environment == environment;
      if (!wanted) continue;
      rli::OptimalTask task;
      task.config = rli::load_paper_configuration({environment, "cmac", "uniform"},
                                                  {"--seed", std::to_string(seed), "--threads", std::to_string(threads)});
      task.actions = task.config.candidates;
      rli::default_grid(environment, task.nodes0, task.nodes1);
      const rli::OptimalResult optimum = rli::compute_optimum(task, rli::resolve_threads(threads));
      const std::string name = file_name(rli::optimal_id(environment));
      {
        rli::OutputFile trajectory(dir / (name + "_trajectory.csv"));
        rli::write_trajectory_csv(trajectory.stream(), optimum);
        trajectory.commit();
      }
      rli::write_optimal_trials_csv(dir / (name + ".csv"), task, optimum);
      configurations.push_back(rli::optimal_summary_entry(task, optimum, name + ".csv", name + "_trajectory.csv"));
      for (const auto& f : rli::non_finite_figures(configurations.back())) non_finite.push_back(rli::optimal_id(environment) + " " + f);
      print_line(configurations.back());
    }
    rli::add_cost_ratios(configurations);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rli::write_json(dir / "summary.json", rli::summary_document(replications, seed, wall, configurations));
    std::filesystem::remove_all(kept, ec);  // summary.json now holds every configuration
    if (reused > 0) std::fprintf(stderr, "reproduce: resumed: %d configurations kept from the interrupted run\n", reused);
    rli::report::ReportOptions report_options;
    report_options.render_figures = !no_figures;
    rli::report::write_report(dir, report_options);
    std::printf("reproduce: %zu configurations, %d replications each, in %.2f s; report: %s\n", plan.size(),
                replications, wall, (dir / "REPORT.md").c_str());
    if (!non_finite.empty()) {
      std::string list;
      for (const auto& f : non_finite) list += (list.empty() ? "" : ", ") + f;
      std::fprintf(stderr, "reproduce: error: the reported %s are not finite (null in summary.json)\n", list.c_str());
      return 1;
    }
    return 0;
  });
}
