// An independent time-stepping oracle for the dynamic criterion, sharing no code with the library (it calls
// only the public verdict API on the scenes it builds). It simulates the rigid body from rest, slightly
// perturbed, with its own compliant rigid-contact model in double precision:
//
//  * each contact is its pair of full primitives (a body corner, circle or line moving with the body; a ground
//    point, circle or line), with the exact signed gap and normal of the pair (no linearisation);
//  * normal force k δ − c v_n ≥ 0 on penetration δ (k = W / 1e-4 m, c critical for the mass), Coulomb friction
//    through a tangential spring (same k, c) capped at μ F_n (stick below the cap, slip on it);
//  * semi-implicit Euler, dt = 2e-5 s, for T = 2 s, starting at rest with the contacts compressed so that
//    their forces are those of the state the verdict claims (the equilibrium witness; for a realizable start,
//    its forces), then kicked (below);
//  * "stays": the largest excursion max |G − G0| + r |θ| (r the largest CG-to-contact distance) stays below
//    5e-3 m; "leaves": it exceeds 5e-2 m; in between is the band (not counted as agreement or disagreement).
//
// Compared against stability_at(..., Criterion::Dynamic) for the inertia the simulation uses (scene
// `inertia`), on random 2–4 contact scenes; verdicts `critical` and `none` are skipped. A `stable` verdict
// must stay under three random kicks; a realizable start must leave when kicked along its acceleration
// (1e-3, then 5e-2: the stick spring captures small slips where the rigid problem also has the static
// solution; then three random kicks); a second-order `unstable` is kicked along its mode for 12 s and only
// reported. A `stable` verdict whose witness is a self-stress at friction saturation (criterion at the loop) is a
// declared band, simulated and counted apart. Every verdict is also checked against an exact brute-force
// acceleration-level start problem of this file's own (all status patterns, exact rationals).
// POISE_DYNAMIC_ORACLE_TRACE=N prints scene N in detail (verdicts, modes, a 6 s trajectory). Scenes:
// POISE_DYNAMIC_ORACLE_SCENES (default 40 in CI; the reported run uses 1000).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <utility>
#include <sstream>
#include <string>
#include <vector>

#include "poise/geom/exact_input.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/geom/kernel.hpp"
#include "poise/stability/dynamic_realizability.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"

