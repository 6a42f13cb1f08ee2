// bench: the benchmark suite. For every approximator of the
// paper (as far as it is built) on each environment, with the paper's
// configurations (experiments/configs/<environment>_<approximator>.ini,
// uniform and non-uniform skewing), it measures
//  - decision steps per second of a learning agent, single thread, after a
//    warm-up (so memory-based approximators are at their typical size);
//  - the cost of one Q evaluation (value), one one-step search
//    (evaluate_candidates) and one update (visit + update) at the states the
//    warmed-up agent visits;
//  - the same for the naive implementation (experiments/bench/bench_agents.h)
//    and the fast/naive ratios;
//  - the wall time of the full reproduction (every configuration of Tables
//    6 and 7, 36 replications, through run_experiment) with 1 and 2 threads.
// Every figure is a median over repeated runs. Prints a table and writes JSON.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "experiments/bench/bench_agents.h"
#include "git_commit.h"  // generated: RLI_GIT_COMMIT
#include "experiments/lib/cli.h"
#include "experiments/lib/config.h"
#include "experiments/lib/paper_configurations.h"
#include "experiments/lib/factory.h"
#include "experiments/lib/runner.h"
#include "experiments/lib/text.h"

#ifndef RLI_BENCH_COMMIT
#define RLI_BENCH_COMMIT "unknown"
#endif
#ifndef RLI_BENCH_FLAGS
#define RLI_BENCH_FLAGS "unknown"
#endif

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  bool smoke = false;
  bool skip_reproduction = false;
  std::string output;
  std::string only;      // configurations whose id contains this
  int warmup = 40;       // trials before timing
  int timed = 10;        // trials timed per repetition
  int repeats = 5;       // repetitions (median)
  double min_time = 0.05;  // seconds per micro-benchmark repetition
  int replications = 36;   // of the reproduction
};

const char* kHelp =
    "bench: the benchmark suite. Decision steps per second, cost of one Q\n"
    "evaluation / one-step search / update, fast vs naive, for every approximator on\n"
    "each environment with the paper's configurations; and the wall time of the full\n"
    "reproduction (Tables 6 and 7, 36 replications) with 1 and 2 threads.\n\n"
    "Usage: bench [--smoke] [--skip-reproduction] [--output FILE.json] [options]\n\n"
    "Options:\n"
    "  -h, --help             print this help and exit\n"
    "  --smoke                seconds-long run: few trials and iterations, a tiny reproduction\n"
    "  --skip-reproduction    do not time the full reproduction\n"
    "  -o, --output FILE      write the results as JSON to FILE\n"
    "  --only TEXT            only configurations whose id contains TEXT (e.g. pendulum/cmac)\n"
    "  --warmup N             learning trials before timing (default 40)\n"
    "  --timed N              trials timed per repetition (default 10)\n"
    "  --repeats N            repetitions, the median is reported (default 5)\n"
    "  --replications N       replications of the reproduction (default 36)\n";

int parse_int(const std::string& option, const std::string& text, int lo, int hi) {
  const auto v = rli::text::parse_integer(text, lo, hi);
  if (!v)
    throw UsageError(option + " = '" + text + "' is not accepted; accepted: an integer in [" + std::to_string(lo) +
                     ", " + std::to_string(hi) + "]");
  return static_cast<int>(*v);
}

