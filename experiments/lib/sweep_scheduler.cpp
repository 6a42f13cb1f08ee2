#include "experiments/lib/sweep_scheduler.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <system_error>
#include <thread>

namespace rli::sweep {

namespace {

constexpr auto poll_interval = std::chrono::milliseconds(5);

// Starts up to n threads running body; a thread the system will not create
// is not an error (the results do not depend on the count).
std::vector<std::thread> start_threads(int n, const std::function<void()>& body, int& refused) {
  std::vector<std::thread> pool;
  refused = 0;
  for (int i = 0; i < n; ++i) {
    try {
      pool.emplace_back(body);
    } catch (const std::system_error&) {
      refused = n - i;
      break;
    }
  }
  return pool;
}

}  // namespace

CoordinatorResult coordinate(const std::vector<Job>& jobs, const JobRunner& run, Transport* transport,
                             const CoordinatorOptions& options) {
  CoordinatorResult result;
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<Job> pending(jobs.begin(), jobs.end());
  struct Outcome {
    std::optional<JobRecord> record;
    std::string error;
  };
  std::deque<Outcome> outcomes;  // from this process's workers
  std::atomic<bool> stop{false};
  int exited = 0;  // workers that returned (under mutex)

  auto worker = [&] {
    for (;;) {
      Job job;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (pending.empty() || stop.load()) break;
        job = pending.front();
        pending.pop_front();
      }
      Outcome outcome;
      try {
        outcome.record = run(job, stop);
      } catch (const std::exception& e) {
        outcome.error = e.what();
      }
      std::lock_guard<std::mutex> lock(mutex);
      outcomes.push_back(std::move(outcome));
      wake.notify_all();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++exited;
    wake.notify_all();
  };

  const int remote = transport != nullptr ? transport->size() - 1 : 0;
  std::vector<std::thread> pool = start_threads(options.threads, worker, result.threads_refused);
  result.threads = static_cast<int>(pool.size());
  int started = result.threads;
  if (started == 0 && remote == 0) {  // no thread at all: the jobs run here
    worker();
    started = 1;
  }

  int remote_active = remote;  // processes that have not said done
  bool cancelled = false;
  auto fail = [&](const std::string& why) {
    if (result.error.empty()) result.error = why;
  };
  auto cancel = [&] {
    if (cancelled) return;
    cancelled = true;
    stop.store(true);
    {
      std::lock_guard<std::mutex> lock(mutex);
      pending.clear();
    }
    for (int rank = 1; rank <= remote; ++rank) transport->send({Message::Kind::cancel, rank, {}, {}});
  };
  result.per_process.assign(static_cast<std::size_t>(remote + 1), 0);
  auto handle = [&](const JobRecord& record, int source) {
    ++result.finished;
    ++result.per_process[static_cast<std::size_t>(source)];
    try {
      if (options.on_record) options.on_record(record);
    } catch (const std::exception& e) {
      fail(e.what());
      cancel();
    }
  };
  auto reply = [&](int rank) {
    Message m{Message::Kind::stop, rank, {}, {}};
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!cancelled && !pending.empty()) {
        m.kind = Message::Kind::job;
        m.job = pending.front();
        pending.pop_front();
      }
    }
    transport->send(m);
  };

  const int total = static_cast<int>(jobs.size());
  for (;;) {
    std::deque<Outcome> got;
    bool workers_done = false;
    {
      std::unique_lock<std::mutex> lock(mutex);
      wake.wait_for(lock, poll_interval, [&] { return !outcomes.empty() || exited == started; });
      got.swap(outcomes);
      workers_done = exited == started;
    }
    for (auto& o : got) {
      if (o.record) handle(*o.record, 0);
      else if (!o.error.empty()) {
        fail(o.error);
        cancel();
      }
    }
    while (remote > 0) {
      auto m = transport->poll();
      if (!m) break;
      switch (m->kind) {
        case Message::Kind::request:
          reply(m->peer);
          break;
        case Message::Kind::result:
          if (auto record = decode(m->text)) handle(*record, m->peer);
          else {
            fail("process " + std::to_string(m->peer) + " sent a damaged record");
            cancel();
          }
          reply(m->peer);
          break;
        case Message::Kind::error:
          fail(m->text);
          cancel();
          break;
        case Message::Kind::done:
          --remote_active;
          break;
        default:
          break;
      }
    }
    if (options.interrupt != nullptr && options.interrupt->load() && !cancelled) {
      result.interrupted = true;
      cancel();
    }
    if (options.progress) options.progress(result.finished, total);
    if (workers_done && remote_active == 0) {
      std::lock_guard<std::mutex> lock(mutex);
      if (outcomes.empty()) break;
    }
  }
  for (auto& t : pool) t.join();
  return result;
}

