#pragma once
// The Goswami–Thuilot–Espiau compass gait (theory dynamics.md §5.4): two rigid legs with point masses m at
// distance a from the foot (b from the hip), a point hip mass mH, passive, on any ground of ground.hpp.
// Same angle convention as the kneed walker: θ1 stance leg (foot → hip, ≈ π), θ2 swing leg (hip → foot).

#include <Eigen/Dense>

#include "poise/gait/chain.hpp"
#include "poise/gait/ground.hpp"
#include "poise/gait/step.hpp"

namespace poise::gait {

/// Compass-gait parameters (SI).
struct CompassParams {
  double m = 5;      ///< leg mass [kg]
  double mH = 10;    ///< hip mass [kg]
  double a = 0.5;    ///< leg mass from the foot [m]
  double b = 0.5;    ///< leg mass from the hip [m]; leg length l = a + b
  double g = 9.81;   ///< gravity [m/s²]
};

/// Immutable model: the 2-link chain (stance leg with the hip mass at its tip, swing leg).
struct CompassModel {
  CompassParams params;
  Chain chain;
};

/// \throws poise::InvalidArgument if a mass is negative or a, b are not positive.
CompassModel make_compass_model(const CompassParams& params);

/// Heel strike with leg exchange: post (θ⁺, θ̇⁺) with θ⁺ = (π + θ2, θ1 − π) from the pre-impact state.
std::pair<VecN, VecN> compass_heel_strike(const CompassModel& model, const VecN& theta, const VecN& theta_dot);

/// Total mechanical energy about the stance foot [J].
double compass_energy(const CompassModel& model, const VecN& theta, const VecN& theta_dot);

/// One step from the post-heel-strike state (2 angles, 2 rates), stance foot at p_WS. Mid-swing foot
/// scuffing is ignored (heel strike is a downward crossing with the swing foot ahead of the stance foot).
StepOutcome compass_step(const CompassModel& model, const Ground& ground, const Eigen::Vector2d& p_WS,
                         const VecN& theta, const VecN& theta_dot, const StepOptions& opt, double t_start,
                         int step_index);

}  // namespace poise::gait