// Returns false when --help was printed.
bool parse_options(int argc, char* argv[], Options& o) {
  bool warmup_set = false, timed_set = false, repeats_set = false, replications_set = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    std::string value;
    bool has_value = false;
    if (const auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
      has_value = true;
    }
    auto need_value = [&]() -> std::string {
      if (has_value) return value;
      if (i + 1 >= argc) throw UsageError("option " + a + " needs a value");
      return argv[++i];
    };
    auto no_value = [&] {
      if (has_value) throw UsageError("option " + a + " takes no value");
    };
    if (a == "-h" || a == "--help") {
      no_value();
      std::fputs(kHelp, stdout);
      return false;
    } else if (a == "--smoke") {
      no_value();
      o.smoke = true;
    } else if (a == "--skip-reproduction") {
      no_value();
      o.skip_reproduction = true;
    } else if (a == "-o" || a == "--output") {
      o.output = need_value();
      if (o.output.empty()) throw UsageError("--output needs a file name");
    } else if (a == "--only") {
      o.only = need_value();
    } else if (a == "--warmup") {
      o.warmup = parse_int(a, need_value(), 0, 100000);
      warmup_set = true;
    } else if (a == "--timed") {
      o.timed = parse_int(a, need_value(), 1, 100000);
      timed_set = true;
    } else if (a == "--repeats") {
      o.repeats = parse_int(a, need_value(), 1, 1000);
      repeats_set = true;
    } else if (a == "--replications") {
      o.replications = parse_int(a, need_value(), 1, 100000);
      replications_set = true;
    } else {
      throw UsageError("unknown option '" + a + "' (see --help)");
    }
  }
  if (o.smoke) {
    if (!warmup_set) o.warmup = 3;
    if (!timed_set) o.timed = 2;
    if (!repeats_set) o.repeats = 1;
    if (!replications_set) o.replications = 2;
    o.min_time = 0.002;
  }
  return true;
}

// The configurations of Tables 6 and 7 (lib/paper_configurations.h).
using Entry = rli::PaperConfiguration;

// Loads an entry's configuration, or explains why it is not available.
bool load_entry(const Entry& e, const std::vector<std::string>& extra, rli::ExperimentConfig& c, std::string& why) {
  try {
    c = rli::load_paper_configuration(e, extra);
    (void)rli::make_agent(c, 0);  // is the approximator built?
  } catch (const std::exception& ex) {
    why = ex.what();
    return false;
  }
  return true;
}

// ---------------------------------------------------------------- timing

// Nanoseconds per call of body(i), i cycling over [0, items): the loop is
// sized to last about min_time, the median of `repeats` loops is returned.
template <class F>
double ns_per_call(std::size_t items, double min_time, int repeats, F&& body) {
  std::size_t n = std::max<std::size_t>(items, 16);
  for (;;) {  // calibrate
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < n; ++k) body(k % items);
    const double t = seconds_since(t0);
    if (t >= min_time || n > (std::size_t{1} << 34)) break;
    n = t <= 0.0 ? n * 16 : static_cast<std::size_t>(static_cast<double>(n) * std::min(16.0, 1.5 * min_time / t)) + 1;
  }
  std::vector<double> per;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < n; ++k) body(k % items);
    per.push_back(seconds_since(t0) * 1e9 / static_cast<double>(n));
  }
  return median(per);
}

volatile double g_sink = 0.0;  // keeps the measured results alive

struct Measurement {
  std::string id, environment, approximator, skewing, variant;
  double steps_per_second = 0.0;
  double ns_per_step = 0.0;
  std::int64_t steps_timed = 0;  // decision steps per repetition
  std::size_t cases = 0;         // memory size after the warm-up
  double value_ns = 0.0, search_ns = 0.0, update_ns = 0.0;
  int warmup = 0, timed = 0, repeats = 0;
};