void serve(const JobRunner& run, Transport& transport, int threads, const std::atomic<bool>* interrupt) {
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<Job> queue;
  bool closing = false;  // no more jobs will come
  struct Outcome {
    std::optional<JobRecord> record;
    std::string error;
  };
  std::deque<Outcome> outbox;
  std::atomic<bool> stop{false};
  int exited = 0;

  auto worker = [&] {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, [&] { return !queue.empty() || closing; });
        if (queue.empty()) break;
        job = queue.front();
        queue.pop_front();
      }
      Outcome outcome;
      try {
        outcome.record = run(job, stop);
      } catch (const std::exception& e) {
        outcome.error = e.what();
        if (outcome.error.empty()) outcome.error = "a job failed";
      }
      std::lock_guard<std::mutex> lock(mutex);
      outbox.push_back(std::move(outcome));
      wake.notify_all();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++exited;
    wake.notify_all();
  };

  int refused = 0;
  std::vector<std::thread> pool = start_threads(threads, worker, refused);
  const int started = static_cast<int>(pool.size());
  // Each slot has at most one request out: a request, or a result (which
  // asks for the next job), answered by a job or a stop. Two slots per
  // worker keep a job waiting while one runs, so a worker does not idle for
  // the round trip to the coordinator.
  const int slots = 2 * started;
  int outstanding = 0, retired = 0;
  for (int i = 0; i < slots; ++i) {
    transport.send({Message::Kind::request, 0, {}, {}});
    ++outstanding;
  }
  auto close_if_retired = [&] {
    if (retired < slots) return;
    std::lock_guard<std::mutex> lock(mutex);
    closing = true;
    wake.notify_all();
  };
  for (;;) {
    while (auto m = transport.poll()) {
      std::lock_guard<std::mutex> lock(mutex);
      if (m->kind == Message::Kind::job) {
        --outstanding;
        queue.push_back(m->job);
      } else if (m->kind == Message::Kind::stop) {
        --outstanding;
        ++retired;
      } else if (m->kind == Message::Kind::cancel) {
        stop.store(true);
        closing = true;
      }
      wake.notify_all();
    }
    close_if_retired();
    if (interrupt != nullptr && interrupt->load()) stop.store(true);
    std::deque<Outcome> got;
    bool done = false;
    {
      std::unique_lock<std::mutex> lock(mutex);
      wake.wait_for(lock, poll_interval, [&] { return !outbox.empty(); });
      got.swap(outbox);
    }
    for (auto& o : got) {
      if (o.record) {
        transport.send({Message::Kind::result, 0, {}, encode(*o.record)});
        ++outstanding;
      } else {
        ++retired;  // stopped or failed: this slot asks for nothing more
        if (!o.error.empty()) transport.send({Message::Kind::error, 0, {}, o.error});
      }
    }
    close_if_retired();
    {
      std::lock_guard<std::mutex> lock(mutex);
      done = exited == started && outbox.empty() && outstanding == 0;
    }
    if (done) break;
  }
  for (auto& t : pool) t.join();
  transport.send({Message::Kind::done, 0, {}, {}});
}

}  // namespace rli::sweep
