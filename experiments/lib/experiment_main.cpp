#include "lib/experiment_main.h"

#include <cstdio>
#include <iostream>

#include "lib/cli.h"
#include "lib/config.h"
#include "lib/interrupt.h"
#include "lib/progress.h"
#include "lib/results_io.h"
#include "lib/runner.h"

namespace rli {

int experiment_main(int argc, char* argv[], const std::string& program, const std::string& description,
                    const std::string& config_file) {
  return cli::guarded_main(program, [&]() -> int {
    ExperimentConfig c;
    if (!load_config(argc, argv, program, description, config_dir() + "/" + config_file, c)) return 0;
    const std::filesystem::path out = c.output;
    std::filesystem::create_directories(out);
    InterruptGuard interrupt;
    ProgressLine progress(c.id());
    RunOptions options;
    options.progress = [&](const Progress& p) { progress(p); };
    options.stop = &interrupt.flag();
    RunResult run = run_experiment(c, options);
    progress.finish();
    if (run.interrupted) {
      std::fprintf(stderr, "%s: interrupted; no result written\n", program.c_str());
      return 130;
    }
    write_trials_csv(out / "trials.csv", c, run);
    const auto entry = summary_entry(c, run, "trials.csv");
    write_json(out / "summary.json",
               summary_document(c.replications, c.seed, run.wall_seconds, nlohmann::json::array({entry})));
    const auto& cost = entry["cost"];
    const auto& steps = entry["steps"];
    std::printf("%s: trial %d, %d replications: cost %.4f (se %.4f, sd %.4f), steps %.1f", c.id().c_str(),
                entry["report_trial"].get<int>(), c.replications, cost["mean"].get<double>(),
                cost["se"].get<double>(), cost["sd"].get<double>(), steps["mean"].get<double>());
    if (entry["first_all_in_bounds_trial"].is_null())
      std::printf("; never all in bounds");
    else
      std::printf("; all in bounds first at trial %d", entry["first_all_in_bounds_trial"].get<int>());
    if (entry["diverged_replications"].get<int>() > 0)
      std::printf("; %d replications DIVERGED", entry["diverged_replications"].get<int>());
    std::printf("\n%s: wrote %s/trials.csv and %s/summary.json (%.2f s)\n", program.c_str(), out.c_str(),
                out.c_str(), run.wall_seconds);
    for (const auto& m : entry["messages"]) std::fprintf(stderr, "%s: %s\n", program.c_str(), m.get<std::string>().c_str());
    return entry["diverged_replications"].get<int>() > 0 ? 1 : 0;
  });
}

}  // namespace rli
