// Every model against MuJoCo 2.2.2 (the independent reference): torques (mj_inverse), GIM (mj_fullM), bias
// (qfrc_bias = h + gamma), JARF (joint-axis projection of cfrc_int after mj_rnePostConstraint) and
// accelerations (mj_forward), all to 1e-9 relative, on random states.
#include <fstream>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "dyn/random_model.hpp"
#include "poise/core/check.hpp"
#include "poise/dyn/forward_dynamics.hpp"
#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"
#include "poise/sim/mjcf.hpp"
#include "poise/sim/mujoco_reference.hpp"

using namespace poise::dyn;
using poise::dyn::testing::rel_diff;
using poise::sim::MujocoReference;

namespace {

std::string biped12_path() {
  const std::string local = std::string(POISE_SOURCE_DIR) + "/../shared/models/biped12/Biped_12DOF_210923.urdf";
  std::ifstream f(local);
  return f ? local : std::string("/work/shared/models/biped12/Biped_12DOF_210923.urdf");
}

// compares our ID/JARF/GIM/bias/FD with MuJoCo at `states` random states
void compare(const Model& model, int states, unsigned seed) {
  INFO(model.name);
  MujocoReference mj(model);
  Data data = make_data(model);
  std::mt19937 rng(seed);
  for (int k = 0; k < states; ++k) {
    const auto s = poise::dyn::testing::random_state(model.nv(), rng);
    const Eigen::VectorXd tau = inverse_dynamics(model, data, s.q, s.qd, s.qdd);
    const Eigen::VectorXd jarf = data.joint_reaction;
    const Eigen::VectorXd tau_mj = mj.inverse_dynamics(s.q, s.qd, s.qdd);
    CHECK(rel_diff(tau, tau_mj) < 1e-9);
    const Eigen::VectorXd jarf_mj = mj.jarf(s.q, s.qd, s.qdd);
    CHECK(rel_diff(jarf, jarf_mj) < 1e-9);
    const Eigen::MatrixXd M_mj = mj.mass_matrix(s.q);
    CHECK(rel_diff(generalized_inertia(model, data, s.q), M_mj) < 1e-9);
    const Eigen::VectorXd h = convective_torque(model, data, s.q, s.qd);
    const Eigen::VectorXd bias = h + gravity_torque(model, data, s.q);
    CHECK(rel_diff(bias, mj.bias(s.q, s.qd)) < 1e-9);
    const Eigen::VectorXd qdd_mj = mj.forward_dynamics(s.q, s.qd, tau_mj);
    CHECK(rel_diff(forward_dynamics(model, data, s.q, s.qd, tau_mj), qdd_mj) < 1e-9);
    CHECK(rel_diff(qdd_mj, s.qdd) < 1e-7);  // MuJoCo's own round trip (its LDL solve)
  }
}

}  // namespace

TEST_CASE("MujocoReference: RR-A, planar 2R, 7-DoF arm and nine-link biped agree with MuJoCo", "[sim]") {
  const std::string dir = std::string(POISE_SOURCE_DIR) + "/examples/models/";
  for (const char* f : {"rr_a.json", "planar_2r.json", "arm7.json", "biped9.json"}) {
    compare(read_dh_json(dir + f), 10, 1234u);
  }
}

TEST_CASE("MujocoReference: 12-DoF biped URDF (fixed and floating base) agrees with MuJoCo", "[sim]") {
  // biped12's CAD inertias violate the triangle inequality; the dynamics are compared as written
  compare(read_urdf(biped12_path(), false, poise::dyn::InertiaPolicy::allow_triangle_violation), 10, 99u);
  compare(read_urdf(biped12_path(), true, poise::dyn::InertiaPolicy::allow_triangle_violation), 10, 98u);
}

TEST_CASE("MujocoReference: random trees of 1-30 links agree with MuJoCo", "[sim]") {
  for (int n = 1; n <= 30; ++n) {
    compare(poise::dyn::testing::random_tree(n, 7000u + static_cast<unsigned>(n), n % 5 == 0), 3,
            static_cast<unsigned>(n));
  }
}

