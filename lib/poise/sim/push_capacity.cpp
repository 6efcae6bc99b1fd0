#include "poise/sim/push_capacity.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "poise/core/check.hpp"
#include "poise/core/interrupt.hpp"
#include "poise/core/limits.hpp"
#include "poise/ctrl/centroidal_momentum.hpp"

namespace poise::sim {

namespace {

constexpr double kCapacityWatch = 1.0;   // simulated time after the push end [s]
constexpr double kCapacitySettle = 0.5;  // latest push start [s]

bool recovers(PushScenario sc, ctrl::ControllerKind kind, double phi, double impulse) {
  check_interrupt();  // one simulation per call; the worker's catch hands Interrupted to the caller
  sc.controller = kind;
  sc.statics = false;
  // 0.5 s of standing settles the stance; a fall shows within a second of the push end here
  sc.push_start = std::min(sc.push_start, kCapacitySettle);
  sc.duration = std::min(sc.duration, sc.push_start + sc.push_duration + kCapacityWatch);
  const double f = impulse / sc.push_duration;
  sc.f_push_W = Eigen::Vector3d(f * std::cos(phi), f * std::sin(phi), 0.0);
  return run_push(sc, false, true).recovered;
}

}  // namespace

PushCapacity push_capacity(const PushScenario& sc, const std::vector<ctrl::ControllerKind>& controllers,
                           int directions, unsigned threads, int bisection_steps,
                           const std::function<void(int, int)>& progress) {
  POISE_CHECK_ARG(directions >= 1 && directions <= limits::max_push_directions, "1..360 directions");
  POISE_CHECK_ARG(threads >= 1 && threads <= limits::max_push_threads, "1..64 threads");
  POISE_CHECK_ARG(bisection_steps >= 0 && bisection_steps <= 30, "0..30 bisection steps");
  PushCapacity cap;
  cap.name = sc.name;
  cap.duration = sc.push_duration;
  cap.mass = dyn::total_mass(sc.model);
  {
    const InitialStance st = initial_stance(sc);
    dyn::Data data = dyn::make_data(sc.model);
    cap.com_height = ctrl::center_of_mass(sc.model, data, st.q).z();
  }
  cap.reference = cap.mass * std::sqrt(sc.model.gravity_W.norm() * cap.com_height);
  for (ctrl::ControllerKind k : controllers) {
    for (int d = 0; d < directions; ++d) {
      CapacityEntry e;
      e.controller = k;
      e.phi = 2.0 * M_PI * d / directions;
      cap.entries.push_back(e);
    }
  }
  // without a push: does each controller keep the stance at all (direction-independent)
  std::vector<bool> stands(3, false);
  for (ctrl::ControllerKind k : controllers) stands[static_cast<std::size_t>(k)] = recovers(sc, k, 0.0, 0.0);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  std::exception_ptr error;
  const auto work = [&]() {
    for (std::size_t i = next++; i < cap.entries.size(); i = next++) {
     try {
      CapacityEntry& e = cap.entries[i];
      // bracket [lo recovered, hi fell] from the reference impulse, then bisect
      double lo = 0.0, hi = cap.reference;
      if (!stands[static_cast<std::size_t>(e.controller)]) {
        hi = 0.0;
      } else {
        int grow = 0;
        while (recovers(sc, e.controller, e.phi, hi) && grow < 6) {
          ++e.runs;
          lo = hi;
          hi *= 2.0;
          ++grow;
        }
        ++e.runs;
        for (int s = 0; s < bisection_steps && hi > 0.0; ++s) {
          const double mid = 0.5 * (lo + hi);
          ++e.runs;
          (recovers(sc, e.controller, e.phi, mid) ? lo : hi) = mid;
        }
      }
      e.impulse = lo;
      e.impulse_fail = hi;
      e.ratio = lo / cap.reference;
      const int n = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(n, static_cast<int>(cap.entries.size()));
      }
     } catch (...) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      if (!error) error = std::current_exception();
      next = cap.entries.size();
     }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return cap;
}

}  // namespace poise::sim
