// Centroidal momentum rows against independent routes: A_lin qd against the central finite difference of
// the whole-body CoM (M dG/dt), A_ang qd against the angular momentum summed link by link from the dyn
// velocity recursion (sum I_i w_i + m_i (c_i - G) x v_ci).
#include <random>

#include <catch2/catch.hpp>

#include "ctrl/biped12.hpp"
#include "dyn/random_model.hpp"
#include "poise/ctrl/centroidal_momentum.hpp"
#include "poise/dyn/model_io.hpp"

using namespace poise;

namespace {

void check_model(const dyn::Model& model, int states, unsigned seed) {
  INFO(model.name);
  dyn::Data data = dyn::make_data(model);
  std::mt19937 rng(seed);
  for (int k = 0; k < states; ++k) {
    const auto s = dyn::testing::random_state(model.nv(), rng);
    const ctrl::CentroidalMomentum cm = ctrl::centroidal_momentum(model, data, s.q, s.qd);
    // finite differences of the CoM along qd (central, h = 1e-6: error O(h^2) ~ 1e-12)
    const double h = 1e-6;
    const Eigen::Vector3d Gp = ctrl::center_of_mass(model, data, s.q + h * s.qd);
    const Eigen::Vector3d Gm = ctrl::center_of_mass(model, data, s.q - h * s.qd);
    const Eigen::Vector3d L_fd = cm.mass * (Gp - Gm) / (2 * h);
    CHECK((cm.L_W - L_fd).norm() <= 1e-7 * (1.0 + L_fd.norm()));
    // angular momentum about G from the link twists of forward_velocities
    dyn::forward_kinematics(model, data, s.q);
    dyn::forward_velocities(model, data, s.qd);
    Eigen::Vector3d k_sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < model.nv(); ++i) {
      const Eigen::Vector3d c = data.p_WO[i] + data.d_W[i];
      const Eigen::Vector3d v_c = data.v_W[i] + data.w_W[i].cross(data.d_W[i]);
      k_sum += data.I_C_W[i] * data.w_W[i] + model.links[i].mass * (c - cm.p_WG).cross(v_c);
    }
    CHECK((cm.k_G_W - k_sum).norm() <= 1e-10 * (1.0 + k_sum.norm()));
  }
}

}  // namespace

TEST_CASE("centroidal_momentum: 12-DoF biped (floating base) against CoM finite differences and link sums", "[ctrl]") {
  check_model(dyn::read_urdf(poise::testing::biped12_urdf(), true), 20, 11u);
}

TEST_CASE("centroidal_momentum: random trees with prismatic joints and floating bases", "[ctrl]") {
  for (int n = 1; n <= 12; ++n) {
    check_model(dyn::testing::random_tree(n, 500u + static_cast<unsigned>(n), n % 3 == 0), 4, static_cast<unsigned>(n));
  }
}

TEST_CASE("centroidal_momentum: a pure base translation gives L = M v (closed form)", "[ctrl]") {
  const dyn::Model model = dyn::read_urdf(poise::testing::biped12_urdf(), true);
  dyn::Data data = dyn::make_data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv()), qd = Eigen::VectorXd::Zero(model.nv());
  qd.head<3>() << 0.3, -0.2, 0.1;
  const ctrl::CentroidalMomentum cm = ctrl::centroidal_momentum(model, data, q, qd);
  // M = 1.4016 kg from the URDF masses (theory A1) to the 4 digits given there
  CHECK_THAT(cm.mass, Catch::Matchers::WithinAbs(1.4016, 6e-4));
  CHECK((cm.L_W - cm.mass * Eigen::Vector3d(0.3, -0.2, 0.1)).norm() < 1e-12);
  CHECK(cm.k_G_W.norm() < 1e-12);
}
