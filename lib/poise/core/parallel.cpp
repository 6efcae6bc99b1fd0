#include "poise/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "poise/core/interrupt.hpp"

namespace poise {

unsigned resolve_threads(unsigned threads) {
  return threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
}

unsigned worker_count(unsigned threads, std::size_t n) {
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(resolve_threads(threads), n)));
}

void parallel_for(std::size_t n, unsigned threads, const std::function<void(unsigned, std::size_t)>& body,
                  const std::function<void(std::size_t, std::size_t)>& progress) {
  const unsigned nw = worker_count(threads, n);
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_mutex;
  auto work = [&](unsigned w) {
    for (std::size_t i = next++; i < n && !failed.load(); i = next++) {
      try {
        check_interrupt();  // Ctrl-C stops every worker; the caller rethrows Interrupted
        body(w, i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!first_error) {
          first_error = std::current_exception();
        }
        failed = true;
      }
      ++done;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < nw; ++w) {
    pool.emplace_back(work, w);
  }
  if (progress) {
    // the calling thread reports; worker 0 runs on its own thread so that reports keep coming
    pool.emplace_back(work, 0u);
    while (done.load() < n && !failed.load()) {
      progress(done.load(), n);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  } else {
    work(0);
  }
  for (auto& t : pool) {
    t.join();
  }
  if (first_error) {
    std::rethrow_exception(first_error);
  }
  if (progress) {
    progress(n, n);
  }
}

}  // namespace poise