namespace {

namespace st = poise::stability;
using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Vector2;

struct V2 {
  double x = 0, y = 0;
};
V2 operator+(V2 a, V2 b) { return {a.x + b.x, a.y + b.y}; }
V2 operator-(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
V2 operator*(double s, V2 a) { return {s * a.x, s * a.y}; }
double dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
double crs(V2 a, V2 b) { return a.x * b.y - a.y * b.x; }
double norm(V2 a) { return std::sqrt(dot(a, a)); }
V2 rot(double th, V2 a) { return {std::cos(th) * a.x - std::sin(th) * a.y, std::sin(th) * a.x + std::cos(th) * a.y}; }
double d(const FT& x) { return CGAL::to_double(x); }

enum class Shape { Corner, Line, Arc };

// one contact as two full primitives; rho signed along the initial unit normal (centre C + rho n)
struct SimContact {
  Shape body, ground;
  double rho_m = 0, rho_f = 0, mu = 0;
  V2 C0, n0;
  double spring = 0;  // tangential elastic displacement
  double preload_n = 0, preload_t = 0;  // contact force at t = 0 along n0 and t0 = (n0_y, −n0_x) [N]
};

struct Sim {
  std::vector<SimContact> contacts;
  double m = 1, I = 1, g = 9.81;
  V2 G0;
};

double rho_of(const st::Curve& c) { return c.is_arc() ? d(c.rho) : 0.0; }

Sim make_sim(const st::Scene& s, const Point2& G) {
  Sim out;
  out.m = d(s.mass);
  out.g = d(s.gravity);
  out.I = d(*s.inertia);
  out.G0 = {d(G.x()), d(G.y())};
  for (const st::Contact& c : s.contacts) {
    SimContact k;
    V2 n{d(c.n_W.x()), d(c.n_W.y())};
    k.n0 = (1.0 / norm(n)) * n;
    k.C0 = {d(c.p_WC.x()), d(c.p_WC.y())};
    k.body = c.body.is_corner() ? Shape::Corner : c.body.is_line() ? Shape::Line : Shape::Arc;
    k.ground = c.ground.is_corner() ? Shape::Corner : c.ground.is_line() ? Shape::Line : Shape::Arc;
    k.rho_m = rho_of(c.body);
    k.rho_f = rho_of(c.ground);
    k.mu = d(c.mu);
    out.contacts.push_back(k);
  }
  return out;
}

// gap, unit normal into the body and the contact point (world) at pose (G, θ)
struct Pair {
  double gap;
  V2 n, P;
};

Pair geometry(const SimContact& k, V2 G0, V2 G, double th) {
  auto body_point = [&](V2 X0) { return G + rot(th, X0 - G0); };
  if (k.ground == Shape::Line) {
    V2 M = body_point(k.C0 + k.rho_m * k.n0);
    return {dot(M - k.C0, k.n0) - k.rho_m, k.n0, M - k.rho_m * k.n0};
  }
  V2 F0 = k.C0 + k.rho_f * k.n0;
  if (k.body == Shape::Line) {
    V2 nw = rot(th, k.n0);
    V2 P = body_point(k.C0);
    return {dot(P - F0, nw) + k.rho_f, nw, F0 - k.rho_f * nw};
  }
  V2 M = body_point(k.C0 + k.rho_m * k.n0);
  V2 dv = M - F0;
  double dist = norm(dv);
  double sg = k.rho_m > k.rho_f ? 1.0 : -1.0;
  V2 n = (sg / dist) * dv;
  return {sg * (dist - std::abs(k.rho_m - k.rho_f)), n, M - k.rho_m * n};
}

enum class Outcome { Stays, Leaves, Band };

// initial velocity of the CG [m/s] and angular velocity [rad/s]
struct Kick {
  V2 v;
  double w = 0;
};

Kick random_kick(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  return {{u(rng), u(rng)}, u(rng)};
}

// a kick of the given size along a twist at the CG (v_G, ω)
Kick kick_along(V2 v, double w, double size = 1e-3) {
  double n = std::sqrt(dot(v, v) + w * w);
  return {(size / n) * v, size * w / n};
}

// the contacts start compressed so that their forces at t = 0 are f_W (the state the verdict claims: the
// equilibrium witness, or a realizable start's forces); without it every contact starts unloaded
void preload(Sim& sim, const std::vector<Vector2>& f_W) {
  for (std::size_t i = 0; i < sim.contacts.size() && i < f_W.size(); ++i) {
    SimContact& k = sim.contacts[i];
    V2 f{d(f_W[i].x()), d(f_W[i].y())};
    k.preload_n = dot(f, k.n0);
    k.preload_t = dot(f, V2{k.n0.y, -k.n0.x});
  }
}

Outcome simulate(Sim sim, const Kick& kick, double T, double* excursion, bool trace = false) {
  const double W = sim.m * sim.g, k = W / 1e-4, c = 2 * std::sqrt(k * sim.m);
  const double dt = 2e-5;
  for (SimContact& s : sim.contacts) {
    s.spring = -s.preload_t / k;
  }
  V2 G = sim.G0, v = kick.v;
  double th = 0, w = kick.w;
  double r = 0;
  for (const SimContact& s : sim.contacts) {
    r = std::max(r, norm(s.C0 - sim.G0));
  }
  double worst = 0;
  for (double t = 0; t < T; t += dt) {
    V2 F{0, -W};
    double tau = 0;
    for (SimContact& s : sim.contacts) {
      Pair p = geometry(s, sim.G0, G, th);
      p.gap -= s.preload_n / k;  // the initial compression
      if (p.gap >= 0) {
        s.spring = 0;
        continue;
      }
      V2 rel = p.P - G;
      V2 vP = v + w * V2{-rel.y, rel.x};
      V2 tn{p.n.y, -p.n.x};
      double vn = dot(vP, p.n), vt = dot(vP, tn);
      double Fn = std::max(0.0, -k * p.gap - c * vn);
      double Ft = 0;
      if (s.mu > 0) {
        s.spring += vt * dt;
        Ft = -k * s.spring - c * vt;
        if (std::abs(Ft) > s.mu * Fn) {
          Ft = std::copysign(s.mu * Fn, Ft);
          s.spring = -Ft / k;
        }
      }
      V2 f = Fn * p.n + Ft * tn;
      F = F + f;
      tau += crs(rel, f);
    }
    v = v + (dt / sim.m) * F;
    w += dt * tau / sim.I;
    G = G + dt * v;
    th += dt * w;
    worst = std::max(worst, norm(G - sim.G0) + r * std::abs(th));
    if (trace && std::fmod(t, 0.25) < dt) {
      std::printf("  t %.2f  |G - G0| %.3g  theta %.3g  r %.3g  v (%.3g, %.3g) w %.3g\n", t, norm(G - sim.G0), th, r,
                  v.x, v.y, w);
      for (const SimContact& c : sim.contacts) {
        std::printf("    contact spring %.3g\n", c.spring);
      }
    }
    if (worst > 5e-2 && !trace) {
      break;
    }
  }
  *excursion = worst;
  return worst < 5e-3 ? Outcome::Stays : worst > 5e-2 ? Outcome::Leaves : Outcome::Band;
}

// --- random scenes: rational data, unit normals of rational length (Pythagorean directions) ---

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(unsigned long seed) : rng(seed) {}
  long uni(long a, long b) { return std::uniform_int_distribution<long>(a, b)(rng); }
  FT frac(long a, long b, long den) { return FT(uni(a, b)) / FT(den); }

  st::Scene scene() {
    static const int dirs[][2] = {{0, 1}, {3, 4}, {-3, 4}, {4, 3}, {-4, 3}, {5, 12}, {-5, 12}, {1, 0}, {-1, 0},
                                  {12, 5}, {-12, 5}, {0, 1}, {0, 1}};
    static const char* mus[] = {"0", "1/10", "1/4", "1/2", "1", "2"};
    st::Scene s;
    s.mass = FT(1);
    s.gravity = FT(981) / FT(100);
    s.inertia = frac(2, 20, 40);  // 1/20 … 1/2 kg m²
    const long n = uni(2, 4);
    for (long i = 0; i < n; ++i) {
      st::Contact c;
      c.id = "c" + std::to_string(i + 1);
      c.p_WC = Point2(frac(-8, 8, 8), frac(-4, 4, 8));
      const auto& dd = dirs[uni(0, 12)];
      c.n_W = Vector2(dd[0], dd[1]);
      c.mu = *poise::geom::parse_exact(mus[uni(0, 5)]);
      // body: corner or convex arc; ground: line, convex or concave arc (local non-penetration)
      long b = uni(0, 3), gnd = uni(0, 3);
      FT rm = FT(uni(1, 5)) / FT(5), rf = FT(uni(1, 6)) / FT(2);
      c.body = b == 0 ? st::Curve::arc(rm) : st::Curve::corner();
      if (gnd <= 1) {
        c.ground = st::Curve::line();
      } else if (gnd == 2) {
        c.ground = st::Curve::arc(-rf);  // convex ground (a fingertip, a hump)
        if (b == 3) {
          c.body = st::Curve::line();  // a flat face of the body on it
        }
      } else {
        c.ground = c.body.is_arc() && !(rm < rf) ? st::Curve::line() : st::Curve::arc(rf);
      }
      s.contacts.push_back(c);
    }
    return s;
  }
};

// A first-order neutral mode probed the way a second-order verdict is checked: from an equilibrium of the
// contacts the mode keeps (they hold the body alone, or the verdict would not be decided at second order — a
// compliant contact the mode lifts, preloaded with a share of the weight, stores ½ f²/k of elastic energy,
// ≈ 5e-4 J at f = W, that a 1e-3 kick, 5e-7 J, cannot release: from the full witness the kick only rings the
// springs), kicked along the mode in both senses for 12 s: a second-order instability grows like sinh(λ t)
// (λ² the lowering curvature over the mode's inertia), slow for small λ, and 12 s lets λ ≥ 0.5 /s carry a 1e-3
// kick past 5e-2 m. The worst outcome of the two senses; Band when the mode cannot be probed.
Outcome probe_mode(const st::Scene& scene, const Point2& G, const st::MotionMode& mode, Sim sim, double* excursion,
                   std::ostringstream* log) {
  std::array<Kick, 2> kicks;
  if (mode.pole_W) {
    const Point2& O = *mode.pole_W;
    V2 r{d(G.x() - O.x()), d(G.y() - O.y())};
    kicks = {{kick_along(V2{-r.y, r.x}, 1), kick_along(V2{r.y, -r.x}, -1)}};
  } else if (!mode.persisting.empty()) {
    // a translation (pole at infinity): along the kept contacts' common tangent
    const Vector2& n = scene.contacts[mode.persisting.front()].n_W;
    kicks = {{kick_along(V2{d(n.y()), -d(n.x())}, 0), kick_along(V2{-d(n.y()), d(n.x())}, 0)}};
  } else {
    return Outcome::Band;
  }
  st::Scene kept = scene;
  kept.contacts.clear();
  for (std::size_t i : mode.persisting) {
    kept.contacts.push_back(scene.contacts[i]);
  }
  const st::EquilibriumRegion kept_region = st::equilibrium_region(kept);
  if (kept_region.kind == st::EquilibriumRegion::Kind::Empty) {
    return Outcome::Band;
  }
  const st::EquilibriumVerdict kept_eq = st::equilibrium_at(kept, kept_region, G);
  if (!kept_eq.equilibrium) {
    return Outcome::Band;
  }
  std::vector<Vector2> f(scene.contacts.size(), Vector2(0, 0));
  for (std::size_t j = 0; j < mode.persisting.size(); ++j) {
    f[mode.persisting[j]] = kept_eq.f_W[j];
  }
  preload(sim, f);
  Outcome o = Outcome::Stays;
  *excursion = 0;
  for (const Kick& kk : kicks) {
    double e = 0;
    const Outcome ok = simulate(sim, kk, 12.0, &e);
    *log << "  " << mode.name << ": kick along it, excursion " << e << "\n";
    *excursion = std::max(*excursion, e);
    if (ok == Outcome::Leaves || (ok == Outcome::Band && o == Outcome::Stays)) {
      o = ok;
    }
  }
  return o;
}

long env_scenes(long dflt) {
  const char* e = std::getenv("POISE_DYNAMIC_ORACLE_SCENES");
  return e ? std::max(1L, std::atol(e)) : dflt;
}

}  // namespace

