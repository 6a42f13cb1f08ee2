#include "experiments/lib/runner.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <mutex>
#include <system_error>
#include <thread>

#include "experiments/lib/factory.h"
#include "rlinterface/simulation.h"
#include "rlinterface/time_limit.h"

namespace rli {

namespace {

// Accumulates each trial's cost and whether it ended at a terminal state.
class TrialSimulation final : public Simulation {
 public:
  void collect_data(const Sensation&, const Action&, const Sensation* next_s, double reward) override {
    cost -= reward;
    if (next_s == TERMINAL_STATE) terminal = true;
  }
  void reset() {
    cost = 0.0;
    terminal = false;
  }
  double cost = 0.0;
  bool terminal = false;
};

}  // namespace

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

ReplicationResult run_replication(const ExperimentConfig& c, int replication, const std::atomic<bool>* stop,
                                  const std::string* initial_agent, bool save_agent) {
  ReplicationResult result;
  result.trials.reserve(static_cast<std::size_t>(c.trials));
  auto environment = make_environment(c);
  std::unique_ptr<LearningAgent> agent = make_agent(c, static_cast<std::uint64_t>(replication));
  if ((initial_agent != nullptr || save_agent) && !agent->savable())
    throw std::runtime_error("the " + c.approximator + " agent has no learned parameters to save or load");
  if (initial_agent != nullptr) {
    std::istringstream in(*initial_agent);
    try {
      agent->load(in);
    } catch (const std::exception& e) {
      throw std::runtime_error("replication " + std::to_string(replication) + ": " + e.what());
    }
  }
  auto finish = [&] {
    result.finished = true;
    result.cases_refused = agent->cases_refused();
    if (save_agent) {
      std::ostringstream out;
      agent->save(out);
      result.agent_state = out.str();
    }
  };
  TimeLimit limited(*environment, c.max_steps);
  Environment& env = c.time_limit_terminal ? static_cast<Environment&>(limited) : *environment;
  TrialSimulation sim;
  sim.init(*agent, env);
  for (int t = 1; t <= c.trials; ++t) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) return result;  // unfinished
    sim.reset();
    try {
      sim.trials(1, c.max_steps);
    } catch (const DivergenceError& e) {
      result.diverged = true;
      result.message = c.id() + ", replication " + std::to_string(replication) + ", trial " + std::to_string(t) +
                       ": " + e.what();
      finish();
      return result;
    }
    if (!std::isfinite(sim.cost)) {  // never reported as a result: the replication stops as if it diverged
      result.diverged = true;
      result.message = c.id() + ", replication " + std::to_string(replication) + ", trial " + std::to_string(t) +
                       ": the trial's cost is " + (std::isnan(sim.cost) ? "nan" : sim.cost > 0 ? "inf" : "-inf") +
                       " (beyond double precision)";
      finish();
      return result;
    }
    TrialRecord r;
    r.steps = static_cast<int>(sim.trial_steps());
    r.cost = sim.cost;
    r.cases = agent->num_cases();
    r.in_bounds = !sim.terminal || (c.time_limit_terminal && limited.timed_out());
    result.trials.push_back(r);
  }
  finish();
  if (result.cases_refused > 0)
    result.message = c.id() + ", replication " + std::to_string(replication) + ": the memory bound (max_cases) was " +
                     "reached; " + std::to_string(result.cases_refused) + " cases were not added";
  return result;
}

RunResult run_experiment(const ExperimentConfig& c, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RunResult run;
  const int n = c.replications;
  run.replications.resize(static_cast<std::size_t>(n));
  auto skipped = [&](int r) {
    return static_cast<std::size_t>(r) < options.skip.size() && options.skip[static_cast<std::size_t>(r)];
  };
  std::atomic<int> next{0}, done{0};  // done: taken and handled; completed: skipped or finished
  std::atomic<int> completed{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  std::atomic<bool> failed{false};  // error is set (read by the progress loop without the lock)
  auto worker = [&] {
    for (;;) {
      const int r = next.fetch_add(1);
      if (r >= n) return;
      if (skipped(r)) {
        completed.fetch_add(1);
        done.fetch_add(1);
        continue;
      }
      if (options.stop != nullptr && options.stop->load()) {  // do not start new replications
        done.fetch_add(1);
        continue;
      }
      try {
        auto& result = run.replications[static_cast<std::size_t>(r)];
        const std::string* initial =
            options.load_agents != nullptr ? &(*options.load_agents)[static_cast<std::size_t>(r)] : nullptr;
        result = run_replication(c, r, options.stop, initial, options.save_agents);
        if (result.finished && options.on_finished) options.on_finished(r, result);
        if (result.finished) completed.fetch_add(1);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed.store(true);
        next.store(n);
      }
      done.fetch_add(1);
    }
  };
  const int threads = std::min(resolve_threads(c.threads), n);
  std::vector<std::thread> pool;
  // A thread that cannot be created (a process or memory limit) is not an
  // error: the results do not depend on the thread count, so the run goes on
  // with the threads it has, or in this thread when it has none.
  for (int i = 0; i < threads; ++i) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error& e) {
      run.threads_refused = threads - i;
      run.thread_error = e.what();
      break;
    }
  }
  run.threads = static_cast<int>(pool.size());
  if (pool.empty()) worker();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (options.progress) {
    while (done.load() < n && !failed.load()) {
      options.progress({completed.load(), n, elapsed()});
      for (int i = 0; i < 10 && done.load() < n && !failed.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (options.progress) options.progress({completed.load(), n, elapsed()});
  run.wall_seconds = elapsed();
  for (int r = 0; r < n; ++r) {
    if (!skipped(r) && !run.replications[static_cast<std::size_t>(r)].finished) run.interrupted = true;
  }
  return run;
}

}  // namespace rli
