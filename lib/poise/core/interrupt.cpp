#include "poise/core/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace poise {

namespace {
// lock-free, so that the signal handler may set it (std::atomic<bool> is lock-free on every target we build)
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the interrupt flag must be usable in a signal handler");

extern "C" void on_interrupt_signal(int sig) {
  g_interrupted.store(true, std::memory_order_relaxed);
  // the next one terminates at once, for a loop that never polls
  std::signal(sig, SIG_DFL);
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_interrupt_signal);
  std::signal(SIGTERM, on_interrupt_signal);
}

bool interrupt_requested() { return g_interrupted.load(std::memory_order_relaxed); }

void check_interrupt() {
  if (interrupt_requested()) {
    throw Interrupted();
  }
}

void request_interrupt() { g_interrupted.store(true, std::memory_order_relaxed); }

void clear_interrupt() { g_interrupted.store(false, std::memory_order_relaxed); }

}  // namespace poise