template <class Maker>
Measurement measure(const rli::ExperimentConfig& c, const std::string& variant, Maker make, const Options& o) {
  using namespace rli;
  Measurement m;
  m.id = c.id();
  m.environment = c.environment;
  m.approximator = c.approximator;
  m.skewing = to_string(c.skewing);
  m.variant = variant;
  m.warmup = o.warmup;
  m.timed = o.timed;
  m.repeats = o.repeats;

  using A = decltype(make(std::declval<const rli::bench::AgentContext&>()));
  std::vector<double> rates;
  std::vector<double> points;  // visited points after the warm-up (skewed state + action)
  std::unique_ptr<A> warmed;   // the approximator after the warm-up
  const rli::bench::AgentContext ctx = rli::bench::make_agent_context(c, 0);
  for (int r = 0; r < o.repeats; ++r) {
    // Deterministic: every repetition repeats the same warm-up and the same timed trials.
    auto agent = bench::make_sarsa(ctx, make(ctx));
    auto environment = make_environment(c);
    bench::BenchSimulation sim;
    sim.init(*agent, *environment);
    for (int t = 0; t < o.warmup; ++t) sim.run_trial(c.max_steps);
    if (r == 0) {
      warmed = std::make_unique<A>(agent->approximator());
      m.cases = agent->num_cases();
    }
    const std::int64_t before = sim.total_steps();
    const auto t0 = Clock::now();
    for (int t = 0; t < o.timed; ++t) sim.run_trial(c.max_steps);
    const double seconds = seconds_since(t0);
    m.steps_timed = sim.total_steps() - before;
    rates.push_back(static_cast<double>(m.steps_timed) / seconds);
    if (r == 0) {  // the points of one more trial, for the micro-benchmarks
      sim.recording = &points;
      sim.skewing = &ctx.space.skewing();
      sim.state_size = ctx.space.state_size();
      sim.run_trial(c.max_steps);
      sim.recording = nullptr;
    }
  }
  m.steps_per_second = median(rates);
  m.ns_per_step = 1e9 / m.steps_per_second;

  const std::size_t dim = ctx.space.size();
  const std::size_t n_points = points.size() / dim;
  if (n_points == 0) return m;
  const std::vector<double> cand = ctx.space.skewed_candidates();
  const std::size_t C = cand.size();
  // value(): at every visited state, each candidate action in turn.
  {
    A& a = *warmed;
    std::vector<double> queries;
    for (std::size_t i = 0; i < n_points; ++i)
      for (std::size_t k = 0; k < C; ++k) {
        queries.insert(queries.end(), points.begin() + static_cast<std::ptrdiff_t>(i * dim),
                       points.begin() + static_cast<std::ptrdiff_t>(i * dim + ctx.space.state_size()));
        queries.push_back(cand[k]);
      }
    double sum = 0.0;
    m.value_ns = ns_per_call(n_points * C, o.min_time, o.repeats,
                             [&](std::size_t i) { sum += a.value(&queries[i * dim]); });
    g_sink = sum;
  }
  // evaluate_candidates(): the one-step search at every visited state.
  {
    A& a = *warmed;
    std::vector<double> q(C);
    double sum = 0.0;
    m.search_ns = ns_per_call(n_points, o.min_time, o.repeats, [&](std::size_t i) {
      a.evaluate_candidates(&points[i * dim], q.data());
      sum += q[i % C];
    });
    g_sink = sum;
  }
  // visit() + update(): the learning part of a step, along the visited points.
  {
    A a = *warmed;
    a.begin_trial();
    const double decay = c.sarsa.gamma * c.sarsa.lambda;
    const double cutoff = c.sarsa.trace_cutoff;
    const double step = c.sarsa.alpha * 1e-3;
    m.update_ns = ns_per_call(n_points, o.min_time, o.repeats, [&](std::size_t i) {
      a.visit(&points[i * dim], decay, cutoff);
      a.update(i % 2 == 0 ? step : -step);
    });
  }
  return m;
}

json to_json(const Measurement& m) {
  return {{"id", m.id},
          {"environment", m.environment},
          {"approximator", m.approximator},
          {"skewing", m.skewing},
          {"variant", m.variant},
          {"decision_steps_per_second", m.steps_per_second},
          {"ns_per_decision_step", m.ns_per_step},
          {"steps_per_repetition", m.steps_timed},
          {"cases_after_warmup", m.cases},
          {"value_ns", m.value_ns},
          {"search_ns", m.search_ns},
          {"update_ns", m.update_ns},
          {"warmup_trials", m.warmup},
          {"timed_trials", m.timed},
          {"repeats", m.repeats}};
}

