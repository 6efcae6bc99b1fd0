// Null space of J_h by the SVD: rank 3, J_h V = 0 and V^T V = I on the biped's own J_h, J_h J_h^+ = I;
// a rank-deficient input keeps its rank.
#include <random>

#include <catch2/catch.hpp>

#include "ctrl/biped12.hpp"
#include "dyn/random_model.hpp"
#include "poise/core/check.hpp"
#include "poise/ctrl/centroidal_momentum.hpp"
#include "poise/ctrl/momentum_null_space.hpp"
#include "poise/dyn/model_io.hpp"

using namespace poise;

TEST_CASE("momentum_null_space: rank 3 and J_h V = 0 for the 12-DoF biped at random states", "[ctrl]") {
  const dyn::Model model = dyn::read_urdf(poise::testing::biped12_urdf(), true);
  dyn::Data data = dyn::make_data(model);
  std::mt19937 rng(7);
  for (int k = 0; k < 20; ++k) {
    auto s = dyn::testing::random_state(model.nv(), rng);
    if (k == 0) s.q.setZero();  // the standing posture of the scenarios
    const ctrl::CentroidalMomentum cm = ctrl::centroidal_momentum(model, data, s.q, s.qd);
    const Eigen::MatrixXd J_h = cm.A_lin.rightCols(12);
    const ctrl::MomentumNullSpace ns = ctrl::momentum_null_space(J_h);
    CHECK(ns.rank == 3);
    REQUIRE(ns.V.rows() == 12);
    REQUIRE(ns.V.cols() == 9);
    CHECK((J_h * ns.V).cwiseAbs().maxCoeff() < 1e-14 * (1.0 + J_h.norm()) * 100);
    CHECK((ns.V.transpose() * ns.V - Eigen::MatrixXd::Identity(9, 9)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((J_h * ns.J_pinv - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-10);
    // the pseudo-inverse from the SVD agrees with the normal-equation form J^T (J J^T)^-1 (full row rank)
    const Eigen::MatrixXd pinv = J_h.transpose() * (J_h * J_h.transpose()).inverse();
    CHECK((ns.J_pinv - pinv).cwiseAbs().maxCoeff() < 1e-8 * (1.0 + pinv.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("momentum_null_space: a rank-2 Jacobian keeps rank 2 and a 10-dimensional null space", "[ctrl]") {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 12);
  J.row(0).setLinSpaced(12, 1.0, 2.0);
  J.row(1).setLinSpaced(12, -1.0, 3.0);
  J.row(2) = 2.0 * J.row(0) - 0.5 * J.row(1);
  const ctrl::MomentumNullSpace ns = ctrl::momentum_null_space(J);
  CHECK(ns.rank == 2);
  CHECK(ns.V.cols() == 10);
  CHECK((J * ns.V).cwiseAbs().maxCoeff() < 1e-12);
  CHECK_THROWS_AS(ctrl::momentum_null_space(Eigen::MatrixXd::Zero(2, 12)), poise::InvalidArgument);
}
