#include "experiments/lib/results_io.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <string_view>
#include <sys/utsname.h>

#include "git_commit.h"  // generated: RLI_GIT_COMMIT
#include "experiments/lib/output_file.h"
#include "experiments/report/paper_values.h"
#include "experiments/report/statistics.h"

namespace rli {

int reported_trial(const ExperimentConfig& c) { return c.report_trial > 0 ? c.report_trial : c.trials; }

void write_trials_csv(const std::filesystem::path& path, const ExperimentConfig& c, const RunResult& run) {
  OutputFile file(path);
  auto& out = file.stream();
  out << "# configuration " << c.id() << "\n";
  // threads and output do not change the results, so the file does not record them
  // (the same seed gives the same bytes whatever the thread count).
  for (const auto& [key, value] : c.effective)
    if (key != "threads" && key != "output" && key != "config" && key != "save-agent") out << "# " << key << " = " << value << "\n";
  out << "replication,trial,steps,cost,cases,in_bounds\n";
  for (std::size_t r = 0; r < run.replications.size(); ++r) {
    const auto& rep = run.replications[r];
    for (std::size_t t = 0; t < rep.trials.size(); ++t) {
      const auto& tr = rep.trials[t];
      out << r << ',' << t + 1 << ',' << tr.steps << ',' << tr.cost << ',' << tr.cases << ','
          << (tr.in_bounds ? 1 : 0) << '\n';
    }
  }
  file.commit();
}

namespace {

nlohmann::json stats_json(const std::vector<double>& xs) {
  // No replication to summarise (every one diverged): nulls, never NaN.
  if (xs.empty()) return {{"mean", nullptr}, {"sd", nullptr}, {"se", nullptr}, {"n", 0}};
  const auto s = report::summarize(xs);
  return {{"mean", s.mean}, {"sd", s.sd}, {"se", s.se}, {"n", s.n}};
}

std::string skewing_of(const ExperimentConfig& c) { return to_string(c.skewing); }

}  // namespace

nlohmann::json summary_entry(const ExperimentConfig& c, const RunResult& run, const std::string& trials_csv) {
  const int report = reported_trial(c);
  std::vector<double> cost, steps;
  int diverged = 0, unfinished = 0, memory_full = 0;
  std::size_t max_cases = 0;
  for (const auto& rep : run.replications) {
    if (rep.diverged) ++diverged;
    if (rep.cases_refused > 0) ++memory_full;
    if (!rep.finished) ++unfinished;
    if (rep.diverged || !rep.finished || static_cast<int>(rep.trials.size()) < report) continue;
    cost.push_back(rep.trials[static_cast<std::size_t>(report - 1)].cost);
    steps.push_back(rep.trials[static_cast<std::size_t>(report - 1)].steps);
    max_cases = std::max(max_cases, rep.trials[static_cast<std::size_t>(report - 1)].cases);
  }
  // First trial at which every replication stayed in bounds for the whole
  // trial, counted from the first trial in which some replication failed
  // (before it the pendulum merely hangs near the bottom); 1 if none failed.
  nlohmann::json first_all = nullptr;
  if (diverged == 0 && unfinished == 0) {
    auto all_in = [&](int t) {
      for (const auto& rep : run.replications)
        if (!rep.trials[static_cast<std::size_t>(t)].in_bounds) return false;
      return true;
    };
    int start = 0;
    while (start < c.trials && all_in(start)) ++start;
    if (start == c.trials) first_all = 1;
    for (int t = start; t < c.trials; ++t)
      if (all_in(t)) {
        first_all = t + 1;
        break;
      }
  }
  nlohmann::json e;
  e["id"] = c.id();
  e["environment"] = c.environment;
  e["approximator"] = c.approximator;
  e["skewing"] = !c.learns() ? nlohmann::json(nullptr) : nlohmann::json(skewing_of(c));
  e["replications"] = c.replications;
  e["trials"] = c.trials;
  e["report_trial"] = report;
  e["max_steps"] = c.max_steps;
  e["cost"] = stats_json(cost);
  e["steps"] = stats_json(steps);
  e["first_all_in_bounds_trial"] = first_all;
  if (auto p = report::paper_cell(c.id()))
    e["paper"] = {{"cost_mean", p->cost_mean}, {"cost_se", p->cost_se}, {"steps_mean", p->steps_mean}};
  else
    e["paper"] = nullptr;
  e["wall_seconds"] = run.wall_seconds;
  e["trials_csv"] = trials_csv;
  e["diverged_replications"] = diverged;
  e["unfinished_replications"] = unfinished;
  e["memory_full_replications"] = memory_full;  // reached max_cases (cases were refused)
  e["cases_at_report_trial_max"] = max_cases;
  nlohmann::json messages = nlohmann::json::array();
  for (const auto& rep : run.replications)
    if (!rep.message.empty()) messages.push_back(rep.message);
  e["messages"] = messages;
  e["seed"] = c.seed;
  e["config"] = c.effective;
  return e;
}

nlohmann::json summary_document(int replications, std::uint64_t seed, double wall_seconds,
                                const nlohmann::json& configurations) {
  nlohmann::json d;
  d["replications"] = replications;
  d["seed"] = seed;
  d["wall_seconds"] = wall_seconds;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  d["date"] = date;
  utsname u{};
  if (uname(&u) == 0) d["machine"] = std::string(u.sysname) + " " + u.release + " " + u.machine;
  d["commit"] = RLI_GIT_COMMIT;
  d["configurations"] = configurations;
  return d;
}

std::vector<std::string> non_finite_figures(const nlohmann::json& entry) {
  std::vector<std::string> bad;
  for (const char* block : {"cost", "steps"}) {
    const auto& b = entry.at(block);
    const int n = b.at("n").get<int>();
    for (const char* key : {"mean", "sd", "se"}) {
      const auto& x = b.at(key);
      const bool defined = std::string_view(key) == "mean" ? n >= 1 : n >= 2;
      if (defined && (!x.is_number() || !std::isfinite(x.get<double>()))) bad.push_back(std::string(block) + "." + key);
    }
  }
  return bad;
}

void write_json(const std::filesystem::path& path, const nlohmann::json& document) {
  OutputFile file(path);
  file.stream() << document.dump(2) << "\n";
  file.commit();
}

}  // namespace rli
