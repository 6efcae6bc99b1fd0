#pragma once
// Planar serial chain pinned at its first joint (the stance foot), described by absolute link angles measured
// from the downward vertical, positive toward +x: link i points along u(θi) = (sin θi, −cos θi). This is the
// common kinematic/dynamic core of the kneed walker (3 links, then 2), the compass gait (2 links + hip mass).
//
// Frames: W is the world (x horizontal, y up against gravity); positions returned here are relative to the
// pinned first joint S (the stance foot), expressed in W [m].

#include <vector>

#include <Eigen/Dense>

namespace poise::gait {

/// Up to three links: fixed-capacity Eigen types (no heap).
using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;

/// The 2-vector (a, b) as a VecN.
inline VecN vec2(double a, double b) {
  VecN v(2);
  v << a, b;
  return v;
}
using MatN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;

/// One rigid link of a chain.
struct ChainLink {
  double m = 0;  ///< mass [kg]
  double I = 0;  ///< moment of inertia about its own centre of mass [kg m²]
  double a = 0;  ///< distance of the centre of mass from the proximal joint, along the link [m]
  double l = 0;  ///< length, proximal joint to distal joint [m]
  double tip_mass = 0;  ///< point mass at the distal joint (e.g. the hip mass of the compass gait) [kg]
};

/// Immutable chain model with the precomputed inertial coefficients.
struct Chain {
  std::vector<ChainLink> links;  ///< from the pinned joint outward (1..3 links)
  double g = 9.8;                ///< gravity [m/s²], along −y of W
  MatN c;                        ///< c(i,j) = Σ_k m_k r_ki r_kj [kg m²] (r_ki: lever of body k on link i)
  VecN d;                        ///< d(i) = Σ_k m_k r_ki, first mass moment carried by link i [kg m]
  double total_mass = 0;         ///< [kg]
};

/// Builds a chain and its coefficients.
/// \throws poise::InvalidArgument if there are 0 or more than 3 links, or a mass/length is negative.
Chain make_chain(const std::vector<ChainLink>& links, double g);

/// u(φ) = (sin φ, −cos φ), the unit vector of a link at absolute angle φ (W, dimensionless).
Eigen::Vector2d link_direction(double phi);

/// Mass matrix M(θ) (n × n) [kg m²] of the pinned chain: M_ij = c_ij cos(θi − θj) + δ_ij I_i.
MatN mass_matrix(const Chain& chain, const VecN& theta);

/// Velocity-product and gravity terms h(θ, θ̇) (n) [N m]: M θ̈ + h = Q.
VecN bias_forces(const Chain& chain, const VecN& theta, const VecN& theta_dot);

/// Kinetic energy [J] of the pinned chain.
double kinetic_energy(const Chain& chain, const VecN& theta, const VecN& theta_dot);

/// Potential energy [J] relative to the pinned joint (height measured along y of W).
double potential_energy(const Chain& chain, const VecN& theta);

/// Position of the distal end of link `link` (0-based) relative to the pinned joint, in W [m].
Eigen::Vector2d joint_position(const Chain& chain, const VecN& theta, int link);

/// Velocity of the distal end of link `link` in W [m/s] (pinned first joint at rest).
Eigen::Vector2d joint_velocity(const Chain& chain, const VecN& theta, const VecN& theta_dot, int link);

/// Centre of mass of the whole chain relative to the pinned joint, in W [m].
Eigen::Vector2d centre_of_mass(const Chain& chain, const VecN& theta);

/// Angular momentum [kg m²/s] of the whole chain about the point p_SO (relative to the pinned joint, in W)
/// when the pinned joint moves with velocity v_S (W, m/s): explicit Σ (I ω + m (r − p) × v), computed from
/// positions and velocities (an independent route to the mass-matrix formulas).
double angular_momentum_about(const Chain& chain, const VecN& theta, const VecN& theta_dot,
                              const Eigen::Vector2d& p_SO, const Eigen::Vector2d& v_S);

/// Impact at a new pinned point: post-impact joint rates of the chain `post` (already relabelled, angles
/// theta_post) given the pre-impact velocity v_S_minus [m/s] of its (new) pinned joint and the pre-impact
/// absolute link rates theta_dot_minus (relabelled). Impulse only at the new pinned joint; floating-base
/// angular-momentum balance: θ̇⁺ = M⁻¹ (Bᵀ v⁻ + M θ̇⁻), B(:,i) = d_i u'(θi).
VecN pinned_impact(const Chain& post, const VecN& theta_post, const VecN& theta_dot_minus,
                   const Eigen::Vector2d& v_S_minus);

/// Ground impulse [N s] (in W) at the new pinned joint for the same impact: P = m_tot v_G⁺ − m_tot v_G⁻.
Eigen::Vector2d pinned_impact_impulse(const Chain& post, const VecN& theta_post,
                                      const VecN& theta_dot_minus, const Eigen::Vector2d& v_S_minus,
                                      const VecN& theta_dot_plus);

}  // namespace poise::gait
