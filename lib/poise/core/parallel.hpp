#pragma once
// The one worker pool of poise (CG sweeps, gain searches): n independent tasks on a few std::threads that
// take the next index from a shared counter. threads = 0 means "all hardware threads" everywhere.

#include <cstddef>
#include <functional>

namespace poise {

/// The number of threads asked for: `threads`, or the hardware concurrency (at least 1) when it is 0.
unsigned resolve_threads(unsigned threads);

/// The number of workers parallel_for starts for n tasks: min(resolve_threads(threads), n), at least 1.
unsigned worker_count(unsigned threads, std::size_t n);

/// Runs body(worker, i) for every i in [0, n) on worker_count(threads, n) threads; `worker` in
/// [0, worker_count) lets the caller keep per-thread state (e.g. a deep copy of a scene). progress(done, n) is
/// called from the calling thread about every 0.1 s and once at the end (it may be empty). When a body throws,
/// the remaining tasks are skipped and the first exception is rethrown after every worker has stopped.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(unsigned worker, std::size_t i)>& body,
                  const std::function<void(std::size_t done, std::size_t n)>& progress = {});

}  // namespace poise
