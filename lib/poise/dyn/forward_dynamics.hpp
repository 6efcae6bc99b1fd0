#pragma once
// Forward dynamics: the O(n) recursion (articulated form of Saha's U D U^T decomposition of the GIM,
// theory/dynamics.md §3) and, as a cross-check, GIM (composite bodies) + Cholesky.

#include <Eigen/Core>

#include "poise/dyn/model.hpp"

namespace poise::dyn {

/// Accelerations qdd (nv) from q, qd, tau (nv each) with gravity model.gravity_W and optional external
/// wrenches (6 x nv, as in inverse_dynamics). O(n). \returns data.qdd [rad/s^2 | m/s^2];
/// data.articulated_joint_inertia holds the diagonal D of I = U D U^T.
const Eigen::VectorXd& forward_dynamics(const Model& model, Data& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                        const Matrix6Xd* w_ext_W = nullptr);

/// Same answer by I(q) qdd = tau - h - gamma + tau_E with the GIM and a Cholesky factorization, O(n^3).
const Eigen::VectorXd& forward_dynamics_cholesky(const Model& model, Data& data, const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                                 const Matrix6Xd* w_ext_W = nullptr);

}  // namespace poise::dyn
