#pragma once
// SIGINT / SIGTERM set a flag the runner polls between trials, so a run
// stops cleanly instead of dying mid-write. The first signal only sets the
// flag and says so on stderr at once (a trial can be long); a second one of
// the same kind gets the default action (the program dies at once, as a user
// pressing Ctrl-C twice expects; finished replications are already on disk).
// One guard at a time.

#include <atomic>
#include <string>

namespace rli {

class InterruptGuard {
 public:
  // program names the lines written on the first signal; empty: silent.
  explicit InterruptGuard(const std::string& program = "");
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  const std::atomic<bool>& flag() const;
  bool interrupted() const { return flag().load(); }
  int signal_number() const;  // the first signal received, 0 if none
};

}  // namespace rli
