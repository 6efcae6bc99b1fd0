// Generic curves must not slow verdicts on rational-only scenes. The same scenes, in one run:
//  * BM_VerdictRadiusForm/k   stability_at on k arc feet on circular hills, sides given by signed radius ρ
//                             (Curve::arc: the form of the analysis before generic curves) — the baseline
//  * BM_VerdictCentreForm/k   the same contacts with the sides in centre form σ = ρ/|n| (Curve::centred, what
//                             the curve builders produce), |n| = 5 rational so both describe one geometry
//  * BM_BuildCurveScene       reading a scene whose two contacts come from a polynomial valley and elliptical
//                             soles (the builders' osculating data) against BM_ReadContactScene, the same
//                             contacts given by hand
//  * BM_VerdictQSqrt5/k        the same kind of scene on normals (0, 5), (1, 2), (−1, 2): arcs given by radius
//                             on |n| = √5 are decided in Q(√5) (the algebraic path of the second order)
//  * BM_VerdictTwoClasses/k    normals (0, 5), (1, 2), (−1, 3): two square classes, the field Q(√2, √5)
//  * BM_KernelSqrtExtension/BM_KernelRoot   one contact's second-order kernel (the curvature coefficients of
//                             an arc on an arc, a_req and the sign of D) in Q(√5): CGAL's Sqrt_extension (the
//                             type geom::Root was before, the named baseline) against geom::Root, same inputs;
//                             BM_KernelRootTwoClasses the same with σ of two classes (Q(√2, √5), Root only)
// Each scene's verdicts are checked equal across the forms before timing.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include <CGAL/Sqrt_extension.h>

#include "poise/geom/algebraic.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/stability/stability_at.hpp"

namespace {

using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Vector2;
namespace st = poise::stability;

// k arc feet (radii 1/4, 1/3, 1/2 cyclic, convex) on hills of radius 2 at x = i/k; normals (±3, 4)/(0, 5) of
// length 5; friction 1/2
st::Scene arcs_scene(int k, bool centre_form) {
  st::Scene s;
  static const int nx[] = {0, 3, -3};
  for (int i = 0; i < k; ++i) {
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    c.p_WC = Point2(FT(i) / FT(k), FT(i % 3) / FT(50));
    c.n_W = Vector2(FT(nx[i % 3]), FT(nx[i % 3] == 0 ? 5 : 4));
    c.mu = FT(1) / FT(2);
    const FT rho_m = FT(1) / FT(4 - i % 3), rho_f = FT(-2);
    c.body = centre_form ? st::Curve::centred(rho_m / FT(5)) : st::Curve::arc(rho_m);
    c.ground = centre_form ? st::Curve::centred(rho_f / FT(5)) : st::Curve::arc(rho_f);
    s.contacts.push_back(c);
  }
  return s;
}

Point2 cg(int k) { return Point2(FT(k - 1) / FT(2 * k) + FT(1) / FT(1000), FT(3) / FT(10)); }

void verdict_bench(benchmark::State& state, bool centre_form) {
  const int k = static_cast<int>(state.range(0));
  const st::Scene s = arcs_scene(k, centre_form);
  const st::StabilityVerdict a = st::stability_at(arcs_scene(k, false), cg(k));
  const st::StabilityVerdict b = st::stability_at(arcs_scene(k, true), cg(k));
  if (a.stability != b.stability || a.modes.size() != b.modes.size() || a.s_lim_minus_s != b.s_lim_minus_s) {
    state.SkipWithError("the radius and centre forms disagree");
    return;
  }
  std::size_t stable = 0;
  for (auto _ : state) {
    stable += st::stability_at(s, cg(k)).stability == st::Stability::Stable;
  }
  benchmark::DoNotOptimize(stable);
  state.SetLabel(st::to_string(a.stability));
}
// k arc feet by radius on hills, normals (0, 5), (1, 2), (−1, 2) cyclic: σ = ρ/√5 in Q(√5) for two of three
st::Scene sqrt5_scene(int k) {
  st::Scene s = arcs_scene(k, false);
  static const int nx[] = {0, 1, -1};
  for (int i = 0; i < k; ++i) {
    s.contacts[i].n_W = Vector2(FT(nx[i % 3]), FT(nx[i % 3] == 0 ? 5 : 2));
  }
  return s;
}

// stability_at on the scene make(k), timed
void scene_verdict_bench(benchmark::State& state, st::Scene (*make)(int)) {
  const int k = static_cast<int>(state.range(0));
  const st::Scene s = make(k);
  std::size_t stable = 0;
  for (auto _ : state) {
    stable += st::stability_at(s, cg(k)).stability == st::Stability::Stable;
  }
  benchmark::DoNotOptimize(stable);
  state.SetLabel(st::to_string(st::stability_at(s, cg(k)).stability));
}

void BM_VerdictQSqrt5(benchmark::State& state) { scene_verdict_bench(state, sqrt5_scene); }
BENCHMARK(BM_VerdictQSqrt5)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

// the same on normals (0, 5), (1, 2), (−1, 3) cyclic: σ in Q(√5) and Q(√10), the scene's field Q(√2, √5)
st::Scene two_classes_scene(int k) {
  st::Scene s = arcs_scene(k, false);
  static const int nx[] = {0, 1, -1}, ny[] = {5, 2, 3};
  for (int i = 0; i < k; ++i) {
    s.contacts[i].n_W = Vector2(FT(nx[i % 3]), FT(ny[i % 3]));
  }
  return s;
}

void BM_VerdictTwoClasses(benchmark::State& state) { scene_verdict_bench(state, two_classes_scene); }
BENCHMARK(BM_VerdictTwoClasses)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_VerdictRadiusForm(benchmark::State& state) { verdict_bench(state, false); }
void BM_VerdictCentreForm(benchmark::State& state) { verdict_bench(state, true); }
BENCHMARK(BM_VerdictRadiusForm)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VerdictCentreForm)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