TEST_CASE("MujocoReference: RR-A reproduces theory §4.1 in MuJoCo too (the test harness itself)", "[sim]") {
  // guards the comparison helper: MuJoCo alone must give the theory numbers [calc]
  const Model model = read_dh_json(std::string(POISE_SOURCE_DIR) + "/examples/models/rr_a.json");
  MujocoReference mj(model);
  const Eigen::Vector2d q(0.5, -0.8), qd(0.7, -1.1), qdd(0.4, 1.3);
  CHECK(rel_diff(mj.inverse_dynamics(q, qd, qdd), Eigen::Vector2d(0.037880626535, 1.300329857066)) < 1e-9);
  CHECK(rel_diff(mj.jarf(q, qd, qdd), Eigen::Vector2d(34.667572423526, -0.098616431954)) < 1e-9);
}

TEST_CASE("to_mjcf: a massless link that cannot be merged is rejected", "[sim]") {
  Model model;
  Link a;
  a.name = "a";
  add_link(model, a);
  Link b;
  b.name = "b";
  b.parent = 0;
  b.mass = 1.0;
  b.inertia_C_L = Eigen::Matrix3d::Identity() * 0.01;
  b.p_PL = Eigen::Vector3d(0.1, 0, 0);
  add_link(model, b);
  finalize(model);
  CHECK_THROWS_AS(poise::sim::to_mjcf(model), poise::InvalidArgument);
}

TEST_CASE("read_urdf agrees with MuJoCo's own URDF import: rpy, inertial frames, merged fixed joints", "[sim]") {
  // the reference is MuJoCo parsing the URDF itself (mj_loadXML), not MJCF written from our parsed model
  const std::string path = std::string(POISE_SOURCE_DIR) + "/tests/sim/data/conventions.urdf";
  const Model model = read_urdf(path);
  REQUIRE(model.nv() == 3);
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  INFO(err);
  REQUIRE(m != nullptr);
  mjData* d = mj_makeData(m);
  REQUIRE(m->nv == model.nv());
  // our joint i is MuJoCo's joint of the same name
  std::vector<int> qadr(model.nv()), dadr(model.nv());
  for (int i = 0; i < model.nv(); ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, model.links[i].joint_name.c_str());
    REQUIRE(j >= 0);
    qadr[i] = m->jnt_qposadr[j];
    dadr[i] = m->jnt_dofadr[j];
  }
  // the merged mass: every URDF mass except the base plate's moves (1.5 + 0.8 + 0.25 + 0.4)
  CHECK(std::abs(total_mass(model) - 2.95) < 1e-12);
  Data data = make_data(model);
  std::mt19937 rng(4242u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<mjtNum> M(static_cast<std::size_t>(m->nv * m->nv));
  for (int k = 0; k < 10; ++k) {
    Eigen::VectorXd q(3), qd(3), qdd(3);
    for (int i = 0; i < 3; ++i) {
      q[i] = (i == 1 ? 0.3 : 1.0) * u(rng);  // inside the joint limits: no constraint force in mj_inverse
      qd[i] = u(rng);
      qdd[i] = u(rng);
    }
    for (int i = 0; i < 3; ++i) {
      d->qpos[qadr[i]] = q[i];
      d->qvel[dadr[i]] = qd[i];
      d->qacc[dadr[i]] = qdd[i];
    }
    mj_inverse(m, d);
    Eigen::VectorXd tau_mj(3);
    for (int i = 0; i < 3; ++i) tau_mj[i] = d->qfrc_inverse[dadr[i]];
    CHECK(rel_diff(inverse_dynamics(model, data, q, qd, qdd), tau_mj) < 1e-9);
    mj_fullM(m, M.data(), d->qM);
    Eigen::MatrixXd M_mj(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) M_mj(i, c) = M[static_cast<std::size_t>(dadr[i] * m->nv + dadr[c])];
    CHECK(rel_diff(generalized_inertia(model, data, q), M_mj) < 1e-9);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}
