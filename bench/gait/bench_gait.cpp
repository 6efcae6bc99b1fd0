// Benchmarks of the gait module: time per simulated step (kneed walker on its level-ground limit cycle,
// compass gait, simplest walker) and the full gains search of issue 6 (four grounds, 20 × 20 grid, 10 steps
// per cell, 2 threads).
#include <cmath>

#include <benchmark/benchmark.h>

#include "poise/core/constants.hpp"
#include "poise/gait/gains_search.hpp"
#include "poise/gait/limit_cycle.hpp"

namespace {

using namespace poise::gait;
using poise::kPi;

WalkState thesis_start() {
  WalkState s;
  s.theta = VecN(3);
  s.theta << kPi - 0.14, 0.14, 0.14;
  s.theta_dot = VecN(3);
  s.theta_dot << 1.0542, 0, 0;
  return s;
}

void BM_KneedStep(benchmark::State& state) {
  Walker w;
  w.gains = {6, 0};
  const LimitCycle lc = find_limit_cycle(w, thesis_start(), LimitCycleOptions{});
  for (auto _ : state) {
    StepOutcome o = walker_step(w, lc.state, Eigen::Vector2d::Zero(), StepOptions{}, 0, 0);
    benchmark::DoNotOptimize(o.record.time);
  }
  state.SetLabel("level kp=6 kd=0, one step of the limit cycle");
}
BENCHMARK(BM_KneedStep)->Unit(benchmark::kMicrosecond);

void BM_CompassStep(benchmark::State& state) {
  Walker w;
  w.model = ModelType::Compass;
  w.ground.type = GroundType::Incline;
  w.ground.slope = 3 * kPi / 180;
  const WalkState s = default_initial_state(w);
  for (auto _ : state) {
    StepOutcome o = walker_step(w, s, Eigen::Vector2d::Zero(), StepOptions{}, 0, 0);
    benchmark::DoNotOptimize(o.record.time);
  }
}
BENCHMARK(BM_CompassStep)->Unit(benchmark::kMicrosecond);

void BM_SimplestStep(benchmark::State& state) {
  Walker w;
  w.model = ModelType::Simplest;
  const WalkState s = default_initial_state(w);
  for (auto _ : state) {
    StepOutcome o = walker_step(w, s, Eigen::Vector2d::Zero(), StepOptions{}, 0, 0);
    benchmark::DoNotOptimize(o.record.time);
  }
}
BENCHMARK(BM_SimplestStep)->Unit(benchmark::kMicrosecond);

void BM_KneedLimitCycle(benchmark::State& state) {
  Walker w;
  w.gains = {6, 0};
  for (auto _ : state) {
    const LimitCycle lc = find_limit_cycle(w, thesis_start(), LimitCycleOptions{});
    benchmark::DoNotOptimize(lc.max_abs);
  }
  state.SetLabel("10 warm-up steps + Newton + Floquet");
}
BENCHMARK(BM_KneedLimitCycle)->Unit(benchmark::kMillisecond);

// the target: level, 2°, 4° (descending) and circle R = 8 m hill; kp 3..8, kd 0..1 (20 × 20),
// 10 steps per cell, on 2 threads — under 10 s
void BM_GainsSearchFourGrounds(benchmark::State& state) {
  std::vector<Ground> grounds(4);
  grounds[1].type = grounds[2].type = GroundType::Incline;
  grounds[1].slope = 2 * kPi / 180;
  grounds[2].slope = 4 * kPi / 180;
  grounds[3].type = GroundType::Circle;
  grounds[3].radius = 8;
  GainsGrid grid;
  grid.kp = {3, 8, 20};
  grid.kd = {0, 1, 20};
  long cells = 0, steps = 0;
  for (auto _ : state) {
    for (const Ground& g : grounds) {
      Walker w;
      w.ground = g;
      const GainsResult r = gains_search(w, thesis_start(), grid, 10, StepOptions{}, 2, {});
      for (const auto& c : r.cells) {
        steps += c.steps_walked + (c.walked ? 0 : 1);
      }
      cells += static_cast<long>(r.cells.size());
    }
  }
  state.counters["cells"] = benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kAvgIterations);
  state.counters["steps"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_GainsSearchFourGrounds)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
