// Inverse dynamics, gravity, VCI and JARF against the three-way cross-checked numbers of
// theory/dynamics.md §4 (sympy Euler–Lagrange + Newton, an independent Python DeNOC, MuJoCo) [calc].
#include <cmath>

#include <catch2/catch.hpp>

#include "dyn/random_model.hpp"
#include "poise/core/check.hpp"
#include "poise/dyn/dual.hpp"
#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"

using namespace poise::dyn;
using poise::dyn::testing::rel_diff;

namespace {
std::string model_path(const char* name) { return std::string(POISE_SOURCE_DIR) + "/examples/models/" + name; }
Eigen::Vector2d v2(double a, double b) { return {a, b}; }
Eigen::Matrix2d m2(double a, double b, double c, double d) {
  Eigen::Matrix2d m;
  m << a, b, c, d;
  return m;
}
}  // namespace

TEST_CASE("inverse_dynamics: spatial RR case RR-A matches theory §4.1", "[dyn]") {
  const Model model = read_dh_json(model_path("rr_a.json"));
  Data data = make_data(model);
  const Eigen::VectorXd q = v2(0.5, -0.8), qd = v2(0.7, -1.1), qdd = v2(0.4, 1.3);
  // expected values: theory §4.1 case RR-A [calc, three independent routes]
  const Eigen::VectorXd tau = inverse_dynamics(model, data, q, qd, qdd);
  CHECK(rel_diff(tau, v2(0.037880626535, 1.300329857066)) < 1e-9);
  CHECK(rel_diff(data.joint_reaction, v2(34.667572423526, -0.098616431954)) < 1e-9);
  // transmitted forces in W (6 digits in the theory)
  CHECK((data.f_W[0] - Eigen::Vector3d(-0.416106, 0.021792, 34.667572)).cwiseAbs().maxCoeff() < 1e-6);
  CHECK((data.f_W[1] - Eigen::Vector3d(-0.229570, -0.013042, 15.047572)).cwiseAbs().maxCoeff() < 1e-6);
  const Eigen::VectorXd g = gravity_torque(model, data, q);
  CHECK(rel_diff(g, v2(0.0, 1.281504903505)) < 1e-9);
  CHECK(rel_diff(data.joint_reaction, v2(34.335, 0.0)) < 1e-9);  // (m1 + m2) g on the vertical axis 1
  const Eigen::VectorXd h = convective_torque(model, data, q, qd);
  CHECK(rel_diff(h, v2(-0.101230072991, -0.027180217121)) < 1e-9);
  CHECK(rel_diff(data.joint_reaction, v2(0.162750163127, 0.133636571263)) < 1e-9);  // RVCI
  generalized_inertia(model, data, q);
  CHECK(rel_diff(data.mass_matrix, m2(0.304062862027, 0.013450426704, 0.013450426704, 0.031250000000)) < 1e-9);
  CHECK(rel_diff(data.reaction_inertia_matrix, m2(0.0, 0.130632508003, -0.580632508003, 0.0)) < 1e-9);
  convective_inertia(model, data, q, qd);
  CHECK(rel_diff(data.convective_inertia_matrix, m2(-0.061016813945, 0.053198457482, -0.038828881604, 0.0)) < 1e-9);
}

TEST_CASE("inverse_dynamics: planar 2R matches theory §4.2 and the closed form", "[dyn]") {
  const Model model = read_dh_json(model_path("planar_2r.json"));
  Data data = make_data(model);
  const Eigen::VectorXd q = v2(0.3, 0.6), qd = v2(1.0, -0.5), qdd = v2(0.2, 0.3);
  // expected values: theory §4.2 [calc]
  CHECK(rel_diff(inverse_dynamics(model, data, q, qd, qdd), v2(19.647090073418, 2.837748020712)) < 1e-9);
  CHECK(data.joint_reaction.cwiseAbs().maxCoeff() < 1e-12);  // axes normal to the plane of motion
  CHECK(rel_diff(gravity_torque(model, data, q), v2(18.839936692558, 2.439197515494)) < 1e-9);
  CHECK(rel_diff(convective_torque(model, data, q, qd), v2(0.169392742037, 0.225856989359)) < 1e-9);
  CHECK(rel_diff(generalized_inertia(model, data, q),
                 m2(2.373601825261, 0.543467579297, 0.543467579297, 0.213333333333)) < 1e-9);
  CHECK(rel_diff(convective_inertia(model, data, q, qd),
                 m2(0.112928494724, -0.112928494659, 0.225856989356, 0.0)) < 1e-9);

  // the closed-form Euler–Lagrange torques of theory §4.2 on random states (independent route)
  std::mt19937 rng(7);
  const double m1 = 1.5, m2v = 1.0, l1 = 1.0, lc1 = 0.5, lc2 = 0.4, I1 = 0.125, I2 = 0.64 / 12.0, gg = 9.81;
  for (int k = 0; k < 20; ++k) {
    const auto s = poise::dyn::testing::random_state(2, rng);
    const double c2 = std::cos(s.q[1]), s2 = std::sin(s.q[1]), H = m2v * l1 * lc2;
    const double M11 = I1 + I2 + m1 * lc1 * lc1 + m2v * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    const double M12 = I2 + m2v * (lc2 * lc2 + l1 * lc2 * c2), M22 = I2 + m2v * lc2 * lc2;
    const double t1 = M11 * s.qdd[0] + M12 * s.qdd[1] - H * s2 * (2 * s.qd[0] * s.qd[1] + s.qd[1] * s.qd[1]) +
                      (m1 * lc1 + m2v * l1) * gg * std::cos(s.q[0]) + m2v * lc2 * gg * std::cos(s.q[0] + s.q[1]);
    const double t2 = M12 * s.qdd[0] + M22 * s.qdd[1] + H * s2 * s.qd[0] * s.qd[0] +
                      m2v * lc2 * gg * std::cos(s.q[0] + s.q[1]);
    CHECK(rel_diff(inverse_dynamics(model, data, s.q, s.qd, s.qdd), v2(t1, t2)) < 1e-12);
  }
}

