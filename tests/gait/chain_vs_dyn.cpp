// gait's Lagrangian chain (closed-form M(θ), h(θ, θ̇) in absolute angles) against dyn (composite-body GIM and
// recursive inverse dynamics in relative joint coordinates) on the kneed walker's phase-1 chain: two
// independent routes, so that the two engines cannot drift apart.
//
// Coordinates: dyn's joint i rotates link i relative to its parent, so the absolute angles are θ = T q with
// T lower-triangular ones (θ_i = q_1 + ... + q_i); T is constant, hence θ̇ = T q̇, θ̈ = T q̈ and, by virtual
// work, M_dyn = Tᵀ M_gait T and h_dyn = Tᵀ h_gait (gravity included in both).
#include <catch2/catch.hpp>

#include <random>

#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model.hpp"
#include "poise/gait/kneed_walker.hpp"

using namespace poise;

namespace {

// the phase-1 chain as a dyn model: link frames rotate about z of W; at q = 0 every link hangs along −y
// (absolute angle 0 from the downward vertical), its centre of mass a_i and its distal joint l_i below
dyn::Model dyn_chain(const gait::Chain& ch) {
  dyn::Model m;
  m.name = "kneed phase 1";
  m.gravity_W = Eigen::Vector3d(0, -ch.g, 0);
  for (std::size_t i = 0; i < ch.links.size(); ++i) {
    const gait::ChainLink& c = ch.links[i];
    dyn::Link l;
    l.name = "link" + std::to_string(i + 1);
    l.joint_name = "joint" + std::to_string(i + 1);
    l.parent = static_cast<int>(i) - 1;
    l.p_PL = i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0, -ch.links[i - 1].l, 0);
    l.axis_L = Eigen::Vector3d::UnitZ();
    l.mass = c.m;
    l.com_L = Eigen::Vector3d(0, -c.a, 0);
    // only I_zz acts in planar motion; the others make a valid inertia
    l.inertia_C_L = Eigen::Vector3d(c.I, c.I, c.I).asDiagonal();
    dyn::add_link(m, l);
  }
  dyn::finalize(m);
  return m;
}

}  // namespace

TEST_CASE("gait chain and dyn agree on the kneed walker's mass matrix and bias", "[gait]") {
  const gait::KneedModel km = gait::make_kneed_model(gait::table41_normal());
  const gait::Chain& ch = km.phase1;
  REQUIRE(ch.links.size() == 3);
  const dyn::Model model = dyn_chain(ch);
  dyn::Data data = dyn::make_data(model);
  Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
  T << 1, 0, 0, 1, 1, 0, 1, 1, 1;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> angle(-3.2, 3.2), rate(-4, 4);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(3), qd(3);
    q << angle(rng), angle(rng), angle(rng);
    qd << rate(rng), rate(rng), rate(rng);
    const Eigen::Vector3d th = T * q, thd = T * qd;
    const gait::VecN theta = th, theta_dot = thd;
    const Eigen::Matrix3d M_gait = gait::mass_matrix(ch, theta);
    const Eigen::Vector3d h_gait = gait::bias_forces(ch, theta, theta_dot);
    const Eigen::MatrixXd M_dyn = dyn::generalized_inertia(model, data, q);
    const Eigen::VectorXd h_dyn = dyn::inverse_dynamics(model, data, q, qd, Eigen::VectorXd::Zero(3));
    // both are a few dozen flops on O(1) values (masses 2–4 kg, lengths ≤ 0.8 m, rates ≤ 4 rad/s: entries
    // up to ~60 N m), so double rounding stays near 1e-14 relative; 1e-10 leaves room and still catches
    // any modelling difference (a wrong lever or sign changes entries at the 1e-2 level)
    INFO("trial " << trial);
    CHECK((M_dyn - T.transpose() * M_gait * T).norm() <= 1e-10 * (1 + M_dyn.norm()));
    CHECK((h_dyn - T.transpose() * h_gait).norm() <= 1e-10 * (1 + h_dyn.norm()));
  }
}
