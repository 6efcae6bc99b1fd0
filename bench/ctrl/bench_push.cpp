// Push recovery: a whole 5 s scenario (real-time factor = simulated s / CPU s), one controller step against one
// mj_step of the plant in the same state, in the same process. Scenario: examples/push/double_level_forward with
// the push scaled to 10 % (so that the 5 s are simulated to the end), posture hold and momentum controllers.
#include <benchmark/benchmark.h>

#include <mujoco/mujoco.h>

#include "poise/ctrl/push_controller.hpp"
#include "poise/sim/plant.hpp"
#include "poise/sim/push_scenario.hpp"
#include "poise/sim/push_spec.hpp"

namespace {

poise::sim::PushScenario scenario(poise::ctrl::ControllerKind kind, bool statics) {
  poise::sim::PushSpec spec =
      poise::sim::read_push_spec_file(std::string(POISE_SOURCE_DIR) + "/examples/push/double_level_forward.json");
  spec.scenario.f_push_W *= 0.1;
  spec.scenario.duration = 5.0;
  spec.scenario.controller = kind;
  spec.scenario.statics = statics;
  return spec.scenario;
}

void run(benchmark::State& state, poise::ctrl::ControllerKind kind, bool statics) {
  const poise::sim::PushScenario sc = scenario(kind, statics);
  double simulated = 0.0;
  for (auto _ : state) {
    const poise::sim::PushResult r = poise::sim::run_push(sc, false, true);
    simulated += r.final_time;
    benchmark::DoNotOptimize(r.recovered);
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

void BM_Scenario5s_PostureHold(benchmark::State& s) { run(s, poise::ctrl::ControllerKind::posture_hold, false); }
void BM_Scenario5s_Momentum(benchmark::State& s) { run(s, poise::ctrl::ControllerKind::momentum, false); }
void BM_Scenario5s_PostureHold_Statics(benchmark::State& s) { run(s, poise::ctrl::ControllerKind::posture_hold, true); }

// one control step and one plant step at the same standing state (after 0.5 s of settling)
struct Standing {
  poise::sim::PushScenario sc = scenario(poise::ctrl::ControllerKind::momentum, false);
  poise::sim::InitialStance st = poise::sim::initial_stance(sc);
  poise::sim::MjcfWorld world;
  std::unique_ptr<poise::sim::Plant> plant;
  std::unique_ptr<poise::ctrl::PushController> ctrl;
  poise::ctrl::ControllerInput in;
  Standing() {
    world.timestep = sc.params.control_period / 5;
    world.soles = sc.soles;
    world.parts = sc.parts;
    plant = std::make_unique<poise::sim::Plant>(sc.model, world);
    plant->reset(st.q, Eigen::VectorXd::Zero(sc.model.nv()));
    ctrl = std::make_unique<poise::ctrl::PushController>(sc.model, sc.controller, sc.params, sc.feet, st.q.tail(12), 0.0,
                                                         std::vector<int>{0, 1});
    for (int k = 0; k < 120; ++k) {
      in = input(k * sc.params.control_period);
      const auto out = ctrl->step(in);
      for (int i = 0; i < 5; ++i) plant->step(out.tau, Eigen::Vector3d::Zero());
    }
    in = input(0.5);
  }
  poise::ctrl::ControllerInput input(double t) {
    poise::ctrl::ControllerInput x;
    x.t = t;
    x.q = plant->q();
    x.qd = plant->qd();
    x.feet.assign(2, {});
    for (const auto& c : plant->contacts()) {
      if (c.sole >= 0) x.feet[c.sole].push_back({c.p_W, c.f_W});
    }
    return x;
  }
};

void BM_ControllerStep_Momentum(benchmark::State& state) {
  Standing s;
  for (auto _ : state) benchmark::DoNotOptimize(s.ctrl->step(s.in).tau.data());
}

void BM_MjStep(benchmark::State& state) {
  Standing s;
  const mjModel* m = s.plant->mujoco().mj_model();
  mjData* d = s.plant->mujoco().mj_data();
  std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
  for (auto _ : state) {
    // same state every time: the standing one
    mju_copy(d->qpos, qpos.data(), m->nq);
    mju_copy(d->qvel, qvel.data(), m->nv);
    mj_step(m, d);
  }
}

}  // namespace

BENCHMARK(BM_Scenario5s_PostureHold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Scenario5s_Momentum)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Scenario5s_PostureHold_Statics)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ControllerStep_Momentum)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MjStep)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
