#pragma once
// SIGINT / SIGTERM set a flag the runner polls between trials, so a run
// stops cleanly instead of dying mid-write. One guard at a time.

#include <atomic>

namespace rli {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  const std::atomic<bool>& flag() const;
  bool interrupted() const { return flag().load(); }
};

}  // namespace rli
