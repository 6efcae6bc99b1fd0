// Benchmarks of the exact statics core, all in one run so the ratios compare like with like:
//  * BM_EquilibriumRegion/k      exact region of k contacts (k = 1 … 1024), the dual 2-variable LPs
//  * BM_EquilibriumRegionAlgebraic/k  the same feet at irrational abscissae (Contact::p_root), k = 8, 64, 512
//  * BM_EquilibriumRegionRootNormals/k  the same feet with normals of irrational direction (Contact::n_root),
//                                k = 8, 64, 512: the field path (field simplex over algebraic force rows)
//  * BM_EquilibriumAt[Algebraic|RootNormals]/k  the per-CG witness (equilibrium_at, Simplex), rational /
//                                algebraic-point / algebraic-normal feet; BM_EquilibriumAtCached*: the same
//                                with a WitnessCache kept over the calls (the stability region's way)
//  * BM_EquilibriumSideOf/k      per-CG equilibrium verdict against the computed region (region.side_of)
//  * BM_EquilibriumClassify/k    the same verdict through certify.hpp's EquilibriumClassifier (interval filter,
//                                exact fallback); BM_EquilibriumClassifyAlgebraic/k on the algebraic feet
//  * BM_LpEquilibrium/k          baseline: the per-CG equilibrium test by LP (GLPK simplex, built and solved
//                                per CG, as peer tools do) on the same scenes and CGs
//  * BM_LpEquilibriumWarm/k      kinder baseline: one LP per scene, warm-started re-solve per CG
//  * BM_StabilityContains        per-CG stability verdict against a precomputed stability region (contains)
//  * BM_StabilityClassify        the same through certify.hpp's classify() (interval filter + exact fallback)
//  * BM_CheckTwoContacts         full `check`: stability_at from a parsed scene with 2 contacts
//  * BM_StabilityAt/k            full verdict from a parsed scene, k feet (modes, second order, margins)
//  * BM_StabilityAtFlatSoles/k   the same on two flat soles: all corners collinear, parallel normals
//  * BM_VerdictSoleRoot/k        the verdict assembly (prepared context, region given) on a sole of k corners
//                                at irrational points (an incline of direction (2, 1)): the algebraic engine
//  * BM_VerdictSoleRational/k    the same on the rational incline (3, 4)/5: the rational engine, same call
//  * BM_StabilityRegion/k        the exact stability region (with the verdict map), k = 2 … 128, one iteration
//  * BM_StabilityRegionSole{Root,Rational}/k  the region of the sole of k corners (an irrational toe line
//                                decided by translation / the rational incline); BM_StabilityRegionFlatSolesIncline:
//                                the example flat_soles_incline_half.json (four irrational lines);
//                                BM_StabilityRegionSoleRoot/256 (~20 s, one iteration) only with POISE_BENCH_LARGE=1
//  * BM_SweepTwoContacts, BM_SweepFeet/32   10^6-CG sweep on one thread, the analysis included
// Scenes: k point feet (corners) with friction on gently tilted straight ground, deterministic.
#include <glpk.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "poise/io/scene_reader.hpp"
#include "poise/stability/certify.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/equilibrium_witness.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/stability_region.hpp"
#include "poise/viz/sweep.hpp"

