#pragma once
// Garcia, Chatterjee, Ruina & Coleman (1998) "simplest walking model" (theory dynamics.md §5.3), in its
// nondimensional form (g = l = 1, foot/hip mass ratio β → 0) on a slope γ [rad]:
//   θ̈ = sin(θ − γ),  φ̈ = sin φ (θ̇² − cos(θ − γ)) + sin(θ − γ),
// θ the stance-leg angle from the slope normal, φ the angle between the legs; heel strike when φ − 2θ
// crosses 0 upward with θ < −|θ0|/2 (the scuffing crossing near φ = 0 at mid-stance is ignored), then
//   θ⁺ = −θ⁻, φ⁺ = −2θ⁻, θ̇⁺ = cos(2θ⁻) θ̇⁻, φ̇⁺ = cos(2θ⁻)(1 − cos 2θ⁻) θ̇⁻.
// Times are in units of sqrt(l/g), lengths in units of l.

#include <Eigen/Dense>

#include "poise/gait/step.hpp"

namespace poise::gait {

/// Simplest-walker parameters.
struct SimplestParams {
  double slope = 0.009;  ///< γ [rad], 0 < γ (downhill in the walking direction)
};

/// Heel-strike map of the simplest walker: (θ, φ, θ̇, φ̇)⁻ → (θ, φ, θ̇, φ̇)⁺.
Eigen::Vector4d simplest_heel_strike(const Eigen::Vector4d& x_minus);

/// The swing-phase vector field (θ̇, φ̇, θ̈, φ̈) at x = (θ, φ, θ̇, φ̇).
Eigen::Vector4d simplest_rhs(const SimplestParams& params, const Eigen::Vector4d& x);

/// One step from x = (θ, φ, θ̇, φ̇) at the start of the step. Samples carry theta = (θ, φ).
/// record.length = 2 sin|θ⁻| (foot to foot, along the slope), record.time nondimensional.
StepOutcome simplest_step(const SimplestParams& params, const Eigen::Vector4d& x, const StepOptions& opt,
                          double t_start, int step_index);

}  // namespace poise::gait
