// Issue 2: randomized cross-check of the exact equilibrium region (theory statics.md §2) on 10^4 random
// scenes (1–6 contacts, random rational normals, friction coefficients, applied forces at body points and at
// the CG), against two routes that share no code with the library:
//  * inside:  random feasible contact forces. Nonnegative coefficients α on the friction-cone edges
//             (computed here from the raw scene data, in GMP rationals mpq_class), completed exactly so that
//             Σ α e = R (force balance); the moment balance then fixes the CG's load line, and every CG on
//             it must be in the exact region (side_of ≠ ON_UNBOUNDED_SIDE). Zero tolerance: both sides exact.
//  * outside: GLPK's simplex (double precision). For a candidate CG it minimises the moment residual
//             |Σ α m − (s(G) − m_F)| over α ≥ 0 with Σ α e = R; a residual above a clear margin means the
//             LP rejects the CG, and then the exact region must exclude it.
// Counts (agree / skipped near the boundary / disagree) are printed with WARN so they can be quoted.
#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include <catch2/catch.hpp>

#include "glpk_lp.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/stability/equilibrium_region.hpp"

namespace {

using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Vector2;
namespace st = poise::stability;

// a small rational p/q, kept as integers so that the library (FT) and this test (mpq_class) each build their
// own exact value from the same text-like data
struct Rat {
  long p = 0, q = 1;
  mpq_class mpq() const { mpq_class r(p, q); r.canonicalize(); return r; }
  FT ft() const { return FT(p) / FT(q); }
  double d() const { return double(p) / double(q); }
};

struct RawContact {
  Rat x, y, nx, ny, mu;
};
struct RawForce {
  Rat fx, fy, px, py;
  bool at_cg = false;
};
struct RawScene {
  Rat weight;
  std::vector<RawContact> contacts;
  std::vector<RawForce> applied;
};

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}
  long uniform(long lo, long hi) { return std::uniform_int_distribution<long>(lo, hi)(rng_); }
  Rat rat(long lo, long hi, long max_den) {
    long q = uniform(1, max_den);
    return {uniform(lo * q, hi * q), q};
  }
  RawScene scene() {
    RawScene s;
    s.weight = uniform(0, 1) ? Rat{1, 1} : Rat{981, 100};
    const long k = uniform(1, 6);
    for (long i = 0; i < k; ++i) {
      RawContact c;
      c.x = rat(-3, 3, 4);
      c.y = rat(-2, 2, 4);
      do {
        c.nx = Rat{uniform(-5, 5), 1};
        c.ny = Rat{uniform(-1, 6), 1};
      } while (c.nx.p == 0 && c.ny.p == 0);
      c.mu = uniform(0, 2) == 0 ? Rat{0, 1} : Rat{uniform(1, 15), 10};
      s.contacts.push_back(c);
    }
    const long nf = uniform(0, 2);
    for (long i = 0; i < nf; ++i) {
      RawForce f;
      // CG forces at most W/4 each (two at most): the CG load L = −W ŷ + Σ F_cg never vanishes
      f.at_cg = uniform(0, 2) == 0;
      Rat w4{s.weight.p, s.weight.q * 4};
      f.fx = Rat{uniform(-w4.p, w4.p), w4.q};
      f.fy = Rat{uniform(-w4.p, w4.p), w4.q};
      f.px = rat(-2, 2, 4);
      f.py = rat(-1, 2, 4);
      s.applied.push_back(f);
    }
    return s;
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

st::Scene to_scene(const RawScene& r) {
  st::Scene s;
  s.mass = FT(1);
  s.gravity = r.weight.ft();
  for (std::size_t i = 0; i < r.contacts.size(); ++i) {
    const RawContact& c = r.contacts[i];
    st::Contact k;
    k.id = "c" + std::to_string(i + 1);
    k.p_WC = Point2(c.x.ft(), c.y.ft());
    k.n_W = Vector2(c.nx.ft(), c.ny.ft());
    k.mu = c.mu.ft();
    k.body = st::Curve::corner();
    k.ground = st::Curve::line();
    s.contacts.push_back(k);
  }
  for (const RawForce& f : r.applied) {
    st::AppliedForce a;
    a.f_W = Vector2(f.fx.ft(), f.fy.ft());
    a.at_cg = f.at_cg;
    a.p_WP = Point2(f.px.ft(), f.py.ft());
    s.applied.push_back(a);
  }
  return s;
}

// --- the independent model, in mpq_class ---
struct V2 {
  mpq_class x, y;
};
mpq_class crs(const V2& a, const V2& b) { return a.x * b.y - a.y * b.x; }

struct Edge {
  V2 e;         // cone edge direction n ± μ t, t = (n_y, −n_x)
  mpq_class m;  // moment about the origin of the unit force e at C
};

struct Model {
  std::vector<Edge> edges;
  V2 L;            // load travelling with the CG
  V2 R;            // total contact force needed
  mpq_class m_F;   // moment of the fixed applied forces
};

Model model(const RawScene& r) {
  Model M;
  for (const RawContact& c : r.contacts) {
    V2 C{c.x.mpq(), c.y.mpq()}, n{c.nx.mpq(), c.ny.mpq()}, t{n.y, -n.x};
    mpq_class mu = c.mu.mpq();
    std::vector<V2> es;
    if (mu == 0) {
      es.push_back(n);
    } else {
      es.push_back({n.x + mu * t.x, n.y + mu * t.y});
      es.push_back({n.x - mu * t.x, n.y - mu * t.y});
    }
    for (const V2& e : es) {
      M.edges.push_back({e, crs(C, e)});
    }
  }
  M.L = {0, -r.weight.mpq()};
  V2 Ff{0, 0};
  M.m_F = 0;
  for (const RawForce& f : r.applied) {
    V2 F{f.fx.mpq(), f.fy.mpq()};
    if (f.at_cg) {
      M.L.x += F.x;
      M.L.y += F.y;
    } else {
      Ff.x += F.x;
      Ff.y += F.y;
      M.m_F += crs(V2{f.px.mpq(), f.py.mpq()}, F);
    }
  }
  M.R = {-(M.L.x + Ff.x), -(M.L.y + Ff.y)};
  return M;
}

FT to_ft(const mpq_class& q) {
  // via the text "p/q" of the exact rational (the library's text reader is exact by contract)
  return *poise::geom::parse_exact(q.get_str());
}

// A random feasible contact-force distribution: random α ≥ 0 on a random subset, then two edges e_i, e_j
// absorb the rest exactly, R − Σ α e = a e_i + b e_j with a, b ≥ 0. Returns the moment Σ α m, or false.
bool random_feasible_moment(const Model& M, Gen& g, mpq_class& moment) {
  const std::size_t k = M.edges.size();
  if (k == 0) {
    return false;
  }
  std::vector<mpq_class> alpha(k, 0);
  // random small loads on the other edges (often none)
  if (g.uniform(0, 1)) {
    for (std::size_t j = 0; j < k; ++j) {
      if (g.uniform(0, 2) == 0) {
        alpha[j] = mpq_class(g.uniform(0, 20), 40);
        alpha[j].canonicalize();
      }
    }
  }
  V2 rest = M.R;
  for (std::size_t j = 0; j < k; ++j) {
    rest.x -= alpha[j] * M.edges[j].e.x;
    rest.y -= alpha[j] * M.edges[j].e.y;
  }
  const std::size_t i = static_cast<std::size_t>(g.uniform(0, static_cast<long>(k) - 1));
  const std::size_t j = static_cast<std::size_t>(g.uniform(0, static_cast<long>(k) - 1));
  const V2& ei = M.edges[i].e;
  const V2& ej = M.edges[j].e;
  mpq_class det = crs(ei, ej);
  mpq_class a, b;
  if (det != 0) {
    a = crs(rest, ej) / det;
    b = crs(ei, rest) / det;
  } else if (i == j || crs(ei, rest) == 0) {
    // one edge along rest
    mpq_class ee = ei.x * ei.x + ei.y * ei.y;
    if (crs(ei, rest) != 0) {
      return false;
    }
    a = (rest.x * ei.x + rest.y * ei.y) / ee;
    b = 0;
  } else {
    return false;
  }
  if (a < 0 || b < 0) {
    return false;
  }
  alpha[i] += a;
  alpha[j] += b;
  moment = 0;
  V2 check{0, 0};
  for (std::size_t q = 0; q < k; ++q) {
    moment += alpha[q] * M.edges[q].m;
    check.x += alpha[q] * M.edges[q].e.x;
    check.y += alpha[q] * M.edges[q].e.y;
  }
  REQUIRE(check.x == M.R.x);
  REQUIRE(check.y == M.R.y);
  return true;
}

// GLPK (double precision): the moment residual of the per-CG LP, see glpk_lp.hpp
double lp_residual(const Model& M, double target) {
  std::vector<poise::test::LpEdge> edges;
  for (const Edge& e : M.edges) edges.push_back({e.e.x.get_d(), e.e.y.get_d(), e.m.get_d()});
  return poise::test::lp_moment_residual(edges, M.R.x.get_d(), M.R.y.get_d(), target);
}

}  // namespace