namespace {

// An exact brute-force acceleration-level contact problem from rest, independent of the library (no pole
// arrangement, no LP): every status per contact (frictional: separates, sticks, slips +t, slips −t;
// frictionless: separates, slides), and for each the square linear system "kept contacts do not accelerate
// along their constrained directions" in the force unknowns (stick: f_n, f_t; slip/slide: ν on the cone edge
// or the normal), with z = M⁻¹(loads + contact wrenches). Every solution of the rigid problem falls in exactly
// one pattern (strict separation and slip senses; a zero-force sticking or slipping contact is its own pattern),
// so a start exists iff some pattern's solution meets its signs with z ≠ 0. Patterns whose kept rows fix z = 0
// are equilibria, not starts; a singular pattern system (a degenerate scene) is reported, not decided.
struct ExactContact {
  FT px, py, nx, ny, mu;  // point, unit normal into the body, friction
};

struct ExactStarts {
  int realizable = 0, degenerate = 0, patterns = 0;
};

// Gaussian elimination over the rationals: solves A x = b (square); false when singular
bool solve_exact(std::vector<std::vector<FT>> A, std::vector<FT> b, std::vector<FT>* x) {
  const std::size_t n = b.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t p = c;
    while (p < n && A[p][c] == 0) {
      ++p;
    }
    if (p == n) {
      return false;
    }
    std::swap(A[p], A[c]);
    std::swap(b[p], b[c]);
    for (std::size_t r = 0; r < n; ++r) {
      if (r != c && A[r][c] != 0) {
        const FT f = A[r][c] / A[c][c];
        for (std::size_t k = c; k < n; ++k) {
          A[r][k] -= f * A[c][k];
        }
        b[r] -= f * b[c];
      }
    }
  }
  x->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    (*x)[i] = b[i] / A[i][i];
  }
  return true;
}

// rank of a set of rows of length 3 over the rationals
int rank3(std::vector<std::array<FT, 3>> R) {
  int rank = 0;
  for (int c = 0; c < 3 && rank < static_cast<int>(R.size()); ++c) {
    std::size_t p = rank;
    while (p < R.size() && R[p][c] == 0) {
      ++p;
    }
    if (p == R.size()) {
      continue;
    }
    std::swap(R[p], R[rank]);
    for (std::size_t r = rank + 1; r < R.size(); ++r) {
      const FT f = R[r][c] / R[rank][c];
      for (int k = 0; k < 3; ++k) {
        R[r][k] -= f * R[rank][k];
      }
    }
    ++rank;
  }
  return rank;
}

ExactStarts exact_starts(const std::vector<ExactContact>& cs, const FT& m, const FT& I, const FT& g, const FT& Gx,
                         const FT& Gy) {
  const std::size_t n = cs.size();
  ExactStarts out;
  // status codes: 0 separates, 1 sticks (or slides when frictionless), 2 slips +t, 3 slips −t
  std::vector<int> st(n, 0);
  for (;;) {
    bool ok = true;
    for (std::size_t i = 0; i < n; ++i) {
      ok = ok && !(cs[i].mu == 0 && st[i] > 1);
    }
    if (ok) {
      ++out.patterns;
      // unknown force directions (wrench at G per unit multiplier) and constrained rows (on z)
      std::vector<std::array<FT, 3>> cols, rows;
      auto wrench = [&](std::size_t i, const FT& fx, const FT& fy) {
        return std::array<FT, 3>{fx, fy, (cs[i].px - Gx) * fy - (cs[i].py - Gy) * fx};
      };
      // a_C·u = u·a_G + α (k×r)·u, r = C − G
      auto row = [&](std::size_t i, const FT& ux, const FT& uy) {
        return std::array<FT, 3>{ux, uy, -(cs[i].py - Gy) * ux + (cs[i].px - Gx) * uy};
      };
      for (std::size_t i = 0; i < n; ++i) {
        const ExactContact& c = cs[i];
        const FT tx = c.ny, ty = -c.nx;
        if (st[i] == 1 && c.mu == 0) {
          cols.push_back(wrench(i, c.nx, c.ny));
          rows.push_back(row(i, c.nx, c.ny));
        } else if (st[i] == 1) {
          cols.push_back(wrench(i, c.nx, c.ny));
          cols.push_back(wrench(i, tx, ty));
          rows.push_back(row(i, c.nx, c.ny));
          rows.push_back(row(i, tx, ty));
        } else if (st[i] >= 2) {
          const FT s = st[i] == 2 ? FT(-1) : FT(1);  // force on the edge opposing the slip
          cols.push_back(wrench(i, c.nx + s * c.mu * tx, c.ny + s * c.mu * ty));
          rows.push_back(row(i, c.nx, c.ny));
        }
      }
      // keep an independent subset of the rows (dependent ones are implied on z)
      std::vector<std::array<FT, 3>> indep;
      for (const auto& r : rows) {
        indep.push_back(r);
        if (rank3(indep) < static_cast<int>(indep.size())) {
          indep.pop_back();
        }
      }
      const std::size_t rk = indep.size(), k = cols.size();
      if (rk < 3 && k <= rk + 1) {
        // z = M⁻¹ (loads + Σ λ_q cols_q) with indep·z = 0: rk equations in k unknowns. k = rk: one solution;
        // k = rk + 1: a line λ0 + s λ1 (the parameter one multiplier whose complement is nonsingular)
        const std::array<FT, 3> Minv{FT(1) / m, FT(1) / m, FT(1) / I};
        const std::array<FT, 3> z0{FT(0), -g, FT(0)};
        std::vector<std::vector<FT>> A(rk, std::vector<FT>(k, FT(0)));
        std::vector<FT> b(rk, FT(0));
        for (std::size_t r = 0; r < rk; ++r) {
          for (int j = 0; j < 3; ++j) {
            b[r] -= indep[r][j] * z0[j];
            for (std::size_t q = 0; q < k; ++q) {
              A[r][q] += indep[r][j] * Minv[j] * cols[q][j];
            }
          }
        }
        std::vector<FT> lam0(k, FT(0)), lam1(k, FT(0));
        bool solved = false;
        for (std::size_t p = 0; p < (k == rk ? 1 : k) && !solved; ++p) {
          std::vector<std::vector<FT>> S(rk, std::vector<FT>());
          for (std::size_t r = 0; r < rk; ++r) {
            for (std::size_t q = 0; q < k; ++q) {
              if (k == rk || q != p) {
                S[r].push_back(A[r][q]);
              }
            }
          }
          std::vector<FT> x0, x1, bp(rk);
          for (std::size_t r = 0; r < rk; ++r) {
            bp[r] = k == rk ? FT(0) : -A[r][p];
          }
          if (solve_exact(S, b, &x0) && solve_exact(S, bp, &x1)) {
            solved = true;
            for (std::size_t q = 0, u = 0; q < k; ++q) {
              if (k != rk && q == p) {
                lam1[q] = FT(1);
              } else {
                lam0[q] = x0[u];
                lam1[q] = k == rk ? FT(0) : x1[u];
                ++u;
              }
            }
          }
        }
        if (!solved) {
          ++out.degenerate;
        } else {
          // every condition as a + b s (≥ 0, or > 0 when strict); s free when k = rk + 1 (else b = 0)
          struct Cond {
            FT a, b;
            bool strict;
          };
          std::vector<Cond> conds;
          std::array<FT, 3> za = z0, zb{FT(0), FT(0), FT(0)};
          for (int j = 0; j < 3; ++j) {
            for (std::size_t q = 0; q < k; ++q) {
              za[j] += Minv[j] * cols[q][j] * lam0[q];
              zb[j] += Minv[j] * cols[q][j] * lam1[q];
            }
          }
          bool z_strict = false;
          std::size_t q = 0;
          for (std::size_t i = 0; i < n; ++i) {
            const ExactContact& c = cs[i];
            const std::array<FT, 3> rn = row(i, c.nx, c.ny), rt = row(i, c.ny, -c.nx);
            auto on = [&](const std::array<FT, 3>& r, const std::array<FT, 3>& z) {
              return r[0] * z[0] + r[1] * z[1] + r[2] * z[2];
            };
            if (st[i] == 0) {
              conds.push_back({on(rn, za), on(rn, zb), true});
              z_strict = true;
            } else if (st[i] == 1 && c.mu == 0) {
              conds.push_back({lam0[q], lam1[q], false});
              ++q;
            } else if (st[i] == 1) {
              const FT fa = lam0[q], fb = lam1[q], ta = lam0[q + 1], tb = lam1[q + 1];
              q += 2;
              conds.push_back({fa, fb, false});
              conds.push_back({c.mu * fa - ta, c.mu * fb - tb, false});
              conds.push_back({c.mu * fa + ta, c.mu * fb + tb, false});
            } else {
              conds.push_back({lam0[q], lam1[q], false});
              ++q;
              const FT sg = st[i] == 2 ? FT(1) : FT(-1);
              conds.push_back({sg * on(rt, za), sg * on(rt, zb), true});
              z_strict = true;
            }
          }
          // feasibility on the line s (or at s = 0): the interval of each condition, intersected
          bool feasible = true, has_lo = false, has_hi = false, lo_strict = false, hi_strict = false;
          FT lo(0), hi(0);
          for (const Cond& cd : conds) {
            if (cd.b == 0) {
              feasible = feasible && (cd.strict ? cd.a > 0 : cd.a >= 0);
            } else {
              const FT s0 = -cd.a / cd.b;  // a + b s ≥ 0: s ≥ s0 (b > 0) or s ≤ s0 (b < 0)
              if (cd.b > 0 && (!has_lo || s0 > lo || (s0 == lo && cd.strict))) {
                lo = s0;
                lo_strict = cd.strict;
                has_lo = true;
              } else if (cd.b < 0 && (!has_hi || s0 < hi || (s0 == hi && cd.strict))) {
                hi = s0;
                hi_strict = cd.strict;
                has_hi = true;
              }
            }
          }
          if (feasible && has_lo && has_hi) {
            feasible = lo < hi || (lo == hi && !lo_strict && !hi_strict);
          }
          if (feasible && !z_strict) {
            // no strict condition on z: z must not vanish; decided only at a single point
            feasible = k == rk && !(za[0] == 0 && za[1] == 0 && za[2] == 0);
            out.degenerate += k != rk;
          }
          out.realizable += feasible;
        }
      } else if (rk < 3) {
        ++out.degenerate;
      }
    }
    std::size_t i = 0;
    while (i < n && st[i] == 3) {
      st[i++] = 0;
    }
    if (i == n) {
      break;
    }
    ++st[i];
  }
  return out;
}