std::string read_first_line(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        auto v = line.substr(colon + 1);
        v.erase(0, v.find_first_not_of(" \t"));
        return v;
      }
    }
  return "unknown";
}

std::string today() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return buf;
}

struct ReproductionRun {
  int threads = 0;
  double wall_seconds = 0.0;
  std::int64_t decision_steps = 0;
  json configurations = json::array();
};

ReproductionRun time_reproduction(int threads, const Options& o, std::vector<std::string>& missing) {
  ReproductionRun run;
  run.threads = threads;
  std::vector<std::string> extra{"--replications", std::to_string(o.replications), "--threads",
                                 std::to_string(threads)};
  if (o.smoke) extra.insert(extra.end(), {"--trials", "3", "--report_trial", "3"});
  std::vector<rli::ExperimentConfig> plan;
  for (const Entry& e : rli::paper_configurations()) {
    if (!o.only.empty() && e.id().find(o.only) == std::string::npos) continue;
    rli::ExperimentConfig c;
    std::string why;
    if (!load_entry(e, extra, c, why)) {
      if (std::find(missing.begin(), missing.end(), e.id()) == missing.end()) missing.push_back(e.id());
      continue;
    }
    plan.push_back(std::move(c));
  }
  const auto t0 = Clock::now();
  for (const auto& c : plan) {
    const auto t1 = Clock::now();
    const rli::RunResult result = rli::run_experiment(c);
    const double wall = seconds_since(t1);
    std::int64_t steps = 0;
    for (const auto& rep : result.replications)
      for (const auto& t : rep.trials) steps += t.steps;
    run.decision_steps += steps;
    run.configurations.push_back({{"id", c.id()}, {"wall_seconds", wall}, {"decision_steps", steps}});
  }
  run.wall_seconds = seconds_since(t0);
  return run;
}

