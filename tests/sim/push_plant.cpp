// The push pipeline against MuJoCo 2.2.2 and closed forms: J_h against mj_jacSubtreeCom; CTC on a
// fixed-base, contact-free plant decays as the critically damped omega_n = sqrt(10) predicts; a push in free
// flight without gravity changes the CoM velocity by I/M; the sole boxes from the STL meshes; the A8 table.
#include <cmath>
#include <fstream>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "ctrl/biped12.hpp"
#include "dyn/random_model.hpp"
#include "poise/core/check.hpp"
#include "poise/ctrl/centroidal_momentum.hpp"
#include "poise/ctrl/computed_torque.hpp"
#include "poise/dyn/model_io.hpp"
#include "poise/sim/collision_box.hpp"
#include "poise/sim/mjcf.hpp"
#include "poise/sim/mujoco_reference.hpp"
#include "poise/sim/plant.hpp"
#include "poise/sim/push_scenario.hpp"
#include "poise/sim/push_spec.hpp"

using namespace poise;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("centroidal_momentum: A_lin / M equals MuJoCo's mj_jacSubtreeCom of the root body", "[sim]") {
  const dyn::Model model = dyn::read_urdf(poise::testing::biped12_urdf(), true, dyn::InertiaPolicy::allow_triangle_violation);
  sim::MujocoReference mj(model);
  dyn::Data data = dyn::make_data(model);
  std::mt19937 rng(21);
  const mjModel* m = mj.mj_model();
  mjData* d = mj.mj_data();
  const int root = mj_name2id(m, mjOBJ_BODY, model.links[5].name.c_str());
  REQUIRE(root >= 0);
  for (int k = 0; k < 10; ++k) {
    const auto s = dyn::testing::random_state(model.nv(), rng);
    const ctrl::CentroidalMomentum cm = ctrl::centroidal_momentum(model, data, s.q, s.qd);
    mj.set_state(s.q, s.qd);
    mj_forward(m, d);
    std::vector<mjtNum> jac(3 * static_cast<std::size_t>(m->nv));
    mj_jacSubtreeCom(m, d, jac.data(), root);
    double err = 0.0, scale = 0.0;
    for (int i = 0; i < model.nv(); ++i) {
      for (int r = 0; r < 3; ++r) {
        const double ours = cm.A_lin(r, i) / cm.mass;
        const double theirs = jac[static_cast<std::size_t>(r) * m->nv + mj.dof(i)];
        err = std::max(err, std::abs(ours - theirs));
        scale = std::max(scale, std::abs(theirs));
      }
    }
    CHECK(err < 1e-10 * (1.0 + scale));
    // and the CoM itself against MuJoCo's subtree_com
    const Eigen::Map<const Eigen::Vector3d> com(d->subtree_com + 3 * root);
    CHECK((cm.p_WG - com).norm() < 1e-12);
  }
}

TEST_CASE("computed_torque: tracking error on a fixed-base, contact-free MuJoCo plant decays as omega_n = sqrt(10)", "[sim]") {
  dyn::Model model = dyn::read_urdf(poise::testing::biped12_urdf(), false, dyn::InertiaPolicy::allow_triangle_violation);
  sim::MujocoReference mj(model);  // contacts disabled, gravity on, step 1 ms
  dyn::Data data = dyn::make_data(model);
  const mjModel* m = mj.mj_model();
  mjData* d = mj.mj_data();
  const int n = model.nv();
  const Eigen::VectorXd q_d = Eigen::VectorXd::Constant(n, 0.2);
  const double e0 = 0.05;
  mj.set_state(q_d.array() - e0, Eigen::VectorXd::Zero(n));
  const ctrl::CtcGains g;  // K_p = 10, K_d = 2 sqrt(10)
  const double w = std::sqrt(10.0), dt = m->opt.timestep;
  double worst = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * dt;
    const Eigen::VectorXd q = mj.q(), qd = mj.qd();
    if (k % 250 == 0) {
      // closed form of e'' + 2 w e' + w^2 e = 0, e(0) = e0, e'(0) = 0: e = e0 (1 + w t) exp(-w t)
      const double expected = e0 * (1.0 + w * t) * std::exp(-w * t);
      for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs((q_d[i] - q[i]) - expected));
    }
    const Eigen::VectorXd a = ctrl::ctc_acceleration(g, q_d, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), q, qd);
    const Eigen::VectorXd tau = ctrl::computed_torque(model, data, q, qd, a, {});
    for (int i = 0; i < n; ++i) d->qfrc_applied[mj.dof(i)] = tau[i];
    mj_step(m, d);
  }
  // Euler steps of 1 ms against the continuous solution: within 1 % of e0
  CHECK(worst < 0.01 * e0);
}

