#include "poise/gait/gains_search.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "poise/core/check.hpp"
#include "poise/core/parallel.hpp"
#include "poise/core/limits.hpp"

namespace poise::gait {

GainsResult gains_search(const Walker& walker, const WalkState& initial, const GainsGrid& grid, int steps,
                         const StepOptions& opt, int threads,
                         const std::function<void(int done, int total)>& progress) {
  POISE_CHECK_ARG(walker.model == ModelType::Kneed, "the gains search is for the kneed walker");
  POISE_CHECK_ARG(grid.kp.n >= 1 && grid.kd.n >= 1, "grid sizes must be >= 1");
  POISE_CHECK_ARG(threads >= 0, "the number of threads must be >= 0 (0: all hardware threads)");
  POISE_CHECK_ARG(steps >= 1, "at least one step");
  const std::vector<double> rates =
      grid.hip_rates.empty() ? std::vector<double>{initial.theta_dot(0)} : grid.hip_rates;
  const int nr = static_cast<int>(rates.size());
  POISE_CHECK_ARG(static_cast<double>(grid.kp.n) * grid.kd.n * nr <= limits::max_gains_cells,
                  "at most " + std::to_string(static_cast<long long>(limits::max_gains_cells)) +
                      " grid cells (kp values x kd values x hip rates)");
  const int total = grid.kp.n * grid.kd.n * nr;
  GainsResult res;
  res.cells.resize(total);
  StepOptions o = opt;
  o.record = false;

  // one walker copy per worker (the gains are set per cell)
  const unsigned nw = worker_count(static_cast<unsigned>(threads), static_cast<std::size_t>(total));
  std::vector<Walker> walkers(nw, walker);
  auto cell = [&](unsigned worker, std::size_t index) {
    const int idx = static_cast<int>(index);
    Walker& w = walkers[worker];
    const int ir = idx % nr, ikd = (idx / nr) % grid.kd.n, ikp = idx / (nr * grid.kd.n);
    GainsCell& c = res.cells[idx];
    c.kp = grid.kp.value(ikp);
    c.kd = grid.kd.value(ikd);
    c.hip_rate = rates[ir];
    w.gains = HipGains{c.kp, c.kd};
    WalkState s = initial;
    s.theta_dot(0) = c.hip_rate;
    const WalkResult r = walk(w, s, steps, o);
    c.steps_walked = static_cast<int>(r.steps.size());
    c.walked = !r.fell;
    c.fall = r.fall;
    c.power_repo = r.power_repo;
    c.power_hip = r.power_hip;
    if (!r.steps.empty()) {
      c.last_step_time = r.steps.back().time;
      double t = 0;
      for (const auto& st : r.steps) {
        t += st.time;
      }
      c.mean_speed = (r.contacts.back() - r.contacts.front()).norm() / t;
    }
    if (r.steps.size() >= 2) {
      c.step_time_change = std::abs(r.steps.back().time - r.steps[r.steps.size() - 2].time);
    }
  };
  std::function<void(std::size_t, std::size_t)> report;
  if (progress) {
    report = [&](std::size_t done, std::size_t all) { progress(static_cast<int>(done), static_cast<int>(all)); };
  }
  parallel_for(static_cast<std::size_t>(total), static_cast<unsigned>(threads), cell, report);

  // bounding box of the feasible region
  bool first = true;
  for (const auto& c : res.cells) {
    if (!c.walked) {
      continue;
    }
    ++res.feasible;
    if (first) {
      res.kp_min = res.kp_max = c.kp;
      res.kd_min = res.kd_max = c.kd;
      first = false;
    }
    res.kp_min = std::min(res.kp_min, c.kp);
    res.kp_max = std::max(res.kp_max, c.kp);
    res.kd_min = std::min(res.kd_min, c.kd);
    res.kd_max = std::max(res.kd_max, c.kd);
  }
  return res;
}

}  // namespace poise::gait
