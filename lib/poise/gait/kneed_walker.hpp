#pragma once
// The underactuated (self-excited) kneed biped of thesis ch. 4 (theory dynamics.md §5.1): phase 1 knee free
// with hip torque u = kp θ3 + kd θ̇3 and knee damping, knee-strike impact (knee locks), phase 2 knee locked
// and passive, heel strike with leg exchange (angular-momentum balance). Point feet, pinned stance foot.
//
// Angles: absolute, from the downward vertical, positive toward +x of W; θ1 stance leg (foot → hip, ≈ π),
// θ2 swing thigh (hip → knee), θ3 swing shank (knee → foot). The walker moves toward −x.

#include <Eigen/Dense>

#include "poise/gait/chain.hpp"
#include "poise/gait/ground.hpp"
#include "poise/gait/step.hpp"

namespace poise::gait {

/// Physical parameters (SI). Index 1: stance/whole leg, 2: thigh, 3: shank.
struct KneedParams {
  double m1 = 4, m2 = 2, m3 = 2;          ///< masses [kg]
  double l1 = 0.8, l2 = 0.4, l3 = 0.4;    ///< lengths [m]
  double a1 = 0.4;  ///< stance-leg centre of mass from the foot [m]
  double a2 = 0.2;  ///< thigh centre of mass from the hip [m]
  double a3 = 0.2;  ///< shank centre of mass from the knee [m]
  double I1 = 0.21, I2 = 0.027, I3 = 0.027;  ///< inertias about the centres of mass [kg m²]
  double g = 9.8;                          ///< gravity [m/s²]
  double knee_damping = 0.15;              ///< viscous knee damping G, phase 1 only [N m s/rad]
  /// the swing leg with the knee locked (phase 2): mass [kg], inertia about its centre [kg m²], centre
  /// from the hip [m]; the thesis uses the stance-leg values m1, I1 and l1 − a1
  double locked_m = 4, locked_I = 0.21, locked_b = 0.4;
  double foot_radius = 0;  ///< curved-feet set only; recorded, not modelled (point feet) [m]
};

/// Table 4.1 "normal feet" (theory §5.1; the thesis code's parameters.m).
KneedParams table41_normal();

/// The commented "curved feet" set of the thesis code (point feet here; foot_radius kept for reference).
KneedParams table41_curved();

/// Hip feedback gains of u = kp θ3 + kd θ̇3.
struct HipGains {
  double kp = 0;  ///< [N m/rad]
  double kd = 0;  ///< [N m s/rad]
};

/// Immutable model: the two chains built from the parameters.
struct KneedModel {
  KneedParams params;
  Chain phase1;  ///< stance leg, thigh, shank (3 links)
  Chain phase2;  ///< stance leg, locked swing leg (2 links)
};

/// \throws poise::InvalidArgument on non-positive lengths/masses or negative damping.
KneedModel make_kneed_model(const KneedParams& params);

/// Knee-strike impact: θ̇⁺ = θ̇⁻ + M⁻¹(0, ι, −ι)ᵀ with ι such that θ̇2⁺ = θ̇3⁺ (M of phase 1 at θ).
VecN knee_strike_impact(const KneedModel& model, const VecN& theta, const VecN& theta_dot_minus);

/// Heel strike with leg exchange from the phase-2 state (θ_st, θ_sw, ω_st, ω_sw) [rad, rad/s].
/// \return post-impact (θ⁺, θ̇⁺) of phase 1 in the new labelling: θ⁺ = (π + θ_sw, θ_st − π, θ_st − π).
std::pair<VecN, VecN> heel_strike_impact(const KneedModel& model, const Eigen::Vector2d& theta,
                                         const Eigen::Vector2d& theta_dot);

/// Total mechanical energy of phase 1 / phase 2 about the stance foot [J].
double phase1_energy(const KneedModel& model, const VecN& theta, const VecN& theta_dot);
double phase2_energy(const KneedModel& model, const VecN& theta, const VecN& theta_dot);

/// Simulates one step from the post-heel-strike state (θ, θ̇) (3 each) with the stance foot at p_WS.
/// t_start is only used to stamp the samples.
StepOutcome kneed_step(const KneedModel& model, const HipGains& gains, const Ground& ground,
                       const Eigen::Vector2d& p_WS, const VecN& theta, const VecN& theta_dot,
                       const StepOptions& opt, double t_start, int step_index);

}  // namespace poise::gait
