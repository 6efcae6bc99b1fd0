// CTC pieces against independent routes: the contact Jacobian against finite differences of the point, the
// plain CTC (no stance) against the O(n) inverse dynamics, the stance projector against the contact
// Jacobian, the kappa schedule and the A6 ankle torque on hand cases.
#include <random>

#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "ctrl/biped12.hpp"
#include "dyn/random_model.hpp"
#include "poise/ctrl/computed_torque.hpp"
#include "poise/ctrl/push_controller.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"

using namespace poise;
using Catch::Matchers::WithinAbs;

TEST_CASE("contact_jacobian_transpose: J qd is the point's velocity (finite differences) and the link's omega", "[ctrl]") {
  const dyn::Model model = dyn::read_urdf(poise::testing::biped12_urdf(), true);
  dyn::Data data = dyn::make_data(model);
  std::mt19937 rng(3);
  const Eigen::Vector3d p_L(0.01, -0.02, -0.035);
  for (int k = 0; k < 10; ++k) {
    const auto s = dyn::testing::random_state(model.nv(), rng);
    const int link = 17;
    const auto point = [&](const Eigen::VectorXd& q) {
      dyn::forward_kinematics(model, data, q);
      return Eigen::Vector3d(data.p_WO[link] + data.R_WL[link] * p_L);
    };
    const double h = 1e-6;
    const Eigen::Vector3d v_fd = (point(s.q + h * s.qd) - point(s.q - h * s.qd)) / (2 * h);
    const Eigen::Vector3d p = point(s.q);
    const Eigen::VectorXd twist = ctrl::contact_jacobian_transpose(model, data, link, p).transpose() * s.qd;
    CHECK((twist.tail<3>() - v_fd).norm() < 1e-7 * (1.0 + v_fd.norm()));
    dyn::forward_velocities(model, data, s.qd);
    CHECK((twist.head<3>() - data.w_W[link]).norm() < 1e-12 * (1.0 + data.w_W[link].norm()));
  }
}

TEST_CASE("computed_torque: without stance it is the inverse dynamics of a_bar (fixed base)", "[ctrl]") {
  const dyn::Model model = dyn::read_urdf(poise::testing::biped12_urdf(), false);
  dyn::Data data = dyn::make_data(model);
  std::mt19937 rng(5);
  for (int k = 0; k < 10; ++k) {
    const auto s = dyn::testing::random_state(model.nv(), rng);
    const Eigen::VectorXd tau = ctrl::computed_torque(model, data, s.q, s.qd, s.qdd, {});
    // independent route: the O(n) recursive inverse dynamics (GIM + bias in computed_torque)
    const Eigen::VectorXd id = dyn::inverse_dynamics(model, data, s.q, s.qd, s.qdd);
    CHECK((tau - id).cwiseAbs().maxCoeff() < 1e-10 * (1.0 + id.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("stance_rate_projector: projected joint rates keep both soles still for some base twist", "[ctrl]") {
  const dyn::Model model = dyn::read_urdf(poise::testing::biped12_urdf(), true);
  dyn::Data data = dyn::make_data(model);
  std::mt19937 rng(9);
  const std::vector<ctrl::StanceFoot> feet{{11, {0.006, -0.025, -0.036}}, {17, {0.006, -0.025, -0.036}}};
  const auto s = dyn::testing::random_state(model.nv(), rng);
  const Eigen::MatrixXd P = ctrl::stance_rate_projector(model, data, s.q, feet);
  CHECK((P * P - P).cwiseAbs().maxCoeff() < 1e-10);
  // rank 12 - 6 = 6 with both feet down (closed chain); identity with one foot
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(P).singularValues();
  CHECK((sv.array() > 0.5).count() == 6);
  CHECK((sv.array() < 1e-9).count() == 6);
  CHECK((ctrl::stance_rate_projector(model, data, s.q, {feet[0]}) - Eigen::MatrixXd::Identity(12, 12)).norm() < 1e-9);
  // the base twist solving J_b V_b = -J_j theta-dot exists: the least-squares residual vanishes
  dyn::forward_kinematics(model, data, s.q);
  Eigen::MatrixXd J(12, 18);
  for (int k = 0; k < 2; ++k) {
    const int l = feet[k].link;
    J.middleRows(6 * k, 6) =
        ctrl::contact_jacobian_transpose(model, data, l, data.p_WO[l] + data.R_WL[l] * feet[k].p_L).transpose();
  }
  const Eigen::VectorXd theta = P * s.qd.tail(12);
  const Eigen::VectorXd Vb = J.leftCols(6).colPivHouseholderQr().solve(-J.rightCols(12) * theta);
  CHECK((J.leftCols(6) * Vb + J.rightCols(12) * theta).norm() < 1e-9 * (1.0 + theta.norm()));
}

TEST_CASE("ctc_acceleration / kappa_at / ankle_torque_a6: hand cases", "[ctrl]") {
  ctrl::CtcGains g;
  const Eigen::VectorXd a = ctrl::ctc_acceleration(g, Eigen::VectorXd::Constant(2, 0.1), Eigen::VectorXd::Zero(2),
                                                   Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2),
                                                   Eigen::VectorXd::Constant(2, 0.5));
  CHECK_THAT(a[0], WithinAbs(10.0 * 0.1 - 2.0 * std::sqrt(10.0) * 0.5, 1e-15));
  const std::vector<ctrl::KappaStep> sched{{0.0, 5.5}, {1.0, 2.0}, {2.0, 1.0}};  // A3, offset planes
  CHECK(ctrl::kappa_at(sched, -0.1) == 0.0);
  CHECK(ctrl::kappa_at(sched, 0.5) == 5.5);
  CHECK(ctrl::kappa_at(sched, 1.5) == 2.0);
  CHECK(ctrl::kappa_at(sched, 9.0) == 1.0);
  // e = x, ankle at 0, contact (0, 0.1, -0.05) with f = (0, 0, 10): (r x f)_x = 0.1 * 10 = 1; CoM (0, 0.02, 0.3),
  // W = 10: ((c - a) x (0, 0, 5))_x = 0.02 * 5 = 0.1; tau = -1 + 0.1
  const double tau = ctrl::ankle_torque_a6(Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(),
                                           {{{0.0, 0.1, -0.05}, {0.0, 0.0, 10.0}}}, {0.0, 0.02, 0.3}, 10.0);
  CHECK_THAT(tau, WithinAbs(-0.9, 1e-15));
}