TEST_CASE("equilibrium_region: random scenes against random feasible forces and a GLPK LP", "[tools][random]") {
  Gen g(20261212);
  const int n_scenes = 10000;
  long in_agree = 0, in_disagree = 0, in_trials_failed = 0;
  long out_agree = 0, out_agree_nonempty = 0, out_skipped = 0, out_disagree = 0, lp_trouble = 0;
  long kinds[5] = {0, 0, 0, 0, 0};
  std::ostringstream first_failure;
  for (int sc = 0; sc < n_scenes; ++sc) {
    RawScene raw = g.scene();
    st::Scene scene = to_scene(raw);
    Model M = model(raw);
    st::EquilibriumRegion region = st::equilibrium_region(scene);
    ++kinds[static_cast<int>(region.kind)];
    // the CG on s(G) = L × G = target, displaced by u along L
    auto cg_on = [&](const mpq_class& s, long u_num) {
      mpq_class LL = M.L.x * M.L.x + M.L.y * M.L.y;
      // G = s (−L_y, L_x)/|L|² + (u/4) L   satisfies L × G = s
      mpq_class u(u_num, 4);
      u.canonicalize();
      V2 G{-s * M.L.y / LL + u * M.L.x, s * M.L.x / LL + u * M.L.y};
      return Point2(to_ft(G.x), to_ft(G.y));
    };
    // inside: a few random feasible force distributions
    for (int t = 0; t < 3; ++t) {
      mpq_class moment;
      if (!random_feasible_moment(M, g, moment)) {
        ++in_trials_failed;
        continue;
      }
      Point2 G = cg_on(moment + M.m_F, g.uniform(-8, 8));
      if (region.side_of(G) != CGAL::ON_UNBOUNDED_SIDE) {
        ++in_agree;
      } else {
        ++in_disagree;
        if (first_failure.str().empty()) {
          first_failure << "scene " << sc << ": feasible CG (" << CGAL::to_double(G.x()) << ", "
                        << CGAL::to_double(G.y()) << ") outside the exact region";
        }
      }
    }
    // outside: random candidate CGs judged by the LP
    for (int t = 0; t < 3; ++t) {
      mpq_class s(g.uniform(-400, 400), 40);
      s.canonicalize();
      s *= abs(M.L.y);
      Point2 G = cg_on(s, g.uniform(-8, 8));
      const double target = mpq_class(s - M.m_F).get_d();
      const double res = lp_residual(M, target);
      const double margin = 1e-6 * (1.0 + std::abs(target));
      if (res == -2.0) {
        ++lp_trouble;
        continue;
      }
      if (res >= 0.0 && res <= margin) {
        ++out_skipped;  // the LP accepts (or is within its margin): not a rejection
        continue;
      }
      // LP rejects (infeasible force balance, or moment residual beyond the margin)
      if (region.side_of(G) == CGAL::ON_UNBOUNDED_SIDE) {
        ++out_agree;
        out_agree_nonempty += region.kind != st::EquilibriumRegion::Kind::Empty;
      } else {
        ++out_disagree;
        if (first_failure.str().empty()) {
          first_failure << "scene " << sc << ": LP rejects CG (" << CGAL::to_double(G.x()) << ", "
                        << CGAL::to_double(G.y()) << ") with residual " << res << " but the exact region has it";
        }
      }
    }
  }
  std::ostringstream counts;
  counts << n_scenes << " random scenes (regions: empty " << kinds[0] << ", line " << kinds[1] << ", strip "
         << kinds[2] << ", half-plane " << kinds[3] << ", plane " << kinds[4] << ")\n"
         << "inside (random feasible forces, exact): agree " << in_agree << ", disagree " << in_disagree
         << " (trials without a feasible completion: " << in_trials_failed << ")\n"
         << "outside (GLPK rejects with margin): agree " << out_agree << " (" << out_agree_nonempty
         << " of them next to a nonempty region), LP-accepted/in-band skipped "
         << out_skipped << ", disagree " << out_disagree << ", LP trouble " << lp_trouble;
  WARN(counts.str());
  INFO(first_failure.str());
  CHECK(in_disagree == 0);
  CHECK(out_disagree == 0);
  // the test must exercise both directions substantially
  CHECK(in_agree >= 5000);
  CHECK(out_agree >= 5000);
  CHECK(out_agree_nonempty >= 2000);
  CHECK(kinds[1] + kinds[2] + kinds[3] + kinds[4] >= 3000);
}
