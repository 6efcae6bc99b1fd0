// GIM / MCI / RMCI properties: symmetry and positive definiteness, skew-symmetry of dI/dt - 2C, C qd = VCI,
// C_r qd = RVCI (routes independent of the code under test: central differences of the GIM, the RNEA).
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>

#include "dyn/random_model.hpp"
#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"

using namespace poise::dyn;
using poise::dyn::testing::rel_diff;

namespace {
std::vector<Model> models() {
  std::vector<Model> ms;
  const std::string dir = std::string(POISE_SOURCE_DIR) + "/examples/models/";
  ms.push_back(read_dh_json(dir + "rr_a.json"));
  ms.push_back(read_dh_json(dir + "planar_2r.json"));
  ms.push_back(read_dh_json(dir + "biped9.json"));
  ms.push_back(read_dh_json(dir + "arm7.json"));
  ms.push_back(poise::dyn::testing::random_tree(12, 77u));
  ms.push_back(poise::dyn::testing::random_tree(5, 78u, true));
  return ms;
}
}  // namespace

TEST_CASE("convective_inertia: dI/dt - 2C is skew-symmetric and C qd = VCI", "[dyn]") {
  std::mt19937 rng(21);
  for (const Model& model : models()) {
    INFO(model.name);
    Data data = make_data(model);
    for (int k = 0; k < 3; ++k) {
      const auto s = poise::dyn::testing::random_state(model.nv(), rng);
      // dI/dt by a central difference of the GIM along qd (O(h^2) truncation, h = 1e-5)
      const double hstep = 1e-5;
      const Eigen::MatrixXd Ip = generalized_inertia(model, data, s.q + hstep * s.qd);
      const Eigen::MatrixXd Im = generalized_inertia(model, data, s.q - hstep * s.qd);
      const Eigen::MatrixXd Id = (Ip - Im) / (2 * hstep);
      const Eigen::MatrixXd C = convective_inertia(model, data, s.q, s.qd);
      const Eigen::MatrixXd Cr = data.reaction_convective_inertia_matrix;
      const Eigen::MatrixXd S = Id - 2 * C;
      CHECK((S + S.transpose()).cwiseAbs().maxCoeff() < 1e-7 * (1 + Id.cwiseAbs().maxCoeff()));
      const Eigen::VectorXd h = convective_torque(model, data, s.q, s.qd);
      CHECK(rel_diff(C * s.qd, h, 1e-9) < 1e-10);
      CHECK(rel_diff(Cr * s.qd, data.joint_reaction, 1e-9) < 1e-10);
    }
  }
}

TEST_CASE("generalized_inertia: symmetric positive definite, kinetic energy matches link sums", "[dyn]") {
  std::mt19937 rng(22);
  for (const Model& model : models()) {
    INFO(model.name);
    Data data = make_data(model);
    const auto s = poise::dyn::testing::random_state(model.nv(), rng);
    const Eigen::MatrixXd I = generalized_inertia(model, data, s.q);
    CHECK((I - I.transpose()).cwiseAbs().maxCoeff() == 0.0);
    CHECK(Eigen::LLT<Eigen::MatrixXd>(I).info() == Eigen::Success);
    // kinetic energy from the link velocities (forward_velocities: a different route)
    forward_velocities(model, data, s.qd);
    double T = 0;
    for (int i = 0; i < model.nv(); ++i) {
      const Eigen::Vector3d vc = data.v_W[i] + data.w_W[i].cross(data.d_W[i]);
      T += 0.5 * model.links[i].mass * vc.squaredNorm() + 0.5 * data.w_W[i].dot(data.I_C_W[i] * data.w_W[i]);
    }
    CHECK(std::abs(0.5 * s.qd.dot(I * s.qd) - T) < 1e-12 * (1 + T));
  }
}
