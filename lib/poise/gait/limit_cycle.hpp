#pragma once
// Period-one limit cycles of a walker: the fixed point of the step-to-step map on the post-heel-strike
// section by Newton's method (finite-difference Jacobian), and its Floquet multipliers (the eigenvalues of
// the map's Jacobian at the fixed point; the gait is stable iff all |λ| < 1).

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "poise/gait/walker.hpp"

namespace poise::gait {

/// Newton and Jacobian settings.
struct LimitCycleOptions {
  StepOptions step;          ///< integrator settings of each step
  int warmup_steps = 10;     ///< steps walked from the guess before Newton starts (0: none)
  int period = 1;            ///< steps per cycle k: fixed point of the k-fold step map (1 = period one)
  int max_iterations = 30;
  double tolerance = 1e-10;  ///< on ‖P(x) − x‖∞ (section units: rad, rad/s)
  double fd_step = 1e-6;     ///< central-difference step of the Jacobian
  /// event bracket used by every step map here [s]: the Jacobian quotient amplifies event-time errors by
  /// 1/fd_step, so events are located to round-off (1e-10 s would perturb the multipliers by ~1e-3)
  double event_tol = 1e-14;
};

/// A period-one cycle (or why none was found).
struct LimitCycle {
  bool applicable = true;   ///< false on grounds where the step map depends on the position (circle)
  bool converged = false;
  std::string message;      ///< reason when not converged / not applicable
  WalkState state;          ///< post-heel-strike state on the cycle
  Eigen::VectorXd x;        ///< its section coordinates
  double residual = 0;      ///< ‖P(x) − x‖∞
  int iterations = 0;
  StepRecord step;          ///< the first step along the cycle (period one: period = step.time, ...)
  std::vector<StepRecord> steps;  ///< all k steps of the cycle
  double period = 0;        ///< duration of the whole cycle (sum of the k step times)
  Eigen::MatrixXd jacobian; ///< dP/dx at the fixed point
  std::vector<std::complex<double>> floquet;  ///< multipliers, by decreasing modulus
  double max_abs = 0;       ///< largest |λ|
  bool stable = false;      ///< max_abs < 1
};

/// Sums, means and extremes over the k steps of a converged cycle (units of the walker: m, s, W, J; the
/// simplest walker's are nondimensional).
struct CycleStatistics {
  double length = 0;              ///< Σ step lengths of the cycle
  double mean_step_length = 0;    ///< Σ (step length / k)
  double mean_speed = 0;          ///< length / period
  double power_repo = 0;          ///< Σ ∫|u θ̇2| dt / period (the thesis' formula)
  double power_hip = 0;           ///< Σ ∫|u (θ̇1 − θ̇2)| dt / period (physical hip power)
  double hip_work_per_step = 0;   ///< Σ net hip work / k
  double clearance = 0;           ///< largest swing-foot clearance of the steps
  double hip_vx_min = 1e300, hip_vx_max = -1e300;  ///< range of the hip velocity along x
};

/// The statistics of `cycle` (its steps and period). \throws poise::InvalidArgument when it has no steps.
CycleStatistics cycle_statistics(const LimitCycle& cycle);

/// k-step map on the section: x → x after k steps (false when the walker falls); records the k steps.
bool step_map(const Walker& walker, const Eigen::VectorXd& x, const StepOptions& opt, int k,
              Eigen::VectorXd& x_next, std::vector<StepRecord>& records);

/// Finds the period-k cycle (k = opt.period) near `guess`.
LimitCycle find_limit_cycle(const Walker& walker, const WalkState& guess, const LimitCycleOptions& opt);

}  // namespace poise::gait
