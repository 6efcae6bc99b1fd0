#pragma once
// Generalized inertia matrix (GIM) by composite bodies, its reaction counterpart RIM, and the matrices of
// convective inertia MCI / RMCI (theory/dynamics.md §2.3–2.4).

#include <Eigen/Core>

#include "poise/dyn/model.hpp"

namespace poise::dyn {

/// GIM I(q) (nv x nv, symmetric positive definite) by composite bodies, O(n * depth), and the reaction
/// inertia matrix RIM I_r(q) = N'_d^T N_l^T M N_l N_d (nv x nv, not symmetric): row i maps qdd to the
/// inertial part of the JARF of joint i. \returns data.mass_matrix; data.reaction_inertia_matrix is filled too.
/// Units: kg m^2, kg m, kg.
const Eigen::MatrixXd& generalized_inertia(const Model& model, Data& data, const Eigen::VectorXd& q);

/// Matrix of convective inertia in Saha's COM form, C = N^T (M Ndot + W M E N) (nv x nv), with C qd = h
/// (the VCI) and dI/dt - 2C skew-symmetric; and the reaction counterpart RMCI C_r (C_r qd = h_r, the RVCI).
/// O(sum of depth^2). \returns data.convective_inertia_matrix; data.reaction_convective_inertia_matrix is filled too.
const Eigen::MatrixXd& convective_inertia(const Model& model, Data& data, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& qd);

namespace detail {
/// Composite bodies about the W origin (after forward_kinematics): data.composite_mass,
/// composite_first_moment_W, composite_inertia_W.
void composite_bodies(const Model& model, Data& data);
}  // namespace detail

}  // namespace poise::dyn