// the scene's contacts for the brute force (the generator's normals have integer lengths)
std::vector<ExactContact> exact_contacts(const st::Scene& scene) {
  std::vector<ExactContact> cs;
  for (const st::Contact& c : scene.contacts) {
    const double len = std::round(std::sqrt(d(c.n_W.squared_length())));
    REQUIRE(FT(len) * FT(len) == c.n_W.squared_length());
    cs.push_back({c.p_WC.x(), c.p_WC.y(), c.n_W.x() / FT(len), c.n_W.y() / FT(len), c.mu});
  }
  return cs;
}

}  // namespace

TEST_CASE("dynamic criterion: agrees with an independent compliant time-stepper on random scenes",
          "[tools][random][oracle][dynamic]") {
  Gen g(27182818);
  std::mt19937_64 kick_rng(1618);
  const long n_scenes = env_scenes(40);
  long stable_stays = 0, stable_leaves = 0, stable_band = 0, unstable_leaves = 0, unstable_stays = 0,
       unstable_band = 0, second_leaves = 0, second_stays = 0, second_band = 0, skipped = 0,
       kinematic_unstable_dynamic_stable = 0, kinematic_mode_kicked = 0, needed_big_kick = 0, needed_random_kick = 0,
       scenes_used = 0, saturated_stays = 0, saturated_leaves = 0, saturated_band = 0, exact_agree = 0,
       exact_disagree = 0, exact_degenerate = 0, control_probed = 0, control_stays = 0, control_leaves = 0,
       control_band = 0;
  std::ostringstream second_order_log;
  std::ostringstream failures;
  int printed = 0;
  for (long sc = 0; sc < n_scenes; ++sc) {
    // draw until the scene has an equilibrium strip with room inside
    st::Scene scene;
    st::EquilibriumRegion region;
    for (int tries = 0; tries < 200; ++tries) {
      scene = g.scene();
      region = st::equilibrium_region(scene);
      if (region.kind != st::EquilibriumRegion::Kind::Empty && region.kind != st::EquilibriumRegion::Kind::Line) {
        break;
      }
    }
    if (region.kind == st::EquilibriumRegion::Kind::Empty || region.kind == st::EquilibriumRegion::Kind::Line) {
      continue;
    }
    ++scenes_used;
    // a CG strictly inside: s between the bounds (or near the contacts when unbounded), height −0.5 … 1.5
    const FT lo = region.s_lo ? *region.s_lo : region.s_of(scene.contacts.front().p_WC) - FT(2);
    const FT hi = region.s_hi ? *region.s_hi : lo + FT(4);
    const FT sG = lo + (hi - lo) * g.frac(1, 19, 20);
    const Point2 G = region.point_on_bound(sG) + Vector2(0, g.frac(-4, 12, 8));
    st::StabilityVerdict dyn = st::stability_at(scene, region, G, st::Criterion::Dynamic);
    if (dyn.stability != st::Stability::Stable && dyn.stability != st::Stability::Unstable) {
      ++skipped;
      continue;
    }
    Sim sim = make_sim(scene, G);
    preload(sim, dyn.equilibrium.f_W);
    // the exact brute-force start problem (independent of the library): a start iff not `stable`, except at
    // second order (no first-order start there either)
    const ExactStarts ex = exact_starts(exact_contacts(scene), scene.mass, *scene.inertia, scene.gravity, G.x(), G.y());
    bool exact_says_start = ex.realizable > 0;
    if (ex.degenerate > 0 && !exact_says_start) {
      ++exact_degenerate;
    }
    // Declared band of `stable` verdicts (the compliant model cannot judge them): the witness the simulation
    // starts from holds a self-stress at friction saturation — a contact pressed harder than the weight W
    // whose friction slack μ f_n − |f_t| is below the peak force of a kick on a contact, c Δv (c the contact
    // damping, Δv the largest contact-point speed of a random kick, √3·1e-3·max(1, r) m/s). A rigid contact's
    // indeterminate internal force takes whatever value holds the body; the compliant one's is fixed by its
    // compressions, and motions that keep the gaps at first order cannot raise it, so the body creeps
    // (scene 582, decided exactly in its own test). Those verdicts are judged by the exact brute force only.
    bool saturated = false;
    if (dyn.stability == st::Stability::Stable) {
      const double W = sim.m * sim.g, c_damp = 2 * std::sqrt(W / 1e-4 * sim.m);
      double r = 0;
      for (const SimContact& k : sim.contacts) {
        r = std::max(r, norm(k.C0 - sim.G0));
      }
      const double dv = std::sqrt(3.0) * 1e-3 * std::max(1.0, r);
      for (const SimContact& k : sim.contacts) {
        saturated = saturated ||
                    (k.mu > 0 && k.preload_n > W && k.mu * k.preload_n - std::abs(k.preload_t) < c_damp * dv);
      }
    }
    double excursion = 0;
    std::string how;
    Outcome o = Outcome::Stays;
    bool second_order = false;
    if (dyn.stability == st::Stability::Stable) {
      // every one of three random kicks must stay
      for (int r = 0; r < 3 && o == Outcome::Stays; ++r) {
        double e = 0;
        o = simulate(sim, random_kick(kick_rng), 2.0, &e);
        excursion = std::max(excursion, e);
      }
      how = "3 random kicks";
      if (dyn.reason.find("second order") != std::string::npos && !saturated && control_probed < 60) {
        // control of the second-order protocol: the neutral modes of a `stable` verdict, probed the same way
        std::ostringstream ignore;
        for (std::size_t mi = 0; mi < dyn.modes.size() && mi < 2; ++mi) {
          double e = 0;
          const Outcome oc = probe_mode(scene, G, dyn.modes[mi], sim, &e, &ignore);
          if (oc != Outcome::Band || e > 0) {
            ++control_probed;
            (oc == Outcome::Stays ? control_stays : oc == Outcome::Leaves ? control_leaves : control_band)++;
          }
        }
      }
      st::StabilityVerdict kin = st::stability_at(scene, region, G, st::Criterion::Kinematic);
      if (o == Outcome::Stays && kin.stability == st::Stability::Unstable) {
        // the kinematic criterion's lowering motion as the kick (rotation about its pole, both senses)
        if (kin.deciding_mode && kin.modes[*kin.deciding_mode].pole_W) {
          const Point2& O = *kin.modes[*kin.deciding_mode].pole_W;
          V2 r{d(G.x() - O.x()), d(G.y() - O.y())};
          for (double sg : {1.0, -1.0}) {
            double e = 0;
            Outcome ok = simulate(sim, kick_along(sg * V2{-r.y, r.x}, sg), 2.0, &e);
            excursion = std::max(excursion, e);
            o = ok == Outcome::Stays ? o : ok;
          }
          how += " and the kinematic lowering motion about its pole";
          kinematic_mode_kicked += o == Outcome::Stays;
        }
        kinematic_unstable_dynamic_stable += o == Outcome::Stays;
      }
    } else {
      std::vector<st::DynamicStart> starts = st::realizable_starts(scene, G, st::inertia_of(scene), true);
      if (!starts.empty()) {
        // first order: kick along the realizable start's acceleration
        // first order: kick along the realizable start's acceleration; the stick spring captures a 1e-3 slip
        // where the rigid problem also has the static solution (non-unique), so a 5e-2 kick is tried next
        const auto& z = starts.front().zeta_G;
        preload(sim, starts.front().f_W);
        o = simulate(sim, kick_along({d(z[0]), d(z[1])}, d(z[2])), 2.0, &excursion);
        how = "kick 1e-3 along the realizable start";
        if (o != Outcome::Leaves) {
          o = simulate(sim, kick_along({d(z[0]), d(z[1])}, d(z[2]), 5e-2), 2.0, &excursion);
          how = "kick 5e-2 along the realizable start";
          needed_big_kick += o == Outcome::Leaves;
        }
        if (o != Outcome::Leaves) {
          // the compliant model may settle on the static solution that coexists with the start (the rigid
          // problem is not unique there): random kicks from the start's forces
          for (int r = 0; r < 3 && o != Outcome::Leaves; ++r) {
            double e = 0;
            const Outcome ok = simulate(sim, random_kick(kick_rng), 2.0, &e);
            excursion = std::max(excursion, e);
            o = ok == Outcome::Leaves ? ok : o;
          }
          how += ", then 3 random kicks";
          needed_random_kick += o == Outcome::Leaves;
        }
      } else {
        // second order: along the deciding mode (rotation about its pole, both senses), else random kicks
        second_order = true;
        o = Outcome::Stays;
        double e = 0;
        o = dyn.deciding_mode ? probe_mode(scene, G, dyn.modes[*dyn.deciding_mode], sim, &e, &second_order_log)
                              : Outcome::Band;
        excursion = e;
        how = "kicks along the second-order lowering mode, 12 s";
      }
    }
    const bool stable = dyn.stability == st::Stability::Stable;
    if (ex.degenerate == 0 || exact_says_start) {
      (exact_says_start == (!stable && !second_order) ? exact_agree : exact_disagree)++;
    }
    if (second_order) {
      second_order_log << "scene " << sc << " (" << dyn.reason << "): excursion " << excursion << "\n";
    }
    if (stable && saturated) {
      (o == Outcome::Stays ? saturated_stays : o == Outcome::Leaves ? saturated_leaves : saturated_band)++;
    } else if (stable) {
      (o == Outcome::Stays ? stable_stays : o == Outcome::Leaves ? stable_leaves : stable_band)++;
    } else if (!second_order) {
      (o == Outcome::Leaves ? unstable_leaves : o == Outcome::Stays ? unstable_stays : unstable_band)++;
    } else {
      (o == Outcome::Leaves ? second_leaves : o == Outcome::Stays ? second_stays : second_band)++;
    }
    const bool disagree = (stable && !saturated && o == Outcome::Leaves) || (!stable && !second_order && o == Outcome::Stays);
    if (const char* tr = std::getenv("POISE_DYNAMIC_ORACLE_TRACE"); tr && std::atol(tr) == sc) {
      // one scene in detail: both verdicts, the modes, and a long simulation from the same kick
      std::printf("scene %ld: dynamic %s (%s)\n", sc, st::to_string(dyn.stability).c_str(), dyn.reason.c_str());
      st::StabilityVerdict kin = st::stability_at(scene, region, G, st::Criterion::Kinematic);
      std::printf("  kinematic %s (%s)\n", st::to_string(kin.stability).c_str(), kin.reason.c_str());
      for (const auto& m : dyn.modes) {
        std::printf("  mode %s\n", m.name.c_str());
      }
      for (const auto& f : dyn.equilibrium.f_W) {
        std::printf("  witness force (%g, %g)\n", d(f.x()), d(f.y()));
      }
      double e = 0;
      simulate(sim, random_kick(kick_rng), 6.0, &e, true);
    }
    if (disagree && printed++ < 20) {
      failures << "scene " << sc << " G (" << poise::geom::to_rational_string(G.x()) << ", "
               << poise::geom::to_rational_string(G.y()) << ") I_G " << poise::geom::to_rational_string(*scene.inertia)
               << ": dynamic " << st::to_string(dyn.stability) << " (" << dyn.reason << "), " << how << ", excursion "
               << excursion << "; contacts:";
      for (const auto& c : scene.contacts) {
        failures << " [C=(" << poise::geom::to_rational_string(c.p_WC.x()) << ","
                 << poise::geom::to_rational_string(c.p_WC.y()) << ") n=(" << poise::geom::to_rational_string(c.n_W.x())
                 << "," << poise::geom::to_rational_string(c.n_W.y()) << ") mu=" << poise::geom::to_rational_string(c.mu)
                 << " body=" << (c.body.is_corner() ? "corner" : c.body.is_line() ? "line" : "arc " + poise::geom::to_rational_string(c.body.rho))
                 << " ground="
                 << (c.ground.is_line() ? "line" : "arc " + poise::geom::to_rational_string(c.ground.rho)) << "]";
      }
      failures << "\n";
    }
  }
  std::ostringstream counts;
  counts << n_scenes << " random scenes (" << scenes_used << " with an equilibrium strip), one CG each: dynamic "
         << "stable & stays " << stable_stays << ", stable & leaves " << stable_leaves << ", stable in band "
         << stable_band << "; unstable (realizable start) & leaves " << unstable_leaves << ", & stays "
         << unstable_stays << ", in band " << unstable_band << " (" << needed_big_kick
         << " of the leaving ones only with the 5e-2 kick, " << needed_random_kick
         << " only with random kicks); unstable at second order & leaves "
         << second_leaves << ", & stays " << second_stays << ", in band " << second_band
         << "; critical/none skipped " << skipped << "; kinematically unstable but dynamically stable and staying "
         << kinematic_unstable_dynamic_stable << " (" << kinematic_mode_kicked
         << " of them also kicked along the kinematic lowering motion); stable with a self-stressed witness at "
         << "friction saturation (declared band, judged by the exact brute force) stays " << saturated_stays
         << ", leaves " << saturated_leaves << ", in band " << saturated_band << "; exact brute-force start problem "
         << "agrees " << exact_agree << ", disagrees " << exact_disagree << ", degenerate (undecided) "
         << exact_degenerate << "; control of the second-order protocol on the neutral modes of `stable` verdicts "
         << "decided at second order: stays " << control_stays << ", leaves " << control_leaves << ", in band "
         << control_band
         << " (band: excursion 5e-3 … 5e-2 m; 2 s, 12 s at second order)";
  WARN(counts.str());
  INFO(failures.str());
  WARN("second-order verdicts:\n" << second_order_log.str());
  // The reported 1000-scene run (README): no `stable` verdict outside the declared band leaves (701 stay; scene
  // 582, inside the band, creeps and is decided exactly in its own test); every realizable start leaves (173, 9
  // in the band); the 4 second-order verdicts leave; the brute force never disagrees. The bounds allow a margin,
  // so a regression of either side fails; second-order verdicts are reported only.
  const long stable_all = stable_stays + stable_leaves + stable_band;
  const long start_all = unstable_leaves + unstable_stays + unstable_band;
  CHECK(stable_leaves * 100 <= stable_all);
  CHECK(unstable_stays * 50 <= start_all);
  CHECK(stable_stays + unstable_leaves >= n_scenes / 4);
  CHECK(exact_disagree == 0);
}


