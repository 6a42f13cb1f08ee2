#include "lib/interrupt.h"

#include <csignal>

namespace rli {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }
using Handler = void (*)(int);
Handler g_old_int = SIG_DFL, g_old_term = SIG_DFL;
}  // namespace

InterruptGuard::InterruptGuard() {
  g_stop.store(false);
  g_old_int = std::signal(SIGINT, on_signal);
  g_old_term = std::signal(SIGTERM, on_signal);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, g_old_int);
  std::signal(SIGTERM, g_old_term);
}

const std::atomic<bool>& InterruptGuard::flag() const { return g_stop; }

}  // namespace rli