TEST_CASE("Plant: a push in free flight without gravity changes the CoM velocity by I/M", "[sim]") {
  dyn::Model model = dyn::read_urdf(poise::testing::biped12_urdf(), true, dyn::InertiaPolicy::allow_triangle_violation);
  model.gravity_W.setZero();
  sim::MjcfWorld world;  // floor far below: the robot starts 1 m up
  sim::Plant plant(model, world);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv());
  q[2] = 1.0;
  q[8] = 0.3;
  q[14] = -0.2;
  plant.reset(q, Eigen::VectorXd::Zero(model.nv()));
  // RK4: with the joints free the legs spin fast, and Euler's O(dt) momentum drift would be the error measured
  const_cast<mjModel*>(plant.mujoco().mj_model())->opt.integrator = mjINT_RK4;
  dyn::Data data = dyn::make_data(model);
  const Eigen::Vector3d F(3.0, -2.0, 1.5);
  const int steps = 50;  // 50 ms at 1 ms
  for (int k = 0; k < steps; ++k) plant.step(Eigen::VectorXd::Zero(model.nv()), F);
  for (int k = 0; k < 50; ++k) plant.step(Eigen::VectorXd::Zero(model.nv()), Eigen::Vector3d::Zero());
  const ctrl::CentroidalMomentum cm = ctrl::centroidal_momentum(model, data, plant.q(), plant.qd());
  // closed form: dv = I / M with I = F * 0.05 s
  const Eigen::Vector3d dv = F * (steps * world.timestep) / dyn::total_mass(model);
  CHECK((cm.v_WG - dv).norm() < 1e-6 * dv.norm());
  CHECK(plant.contacts().empty());
}

TEST_CASE("read_stl_vertices / collision_boxes_from_urdf: a written cube and the biped's feet", "[sim]") {
  // a binary STL of one triangle with known vertices
  const std::string path = std::string(POISE_BINARY_DIR) + "/tri_test.stl";
  {
    std::ofstream f(path, std::ios::binary);
    const std::string header(80, ' ');
    f.write(header.data(), 80);
    const std::uint32_t n = 1;
    f.write(reinterpret_cast<const char*>(&n), 4);
    const float data[12] = {0, 0, 1, 1, 2, 3, -1, 0.5f, 2, 4, -2, 0};
    f.write(reinterpret_cast<const char*>(data), sizeof(data));
    const std::uint16_t attr = 0;
    f.write(reinterpret_cast<const char*>(&attr), 2);
  }
  const auto v = sim::read_stl_vertices(path);
  REQUIRE(v.size() == 3);
  CHECK(v[1].x() == -1.0);
  CHECK(v[2].y() == -2.0);
  const dyn::Model model = dyn::read_urdf(poise::testing::biped12_urdf(), true, dyn::InertiaPolicy::allow_triangle_violation);
  const auto soles = sim::collision_boxes_from_urdf(poise::testing::biped12_urdf(), model, {"Foot_L1", "Foot_R1"});
  REQUIRE(soles.size() == 2);
  // the feet are carried by the ankle-roll bodies; the sole is 72 x 112.5 mm (the foot mesh's bounding box)
  CHECK(model.links[soles[0].link].joint_name == "Revolute_77");
  CHECK(model.links[soles[1].link].joint_name == "Revolute_76");
  CHECK_THAT(2 * soles[0].half_L.x(), WithinAbs(0.072, 1e-6));
  CHECK_THAT(2 * soles[0].half_L.y(), WithinAbs(0.1125, 1e-6));
  CHECK_THROWS_AS(sim::collision_boxes_from_urdf(poise::testing::biped12_urdf(), model, {"no_such_link"}),
                  poise::InvalidArgument);
}

TEST_CASE("poise-push/1: the six A8 scenarios load with the table's forces and impulses", "[sim]") {
  // (scenario, |F| [N] of table A8) : impulse I = |F| 0.1 s
  const std::vector<std::pair<std::string, double>> a8{
      {"double_level_forward", 10.57}, {"double_level_backward", 8.22}, {"single_forward", 6.71},
      {"single_backward", 6.97},       {"two_planes_forward", 13.41},   {"two_planes_backward", 5.78}};
  for (const auto& [name, F] : a8) {
    INFO(name);
    const sim::PushSpec spec = sim::read_push_spec_file(std::string(POISE_SOURCE_DIR) + "/examples/push/" + name + ".json");
    CHECK(spec.warnings.empty());
    CHECK_THAT(spec.scenario.f_push_W.norm(), WithinAbs(F, 0.006));
    CHECK(spec.scenario.push_duration == 0.1);
    const sim::InitialStance st = sim::initial_stance(spec.scenario);
    if (spec.scenario.stance == sim::StanceKind::two_planes) {
      REQUIRE(st.box.has_value());
      CHECK(st.box->center_W.z() == 0.05);
    }
  }
}

