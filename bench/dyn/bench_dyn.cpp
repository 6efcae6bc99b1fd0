// bench_dyn: poise DeNOC inverse dynamics / GIM / forward dynamics vs MuJoCo 2.2.2 (mj_inverse, mj_fullM,
// mj_forward) on the 12-DoF biped (URDF, fixed base) and the example 7-DoF arm, same models (MJCF generated
// from the poise Model), same state, same run. Per call, including forward kinematics on both sides.
#include <fstream>
#include <random>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "poise/dyn/forward_dynamics.hpp"
#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"
#include "poise/sim/mujoco_reference.hpp"

namespace {

using namespace poise::dyn;

struct Case {
  Model model;
  Data data;
  std::unique_ptr<poise::sim::MujocoReference> mj;
  Eigen::VectorXd q, qd, qdd, tau;
  std::vector<mjtNum> M;
};

std::string biped12_path() {
  const std::string local = std::string(POISE_SOURCE_DIR) + "/../shared/models/biped12/Biped_12DOF_210923.urdf";
  std::ifstream f(local);
  return f ? local : std::string("/work/shared/models/biped12/Biped_12DOF_210923.urdf");
}

Case& get_case(int which) {
  static std::unique_ptr<Case> cases[2];
  if (!cases[which]) {
    auto c = std::make_unique<Case>();
    c->model = which == 0 ? read_urdf(biped12_path(), false, InertiaPolicy::allow_triangle_violation) : read_dh_json(std::string(POISE_SOURCE_DIR) + "/examples/models/arm7.json");
    c->data = make_data(c->model);
    c->mj = std::make_unique<poise::sim::MujocoReference>(c->model);
    const int n = c->model.nv();
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    c->q.resize(n);
    c->qd.resize(n);
    c->qdd.resize(n);
    for (int i = 0; i < n; ++i) {
      c->q[i] = 3.0 * U(rng);
      c->qd[i] = 2.0 * U(rng);
      c->qdd[i] = 3.0 * U(rng);
    }
    c->tau = inverse_dynamics(c->model, c->data, c->q, c->qd, c->qdd);
    c->M.resize(static_cast<std::size_t>(n) * n);
    c->mj->set_state(c->q, c->qd);
    c->mj->set_acceleration(c->qdd);
    cases[which] = std::move(c);
  }
  return *cases[which];
}

const char* name_of(int which) { return which == 0 ? "biped12" : "arm7"; }

void poise_inverse(benchmark::State& st) {
  Case& c = get_case(static_cast<int>(st.range(0)));
  st.SetLabel(name_of(static_cast<int>(st.range(0))));
  for (auto _ : st) benchmark::DoNotOptimize(inverse_dynamics(c.model, c.data, c.q, c.qd, c.qdd).data());
}
void mujoco_inverse(benchmark::State& st) {
  Case& c = get_case(static_cast<int>(st.range(0)));
  st.SetLabel(name_of(static_cast<int>(st.range(0))));
  const mjModel* m = c.mj->mj_model();
  mjData* d = c.mj->mj_data();
  c.mj->set_state(c.q, c.qd);
  c.mj->set_acceleration(c.qdd);
  for (auto _ : st) {
    mj_inverse(m, d);
    benchmark::DoNotOptimize(d->qfrc_inverse);
  }
}
// the RNE part of mj_inverse alone: kinematics, COM positions/velocities and mj_rne
void mujoco_rne_only(benchmark::State& st) {
  Case& c = get_case(static_cast<int>(st.range(0)));
  st.SetLabel(name_of(static_cast<int>(st.range(0))));
  const mjModel* m = c.mj->mj_model();
  mjData* d = c.mj->mj_data();
  c.mj->set_state(c.q, c.qd);
  c.mj->set_acceleration(c.qdd);
  std::vector<mjtNum> out(static_cast<std::size_t>(m->nv));
  for (auto _ : st) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 1, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
void poise_gim(benchmark::State& st) {
  Case& c = get_case(static_cast<int>(st.range(0)));
  st.SetLabel(name_of(static_cast<int>(st.range(0))));
  for (auto _ : st) benchmark::DoNotOptimize(generalized_inertia(c.model, c.data, c.q).data());
}
void mujoco_fullm(benchmark::State& st) {
  Case& c = get_case(static_cast<int>(st.range(0)));
  st.SetLabel(name_of(static_cast<int>(st.range(0))));
  const mjModel* m = c.mj->mj_model();
  mjData* d = c.mj->mj_data();
  c.mj->set_state(c.q, c.qd);
  for (auto _ : st) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_fullM(m, c.M.data(), d->qM);
    benchmark::DoNotOptimize(c.M.data());
  }
}
void poise_forward(benchmark::State& st) {
  Case& c = get_case(static_cast<int>(st.range(0)));
  st.SetLabel(name_of(static_cast<int>(st.range(0))));
  for (auto _ : st) benchmark::DoNotOptimize(forward_dynamics(c.model, c.data, c.q, c.qd, c.tau).data());
}
void poise_forward_cholesky(benchmark::State& st) {
  Case& c = get_case(static_cast<int>(st.range(0)));
  st.SetLabel(name_of(static_cast<int>(st.range(0))));
  for (auto _ : st) benchmark::DoNotOptimize(forward_dynamics_cholesky(c.model, c.data, c.q, c.qd, c.tau).data());
}
void mujoco_forward(benchmark::State& st) {
  Case& c = get_case(static_cast<int>(st.range(0)));
  st.SetLabel(name_of(static_cast<int>(st.range(0))));
  const mjModel* m = c.mj->mj_model();
  mjData* d = c.mj->mj_data();
  c.mj->set_state(c.q, c.qd);
  for (int i = 0; i < m->nv; ++i) d->qfrc_applied[c.mj->dof(i)] = c.tau[i];
  for (auto _ : st) {
    mj_forward(m, d);
    benchmark::DoNotOptimize(d->qacc);
  }
}

}  // namespace

BENCHMARK(poise_inverse)->Arg(0)->Arg(1);
BENCHMARK(mujoco_inverse)->Arg(0)->Arg(1);
BENCHMARK(mujoco_rne_only)->Arg(0)->Arg(1);
BENCHMARK(poise_gim)->Arg(0)->Arg(1);
BENCHMARK(mujoco_fullm)->Arg(0)->Arg(1);
BENCHMARK(poise_forward)->Arg(0)->Arg(1);
BENCHMARK(poise_forward_cholesky)->Arg(0)->Arg(1);
BENCHMARK(mujoco_forward)->Arg(0)->Arg(1);
BENCHMARK_MAIN();
