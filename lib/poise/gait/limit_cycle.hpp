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
  StepRecord step;          ///< the step along the cycle (period = step.time, step.length, ...)
  Eigen::MatrixXd jacobian; ///< dP/dx at the fixed point
  std::vector<std::complex<double>> floquet;  ///< multipliers, by decreasing modulus
  double max_abs = 0;       ///< largest |λ|
  bool stable = false;      ///< max_abs < 1
};

/// Step-to-step map on the section: x → x⁺ (false when the walker falls).
bool step_map(const Walker& walker, const Eigen::VectorXd& x, const StepOptions& opt, Eigen::VectorXd& x_next,
              StepRecord& record);

/// Finds the period-one cycle near `guess`.
LimitCycle find_limit_cycle(const Walker& walker, const WalkState& guess, const LimitCycleOptions& opt);

}  // namespace poise::gait
