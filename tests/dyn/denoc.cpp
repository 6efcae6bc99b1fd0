// The explicit DeNOC matrix forms (theory §2.2–2.4) against the O(n) recursions: GIM = N^T M N,
// RIM = N'_d^T N_l^T M N_l N_d, tau and JARF from N^T (M tdot + b) with tdot = N qdd + Ndot qd.
#include <catch2/catch.hpp>

#include "dyn/random_model.hpp"
#include "poise/dyn/denoc.hpp"
#include "poise/dyn/dual.hpp"
#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"

using namespace poise::dyn;
using poise::dyn::testing::rel_diff;

TEST_CASE("denoc_matrices: matrix forms equal the recursions on random trees", "[dyn]") {
  std::mt19937 rng(41);
  for (int n : {1, 2, 5, 10}) {
    const Model model = poise::dyn::testing::random_tree(n, 900u + static_cast<unsigned>(n));
    INFO(model.name);
    Data data = make_data(model);
    const auto s = poise::dyn::testing::random_state(n, rng);
    const DenocMatrices D = denoc_matrices(model, data, s.q, s.qd);
    const Eigen::MatrixXd N = D.N_l * D.N_d;
    const Eigen::MatrixXd Ndot = D.Nl_dot * D.N_d + D.N_l * D.Nd_dot;
    // gravity as a base acceleration -g: every link origin gets [0; -g]
    Eigen::VectorXd g_acc = Eigen::VectorXd::Zero(6 * n);
    for (int i = 0; i < n; ++i) g_acc.segment<3>(6 * i + 3) = -model.gravity_W;
    const Eigen::VectorXd tdot = N * s.qdd + Ndot * s.qd + g_acc;
    const Eigen::VectorXd w = D.M * tdot + D.b;
    const Eigen::VectorXd tau_m = N.transpose() * w;
    const Eigen::VectorXd jarf_m = (D.N_l * D.Nc_d).transpose() * w;
    const Eigen::VectorXd tau = inverse_dynamics(model, data, s.q, s.qd, s.qdd);
    CHECK(rel_diff(tau_m, tau) < 1e-11);
    CHECK(rel_diff(jarf_m, data.joint_reaction) < 1e-11);
    generalized_inertia(model, data, s.q);
    CHECK(rel_diff(N.transpose() * D.M * N, data.mass_matrix) < 1e-11);
    CHECK(rel_diff(D.Nc_d.transpose() * D.N_l.transpose() * D.M * N, data.reaction_inertia_matrix,
                   data.mass_matrix.norm()) < 1e-11);
    // twists t = N qd equal the recursive velocities
    forward_velocities(model, data, s.qd);
    for (int i = 0; i < n; ++i) {
      CHECK((D.t.segment<3>(6 * i) - data.w_W[i]).norm() < 1e-12);
      CHECK((D.t.segment<3>(6 * i + 3) - data.v_W[i]).norm() < 1e-12);
    }
    // N_l^{-1} is block bidiagonal: identity on the diagonal, -A_{i,parent} below
    Eigen::MatrixXd Ninv = Eigen::MatrixXd::Identity(6 * n, 6 * n);
    for (int i = 0; i < n; ++i) {
      const int p = model.links[i].parent;
      if (p >= 0) Ninv.block<6, 6>(6 * i, 6 * p) = -propagation_matrix(data.p_WO[i] - data.p_WO[p]);
    }
    CHECK((Ninv * D.N_l - Eigen::MatrixXd::Identity(6 * n, 6 * n)).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("propagation_matrix: A_ij A_jk = A_ik, A_ij^-1 = A_ji, dual image", "[dyn]") {
  const Eigen::Vector3d a(0.3, -0.2, 0.5), b(-0.1, 0.4, 0.2);
  CHECK((propagation_matrix(a) * propagation_matrix(b) - propagation_matrix(a + b)).norm() < 1e-15);
  CHECK((propagation_matrix(a) * propagation_matrix(-a) - Matrix6d::Identity()).norm() < 1e-15);
  // the dual twist propagation 1 - eps skew(r) moves the reference point: v_i = v_j + w x r
  const DualVector t(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-1, 0.5, 2));
  const DualVector ti = twist_propagation(a) * t;
  CHECK((ti.du - (t.du + t.re.cross(a))).norm() < 1e-15);
  CHECK((propagation_matrix(a) * t.stacked() - ti.stacked()).norm() < 1e-15);
  // Delta p' for a revolute joint: [e; 0] -> [0; e]
  Vector6d p = Vector6d::Zero();
  p.head<3>() = Eigen::Vector3d(0, 0, 1);
  CHECK((duality_matrix() * p).tail<3>() == Eigen::Vector3d(0, 0, 1));
}