TEST_CASE("dynamic criterion: the examples/ladder scenes (file reading, inertia, both criteria)", "[tools][dynamic]") {
  auto read = [](const char* name) {
    return poise::io::read_scene_file(std::string(POISE_SOURCE_DIR) + "/examples/ladder/" + name).scene;
  };
  auto verdict = [](const st::Scene& s, st::Criterion c) {
    return st::stability_at(s, st::equilibrium_region(s), *s.p_WG, c).stability;
  };
  // the ladder (tests/stability/dynamic_realizability.cpp derives both): unstable by the rock on the top,
  // stable dynamically
  st::Scene ladder = read("ladder.json");
  CHECK_FALSE(ladder.inertia.has_value());
  CHECK(verdict(ladder, st::Criterion::Kinematic) == st::Stability::Unstable);
  CHECK(verdict(ladder, st::Criterion::Dynamic) == st::Stability::Stable);
  // the rod between walls: the free slide, under both
  st::Scene rod = read("rod_between_walls.json");
  CHECK(verdict(rod, st::Criterion::Kinematic) == st::Stability::Unstable);
  CHECK(verdict(rod, st::Criterion::Dynamic) == st::Stability::Unstable);
  // the box on the incline carries its inertia 1/6 kg m² (a unit square about its centre)
  st::Scene box = read("box_on_incline.json");
  REQUIRE(box.inertia.has_value());
  CHECK(*box.inertia == FT(1) / FT(6));
  CHECK(st::stability_at(box, st::equilibrium_region(box), *box.p_WG, st::Criterion::Dynamic).inertia_basis ==
        "the scene's inertia I_G = 1/6 kg m^2");
  CHECK(verdict(box, st::Criterion::Dynamic) == st::Stability::Stable);
  // the pinched blocks: parallel fingers let it slide out; the converging ones hold it
  CHECK(verdict(read("pinched_parallel.json"), st::Criterion::Dynamic) == st::Stability::Unstable);
  CHECK(verdict(read("pinched_converging.json"), st::Criterion::Dynamic) == st::Stability::Stable);
}

