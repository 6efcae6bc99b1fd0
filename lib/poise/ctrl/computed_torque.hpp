#pragma once
// Computed torque control (push-recovery §A5), textbook form with poise's DeNOC GIM and bias:
//   a_bar = qdd_d + K_p (q_d - q) + K_d (qd_d - qd),   tau = M(q) a_bar + h(q, qd) - J_c^T f_c,
// where, with a floating base, qdd = [qdd_b; a_bar] has the base acceleration that keeps the stance feet
// still, J_c,b qdd_b = -(J_c,j a_bar + J-dot_c qd) (least squares when both feet stand: the closed chain), and the
// last term carries the stance feet's contact wrenches f_c: the minimum-norm wrenches that make the six
// unactuated base rows hold, J_c,b^T f_c = (M qdd + h)_b. So the legs support the body (without it the joint
// rows of h hold up only hanging legs) and the gains act on the body's inertia, not only on the links'
// (with M_jj alone, K_p = 10 s^-2 times a foot's inertia is no stiffness at all). With a fixed base (or no
// stance foot) it is the plain tau = M a_bar + h.

#include <vector>

#include <Eigen/Core>

#include "poise/dyn/model.hpp"

namespace poise::ctrl {

/// Scalar CTC gains (the thesis: K_p = 10 s^-2, K_d = 2 sqrt(10) s^-1, critically damped, omega_n = sqrt(10)).
struct CtcGains {
  double kp = 10.0;                  ///< [1/s^2]
  double kd = 6.324555320336759;     ///< [1/s]
};

/// a_bar (n_j = nv - num_floating) for the actuated joints, from desired q_d, qd_d, qdd_d and the measured
/// joint positions/rates (all n_j).
Eigen::VectorXd ctc_acceleration(const CtcGains& gains, const Eigen::VectorXd& q_d, const Eigen::VectorXd& qd_d,
                                 const Eigen::VectorXd& qdd_d, const Eigen::VectorXd& q_j,
                                 const Eigen::VectorXd& qd_j);

/// A stance foot for the CTC: its link and the point (sole centre) where its wrench is expressed.
struct StanceFoot {
  int link = -1;
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  ///< wrench point in the link frame [m]
};

/// Joint torques (nv; the floating-base entries are 0) for the commanded joint acceleration a_bar (n_j) at
/// the state (q, qd) (nv each). `stance`: the feet carrying contact wrenches; the base-row balance picks the
/// least-squares wrenches with moments weighted by 1 / moment_scale^2 (so the centre of pressure stays near
/// each wrench point: a sole can only push). \returns tau [N m]. Runs the GIM and inverse dynamics on `data`.
Eigen::VectorXd computed_torque(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& qd, const Eigen::VectorXd& a_bar,
                                const std::vector<StanceFoot>& stance, double moment_scale = 0.01);

/// Kinematics of a stance at the forward kinematics already in `data`: P (n_j x n_j) projects onto the joint
/// rates theta-dot the stance feet allow (some base twist keeps every stance wrench point still); B (6 x n_j)
/// maps such a rate to the base rates that keep the feet still, qd_b = B theta-dot (zero without stance: the
/// base is then free). With both feet down the feet's twists, taken at one common point, have identical base
/// columns, so the closed chain is (J_1,j - J_2,j) theta-dot = 0: six rows, a 6 x 6 eigenproblem.
struct StanceKinematics {
  Eigen::MatrixXd P;  ///< n_j x n_j
  Eigen::MatrixXd B;  ///< 6 x n_j
};
StanceKinematics stance_kinematics(const dyn::Model& model, const dyn::Data& data, const std::vector<StanceFoot>& stance);

/// Projector (n_j x n_j) onto the joint rates that the stance feet allow: theta-dot such that some base
/// twist keeps every stance wrench point still, J_c,b V_b + J_c,j theta-dot = 0 (identity in single stance,
/// rank n_j - 6 with both feet down: the closed chain). Needs a floating base; runs forward_kinematics.
Eigen::MatrixXd stance_rate_projector(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q,
                                      const std::vector<StanceFoot>& stance);

/// Transposed contact Jacobian of a wrench [n; f] applied at the point p_W of `link` (nv x 6): maps the wrench
/// (W, moment about p_W) to generalized forces; its transpose maps qd to [omega; v_p]. Needs
/// forward_kinematics on `data`.
Eigen::MatrixXd contact_jacobian_transpose(const dyn::Model& model, const dyn::Data& data, int link,
                                           const Eigen::Vector3d& p_W);

}  // namespace poise::ctrl
