// The worker pool: every task runs exactly once, per-worker indices, progress, errors.
#include "poise/core/parallel.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <vector>

TEST_CASE("parallel_for: every index once, worker ids in range, final progress", "[core]") {
  for (unsigned threads : {0u, 1u, 3u}) {
    const std::size_t n = 1000;
    std::vector<std::atomic<int>> hits(n);
    const unsigned nw = poise::worker_count(threads, n);
    std::atomic<bool> bad_worker{false};
    std::size_t last_done = 0, last_total = 0;
    poise::parallel_for(
        n, threads,
        [&](unsigned w, std::size_t i) {
          bad_worker = bad_worker || w >= nw;
          ++hits[i];
        },
        [&](std::size_t done, std::size_t total) {
          last_done = done;
          last_total = total;
        });
    INFO("threads " << threads);
    CHECK_FALSE(bad_worker);
    bool once = true;
    for (const auto& h : hits) once = once && h == 1;
    CHECK(once);
    CHECK(last_done == n);
    CHECK(last_total == n);
  }
  CHECK(poise::resolve_threads(0) >= 1);
  CHECK(poise::resolve_threads(5) == 5);
  CHECK(poise::worker_count(8, 3) == 3);
  CHECK(poise::worker_count(8, 0) == 1);
}

TEST_CASE("parallel_for: the first exception is rethrown after the workers stop", "[core]") {
  CHECK_THROWS_WITH(poise::parallel_for(100, 2,
                                        [](unsigned, std::size_t i) {
                                          if (i == 17) throw std::runtime_error("task 17");
                                        }),
                    "task 17");
  std::size_t calls = 0;
  poise::parallel_for(0, 2, [&](unsigned, std::size_t) { ++calls; });
  CHECK(calls == 0);
}
