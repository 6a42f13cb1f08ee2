#pragma once
// The experiment runner: N replications of M trials of one configuration,
// replications spread over worker threads. Replication r builds its own
// environment and agent and seeds its generator from (seed, r); results are
// stored by replication index, so the output is identical for any thread
// count.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiments/lib/config.h"

namespace rli {

struct TrialRecord {
  int steps = 0;
  double cost = 0.0;       // negative sum of rewards, penalties included
  std::size_t cases = 0;   // memory size after the trial (0 for CMAC / LQR)
  bool in_bounds = false;  // the trial did not end by failing
};

struct ReplicationResult {
  std::vector<TrialRecord> trials;
  bool finished = false;
  bool diverged = false;   // stopped early: a Q estimate or TD error became non-finite
  std::string message;     // why it stopped, when it did
  std::size_t cases_refused = 0;  // visits that wanted a new case after the memory bound was reached
  std::string agent_state;        // the learned parameters at the end (with save_agents)
};

struct RunResult {
  std::vector<ReplicationResult> replications;
  double wall_seconds = 0.0;
  bool interrupted = false;  // stopped before every (not skipped) replication finished
  int threads = 0;           // worker threads started
  int threads_refused = 0;   // worker threads the system would not create
  std::string thread_error;  // why, when it would not
};

// Progress of a run, reported from the calling thread about twice a second.
struct Progress {
  int replications_done = 0;
  int replications_total = 0;
  double elapsed_seconds = 0.0;
};

struct RunOptions {
  std::function<void(const Progress&)> progress;  // may be empty
  const std::atomic<bool>* stop = nullptr;        // set to stop after the current trials
  std::vector<bool> skip;                         // replications already done (resume)
  // Called in the worker thread as soon as a replication has finished
  // (finished == true, diverged or not), e.g. to keep it on disk; an
  // exception stops the run and is rethrown by run_experiment.
  std::function<void(int replication, const ReplicationResult&)> on_finished;
  // Saved agents: start replication r from (*load_agents)[r] (agent_file.h
  // blocks), and/or keep each replication's learned parameters at the end.
  const std::vector<std::string>* load_agents = nullptr;
  bool save_agents = false;
};

// Runs one replication in the calling thread.
// `initial_agent`: learned parameters to start from (nullptr: a fresh agent);
// `save_agent`: keep the learned parameters in the result's agent_state.
ReplicationResult run_replication(const ExperimentConfig& c, int replication,
                                  const std::atomic<bool>* stop = nullptr,
                                  const std::string* initial_agent = nullptr, bool save_agent = false);

RunResult run_experiment(const ExperimentConfig& c, const RunOptions& options = {});

int resolve_threads(int requested);

}  // namespace rli
