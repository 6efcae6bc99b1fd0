// The dynamic criterion's verdict against the kinematic verdict on the same scenes, in the same run (ratios
// compare like with like): k corners of a body resting in a valley y = x²/2 (contacts (x_i, x_i²/2) with the
// normals (−x_i, 1), x_i = (2i − k + 1)/(2k), μ = 1/2; pairwise distinct, non-parallel normal lines, so the
// arrangement of candidate starts is in general position), the CG above the valley's bottom.
//   BM_CandidateStarts   candidate_starts (the faces of the normal/tangent plane arrangement, ≤ 8k² − 4k + 1)
//   BM_DynamicVerdict    stability_at(..., Criterion::Dynamic), unknown inertia (3 LPs per candidate)
//   BM_KinematicVerdict  stability_at(..., Criterion::Kinematic), the baseline
//   BM_SoleStartsRational / BM_SoleStartsAlgebraic  realizable_starts on k corners of a flat sole of length 1
//       on an incline, the rational one of direction (4, 3) (|d| = 5) and the algebraic one of direction
//       (2, 1) (|d| = √5: the corners in Q(√5), Contact::p_root, the LPs over the field), same structure
#include <benchmark/benchmark.h>

#include "poise/geom/algebraic.hpp"
#include "poise/stability/dynamic_realizability.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"

namespace st = poise::stability;
using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Vector2;

namespace {

st::Scene valley(long k) {
  st::Scene s;
  s.mass = FT(1);
  s.gravity = FT(981) / FT(100);
  for (long i = 0; i < k; ++i) {
    const FT x = FT(2 * i - k + 1) / FT(2 * k);
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    c.p_WC = Point2(x, x * x / 2);
    c.n_W = Vector2(-x, 1);
    c.mu = FT(1) / FT(2);
    c.body = st::Curve::corner();
    c.ground = st::Curve::line();
    s.contacts.push_back(c);
  }
  return s;
}

const Point2 kG(FT(1) / FT(7), FT(1) / FT(3));

void BM_CandidateStarts(benchmark::State& state) {
  const st::Scene s = valley(state.range(0));
  std::size_t n = 0;
  for (auto _ : state) {
    n = st::candidate_starts(s).size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["candidates"] = static_cast<double>(n);
}
BENCHMARK(BM_CandidateStarts)->RangeMultiplier(2)->Range(2, 64)->Unit(benchmark::kMillisecond);

void BM_DynamicVerdict(benchmark::State& state) {
  const st::Scene s = valley(state.range(0));
  const st::EquilibriumRegion R = st::equilibrium_region(s);
  for (auto _ : state) {
    benchmark::DoNotOptimize(st::stability_at(s, R, kG, st::Criterion::Dynamic).stability);
  }
}
BENCHMARK(BM_DynamicVerdict)->RangeMultiplier(2)->Range(2, 64)->Unit(benchmark::kMillisecond);

void BM_KinematicVerdict(benchmark::State& state) {
  const st::Scene s = valley(state.range(0));
  const st::EquilibriumRegion R = st::equilibrium_region(s);
  for (auto _ : state) {
    benchmark::DoNotOptimize(st::stability_at(s, R, kG, st::Criterion::Kinematic).stability);
  }
}
BENCHMARK(BM_KinematicVerdict)->RangeMultiplier(2)->Range(2, 64)->Unit(benchmark::kMillisecond);

// k corners at t_i = i/(k − 1) along the sole from the heel at the origin, μ = 1/2, normal ⊥ d
st::Scene incline_sole(long k, bool algebraic) {
  st::Scene s;
  s.mass = FT(1);
  s.gravity = FT(981) / FT(100);
  const poise::geom::Root r5 = poise::geom::sqrt_root(FT(5));
  for (long i = 0; i < k; ++i) {
    const FT t = FT(i) / FT(k - 1);
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    if (algebraic) {
      c.p_root = poise::geom::RootPoint{r5 * (FT(2) * t / FT(5)), r5 * (t / FT(5))};
      c.p_WC = Point2(poise::geom::to_double(c.p_root->x), poise::geom::to_double(c.p_root->y));
      c.n_W = Vector2(-1, 2);
    } else {
      c.p_WC = Point2(FT(4) * t / FT(5), FT(3) * t / FT(5));
      c.n_W = Vector2(-3, 4);
    }
    c.mu = FT(1) / FT(2);
    c.body = st::Curve::corner();
    c.ground = st::Curve::line();
    s.contacts.push_back(c);
  }
  return s;
}

// the CG above the middle of the sole, then beyond its toe (a start is realizable there)
const Point2 kSoleG[] = {Point2(FT(2) / FT(5), FT(1)), Point2(FT(11) / FT(10), FT(1))};

void sole_starts(benchmark::State& state, bool algebraic) {
  const st::Scene s = incline_sole(state.range(0), algebraic);
  std::size_t n = 0;
  for (auto _ : state) {
    for (const Point2& G : kSoleG) {
      n = st::realizable_starts(s, G, st::InertiaModel{}).size();
      benchmark::DoNotOptimize(n);
    }
  }
  state.counters["starts"] = static_cast<double>(n);
}
void BM_SoleStartsRational(benchmark::State& state) { sole_starts(state, false); }
void BM_SoleStartsAlgebraic(benchmark::State& state) { sole_starts(state, true); }
BENCHMARK(BM_SoleStartsRational)->RangeMultiplier(2)->Range(2, 8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SoleStartsAlgebraic)->RangeMultiplier(2)->Range(2, 8)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