TEST_CASE("dynamic criterion: oracle scene 582 (a self-stressed pinch at friction saturation) decided exactly",
          "[tools][dynamic]") {
  // Scene 582 of the reported oracle run (seed 27182818): m = 1, g = 981/100, I_G = 3/40, G = (−239/60, 0).
  const FT m(1), g = FT(981) / FT(100), I = FT(3) / FT(40), Gx = FT(-239) / FT(60), Gy(0);
  const std::vector<ExactContact> cs = {
      {FT(-5) / 8, FT(1) / 4, FT(1), FT(0), FT(1) / 10},             // c1: corner on a wall line
      {FT(0), FT(-1) / 4, FT(-4) / 5, FT(3) / 5, FT(1) / 2},         // c2: flat on a convex arc
      {FT(1) / 8, FT(1) / 2, FT(12) / 13, FT(5) / 13, FT(1) / 2},    // c3: arc on a line
      {FT(1) / 8, FT(-1) / 8, FT(0), FT(1), FT(2)}};                 // c4: arc on a line
  // (i) the brute-force exact problem finds no start from rest among all 4^4 patterns, none degenerate: the
  // rigid body is held (its only motion from rest is none), as the library says
  const ExactStarts e = exact_starts(cs, m, I, g, Gx, Gy);
  CHECK(e.patterns == 256);
  CHECK(e.degenerate == 0);
  CHECK(e.realizable == 0);
  st::Scene scene;
  scene.mass = m;
  scene.gravity = g;
  scene.inertia = I;
  const char* bodies[] = {"corner", "line", "arc", "arc"};
  const FT grounds_rho[] = {FT(0), FT(-3) / 2, FT(0), FT(0)};
  const FT bodies_rho[] = {FT(0), FT(0), FT(1) / 5, FT(4) / 5};
  for (std::size_t i = 0; i < cs.size(); ++i) {
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    c.p_WC = Point2(cs[i].px, cs[i].py);
    c.n_W = Vector2(cs[i].nx, cs[i].ny);
    c.mu = cs[i].mu;
    c.body = std::string(bodies[i]) == "corner" ? st::Curve::corner()
             : std::string(bodies[i]) == "line" ? st::Curve::line()
                                                : st::Curve::arc(bodies_rho[i]);
    c.ground = grounds_rho[i] == 0 ? st::Curve::line() : st::Curve::arc(grounds_rho[i]);
    scene.contacts.push_back(c);
  }
  const Point2 G(Gx, Gy);
  CHECK(st::realizable_starts(scene, G, st::inertia_of(scene)).empty());
  CHECK(st::stability_at(scene, st::equilibrium_region(scene), G, st::Criterion::Dynamic).stability ==
        st::Stability::Stable);
  // (ii) why the compliant model creeps: c3 and c4 carry little (3.2 N and 0.5 N in the witness) and a kick
  // unloads them; c1 and c2 alone hold the body only through a self-stress whose c2 normal force lies in a
  // narrow window (by hand: about 77.5 … 82.7 N, 8 W). Exactly: the equilibria on c1, c2 form a family
  // affine in ν = c2's normal force; the window is where both cones hold. The compliant pinch force is set by
  // its compressions (the witness's 76.6 N, below the window), and rotating about the normals' intersection
  // (−2/3, 1/4) — the motion that slips both — keeps the gaps at first order, so the compliant model cannot
  // raise it the way the rigid problem's indeterminate reaction does: it creeps there.
  auto c1c2_equilibrium = [&](const FT& nu, FT* fn1, FT* ft1, FT* ft2) {
    // unknowns fn1, ft1, ft2 with c2's normal force nu: ΣF = (0, W), moment about G = 0
    std::vector<std::array<FT, 2>> dir = {{cs[0].nx, cs[0].ny}, {cs[0].ny, -cs[0].nx}, {cs[1].ny, -cs[1].nx}};
    std::vector<std::size_t> at = {0, 0, 1};
    std::vector<std::vector<FT>> A(3, std::vector<FT>(3));
    for (int q = 0; q < 3; ++q) {
      const ExactContact& c = cs[at[q]];
      A[0][q] = dir[q][0];
      A[1][q] = dir[q][1];
      A[2][q] = (c.px - Gx) * dir[q][1] - (c.py - Gy) * dir[q][0];
    }
    const ExactContact& c2 = cs[1];
    std::vector<FT> b = {-nu * c2.nx, m * g - nu * c2.ny, -nu * ((c2.px - Gx) * c2.ny - (c2.py - Gy) * c2.nx)};
    std::vector<FT> x;
    REQUIRE(solve_exact(A, b, &x));
    *fn1 = x[0];
    *ft1 = x[1];
    *ft2 = x[2];
    return *fn1 >= 0 && *ft1 <= cs[0].mu * *fn1 && -*ft1 <= cs[0].mu * *fn1 && *ft2 <= cs[1].mu * nu &&
           -*ft2 <= cs[1].mu * nu;
  };
  FT fn1, ft1, ft2;
  CHECK(c1c2_equilibrium(FT(80), &fn1, &ft1, &ft2));        // inside the window: held by c1, c2 alone
  CHECK_FALSE(c1c2_equilibrium(FT(766) / 10, &fn1, &ft1, &ft2));  // the witness's c2 force: not enough
  CHECK_FALSE(c1c2_equilibrium(FT(85), &fn1, &ft1, &ft2));  // above it: c1 slips
  // a positive control for the brute force: the rod between two parallel walls with friction (any CG) slides
  // down with zero contact force, a start
  const std::vector<ExactContact> rod = {{FT(0), FT(0), FT(1), FT(0), FT(1) / 2},
                                         {FT(1), FT(1) / 2, FT(-1), FT(0), FT(1) / 2}};
  CHECK(exact_starts(rod, m, I, g, FT(1) / 2, FT(1) / 4).realizable >= 1);
}

