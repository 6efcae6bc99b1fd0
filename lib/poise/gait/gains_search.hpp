#pragma once
// The thesis' methodology (Fig. 4.4): search the hip-feedback gains (kp, kd) — and optionally the initial
// hip joint velocity θ̇1(0) — for walking that survives a number of steps; report the feasible region
// (Table 4.3) and the actuation powers (Table 4.4). Multithreaded (std::thread), each cell independent.

#include <functional>
#include <vector>

#include "poise/gait/walker.hpp"

namespace poise::gait {

/// An evenly spaced range a:b:n (n ≥ 1 values; n = 1 gives a).
struct GridRange {
  double min = 0, max = 0;
  int n = 1;
  double value(int i) const { return n <= 1 ? min : min + (max - min) * i / (n - 1); }
};

/// The search grid. hip_rates empty: use the initial state as given.
struct GainsGrid {
  GridRange kp, kd;
  std::vector<double> hip_rates;  ///< initial θ̇1 values [rad/s]
};

/// One grid cell.
struct GainsCell {
  double kp = 0, kd = 0, hip_rate = 0;
  int steps_walked = 0;       ///< completed steps
  bool walked = false;        ///< all requested steps without a fall
  FallReason fall = FallReason::None;
  double power_repo = 0;      ///< [W], the thesis' formula
  double power_hip = 0;       ///< [W], physical |u (θ̇1 − θ̇2)|
  double last_step_time = 0;  ///< [s]
  double step_time_change = 0;///< |T_N − T_{N−1}| of the last two steps [s]: small when settled
  double mean_speed = 0;      ///< distance between first and last contact / time [m/s]
};

/// All cells (kp slowest, then kd, then hip rate) and the feasible ranges.
struct GainsResult {
  std::vector<GainsCell> cells;
  int feasible = 0;                     ///< cells that walked all steps
  double kp_min = 0, kp_max = 0, kd_min = 0, kd_max = 0;  ///< bounding box of the feasible cells
};

/// Runs the search on `threads` threads (0: all hardware threads; poise::parallel_for). `progress(done, total)` is called from the calling thread
/// while the workers run (may be empty).
/// \pre walker.model == ModelType::Kneed.
GainsResult gains_search(const Walker& walker, const WalkState& initial, const GainsGrid& grid, int steps,
                         const StepOptions& opt, int threads,
                         const std::function<void(int done, int total)>& progress);

}  // namespace poise::gait