TEST_CASE("inverse_dynamics: tau = I qdd + h + gamma and JARF = I_r qdd + h_r + gamma_r on random trees", "[dyn]") {
  std::mt19937 rng(11);
  for (int n : {1, 3, 8, 20}) {
    const Model model = poise::dyn::testing::random_tree(n, 100u + static_cast<unsigned>(n));
    Data data = make_data(model);
    const auto s = poise::dyn::testing::random_state(n, rng);
    const Eigen::VectorXd tau = inverse_dynamics(model, data, s.q, s.qd, s.qdd);
    const Eigen::VectorXd jarf = data.joint_reaction;
    const Eigen::VectorXd h = convective_torque(model, data, s.q, s.qd);
    const Eigen::VectorXd hr = data.joint_reaction;
    const Eigen::VectorXd g = gravity_torque(model, data, s.q);
    const Eigen::VectorXd gr = data.joint_reaction;
    generalized_inertia(model, data, s.q);
    CHECK(rel_diff(data.mass_matrix * s.qdd + h + g, tau) < 1e-11);
    CHECK(rel_diff(data.reaction_inertia_matrix * s.qdd + hr + gr, jarf) < 1e-11);
  }
}

TEST_CASE("inverse_dynamics: JARF and torque are the real and dual parts of the dual projection", "[dyn]") {
  std::mt19937 rng(5);
  const Model model = poise::dyn::testing::random_tree(6, 42u);
  Data data = make_data(model);
  const auto s = poise::dyn::testing::random_state(6, rng);
  inverse_dynamics(model, data, s.q, s.qd, s.qdd);
  for (int i = 0; i < model.nv(); ++i) {
    // wrench referred to the W origin as a dual vector f + eps n_0, joint line e + eps (O x e)
    const Eigen::Vector3d n0 = data.n_W[i] + data.p_WO[i].cross(data.f_W[i]);
    const Dual p = dot(line(data.e_W[i], data.p_WO[i]), DualVector(data.f_W[i], n0));
    if (model.links[i].type == JointType::revolute) {
      CHECK(std::abs(p.re - data.joint_reaction[i]) < 1e-12 * (1 + std::abs(p.re)));
      CHECK(std::abs(p.du - data.tau[i]) < 1e-12 * (1 + std::abs(p.du)));
    } else {
      CHECK(std::abs(p.re - data.tau[i]) < 1e-12 * (1 + std::abs(p.re)));
      CHECK(std::abs(p.du - data.joint_reaction[i]) < 1e-12 * (1 + std::abs(p.du)));
    }
  }
}

TEST_CASE("floating_base_inverse_dynamics: base rows vanish and GIM rows agree", "[dyn]") {
  std::mt19937 rng(3);
  const Model model = poise::dyn::testing::random_tree(8, 9u, true);
  Data data = make_data(model);
  auto s = poise::dyn::testing::random_state(model.nv(), rng);
  const Eigen::VectorXd tau = floating_base_inverse_dynamics(model, data, s.q, s.qd, s.qdd);
  CHECK(tau.head<6>().cwiseAbs().maxCoeff() < 1e-10 * (1 + tau.cwiseAbs().maxCoeff()));
  CHECK(rel_diff(data.qdd.tail(model.nv() - 6), s.qdd.tail(model.nv() - 6)) == 0.0);
  // the same torques from the full GIM equation with the solved base accelerations
  const Eigen::VectorXd qdd = data.qdd;
  const Eigen::VectorXd ref = inverse_dynamics(model, data, s.q, s.qd, qdd);
  CHECK(rel_diff(tau, ref) < 1e-12);
}

TEST_CASE("inverse_dynamics: bad sizes throw", "[dyn]") {
  const Model model = poise::dyn::testing::random_tree(3, 1u);
  Data data = make_data(model);
  CHECK_THROWS_AS(inverse_dynamics(model, data, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3),
                                   Eigen::VectorXd::Zero(3)),
                  poise::InvalidArgument);
}
