#include "experiments/lib/interrupt.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace rli {

namespace {
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

// Written by the handler with write(2), the only output that is safe there.
char g_message[512];
std::size_t g_message_length = 0;

extern "C" void on_signal(int sig) {
  const bool first = g_signal == 0;
  if (first) g_signal = sig;
  g_stop.store(true);
  if (first && g_message_length > 0) {
    const int saved = errno;
    (void)!::write(2, g_message, g_message_length);
    errno = saved;
  }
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

InterruptGuard::InterruptGuard(const std::string& program) {
  g_stop.store(false);
  g_signal = 0;
  g_message_length = 0;
  if (!program.empty()) {
    const std::string text = std::string(isatty(2) ? "\n" : "") + program +
                             ": interrupt received: stopping after the current trials, finished replications are "
                             "kept; interrupt again to stop at once\n";
    g_message_length = std::min(text.size(), sizeof g_message);
    std::memcpy(g_message, text.data(), g_message_length);
  }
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
