#pragma once
// Recursive O(n) inverse dynamics with joint-axis reaction forces (JARF), gravity vector and vector of
// convective inertia (theory/dynamics.md §2.3–2.5, §3). One forward pass (twists and twist rates of the
// link origins O_i) and one backward pass (wrenches transmitted through the joints); the torque is the
// projection of the transmitted wrench on p_i and the JARF its projection on the complement p'_i = Δ p_i,
// i.e. the dual and real parts of the dual projection e_hat_i . w_hat_i.

#include <Eigen/Core>

#include "poise/dyn/model.hpp"

namespace poise::dyn {

/// Joint torques tau = I(q) qdd + C(q, qd) qd + gamma(q) - tau_E for given q, qd, qdd (each nv) with gravity
/// model.gravity_W. Optional `w_ext_W` (6 x nv): external wrench on link i, column i = [moment about O_i;
/// force] in W [N m; N]. \returns data.tau (nv) [N m | N]; data.joint_reaction (nv) receives the joint-axis reaction
/// forces [N] (revolute; for prismatic joints the reaction moment about the axis [N m]). data.n_W/f_W hold
/// the transmitted wrenches.
const Eigen::VectorXd& inverse_dynamics(const Model& model, Data& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                        const Matrix6Xd* w_ext_W = nullptr);

/// Gravity vector gamma(q) (nv) = inverse_dynamics(q, 0, 0); data.joint_reaction receives its reaction counterpart.
const Eigen::VectorXd& gravity_torque(const Model& model, Data& data, const Eigen::VectorXd& q);

/// Vector of convective inertia h = C(q, qd) qd (nv), without gravity; data.joint_reaction receives the RVCI h_r.
const Eigen::VectorXd& convective_torque(const Model& model, Data& data, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd);

/// Floating-base inverse dynamics (needs model.num_floating == 6): the joint accelerations qdd[6..] are
/// prescribed and qdd[0..5] ignored; the base accelerations are solved from the 6 unactuated base rows
/// I_bb qdd_b = -(I_bj qdd_j + h_b + gamma_b - tau_E,b). \returns data.tau (base entries ~0); data.qdd holds
/// the full acceleration, data.joint_reaction the JARF.
const Eigen::VectorXd& floating_base_inverse_dynamics(const Model& model, Data& data, const Eigen::VectorXd& q,
                                                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                                      const Matrix6Xd* w_ext_W = nullptr);

namespace detail {
/// Backward/forward passes after forward_kinematics: gravity g_W, accelerations qdd (nullptr = 0).
void rnea(const Model& model, Data& data, const Eigen::VectorXd& qd, const Eigen::VectorXd* qdd,
          const Eigen::Vector3d& g_W, const Matrix6Xd* w_ext_W);
}  // namespace detail

}  // namespace poise::dyn
