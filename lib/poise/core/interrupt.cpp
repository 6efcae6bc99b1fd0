#include "poise/core/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <ctime>

namespace poise {

namespace {
// lock-free, so that the signal handler may set it (std::atomic<bool> is lock-free on every target we build)
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the interrupt flag must be usable in a signal handler");
// when the first signal arrived [ns, CLOCK_MONOTONIC], 0 before
std::atomic<long long> g_first_ns{0};
static_assert(std::atomic<long long>::is_always_lock_free, "the time stamp must be usable in a signal handler");

// One Ctrl-C is often delivered twice within microseconds: timeout(1) signals its child and then the child's
// process group, and a terminal signals the whole foreground group. A repeat this soon is the same request.
constexpr long long kRepeatWindowNs = 500'000'000;

long long monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe (POSIX)
  return static_cast<long long>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}

extern "C" void on_interrupt_signal(int) {
  const long long now = monotonic_ns();
  const long long first = g_first_ns.load(std::memory_order_relaxed);
  g_interrupted.store(true, std::memory_order_relaxed);
  if (first == 0) {
    g_first_ns.store(now, std::memory_order_relaxed);
    return;
  }
  if (now - first < kRepeatWindowNs) {
    return;
  }
  // a second, deliberate request: terminate at once, for a loop that never polls (write and _exit only:
  // nothing else is async-signal-safe)
  static const char msg[] = "poise: interrupted\n";
  [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, msg, sizeof msg - 1);
  _exit(130);
}
}  // namespace

void install_interrupt_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupt_requested() { return g_interrupted.load(std::memory_order_relaxed); }

void check_interrupt() {
  if (interrupt_requested()) {
    throw Interrupted();
  }
}

void request_interrupt() { g_interrupted.store(true, std::memory_order_relaxed); }

void clear_interrupt() {
  g_interrupted.store(false, std::memory_order_relaxed);
  g_first_ns.store(0, std::memory_order_relaxed);
}

}  // namespace poise
