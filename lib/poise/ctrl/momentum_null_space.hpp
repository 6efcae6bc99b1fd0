#pragma once
// Null space of the linear-momentum Jacobian J_h (3 x n) by an SVD (push-recovery §A3, advice A11: more robust
// than eigen-decomposing J_h^T J_h). With rank 3 the basis V has n - 3 orthonormal columns, J_h V = 0.

#include <Eigen/Core>

namespace poise::ctrl {

/// SVD results of one J_h.
struct MomentumNullSpace {
  int rank = 0;                                       ///< numerical rank (singular values > tol * largest)
  Eigen::Vector3d singular_values = Eigen::Vector3d::Zero();  ///< decreasing [kg m]
  Eigen::MatrixXd V;       ///< n x (n - rank): orthonormal basis of null(J_h), columns in SVD order
  Eigen::MatrixXd J_pinv;  ///< n x 3: Moore-Penrose pseudo-inverse of J_h (rank-truncated)
};

/// SVD of J_h (3 x n, n >= 3). `rel_tol` is relative to the largest singular value.
/// \throws poise::InvalidArgument when J_h is not 3 x n with n >= 3 or not finite.
MomentumNullSpace momentum_null_space(const Eigen::MatrixXd& J_h, double rel_tol = 1e-10);

}  // namespace poise::ctrl
