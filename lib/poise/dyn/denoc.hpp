#pragma once
// The DeNOC matrices in explicit form (theory/dynamics.md §2.2–2.4): t = N qd with N = N_l N_d, for the
// matrix forms GIM = N^T M N, RIM = N'_d^T N_l^T M N_l N_d, tau = N^T (M tdot + b) and for tests of the
// O(n) recursions that avoid forming them. Reference points: the link origins O_i on the joint axes; all
// blocks in W, angular-first ([omega; v_O], [n_O; f]). O(n^2) memory: for tests and small models.

#include <Eigen/Core>

#include "poise/dyn/model.hpp"

namespace poise::dyn {

/// Explicit DeNOC matrices at (q, qd); sizes for n links: N_l, Nl_dot, M: 6n x 6n; N_d, Nc_d, Nd_dot: 6n x n.
struct DenocMatrices {
  Eigen::MatrixXd N_l;     ///< block lower-triangular, block (i, j) = A_ij for j on the path root -> i
  Eigen::MatrixXd N_d;     ///< block diagonal diag(p_1, ..., p_n)
  Eigen::MatrixXd Nc_d;    ///< complement diag(p'_1, ..., p'_n), p'_i = Delta p_i
  Eigen::MatrixXd M;       ///< block diagonal 6x6 mass matrices M_i(O_i)
  Eigen::MatrixXd Nl_dot;  ///< time derivative of N_l
  Eigen::MatrixXd Nd_dot;  ///< time derivative of N_d
  Eigen::VectorXd b;       ///< stacked gyroscopic/centripetal wrenches [w x I_O w; m w x (w x d)]
  Eigen::VectorXd t;       ///< stacked twists [omega; v_O] = N_l N_d qd
};

/// The 6x6 twist propagation matrix A_ij = [[1, O], [-skew(r_ij), 1]], r_ij = O_i - O_j (the real image of
/// the dual matrix 1 - eps skew(r_ij)).
Matrix6d propagation_matrix(const Eigen::Vector3d& r_ij);

/// The duality-inducing matrix Delta = [[O, O], [1, O]] (real image of eps): p'_i = Delta p_i.
Matrix6d duality_matrix();

/// Forms every DeNOC matrix at (q, qd).
DenocMatrices denoc_matrices(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

}  // namespace poise::dyn
