#pragma once
// Cooperative interruption of long runs: the CLI installs a SIGINT/SIGTERM handler that only sets a flag;
// long loops (integrators, searches, sweeps) poll it and unwind by throwing Interrupted, so that files are
// closed and the process exits with a message instead of dying mid-write. A second Ctrl-C (half a second or
// more after the first; repeats sooner are the same request delivered twice) exits at once with status 130.

#include <stdexcept>

namespace poise {

/// Thrown by check_interrupt() once an interrupt was requested.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

/// Installs the SIGINT/SIGTERM handlers (idempotent). Only the CLI calls it; a library user keeps its own.
void install_interrupt_handler();

/// True once SIGINT/SIGTERM arrived (or request_interrupt() was called). Lock-free, callable from any thread.
bool interrupt_requested();

/// Throws Interrupted when interrupt_requested(). Never let it escape a std::thread: a worker catches it and
/// hands it to the thread that joins (parallel_for does), or polls interrupt_requested() and stops.
void check_interrupt();

/// Sets / clears the flag by hand (tests, embedding applications).
void request_interrupt();
void clear_interrupt();

}  // namespace poise
