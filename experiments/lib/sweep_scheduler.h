#pragma once
// Dynamic load balancing of sweep jobs over worker threads and processes.
// One process (rank 0, the coordinator) holds the list of jobs and hands
// them out one at a time to whoever asks: its own worker threads and the
// worker threads of every other process (an MPI rank, sweep_mpi.h). Jobs
// differ a lot in cost (trials, steps, the approximator's size), so a fixed
// split would leave processes idle; one job per request keeps every worker
// busy until the list is empty. Only job indices go out and only finished
// records (sweep_journal.h lines) come back: every process expands the same
// grid itself. Only the main thread of a process talks to the others.

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiments/lib/sweep_grid.h"
#include "experiments/lib/sweep_journal.h"

namespace rli::sweep {

// What passes between the processes of a distributed sweep.
struct Message {
  enum class Kind { request, job, stop, cancel, result, error, done };
  Kind kind = Kind::request;
  int peer = 0;      // received: the sender; sent: the receiver
  Job job;           // job
  std::string text;  // result: the journal line; error: why the job failed
};

// The other processes of a distributed run; a process on its own has none.
class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void send(const Message& m) = 0;    // to m.peer
  virtual std::optional<Message> poll() = 0;  // a message that has arrived, if any; never blocks
  virtual int agree(int status) = 0;          // collective: the largest status of all processes
  [[noreturn]] virtual void abort(int status) = 0;
};

// Runs one job in the calling thread: its record, or nullopt when stop was
// set before it finished. An exception fails the sweep.
using JobRunner = std::function<std::optional<JobRecord>(const Job&, const std::atomic<bool>& stop)>;

struct CoordinatorOptions {
  int threads = 1;                                // worker threads in this process
  const std::atomic<bool>* interrupt = nullptr;   // set: hand out no more jobs, stop the running ones
  // Called in the calling thread for each finished job, in the order they
  // finish (to journal it); an exception fails the sweep.
  std::function<void(const JobRecord&)> on_record;
  std::function<void(int finished, int total)> progress;  // about every 50 ms
};

struct CoordinatorResult {
  int finished = 0;         // records received
  bool interrupted = false;
  std::string error;        // the first failure (a job, a record, on_record); empty if none
  int threads = 0;          // worker threads started in this process
  int threads_refused = 0;  // worker threads the system would not create
  std::vector<int> per_process;  // records received from each process (0: this one)
};

// Runs every job of `jobs` on this process's threads and, with a transport,
// on the other processes, until all have finished, one failed, or the run was
// interrupted; returns when every process has stopped working.
CoordinatorResult coordinate(const std::vector<Job>& jobs, const JobRunner& run, Transport* transport,
                             const CoordinatorOptions& options);

// The loop of every other process: asks for jobs for `threads` workers, runs
// them, sends back their records, and returns when the coordinator has no
// more (or cancelled the run, or this process was interrupted).
void serve(const JobRunner& run, Transport& transport, int threads, const std::atomic<bool>* interrupt);

}  // namespace rli::sweep