namespace {
sim::PushResult run_scaled(const std::string& name, ctrl::ControllerKind kind, double scale) {
  sim::PushSpec spec = sim::read_push_spec_file(std::string(POISE_SOURCE_DIR) + "/examples/push/" + name + ".json");
  spec.scenario.controller = kind;
  spec.scenario.f_push_W *= scale;
  spec.scenario.statics = false;
  return sim::run_push(spec.scenario, false, true);
}
}  // namespace

TEST_CASE("push recovery: every A8 stance stands unpushed, and the momentum controller recovers each A8 push scaled "
          "to what this model can take", "[sim]") {
  // The full A8 impulses exceed this model's capacity without a step (README "Push recovery": a rigid statue of
  // the same robot falls at 0.6-0.7 of them, the capture bound M h omega_0 d / z_push is 0.4 of them); the
  // fractions here are below each scenario's measured momentum capacity (`poise push --capacity`, bisection).
  const std::vector<std::pair<std::string, double>> cases{
      {"double_level_forward", 0.25}, {"double_level_backward", 0.25}, {"single_forward", 0.25},
      {"single_backward", 0.025},     {"two_planes_forward", 0.15},    {"two_planes_backward", 1.0}};
  for (const auto& [name, scale] : cases) {
    INFO(name);
    for (ctrl::ControllerKind k : {ctrl::ControllerKind::momentum, ctrl::ControllerKind::posture_hold,
                                   ctrl::ControllerKind::capture_point}) {
      INFO(ctrl::to_string(k));
      const sim::PushResult still = run_scaled(name, k, 0.0);
      CHECK(still.recovered);
      CHECK(still.final_time > 2.99);
    }
    const sim::PushResult r = run_scaled(name, ctrl::ControllerKind::momentum, scale);
    CHECK(r.recovered);
    CHECK(r.final_time > 2.99);
    CHECK(r.fall_reason.empty());
  }
}

TEST_CASE("push recovery: the one A8 push within the capture bound (two planes, backward): the momentum "
          "controller recovers it, posture hold falls", "[sim]") {
  const sim::PushResult m = run_scaled("two_planes_backward", ctrl::ControllerKind::momentum, 1.0);
  const sim::PushResult p = run_scaled("two_planes_backward", ctrl::ControllerKind::posture_hold, 1.0);
  CHECK(m.recovered);
  CHECK(m.recovery_time > 0.0);
  CHECK_FALSE(p.recovered);
}

namespace {
// A rigid statue of the robot: stiff joint springs in the plant itself (50 N m/rad, 0.3 N m s/rad about the
// initial posture, plant step 0.2 ms), no controller. Whether it stands says what the feet and the ground can
// take at all, independent of any controller. Returns true when it stands for 3 s.
bool statue_stands(const std::string& name, double scale) {
  const sim::PushSpec spec = sim::read_push_spec_file(std::string(POISE_SOURCE_DIR) + "/examples/push/" + name + ".json");
  const sim::PushScenario& sc = spec.scenario;
  const sim::InitialStance st = sim::initial_stance(sc);
  sim::MjcfWorld world;
  world.timestep = 0.0002;
  world.floor_friction = sc.ground_friction;
  world.box = st.box;
  world.soles = sc.soles;
  world.parts = sc.parts;
  sim::Plant plant(sc.model, world);
  const int n = sc.model.nv();
  plant.reset(st.q, Eigen::VectorXd::Zero(n));
  dyn::Data data = dyn::make_data(sc.model);
  for (int k = 0; k < 15000; ++k) {
    const double t = k * world.timestep;
    const Eigen::VectorXd q = plant.q(), qd = plant.qd();
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
    tau.tail(n - 6) = -50.0 * (q - st.q).tail(n - 6) - 0.3 * qd.tail(n - 6);
    const bool push = t >= sc.push_start && t < sc.push_start + sc.push_duration;
    plant.step(tau, push ? Eigen::Vector3d(scale * sc.f_push_W) : Eigen::Vector3d::Zero());
    dyn::forward_kinematics(sc.model, data, plant.q());
    if (data.R_WL[5](2, 2) < std::cos(sc.fall_tilt)) return false;
    for (const sim::PlantContact& c : plant.contacts()) {
      if (c.sole < 0) return false;
    }
  }
  return plant.warnings() == 0;
}
}  // namespace

TEST_CASE("push recovery: a rigid statue of the robot falls under the full A8 double-stance pushes", "[sim]") {
  // the physical reference for README "Push recovery": the capture bound M h omega_0 d / z_push (LIPM, the push
  // at the base CoM height z_push = 0.292 m, d = CoM-to-edge distance along the push) is 0.45 N s forward and
  // 0.32 N s backward, against A8's 1.057 and 0.822 N s
  CHECK_FALSE(statue_stands("double_level_forward", 1.0));
  CHECK_FALSE(statue_stands("double_level_backward", 1.0));
  CHECK(statue_stands("double_level_forward", 0.5));
  CHECK(statue_stands("double_level_backward", 0.5));
}