TEST_CASE("dynamic criterion: the exact brute-force start problem agrees with the library on random scenes",
          "[tools][random][dynamic]") {
  // validates the brute force used for scene 582 (and the library once more): same answer "some start is
  // realizable" at random CGs of random 2–4 contact scenes, for the scene's inertia; degenerate patterns
  // (a singular pattern system) are not decided by the brute force and their scenes are skipped, counted
  Gen g(314159);
  int agree = 0, with_start = 0, skipped = 0;
  for (int sc = 0; sc < 60; ++sc) {
    const st::Scene scene = g.scene();
    const Point2 G(g.frac(-16, 16, 8), g.frac(-4, 12, 8));
    const std::vector<ExactContact> cs = exact_contacts(scene);
    const ExactStarts e = exact_starts(cs, scene.mass, *scene.inertia, scene.gravity, G.x(), G.y());
    if (e.degenerate > 0) {
      ++skipped;
      continue;
    }
    const bool lib = !st::realizable_starts(scene, G, st::inertia_of(scene), true).empty();
    agree += lib == (e.realizable > 0);
    with_start += lib;
  }
  WARN("brute force vs library: " << agree << " of " << 60 - skipped << " agree (" << with_start
                                  << " with a start), " << skipped << " skipped as degenerate");
  CHECK(agree == 60 - skipped);
  CHECK(with_start > 0);
  CHECK(60 - skipped - with_start > 0);
  CHECK(skipped <= 30);
}