// y = (3/8) x² at x = ±1 (|n| = 5/4), ellipse soles a = 3/10, b = 1/5 at their bottom vertex: ρ_m = 9/20,
// ρ_f = 125/48 (closed forms, tests/io/curve_builders.cpp)
const char* kCurveScene = R"({"format": "poise-scene/1",
  "terrain": {"type": "polynomial", "coefficients": [0, 0, "3/8"], "from": -2, "to": 2},
  "feet": [{"id": "L", "type": "ellipse", "semi_axes": [0.3, 0.2], "x": -1, "friction": 0.5},
           {"id": "R", "type": "ellipse", "semi_axes": [0.3, 0.2], "x": 1, "friction": 0.5}]})";
const char* kContactScene = R"({"format": "poise-scene/1", "contacts": [
  {"id": "L", "point": [-1, "3/8"], "normal": ["3/4", 1], "friction": 0.5,
   "body": {"shape": "arc", "radius": "9/20", "side": "convex"}, "ground": {"shape": "arc", "radius": "125/48", "side": "concave"}},
  {"id": "R", "point": [1, "3/8"], "normal": ["-3/4", 1], "friction": 0.5,
   "body": {"shape": "arc", "radius": "9/20", "side": "convex"}, "ground": {"shape": "arc", "radius": "125/48", "side": "concave"}}]})";

void BM_BuildCurveScene(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(poise::io::read_scene_with_builders_string(kCurveScene, "curves.json").read.scene.contacts.size());
  }
}
void BM_ReadContactScene(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(poise::io::read_scene_with_builders_string(kContactScene, "contacts.json").read.scene.contacts.size());
  }
}
BENCHMARK(BM_BuildCurveScene)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReadContactScene)->Unit(benchmark::kMicrosecond);

// one contact's second-order kernel (kinematic_disturbance.cpp required_from, arc on arc): the coefficients
// from σ_m, σ_f, then D = a − (pp p² + pN pN + NN N²) and its sign
template <class NT>
CGAL::Sign kernel(const NT& sm, const NT& sf) {
  const FT nn(5), p = FT(1) / FT(3), N = FT(1) / FT(2), a = FT(1) / FT(7);
  const NT d = sf - sm;
  const NT pp = NT(1) / (NT(nn) * d), pN = NT(-2) * sm / d, NN = sm * sf * NT(nn) / d;
  const NT D = NT(a) - (pp * NT(p * p) + pN * NT(p * N) + NN * NT(N * N));
  return CGAL::sign(D);
}

template <class NT>
void kernel_bench(benchmark::State& state, const NT& sm, const NT& sf, int expected) {
  if (static_cast<int>(kernel(sm, sf)) != expected) {
    state.SkipWithError("unexpected sign");
    return;
  }
  int sum = 0;
  for (auto _ : state) {
    sum += static_cast<int>(kernel(sm, sf));
  }
  benchmark::DoNotOptimize(sum);
}

// σ_m = (1/4)/√5 = √5/20 (a radius arc on |n| = √5), σ_f = −2/5 (a convex ground in centre form). By hand:
// d = −2/5 − √5/20 < 0, and D = 1/7 − (pp/9 + pN/6 + NN/4) — its sign is checked equal across the two types
using SqrtExt = CGAL::Sqrt_extension<FT, FT, CGAL::Tag_true, CGAL::Tag_true>;
int kernel_sign_q5() { return static_cast<int>(kernel(SqrtExt(FT(0), FT(1) / FT(20), FT(5)), SqrtExt(FT(-2) / FT(5)))); }

void BM_KernelSqrtExtension(benchmark::State& state) {
  kernel_bench(state, SqrtExt(FT(0), FT(1) / FT(20), FT(5)), SqrtExt(FT(-2) / FT(5)), kernel_sign_q5());
}
void BM_KernelRoot(benchmark::State& state) {
  using poise::geom::Root;
  kernel_bench(state, poise::geom::sqrt_root(FT(5)) * (FT(1) / FT(20)), Root(FT(-2) / FT(5)), kernel_sign_q5());
}
// σ_f = −2/5 + √10/30: Q(√2, √5); the sign of the same kernel by the type itself (no second type to check it)
void BM_KernelRootTwoClasses(benchmark::State& state) {
  using poise::geom::Root;
  const Root sm = poise::geom::sqrt_root(FT(5)) * (FT(1) / FT(20));
  const Root sf = Root(FT(-2) / FT(5)) + poise::geom::sqrt_root(FT(10)) * (FT(1) / FT(30));
  kernel_bench(state, sm, sf, static_cast<int>(kernel(sm, sf)));
}
BENCHMARK(BM_KernelSqrtExtension)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KernelRoot)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KernelRootTwoClasses)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
