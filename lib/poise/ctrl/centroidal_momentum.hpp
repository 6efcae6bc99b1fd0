#pragma once
// Centroidal momentum of a tree in joint space (theory push-recovery §A2): the whole-body CoM G, the linear
// momentum L = M v_G = A_lin qd and the angular momentum about G, k_G = A_ang qd. Column j of A_lin is,
//   revolute:  e_j x sum_{i distal to j} m_i (c_i - o_j) = e_j x M_j+ (c_j+ - o_j),   prismatic: M_j+ e_j,
// summed over every coordinate, the floating base's six included, so that L = J_h theta-dot + b holds exactly
// (b = the base columns times the base rates: no dropped omega_base x r terms, no rank-1 estimate). Computed
// from subtree sums of mass, first and second moments and inertia: O(n), no per-pair ancestor test.

#include <Eigen/Core>

#include "poise/dyn/model.hpp"

namespace poise::ctrl {

/// Centroidal quantities of one state, all in W.
struct CentroidalMomentum {
  double mass = 0.0;                                 ///< total mass M [kg]
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();    ///< whole-body CoM [m]
  Eigen::Vector3d v_WG = Eigen::Vector3d::Zero();    ///< CoM velocity [m/s]
  Eigen::Vector3d L_W = Eigen::Vector3d::Zero();     ///< linear momentum M v_G [kg m/s]
  Eigen::Vector3d k_G_W = Eigen::Vector3d::Zero();   ///< angular momentum about G [kg m^2/s]
  Eigen::MatrixXd A_lin;  ///< 3 x nv: L = A_lin qd [kg | kg m per unit rate]
  Eigen::MatrixXd A_ang;  ///< 3 x nv: k_G = A_ang qd
};

/// Centroidal momentum matrix rows and momenta at (q, qd) (nv each); runs forward_kinematics on `data`.
CentroidalMomentum centroidal_momentum(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& qd);

/// Whole-body CoM at q [m] (W); runs forward_kinematics on `data`.
Eigen::Vector3d center_of_mass(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q);

}  // namespace poise::ctrl
