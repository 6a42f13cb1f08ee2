#include "experiments/lib/interrupt.h"

#include <csignal>

namespace rli {

namespace {
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

extern "C" void on_signal(int sig) {
  if (g_signal == 0) g_signal = sig;
  g_stop.store(true);
}

struct sigaction g_old_int {}, g_old_term {};

void install(int sig, struct sigaction* old) {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // the second signal: default action
  sigaction(sig, &sa, old);
}
}  // namespace

InterruptGuard::InterruptGuard() {
  g_stop.store(false);
  g_signal = 0;
  install(SIGINT, &g_old_int);
  install(SIGTERM, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>& InterruptGuard::flag() const { return g_stop; }

int InterruptGuard::signal_number() const { return g_signal; }

}  // namespace rli
