#include "poise/ctrl/momentum_null_space.hpp"

#include <Eigen/SVD>

#include "poise/core/check.hpp"

namespace poise::ctrl {

MomentumNullSpace momentum_null_space(const Eigen::MatrixXd& J_h, double rel_tol) {
  POISE_CHECK_ARG(J_h.rows() == 3 && J_h.cols() >= 3, "J_h must be 3 x n with n >= 3");
  POISE_CHECK_ARG(J_h.allFinite(), "J_h must be finite");
  const int n = static_cast<int>(J_h.cols());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J_h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  MomentumNullSpace ns;
  ns.singular_values = svd.singularValues().head<3>();
  const double cut = rel_tol * ns.singular_values[0];
  while (ns.rank < 3 && ns.singular_values[ns.rank] > cut) ++ns.rank;
  ns.V = svd.matrixV().rightCols(n - ns.rank);
  ns.J_pinv.setZero(n, 3);
  for (int k = 0; k < ns.rank; ++k) {
    ns.J_pinv += svd.matrixV().col(k) * svd.matrixU().col(k).transpose() / ns.singular_values[k];
  }
  return ns;
}

}  // namespace poise::ctrl