namespace {

using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Vector2;
namespace st = poise::stability;

st::Scene feet_scene(int k) {
  std::mt19937 rng(1234u + static_cast<unsigned>(k));
  std::uniform_int_distribution<int> tilt(-3, 3), height(-10, 10);
  st::Scene s;
  for (int i = 0; i < k; ++i) {
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    c.p_WC = Point2(FT(i) / FT(k), FT(height(rng)) / FT(100));
    c.n_W = Vector2(FT(tilt(rng)), FT(20));
    c.mu = FT(1) / FT(2);
    c.body = st::Curve::corner();
    c.ground = st::Curve::line();
    s.contacts.push_back(c);
  }
  return s;
}

// CGs across and around the feet (about half inside the region), off the region's exact bounds (a CG exactly
// on a bound is decided by the exact path of the classifiers, about a microsecond)
std::vector<Point2> cgs(int n) {
  std::vector<Point2> out;
  for (int i = 0; i < n; ++i) {
    out.emplace_back(FT(i * 3 - n) / FT(n) + FT(1) / FT(1000), FT(1) / FT(2) + FT(i % 7) / FT(10));
  }
  return out;
}

void region_bench(benchmark::State& state, const st::Scene& s) {
  for (auto _ : state) {
    st::EquilibriumRegion r = st::equilibrium_region(s);
    benchmark::DoNotOptimize(r.kind);
  }
}
void BM_EquilibriumRegion(benchmark::State& state) {
  region_bench(state, feet_scene(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_EquilibriumRegion)->RangeMultiplier(2)->Range(1, 1024)->Arg(31)->Arg(33)->Unit(benchmark::kMicrosecond);

// the same feet at irrational abscissae x = (i + √2/2)/k (Contact::p_root; p_WC a rational stand-in): the
// algebraic path of the region (moments in Q(√2), the exact simplex with a Root objective)
st::Scene feet_scene_algebraic(int k) {
  st::Scene s = feet_scene(k);
  const poise::geom::Root h = poise::geom::sqrt_root(FT(2)) / 2;
  for (int i = 0; i < k; ++i) {
    st::Contact& c = s.contacts[static_cast<std::size_t>(i)];
    c.p_root = poise::geom::RootPoint{(poise::geom::Root(i) + h) / k, poise::geom::Root(c.p_WC.y())};
    c.p_WC = Point2(FT(poise::geom::to_double(c.p_root->x)), c.p_WC.y());
  }
  return s;
}

void BM_EquilibriumRegionAlgebraic(benchmark::State& state) {
  region_bench(state, feet_scene_algebraic(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_EquilibriumRegionAlgebraic)->Arg(8)->Arg(64)->Arg(512)->Unit(benchmark::kMicrosecond);

// the same feet with the normals (tilt·√2/2, 20) (Contact::n_root: n·n = tilt²/2 + 400 rational, the
// direction irrational unless tilt = 0; n_W a rational stand-in): the field path of the region
st::Scene feet_scene_root_normals(int k) {
  st::Scene s = feet_scene(k);
  const poise::geom::Root h = poise::geom::sqrt_root(FT(2)) / 2;
  for (st::Contact& c : s.contacts) {
    if (c.n_W.x() != 0) {
      c.n_root = poise::geom::RootPoint{h * c.n_W.x(), poise::geom::Root(c.n_W.y())};
      c.n_W = Vector2(FT(poise::geom::to_double(c.n_root->x)), c.n_W.y());
    }
  }
  return s;
}

void BM_EquilibriumRegionRootNormals(benchmark::State& state) {
  region_bench(state, feet_scene_root_normals(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_EquilibriumRegionRootNormals)->Arg(8)->Arg(64)->Arg(512)->Unit(benchmark::kMicrosecond);

// the per-CG witness (equilibrium_at, Simplex) inside the strip, rational and algebraic feet
void equilibrium_at_bench(benchmark::State& state, const st::Scene& s) {
  const st::EquilibriumRegion r = st::equilibrium_region(s);
  const Point2 G(FT(1) / FT(2) + FT(1) / FT(1000), 1);
  for (auto _ : state) {
    st::EquilibriumVerdict v = st::equilibrium_at(s, r, G);
    benchmark::DoNotOptimize(v.equilibrium);
  }
}
void BM_EquilibriumAt(benchmark::State& state) {
  equilibrium_at_bench(state, feet_scene(static_cast<int>(state.range(0))));
}
void BM_EquilibriumAtAlgebraic(benchmark::State& state) {
  equilibrium_at_bench(state, feet_scene_algebraic(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_EquilibriumAt)->Arg(8)->Arg(64)->Unit(benchmark::kMicrosecond);
void BM_EquilibriumAtRootNormals(benchmark::State& state) {
  equilibrium_at_bench(state, feet_scene_root_normals(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_EquilibriumAtAlgebraic)->Arg(8)->Arg(64)->Arg(512)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EquilibriumAtRootNormals)->Arg(8)->Arg(64)->Arg(512)->Unit(benchmark::kMicrosecond);

// the same witness with one WitnessCache for the region (as the stability region asks it): the CG-independent
// strip ends and support points solved once, then per CG only the mix to its moment; 100 CGs in turn
void equilibrium_at_cached_bench(benchmark::State& state, const st::Scene& s) {
  const st::EquilibriumRegion r = st::equilibrium_region(s);
  st::WitnessCache cache;
  int i = 0;
  for (auto _ : state) {
    const Point2 G(FT(1) / FT(2) + FT(1 + i) / FT(1000), 1);
    i = (i + 1) % 100;
    st::EquilibriumVerdict v = st::equilibrium_at(s, r, G, st::SupportMethod::Simplex, cache);
    benchmark::DoNotOptimize(v.equilibrium);
  }
}
void BM_EquilibriumAtCachedAlgebraic(benchmark::State& state) {
  equilibrium_at_cached_bench(state, feet_scene_algebraic(static_cast<int>(state.range(0))));
}
void BM_EquilibriumAtCachedRootNormals(benchmark::State& state) {
  equilibrium_at_cached_bench(state, feet_scene_root_normals(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_EquilibriumAtCachedAlgebraic)->Arg(8)->Arg(64)->Arg(512)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EquilibriumAtCachedRootNormals)->Arg(8)->Arg(64)->Arg(512)->Unit(benchmark::kMicrosecond);

void BM_EquilibriumSideOf(benchmark::State& state) {
  const st::Scene s = feet_scene(static_cast<int>(state.range(0)));
  const st::EquilibriumRegion r = st::equilibrium_region(s);
  const std::vector<Point2> G = cgs(64);
  std::size_t i = 0, inside = 0;
  for (auto _ : state) {
    inside += r.side_of(G[i]) != CGAL::ON_UNBOUNDED_SIDE;
    i = (i + 1) & 63u;
  }
  benchmark::DoNotOptimize(inside);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EquilibriumSideOf)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(32);

void classify_bench(benchmark::State& state, const st::Scene& s) {
  const st::EquilibriumClassifier C(st::equilibrium_region(s));
  const std::vector<Point2> G = cgs(64);
  std::size_t i = 0, inside = 0;
  for (auto _ : state) {
    inside += C.side_of(G[i]) != CGAL::ON_UNBOUNDED_SIDE;
    i = (i + 1) & 63u;
  }
  benchmark::DoNotOptimize(inside);
  state.SetItemsProcessed(state.iterations());
}
void BM_EquilibriumClassify(benchmark::State& state) {
  classify_bench(state, feet_scene(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_EquilibriumClassify)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(32);

// the classifier on the algebraic feet's region (interval filter on the Root bounds, exact fallback)
void BM_EquilibriumClassifyAlgebraic(benchmark::State& state) {
  classify_bench(state, feet_scene_algebraic(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_EquilibriumClassifyAlgebraic)->Arg(8)->Arg(32);

// the classifier on the algebraic-normal feet's region
void BM_EquilibriumClassifyRootNormals(benchmark::State& state) {
  classify_bench(state, feet_scene_root_normals(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_EquilibriumClassifyRootNormals)->Arg(8)->Arg(32);

// the per-CG LP: find α ≥ 0 with Σ α e_j = R and Σ α m_j = L × G − m_F (feasibility, GLPK simplex)
bool lp_equilibrium(const std::vector<std::array<double, 3>>& cols, double Rx, double Ry, double target) {
  const int k = static_cast<int>(cols.size());
  glp_prob* lp = glp_create_prob();
  glp_add_rows(lp, 3);
  glp_set_row_bnds(lp, 1, GLP_FX, Rx, Rx);
  glp_set_row_bnds(lp, 2, GLP_FX, Ry, Ry);
  glp_set_row_bnds(lp, 3, GLP_FX, target, target);
  glp_add_cols(lp, k);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  for (int j = 1; j <= k; ++j) {
    glp_set_col_bnds(lp, j, GLP_LO, 0.0, 0.0);
    for (int r = 1; r <= 3; ++r) {
      ia.push_back(r);
      ja.push_back(j);
      ar.push_back(cols[static_cast<std::size_t>(j - 1)][static_cast<std::size_t>(r - 1)]);
    }
  }
  glp_load_matrix(lp, 3 * k, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  const bool ok = glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT;
  glp_delete_prob(lp);
  return ok;
}

void BM_LpEquilibrium(benchmark::State& state) {
  const st::Scene s = feet_scene(static_cast<int>(state.range(0)));
  const st::EquilibriumRegion r = st::equilibrium_region(s);  // only for the cone edges and loads
  std::vector<std::array<double, 3>> cols;
  for (const st::ConeEdge& e : r.edges) {
    cols.push_back({CGAL::to_double(e.e_W(s).x()), CGAL::to_double(e.e_W(s).y()), CGAL::to_double(e.m(s))});
  }
  const std::vector<Point2> G = cgs(64);
  std::vector<double> targets;
  for (const Point2& g : G) targets.push_back(CGAL::to_double(r.s_of(g) - r.m_F));
  const double Rx = CGAL::to_double(r.R_W.x()), Ry = CGAL::to_double(r.R_W.y());
  std::size_t i = 0, inside = 0;
  for (auto _ : state) {
    inside += lp_equilibrium(cols, Rx, Ry, targets[i]);
    i = (i + 1) & 63u;
  }
  benchmark::DoNotOptimize(inside);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LpEquilibrium)->RangeMultiplier(2)->Range(1, 1024);

// a kinder baseline: one LP object per scene, only the moment row's bound changes per CG (warm start)
void BM_LpEquilibriumWarm(benchmark::State& state) {
  const st::Scene s = feet_scene(static_cast<int>(state.range(0)));
  const st::EquilibriumRegion r = st::equilibrium_region(s);
  const int k = static_cast<int>(r.edges.size());
  glp_prob* lp = glp_create_prob();
  glp_add_rows(lp, 3);
  const double Rx = CGAL::to_double(r.R_W.x()), Ry = CGAL::to_double(r.R_W.y());
  glp_set_row_bnds(lp, 1, GLP_FX, Rx, Rx);
  glp_set_row_bnds(lp, 2, GLP_FX, Ry, Ry);
  glp_add_cols(lp, k);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  for (int j = 1; j <= k; ++j) {
    const st::ConeEdge& e = r.edges[static_cast<std::size_t>(j - 1)];
    const double v[3] = {CGAL::to_double(e.e_W(s).x()), CGAL::to_double(e.e_W(s).y()), CGAL::to_double(e.m(s))};
    glp_set_col_bnds(lp, j, GLP_LO, 0.0, 0.0);
    for (int row = 1; row <= 3; ++row) {
      ia.push_back(row);
      ja.push_back(j);
      ar.push_back(v[row - 1]);
    }
  }
  glp_load_matrix(lp, 3 * k, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  const std::vector<Point2> G = cgs(64);
  std::vector<double> targets;
  for (const Point2& g : G) targets.push_back(CGAL::to_double(r.s_of(g) - r.m_F));
  std::size_t i = 0, inside = 0;
  for (auto _ : state) {
    glp_set_row_bnds(lp, 3, GLP_FX, targets[i], targets[i]);
    inside += glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT;
    i = (i + 1) & 63u;
  }
  glp_delete_prob(lp);
  benchmark::DoNotOptimize(inside);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LpEquilibriumWarm)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(32);

// 2 contacts with curved feet on stairs: a band plus half-lines in the stability region
st::Scene two_contacts() {
  const char* text = R"({
    "format": "poise-scene/1", "name": "stairs, rounded heel and point toe",
    "contacts": [
      {"point": [0, 0], "normal": [0, 1], "friction": 0.6,
       "body": {"shape": "arc", "radius": 0.05, "side": "convex"}, "ground": {"shape": "line"}},
      {"point": [0.3, 0.15], "normal": [0, 1], "friction": 0.6,
       "body": {"shape": "corner"}, "ground": {"shape": "line"}}]})";
  return poise::io::read_scene_string(text, "bench").scene;
}

std::vector<Point2> cgs_two(int n) {
  std::vector<Point2> out;
  for (int i = 0; i < n; ++i) {
    out.emplace_back(FT(i * 5 - n) / FT(10 * n), FT(i % 9) / FT(10) - FT(1) / FT(5));
  }
  return out;
}

void BM_StabilityContains(benchmark::State& state) {
  const st::Scene s = two_contacts();
  const st::StabilityRegion R = st::stability_region(s);
  const std::vector<Point2> G = cgs_two(64);
  std::size_t i = 0, stable = 0;
  for (auto _ : state) {
    stable += st::contains(R, G[i]);
    i = (i + 1) & 63u;
  }
  benchmark::DoNotOptimize(stable);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StabilityContains);

void BM_StabilityClassify(benchmark::State& state) {
  const st::Scene s = two_contacts();
  const st::StabilityClassifier C(st::stability_region(s));
  const std::vector<Point2> G = cgs_two(64);
  std::size_t i = 0, stable = 0;
  for (auto _ : state) {
    stable += C.contains(G[i]);
    i = (i + 1) & 63u;
  }
  benchmark::DoNotOptimize(stable);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StabilityClassify);

void BM_CheckTwoContacts(benchmark::State& state) {
  const st::Scene s = two_contacts();
  const std::vector<Point2> G = cgs_two(64);
  std::size_t i = 0, stable = 0;
  for (auto _ : state) {
    st::StabilityVerdict v = st::stability_at(s, G[i]);
    stable += v.stability == st::Stability::Stable;
    i = (i + 1) & 63u;
  }
  benchmark::DoNotOptimize(stable);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CheckTwoContacts)->Unit(benchmark::kMicrosecond);

// the full verdict (equilibrium region, witness, every motion mode, second order, margins) from a parsed
// scene, with the CG inside the strip
void BM_StabilityAt(benchmark::State& state) {
  const st::Scene s = feet_scene(static_cast<int>(state.range(0)));
  const Point2 G(FT(1) / FT(2) + FT(1) / FT(1000), FT(1) / FT(2));
  std::size_t stable = 0;
  for (auto _ : state) {
    st::StabilityVerdict v = st::stability_at(s, G);
    stable += v.stability == st::Stability::Stable;
  }
  benchmark::DoNotOptimize(stable);
}
BENCHMARK(BM_StabilityAt)->RangeMultiplier(2)->Range(2, 256)->Unit(benchmark::kMillisecond);
// k = 1024 (the contact limit) once: seconds per verdict would make repetitions too long for this machine
BENCHMARK(BM_StabilityAt)->Arg(1024)->Unit(benchmark::kMillisecond)->Iterations(1);

// the degenerate stance: two flat soles of k/2 corners each on one straight line (all corners collinear,
// all normals parallel), μ = 1/2
st::Scene flat_soles(int k) {
  st::Scene s;
  for (int i = 0; i < k; ++i) {
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    const int foot = i < k / 2 ? 0 : 1, j = i < k / 2 ? i : i - k / 2;
    c.p_WC = Point2(FT(foot * 6 + j) / FT(k / 2 + 6), FT(0));
    c.n_W = Vector2(FT(0), FT(1));
    c.mu = FT(1) / FT(2);
    c.body = st::Curve::corner();
    c.ground = st::Curve::line();
    s.contacts.push_back(c);
  }
  return s;
}

void BM_StabilityAtFlatSoles(benchmark::State& state) {
  const st::Scene s = flat_soles(static_cast<int>(state.range(0)));
  const Point2 G(FT(1) / FT(2) + FT(1) / FT(1000), FT(1) / FT(2));
  std::size_t stable = 0;
  for (auto _ : state) {
    stable += st::stability_at(s, G).stability == st::Stability::Stable;
  }
  benchmark::DoNotOptimize(stable);
}
BENCHMARK(BM_StabilityAtFlatSoles)->RangeMultiplier(2)->Range(2, 256)->Unit(benchmark::kMillisecond);

// a sole of k corners on the incline through the origin of unit direction u (irrational on (2, 1)/√5, or
// the rational (3, 4)/5), corner i at (i/(k − 1)) u; its strip 0 ≤ x ≤ u_x (μ = 2 holds both inclines)
st::Scene sole(int k, bool irrational) {
  using poise::geom::Root;
  const Root r5 = poise::geom::sqrt_root(FT(5));
  const Root ux = irrational ? Root(FT(2)) / r5 : Root(FT(3) / FT(5)), uy = irrational ? Root(FT(1)) / r5 : Root(FT(4) / FT(5));
  st::Scene s;
  for (int i = 0; i < k; ++i) {
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    const FT f = FT(i) / FT(k - 1);
    if (irrational) {
      c.p_root = poise::geom::RootPoint{ux * f, uy * f};
      c.p_WC = Point2(FT(poise::geom::to_double(c.p_root->x)), FT(poise::geom::to_double(c.p_root->y)));
      c.n_W = Vector2(FT(-1), FT(2));
    } else {
      c.p_WC = Point2(*poise::geom::rational_value(ux) * f, *poise::geom::rational_value(uy) * f);
      c.n_W = Vector2(FT(-4), FT(3));
    }
    c.mu = FT(2);
    c.body = st::Curve::corner();
    c.ground = st::Curve::line();
    s.contacts.push_back(c);
  }
  return s;
}

// the same sole on the line of irrational DIRECTION through the origin, unit normal u = (−√(1/3), √(2/3))
// (Contact::n_root) and corners at (i/(k − 1))·t, t = (√(2/3), √(1/3)): its strip 0 ≤ x ≤ √(2/3) (μ = 2)
st::Scene sole_root_normals(int k) {
  using poise::geom::Root;
  const Root r13 = poise::geom::sqrt_root(FT(1) / FT(3)), r23 = poise::geom::sqrt_root(FT(2) / FT(3));
  st::Scene s;
  for (int i = 0; i < k; ++i) {
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    const FT f = FT(i) / FT(k - 1);
    c.p_root = poise::geom::RootPoint{r23 * f, r13 * f};
    c.p_WC = Point2(FT(poise::geom::to_double(c.p_root->x)), FT(poise::geom::to_double(c.p_root->y)));
    c.n_root = poise::geom::RootPoint{-r13, r23};
    c.n_W = Vector2(FT(poise::geom::to_double(-r13)), FT(poise::geom::to_double(r23)));  // stand-in
    c.mu = FT(2);
    c.body = st::Curve::corner();
    c.ground = st::Curve::line();
    s.contacts.push_back(c);
  }
  return s;
}

void verdict_sole(benchmark::State& state, bool irrational, bool root_normals = false) {
  const int k = static_cast<int>(state.range(0));
  const st::Scene s = root_normals ? sole_root_normals(k) : sole(k, irrational);
  st::EquilibriumRegion R;  // the strip by hand (the same for both engines: the verdict assembly is measured)
  R.kind = st::EquilibriumRegion::Kind::Strip;
  R.L_W = Vector2(0, -s.weight());
  R.R_W = Vector2(0, s.weight());
  R.m_F = FT(0);
  R.s_lo = FT(0);
  st::EquilibriumVerdict e;
  e.equilibrium = true;
  const Point2 G(FT(1) / FT(2), FT(1));
  std::size_t stable = 0;
  for (auto _ : state) {
    st::VerdictContext ctx(s);
    stable += st::stability_at(ctx, R, G, st::Criterion::Kinematic, e).stability == st::Stability::Stable;
  }
  if (static_cast<benchmark::IterationCount>(stable) != state.iterations()) state.SkipWithError("not stable");
}
void BM_VerdictSoleRoot(benchmark::State& state) { verdict_sole(state, true); }
void BM_VerdictSoleRational(benchmark::State& state) { verdict_sole(state, false); }
void BM_VerdictSoleRootNormals(benchmark::State& state) { verdict_sole(state, true, true); }
BENCHMARK(BM_VerdictSoleRoot)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerdictSoleRational)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerdictSoleRootNormals)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_StabilityRegion(benchmark::State& state) {
  const st::Scene s = feet_scene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    st::StabilityRegion r = st::stability_region(s);
    benchmark::DoNotOptimize(r.pieces.size());
  }
}
BENCHMARK(BM_StabilityRegion)->RangeMultiplier(2)->Range(2, 128)->Unit(benchmark::kMillisecond)->Iterations(1);

// the stability region of the sole of k corners: on (2, 1)/√5 its toe's line x = 2√5/5 is irrational and
// decided in the translated scene; on (3, 4)/5 every line is rational (the rational engine, same call)
void region_sole(benchmark::State& state, bool irrational) {
  const st::Scene s = sole(static_cast<int>(state.range(0)), irrational);
  for (auto _ : state) {
    st::StabilityRegion r = st::stability_region(s);
    if (r.pieces.size() != 3) state.SkipWithError("expected a band and two half-lines");
  }
}
void BM_StabilityRegionSoleRoot(benchmark::State& state) { region_sole(state, true); }
void BM_StabilityRegionSoleRational(benchmark::State& state) { region_sole(state, false); }
BENCHMARK(BM_StabilityRegionSoleRoot)->Arg(8)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
// k = 256 (tens of seconds, one iteration): only with POISE_BENCH_LARGE set, so the default run stays short
const bool large_sole_registered = [] {
  if (std::getenv("POISE_BENCH_LARGE") != nullptr) {
    benchmark::RegisterBenchmark("BM_StabilityRegionSoleRoot", [](benchmark::State& st) { region_sole(st, true); })
        ->Arg(256)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();
BENCHMARK(BM_StabilityRegionSoleRational)->Arg(8)->Arg(32)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond);

// examples/curves/flat_soles_incline_half.json: four irrational lines (strip ends, inner heel and toe)
void BM_StabilityRegionFlatSolesIncline(benchmark::State& state) {
  const st::Scene s =
      poise::io::read_scene_file(std::string(POISE_SOURCE_DIR) + "/examples/curves/flat_soles_incline_half.json").scene;
  for (auto _ : state) {
    st::StabilityRegion r = st::stability_region(s);
    benchmark::DoNotOptimize(r.pieces.size());
  }
}
BENCHMARK(BM_StabilityRegionFlatSolesIncline)->Unit(benchmark::kMillisecond);

// a 1000 × 1000 CG sweep on one thread, the analysis (regions, classifiers) included
void sweep_bench(benchmark::State& state, const st::Scene& s) {
  const poise::viz::GridAxis x = poise::viz::parse_grid_axis("-0.5:1.5:1000", "x");
  const poise::viz::GridAxis y = poise::viz::parse_grid_axis("-0.2:1.3:1000", "y");
  for (auto _ : state) {
    poise::viz::SweepResult r = poise::viz::sweep_cg(s, x, y, 1);
    benchmark::DoNotOptimize(r.cls.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000000);
}
void BM_SweepTwoContacts(benchmark::State& state) { sweep_bench(state, two_contacts()); }
BENCHMARK(BM_SweepTwoContacts)->Unit(benchmark::kMillisecond)->Iterations(1);
void BM_SweepFeet(benchmark::State& state) { sweep_bench(state, feet_scene(static_cast<int>(state.range(0)))); }
BENCHMARK(BM_SweepFeet)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