int run(const Options& o) {
  // ------------------------------------------------ per-approximator figures
  std::vector<Measurement> results;
  std::vector<std::string> unavailable;
  json unavailable_json = json::array();
  std::vector<std::string> extra;
  std::printf("bench: %s run, warm-up %d trials, %d timed trials x %d repetitions (medians)%s\n",
              o.smoke ? "smoke" : "full", o.warmup, o.timed, o.repeats, o.smoke ? "; figures are not meaningful" : "");
  std::fflush(stdout);
  for (const Entry& e : rli::paper_configurations()) {
    if (e.skewing == nullptr) continue;  // LQR learns nothing
    if (!o.only.empty() && e.id().find(o.only) == std::string::npos) continue;
    rli::ExperimentConfig c;
    std::string why;
    if (!load_entry(e, extra, c, why)) {
      unavailable.push_back(e.id());
      unavailable_json.push_back({{"id", e.id()}, {"reason", why}});
      continue;
    }
    const bool known = rli::bench::for_each_variant(c, [&](const std::string& variant, auto make) {
      results.push_back(measure(c, variant, make, o));
      const Measurement& m = results.back();
      std::fprintf(stderr, "  %-40s %-5s %12.0f steps/s\n", m.id.c_str(), m.variant.c_str(), m.steps_per_second);
    });
    if (!known) {
      unavailable.push_back(e.id());
      unavailable_json.push_back({{"id", e.id()}, {"reason", "no fast/naive pair in bench_agents.h"}});
    }
  }

  // ------------------------------------------------ table
  std::printf("\n%-40s %-6s %12s %10s %10s %11s %11s %8s\n", "configuration", "impl", "steps/s", "ns/step",
              "value ns", "search ns", "update ns", "cases");
  json ratios = json::array();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Measurement& m = results[i];
    std::printf("%-40s %-6s %12.0f %10.1f %10.1f %11.1f %11.1f %8zu\n", m.id.c_str(), m.variant.c_str(),
                m.steps_per_second, m.ns_per_step, m.value_ns, m.search_ns, m.update_ns, m.cases);
    if (m.variant == "naive" && i > 0 && results[i - 1].id == m.id && results[i - 1].variant == "fast") {
      const Measurement& f = results[i - 1];
      auto ratio = [](double naive_ns, double fast_ns) { return fast_ns > 0.0 ? naive_ns / fast_ns : 0.0; };
      const double r_steps = ratio(m.ns_per_step, f.ns_per_step);
      const double r_value = ratio(m.value_ns, f.value_ns);
      const double r_search = ratio(m.search_ns, f.search_ns);
      const double r_update = ratio(m.update_ns, f.update_ns);
      std::printf("%-40s %-6s %11.2fx %10s %9.2fx %10.2fx %10.2fx\n", "", "speedup", r_steps, "", r_value, r_search,
                  r_update);
      ratios.push_back({{"id", m.id},
                        {"decision_steps", r_steps},
                        {"value", r_value},
                        {"search", r_search},
                        {"update", r_update}});
    }
  }
  std::printf("(speedup = naive time / fast time; value = one Q evaluation, search = one one-step search over all\n"
              " candidates, update = visit + update of one step; cases = memory size after the warm-up)\n");
  if (!unavailable.empty()) {
    std::printf("not measured (not available in this build):");
    for (const auto& u : unavailable) std::printf(" %s", u.c_str());
    std::printf("\n");
  }

  // ------------------------------------------------ reproduction
  json reproduction = json::array();
  std::vector<std::string> missing;
  if (!o.skip_reproduction) {
    std::printf("\nreproduction: every available configuration of Tables 6 and 7, %d replications%s\n",
                o.replications, o.smoke ? ", 3 trials (smoke)" : "");
    for (int threads : {1, 2}) {
      const ReproductionRun r = time_reproduction(threads, o, missing);
      std::printf("  %d thread%s: %8.3f s wall, %lld decision steps (%.0f steps/s)\n", threads,
                  threads == 1 ? " " : "s", r.wall_seconds, static_cast<long long>(r.decision_steps),
                  r.wall_seconds > 0 ? static_cast<double>(r.decision_steps) / r.wall_seconds : 0.0);
      std::fflush(stdout);
      reproduction.push_back({{"threads", r.threads},
                              {"wall_seconds", r.wall_seconds},
                              {"decision_steps", r.decision_steps},
                              {"configurations", r.configurations}});
    }
    if (!missing.empty()) {
      std::printf("  not included (not available in this build):");
      for (const auto& u : missing) std::printf(" %s", u.c_str());
      std::printf("\n");
    }
  }

  // ------------------------------------------------ JSON
  if (!o.output.empty()) {
    json measurements = json::array();
    for (const auto& m : results) measurements.push_back(to_json(m));
    json doc = {{"program", "bench"},
                {"mode", o.smoke ? "smoke" : "full"},
                {"date", today()},
                {"commit", RLI_GIT_COMMIT},
                {"compiler", __VERSION__},
                {"flags", RLI_BENCH_FLAGS},
                {"machine",
                 {{"cpu", read_first_line("/proc/cpuinfo", "model name")},
                  {"hardware_threads", std::thread::hardware_concurrency()}}},
                {"measurements", measurements},
                {"ratios", ratios},
                {"unavailable", unavailable_json},
                {"reproduction", reproduction},
                {"reproduction_missing", missing}};
    const std::filesystem::path path = o.output;
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write '" + o.output + "'");
    out << doc.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write '" + o.output + "'");
    std::printf("\nbench: results written to %s\n", o.output.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char* argv[]) {
  Options o;
  try {
    if (!parse_options(argc, argv, o)) return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "bench: error: %s\n", e.what());
    return 2;
  }
  try {
    return run(o);
  } catch (const rli::cli::UsageError& e) {
    std::fprintf(stderr, "bench: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench: error: %s\n", e.what());
    return 1;
  }
}