namespace {

// The brute force on three decimal feeds of an algebraic scene: the exact points and unit normals rounded to
// 1e-12, and twice more with the points moved by (±1e-9, 1e-9) m (and, with `turn`, the normals turned by
// ±1e-9 rad). nullopt in the declared band (the feeds disagree, or one has a degenerate pattern).
std::optional<bool> brute_force_on_decimals(const st::Scene& s, const Point2& G, bool turn) {
  auto dec = [](double x, double shift) { return FT(std::round((x + shift) * 1e12)) / FT(1e12); };
  int answers[3] = {0, 0, 0};
  bool degenerate = false;
  for (int feed = 0; feed < 3; ++feed) {
    const double sx = feed == 0 ? 0 : feed == 1 ? 1e-9 : -1e-9, sy = feed == 0 ? 0 : 1e-9, th = turn ? sx : 0;
    std::vector<ExactContact> cs;
    for (const st::Contact& c : s.contacts) {
      const poise::geom::RootPoint C = c.point_root(), N = c.normal_root();
      const double nx = poise::geom::to_double(N.x), ny = poise::geom::to_double(N.y), len = std::sqrt(nx * nx + ny * ny);
      const double ux = nx / len, uy = ny / len;
      cs.push_back({dec(poise::geom::to_double(C.x), sx), dec(poise::geom::to_double(C.y), sy), dec(ux - th * uy, 0),
                    dec(uy + th * ux, 0), c.mu});
    }
    const ExactStarts e = exact_starts(cs, s.mass, *s.inertia, s.gravity, G.x(), G.y());
    degenerate = degenerate || e.degenerate > 0;
    answers[feed] = e.realizable > 0;
  }
  if (degenerate || answers[0] != answers[1] || answers[0] != answers[2]) {
    return std::nullopt;
  }
  return answers[0] != 0;
}

struct DecimalTally {
  int agree = 0, disagree = 0, band = 0, with_start = 0, compared = 0;
  std::ostringstream failures;
};

// `count` scenes of draw(g) (a scene with its inertia, and a CG): "some start is realizable for the scene's
// inertia" by the library, exactly, against the brute force on decimals
template <class Draw>
void run_decimal_family(Gen& g, int count, Draw draw, bool turn, DecimalTally& t) {
  for (int sc = 0; sc < count; ++sc) {
    const std::pair<st::Scene, Point2> sg = draw(g);
    const st::Scene& s = sg.first;
    const Point2& G = sg.second;
    const std::optional<bool> want = brute_force_on_decimals(s, G, turn);
    if (!want) {
      ++t.band;
      continue;
    }
    const bool lib = !st::realizable_starts(s, G, st::inertia_of(s), true).empty();
    ++t.compared;
    t.with_start += lib;
    if (lib == *want) {
      ++t.agree;
    } else {
      ++t.disagree;
      t.failures << "scene " << sc << ": library " << lib << ", brute force " << *want << "\n";
    }
  }
}

// the tally's report: no disagreement, enough compared scenes with and without a start
void check_decimal_family(const char* what, const DecimalTally& t) {
  WARN(what << ": " << t.agree << " of " << t.compared << " agree with the brute force on decimals (" << t.with_start
            << " with a start), " << t.band << " in the declared band");
  INFO(t.failures.str());
  CHECK(t.disagree == 0);
  CHECK(t.compared >= 200);
  CHECK(t.with_start > 20);
  CHECK(t.compared - t.with_start > 20);
}

st::Scene decimal_family_scene(Gen& g) {
  st::Scene s;
  s.mass = FT(1);
  s.gravity = FT(981) / FT(100);
  s.inertia = g.frac(2, 20, 40);
  return s;
}

}  // namespace

TEST_CASE("dynamic criterion: starts on irrational contact points against the brute force fed decimals",
          "[tools][random][dynamic]") {
  // Random algebraic scenes (issue 11): 2–3 contacts whose points have coordinates a + b√q (q = 2, 3, 5:
  // Contact::p_root; p_WC their decimals), on normals of rational or irrational length; the library decides
  // "some start is realizable" for the scene's inertia exactly in the field Q(√2, √3, √5). The brute force
  // above (its own code) is fed the scene as decimals (brute_force_on_decimals, its declared band).
  Gen g(1414213);
  static const int dirs[][2] = {{0, 1}, {1, 2}, {-1, 2}, {3, 4}, {-3, 4}, {1, 3}, {-2, 1}, {2, 1}, {1, 0}, {-1, 0}, {0, 1}};
  static const char* mus[] = {"0", "1/10", "1/4", "1/2", "1", "2"};
  static const long radicands[] = {2, 3, 5};
  auto dec = [](double x) { return FT(std::round(x * 1e12)) / FT(1e12); };
  DecimalTally t;
  run_decimal_family(
      g, 240,
      [&](Gen& gen) {
        st::Scene s = decimal_family_scene(gen);
        const long n = gen.uni(2, 3);
        for (long i = 0; i < n; ++i) {
          st::Contact c;
          c.id = "c" + std::to_string(i + 1);
          auto coord = [&](long lo, long hi) {
            return poise::geom::Root(gen.frac(lo, hi, 8)) +
                   poise::geom::sqrt_root(FT(radicands[gen.uni(0, 2)])) * gen.frac(-4, 4, 8);
          };
          c.p_root = poise::geom::RootPoint{coord(-8, 8), coord(-4, 4)};
          c.p_WC = Point2(dec(poise::geom::to_double(c.p_root->x)), dec(poise::geom::to_double(c.p_root->y)));
          const auto& dd = dirs[gen.uni(0, 10)];
          c.n_W = Vector2(dd[0], dd[1]);
          c.mu = *poise::geom::parse_exact(mus[gen.uni(0, 5)]);
          c.body = st::Curve::corner();
          c.ground = st::Curve::line();
          s.contacts.push_back(c);
        }
        return std::make_pair(s, Point2(gen.frac(-16, 16, 8), gen.frac(-4, 12, 8)));
      },
      false, t);
  check_decimal_family("irrational contact points", t);
}

TEST_CASE("dynamic criterion: starts on irrational contact normals against the brute force fed decimals",
          "[tools][random][dynamic]") {
  // Random scenes of 2–3 contacts with normals of irrational DIRECTION (Contact::n_root): n = √m (±√p,
  // √(1 − p)), p ∈ {1/3, 2/5, 1/6}, m ∈ {1, 2, 3} (n·n = m), at rational points or on the line through one
  // along the exact tangent (then Contact::p_root too); the library decides in Q(√2, √3, √5). The brute force
  // is fed decimals, its feeds also turning the normals by ±1e-9 rad.
  Gen g(1732050);
  static const int ps[][2] = {{1, 3}, {2, 5}, {1, 6}};
  static const char* mus[] = {"0", "1/10", "1/4", "1/2", "1", "2"};
  DecimalTally t;
  run_decimal_family(
      g, 240,
      [&](Gen& gen) {
        using poise::geom::Root;
        st::Scene s = decimal_family_scene(gen);
        const long n = gen.uni(2, 3);
        for (long i = 0; i < n; ++i) {
          st::Contact c;
          c.id = "c" + std::to_string(i + 1);
          const auto& pp = ps[gen.uni(0, 2)];
          const FT p = FT(pp[0]) / FT(pp[1]);
          const Root lam = poise::geom::sqrt_root(FT(gen.uni(1, 3)));
          const poise::geom::RootPoint N{lam * poise::geom::sqrt_root(p) * FT(gen.uni(0, 1) ? 1 : -1),
                                         lam * poise::geom::sqrt_root(FT(1) - p)};
          c.n_root = N;
          c.n_W = Vector2(FT(poise::geom::to_double(N.x)), FT(poise::geom::to_double(N.y)));  // stand-in only
          const FT px = gen.frac(-8, 8, 8), py = gen.frac(-4, 4, 8), tau = gen.frac(-2, 2, 4);
          c.p_WC = Point2(px, py);
          if (!CGAL::is_zero(tau)) {
            c.p_root = poise::geom::RootPoint{Root(px) + N.y * tau, Root(py) - N.x * tau};
          }
          c.mu = *poise::geom::parse_exact(mus[gen.uni(0, 5)]);
          c.body = st::Curve::corner();
          c.ground = st::Curve::line();
          s.contacts.push_back(c);
        }
        return std::make_pair(s, Point2(gen.frac(-16, 16, 8), gen.frac(-4, 12, 8)));
      },
      true, t);
  check_decimal_family("irrational contact normals", t);
}
