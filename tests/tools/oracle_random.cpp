// Issue 3 "Tests": an independent numerical oracle for the second-order stability verdict, written here and
// sharing no code with the library (it includes only the public headers of the verdict under test, to build
// the scene and call stability_at / equilibrium_region; the equilibrium region is used only to pick CGs on
// the interesting lines). Everything the oracle decides is computed here in long double (and GLPK for the
// equilibrium LP), directly from the raw scene data:
//
//  * the body pose q = (a, b, θ) acts as X ↦ R(θ) X + (a, b); each contact has its exact gap function of the
//    osculating curves (circle / line / corner on either side), the potential is V = W y_G − Σ F·p_F;
//  * equilibrium: the per-CG LP over the friction-cone edges (GLPK), with a band; a CG that needs a force on a
//    cone edge (infeasible with cones shrunk by 1e-5) is in the band and skipped;
//  * admissible motion families (scene-format.md): (i) pure rolling without slip on one frictional contact
//    (a corner pivots), an explicit exact parametrisation by arc length of the two osculating circles/lines;
//    (ii) every nonempty set P of frictionless contacts kept in contact by solving g_P(q) = 0 (Gauss–Newton
//    projection of a straight chart line onto the constraint manifold). Every other contact must separate
//    (first or second order) or, if frictionless, persist; a frictional contact that persists while slipping
//    is not admissible;
//  * along each motion the first and second derivatives of V and of the gaps are taken by Richardson-
//    extrapolated central differences; on 2-D families (one frictionless contact) the first-order form b·u
//    and the second-order quadratic form are fitted and minimised exactly over the admissible cone of
//    directions (cone ends and stationary directions); on a cone end, where other contacts persist at first
//    order, the curve's free second-order term is chosen by a small LP (GLPK) so that they separate (strictly
//    for a frictional contact, which may not persist while slipping);
//  * a motion with zero first and second order is a symmetry (neutral) if it is a translation that keeps V
//    and every contact exactly (finite t) on straight ground, else `critical` (a V-preserving translation of a
//    straight body edge over curved ground is not named by the spec: in the band).
// Declared band: values with 1e-9 < |x| < 1e-6 (V/W in metres, gaps in metres, per unit parameter) leave the
// CG undecided, and so do CGs whose equilibrium needs friction on a cone edge (infeasible when the cones
// shrink by 1e-5) or lies within the LP margin of a bound; such CGs are skipped and counted. Outside the band
// the exact verdict and the oracle must agree exactly: zero disagreements.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "glpk_lp.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/analysis.hpp"
#include "poise/stability/certify.hpp"
#include "poise/stability/stability_at.hpp"

namespace {

using Real = long double;
namespace st = poise::stability;
using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Vector2;

constexpr Real kZero = 1e-9L;  // |x| ≤ kZero: exactly zero (to the oracle's accuracy)
constexpr Real kBand = 1e-6L;  // kZero < |x| < kBand: undecided (in the band); ≥ kBand: a sign

// ---------------------------------------------------------------------------------------------------------
// raw scene data (small rationals) → exact library scene and long-double oracle scene
struct Rat {
  long p = 0, q = 1;
  FT ft() const { return FT(p) / FT(q); }
  Real r() const { return static_cast<Real>(p) / static_cast<Real>(q); }
};
enum class Shape { Corner, Line, Arc };
struct RawCurve {
  Shape shape = Shape::Line;
  Rat rho;  // signed radius along n (scene.hpp convention), Arc only
};
struct RawContact {
  Rat x, y;
  long nx = 0, ny = 1;
  Rat mu;
  RawCurve body, ground;
};
struct RawForce {
  Rat fx, fy, px, py;
  bool at_cg = false;
};
struct RawScene {
  Rat weight{1, 1};
  std::vector<RawContact> contacts;
  std::vector<RawForce> applied;
};

st::Curve lib_curve(const RawCurve& c) {
  switch (c.shape) {
    case Shape::Corner: return st::Curve::corner();
    case Shape::Line: return st::Curve::line();
    case Shape::Arc: return st::Curve::arc(c.rho.ft());
  }
  return st::Curve::line();
}

st::Scene lib_scene(const RawScene& r) {
  st::Scene s;
  s.mass = FT(1);
  s.gravity = r.weight.ft();
  for (std::size_t i = 0; i < r.contacts.size(); ++i) {
    const RawContact& c = r.contacts[i];
    st::Contact k;
    k.id = "c" + std::to_string(i + 1);
    k.p_WC = Point2(c.x.ft(), c.y.ft());
    k.n_W = Vector2(FT(c.nx), FT(c.ny));
    k.mu = c.mu.ft();
    k.body = lib_curve(c.body);
    k.ground = lib_curve(c.ground);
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

// ---------------------------------------------------------------------------------------------------------
// the oracle's own model
struct V2 {
  Real x = 0, y = 0;
};
V2 operator+(V2 a, V2 b) { return {a.x + b.x, a.y + b.y}; }
V2 operator-(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
V2 operator*(Real s, V2 a) { return {s * a.x, s * a.y}; }
Real dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
Real crs(V2 a, V2 b) { return a.x * b.y - a.y * b.x; }
Real norm(V2 a) { return std::sqrt(dot(a, a)); }

struct OCurve {
  Shape shape;
  Real rho;
};
struct OContact {
  V2 C, n, t;  // unit normal n, tangent t = (n_y, −n_x)
  Real mu;
  OCurve body, ground;
  bool frictional() const { return mu > 0; }
};
struct OForce {
  V2 F, P;
  bool at_cg;
};
struct OScene {
  Real W;
  std::vector<OContact> c;
  std::vector<OForce> f;
  // finite-difference step along motions: 1e-3, or a hundredth of the smallest length on which a gap is not
  // close to its second-order expansion (|ρ_m − ρ_f| of a curved pair, nearly conforming arcs): the
  // Richardson error, ~(h/scale)⁴ relative, then stays far below kZero
  Real step = 1e-3L;
};

Real fd_step(const OScene& s) {
  Real h = 1e-3L;
  for (const OContact& c : s.c) {
    if (c.ground.shape == Shape::Line || c.body.shape == Shape::Line) continue;
    const Real rm = c.body.shape == Shape::Arc ? c.body.rho : 0, rf = c.ground.shape == Shape::Arc ? c.ground.rho : 0;
    h = std::min(h, 1e-2L * std::abs(rm - rf));
  }
  return std::max(h, 1e-4L);  // below that, long double rounding in f'' (~1e-19/h², times 6) nears kZero
}

OScene oracle_scene(const RawScene& r) {
  OScene s;
  s.W = r.weight.r();
  for (const RawContact& c : r.contacts) {
    OContact o;
    o.C = {c.x.r(), c.y.r()};
    Real len = std::sqrt(static_cast<Real>(c.nx * c.nx + c.ny * c.ny));
    o.n = {c.nx / len, c.ny / len};
    o.t = {o.n.y, -o.n.x};
    o.mu = c.mu.r();
    o.body = {c.body.shape, c.body.rho.r()};
    o.ground = {c.ground.shape, c.ground.rho.r()};
    s.c.push_back(o);
  }
  for (const RawForce& f : r.applied) {
    s.f.push_back({{f.fx.r(), f.fy.r()}, {f.px.r(), f.py.r()}, f.at_cg});
  }
  return s;
}

struct Pose {
  Real a = 0, b = 0, th = 0;
};
Pose operator+(Pose p, Pose q) { return {p.a + q.a, p.b + q.b, p.th + q.th}; }
Pose operator*(Real s, Pose p) { return {s * p.a, s * p.b, s * p.th}; }
V2 rot(Real th, V2 X) { return {std::cos(th) * X.x - std::sin(th) * X.y, std::sin(th) * X.x + std::cos(th) * X.y}; }
V2 body_point(const Pose& q, V2 X) { return rot(q.th, X) + V2{q.a, q.b}; }

// exact signed gap of the osculating curves (statics.md Appendix A), > 0 separated
Real gap(const OContact& c, const Pose& q) {
  if (c.ground.shape == Shape::Line) {
    const Real rm = c.body.shape == Shape::Arc ? c.body.rho : 0;  // a corner is an arc of radius 0
    return dot(body_point(q, c.C + rm * c.n) - c.C, c.n) - rm;
  }
  const Real rf = c.ground.shape == Shape::Arc ? c.ground.rho : 0;
  const V2 F0 = c.C + rf * c.n;
  if (c.body.shape == Shape::Line) {
    return dot(body_point(q, c.C) - F0, rot(q.th, c.n)) + rf;
  }
  const Real rm = c.body.shape == Shape::Arc ? c.body.rho : 0;
  const V2 M = body_point(q, c.C + rm * c.n);
  const Real s = rm - rf > 0 ? 1 : -1;
  return s * (norm(M - F0) - std::abs(rm - rf));
}

V2 load_cg(const OScene& s) {
  V2 L{0, -s.W};
  for (const OForce& f : s.f) {
    if (f.at_cg) L = L + f.F;
  }
  return L;
}

// V(q) − V(0) for the CG G, divided by W
Real dV(const OScene& s, V2 G, const Pose& q) {
  const V2 L = load_cg(s);
  Real v = -dot(L, body_point(q, G) - G);
  for (const OForce& f : s.f) {
    if (!f.at_cg) v -= dot(f.F, body_point(q, f.P) - f.P);
  }
  return v / s.W;
}

// pure rolling without slip on contact c by arc length σ (a corner on either side: rotation by σ about C)
Pose rolling_pose(const OContact& c, Real sigma) {
  if (c.body.shape == Shape::Corner || c.ground.shape == Shape::Corner) {
    V2 d = c.C - rot(sigma, c.C);
    return {d.x, d.y, sigma};
  }
  auto curve_point = [&](Real kappa, Real s) {
    if (kappa == 0) return c.C + s * c.t;
    return c.C + (std::sin(kappa * s) / kappa) * c.t + ((1 - std::cos(kappa * s)) / kappa) * c.n;
  };
  const Real km = c.body.shape == Shape::Arc ? 1 / c.body.rho : 0;
  const Real kf = c.ground.shape == Shape::Arc ? 1 / c.ground.rho : 0;
  const Real th = (kf - km) * sigma;
  V2 B = curve_point(km, sigma), P = curve_point(kf, sigma);
  V2 d = P - rot(th, B);
  return {d.x, d.y, th};
}

// ---------------------------------------------------------------------------------------------------------
// derivatives along a curve t ↦ q(t), Richardson-extrapolated central differences
struct Series {
  Real d1, d2;  // f'(0), f''(0)
};
Series series(const std::function<Real(Real)>& f, Real h) {
  const Real f0 = f(0), fp = f(h), fm = f(-h), fp2 = f(h / 2), fm2 = f(-h / 2);
  const Real a1 = (fp - fm) / (2 * h), b1 = (fp2 - fm2) / h;
  const Real a2 = (fp - 2 * f0 + fm) / (h * h), b2 = (fp2 - 2 * f0 + fm2) / (h * h / 4);
  return {(4 * b1 - a1) / 3, (4 * b2 - a2) / 3};
}

enum class Sign { Neg, Zero, Pos, Band };
Sign sign_of(Real x) {
  if (std::abs(x) <= kZero) return Sign::Zero;
  if (std::abs(x) < kBand) return Sign::Band;
  return x > 0 ? Sign::Pos : Sign::Neg;
}

enum class Outcome { Raises, Neutral, Zero, Lowers, Band };

// ---------------------------------------------------------------------------------------------------------
// frictionless families: the manifold g_P(q) = 0
struct Family {
  std::vector<std::size_t> P;
  std::vector<std::array<Real, 3>> rows;  // orthonormal basis of the row space of ∂g_P/∂q at 0
  std::vector<std::array<Real, 3>> null;  // orthonormal basis of its complement (admissible velocities)
  bool ok = true;                         // false: a singular value in the band
};

std::array<Real, 3> grad_gap(const OContact& c) {
  std::array<Real, 3> g{};
  const Real h = 1e-6L;
  for (int k = 0; k < 3; ++k) {
    Pose dp;
    (k == 0 ? dp.a : k == 1 ? dp.b : dp.th) = h;
    g[static_cast<std::size_t>(k)] = (gap(c, dp) - gap(c, (-1) * dp)) / (2 * h);
  }
  return g;
}

Real dot3(const std::array<Real, 3>& a, const std::array<Real, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Family make_family(const OScene& s, const std::vector<std::size_t>& P) {
  Family F;
  F.P = P;
  auto orth = [](std::vector<std::array<Real, 3>>& basis, std::array<Real, 3> v, bool& ok) {
    for (const auto& b : basis) {
      Real d = dot3(v, b);
      for (int k = 0; k < 3; ++k) v[static_cast<std::size_t>(k)] -= d * b[static_cast<std::size_t>(k)];
    }
    Real nn = std::sqrt(dot3(v, v));
    if (nn > 1e-5L) {
      for (auto& x : v) x /= nn;
      basis.push_back(v);
    } else if (nn > 1e-9L) {
      ok = false;
    }
  };
  for (std::size_t i : P) {
    auto g = grad_gap(s.c[i]);
    Real nn = std::sqrt(dot3(g, g));
    for (auto& x : g) x /= nn;
    orth(F.rows, g, F.ok);
  }
  std::vector<std::array<Real, 3>> all = F.rows;
  for (int k = 0; k < 3; ++k) {
    std::array<Real, 3> e{};
    e[static_cast<std::size_t>(k)] = 1;
    std::size_t before = all.size();
    bool dummy = true;
    orth(all, e, dummy);
    if (all.size() > before) F.null.push_back(all.back());
  }
  return F;
}

Pose to_pose(const std::array<Real, 3>& v) { return {v[0], v[1], v[2]}; }

// q(t) on the manifold: t u + Σ y_r rows_r with g_P(q) = 0 (Gauss–Newton); nullopt when it does not converge
std::optional<Pose> project(const OScene& s, const Family& F, const std::array<Real, 3>& u, Real t) {
  const std::size_t m = F.P.size(), r = F.rows.size();
  std::vector<Real> y(r, 0);
  auto pose_of = [&](const std::vector<Real>& yy) {
    Pose q = t * to_pose(u);
    for (std::size_t k = 0; k < r; ++k) q = q + yy[k] * to_pose(F.rows[k]);
    return q;
  };
  for (int it = 0; it < 40; ++it) {
    Pose q = pose_of(y);
    std::vector<Real> g(m);
    Real res = 0;
    for (std::size_t i = 0; i < m; ++i) {
      g[i] = gap(s.c[F.P[i]], q);
      res = std::max(res, std::abs(g[i]));
    }
    if (res < 1e-17L) return q;
    // A = ∂g/∂y (m × r), normal equations (r ≤ 3)
    std::vector<std::vector<Real>> A(m, std::vector<Real>(r));
    const Real h = 1e-7L;
    for (std::size_t k = 0; k < r; ++k) {
      std::vector<Real> yp = y, ym = y;
      yp[k] += h;
      ym[k] -= h;
      Pose qp = pose_of(yp), qm = pose_of(ym);
      for (std::size_t i = 0; i < m; ++i) A[i][k] = (gap(s.c[F.P[i]], qp) - gap(s.c[F.P[i]], qm)) / (2 * h);
    }
    std::vector<std::vector<Real>> N(r, std::vector<Real>(r + 1, 0));
    for (std::size_t a = 0; a < r; ++a) {
      for (std::size_t b = 0; b < r; ++b) {
        for (std::size_t i = 0; i < m; ++i) N[a][b] += A[i][a] * A[i][b];
      }
      for (std::size_t i = 0; i < m; ++i) N[a][r] += A[i][a] * g[i];
    }
    // Gaussian elimination with partial pivoting
    for (std::size_t c = 0; c < r; ++c) {
      std::size_t p = c;
      for (std::size_t k = c + 1; k < r; ++k) {
        if (std::abs(N[k][c]) > std::abs(N[p][c])) p = k;
      }
      std::swap(N[c], N[p]);
      if (std::abs(N[c][c]) < 1e-30L) return std::nullopt;
      for (std::size_t k = 0; k < r; ++k) {
        if (k == c) continue;
        Real f = N[k][c] / N[c][c];
        for (std::size_t j = c; j <= r; ++j) N[k][j] -= f * N[c][j];
      }
    }
    for (std::size_t k = 0; k < r; ++k) y[k] -= N[k][r] / N[k][k];
  }
  Pose q = pose_of(y);
  for (std::size_t i : F.P) {
    if (std::abs(gap(s.c[i], q)) > 1e-15L) return std::nullopt;
  }
  return q;
}

// ---------------------------------------------------------------------------------------------------------
// a 1-D motion t ↦ q(t) (both senses) and its outcome; P = contacts persisting by construction
struct Motion {
  std::function<std::optional<Pose>(Real)> q;
  std::vector<std::size_t> P;
};

bool in(const std::vector<std::size_t>& v, std::size_t i) { return std::find(v.begin(), v.end(), i) != v.end(); }

// a motion with zero first and second order: a symmetry (neutral) when it is a translation that leaves V
// constant for finite t and keeps every contact (it maps the scene to itself: sliding along horizontal
// straight frictionless ground); otherwise `critical` (the spec's "not a symmetry": V changes at finite t,
// or a contact separates, or the motion rotates the body, e.g. a disc rolling with its CG at the centre or
// a CG on the trammel's straight-line circle exactly at J_g)
Outcome zero_order_motion(const OScene& s, V2 G, const Motion& m, Real sense) {
  bool constant = true, translation = true, keeps_contacts = true;
  for (Real t : {0.02L, 0.1L}) {
    auto q = m.q(sense * t);
    if (!q) return Outcome::Band;
    constant = constant && std::abs(dV(s, G, *q)) <= 1e-13L;
    translation = translation && std::abs(q->th) <= 1e-10L;
    for (const OContact& c : s.c) keeps_contacts = keeps_contacts && std::abs(gap(c, *q)) <= 1e-13L;
  }
  if (!(constant && keeps_contacts && translation)) return Outcome::Zero;
  // the spec names sliding along straight ground; a translation that keeps a straight body edge on a curved
  // ground (V and every contact exactly unchanged) is not named either way: in the band
  for (const OContact& c : s.c) {
    if (c.ground.shape != Shape::Line) return Outcome::Band;
  }
  return Outcome::Neutral;
}

Outcome analyse_1d(const OScene& s, V2 G, const Motion& m) {
  auto f_of = [&](const std::function<Real(const Pose&)>& f) {
    return [&, f](Real t) {
      auto q = m.q(t);
      return q ? f(*q) : std::numeric_limits<Real>::quiet_NaN();
    };
  };
  Series V = series(f_of([&](const Pose& q) { return dV(s, G, q); }), s.step);
  if (std::isnan(V.d1) || std::isnan(V.d2)) return Outcome::Band;
  std::vector<Series> g(s.c.size());
  for (std::size_t k = 0; k < s.c.size(); ++k) {
    if (!in(m.P, k)) g[k] = series(f_of([&, k](const Pose& q) { return gap(s.c[k], q); }), s.step);
  }
  Outcome worst = Outcome::Raises;
  auto combine = [&](Outcome o) {
    auto rank = [](Outcome x) {
      switch (x) {
        case Outcome::Raises: return 0;
        case Outcome::Neutral: return 1;
        case Outcome::Zero: return 2;
        case Outcome::Band: return 3;
        case Outcome::Lowers: return 4;
      }
      return 0;
    };
    if (rank(o) > rank(worst)) worst = o;
  };
  for (Real sense : {1.0L, -1.0L}) {
    bool admissible = true, band = false;
    for (std::size_t k = 0; k < s.c.size() && admissible; ++k) {
      if (in(m.P, k)) continue;
      Sign s1 = sign_of(sense * g[k].d1);
      if (s1 == Sign::Pos) continue;
      if (s1 == Sign::Neg) { admissible = false; break; }
      if (s1 == Sign::Band) { band = true; continue; }
      Sign s2 = sign_of(g[k].d2);
      if (s2 == Sign::Pos) continue;
      if (s2 == Sign::Neg) { admissible = false; break; }
      if (s2 == Sign::Band) { band = true; continue; }
      if (s.c[k].frictional()) {
        // a persisting frictional contact must roll: the body point at C_k must not slip
        const OContact& ck = s.c[k];
        Series slip = series(f_of([&ck](const Pose& q) { return dot(body_point(q, ck.C) - ck.C, ck.t); }), s.step);
        Sign sl = sign_of(slip.d1);
        if (sl == Sign::Band) { band = true; continue; }
        if (sl != Sign::Zero) { admissible = false; break; }
      }
    }
    if (!admissible) continue;
    Outcome o;
    Sign v1 = sign_of(sense * V.d1);
    if (v1 == Sign::Pos) o = Outcome::Raises;
    else if (v1 == Sign::Neg) o = Outcome::Lowers;
    else if (v1 == Sign::Band) o = Outcome::Band;
    else {
      Sign v2 = sign_of(V.d2);
      if (v2 == Sign::Pos) o = Outcome::Raises;
      else if (v2 == Sign::Neg) o = Outcome::Lowers;
      else if (v2 == Sign::Band) o = Outcome::Band;
      else o = zero_order_motion(s, G, m, sense);
    }
    if (band && o != Outcome::Lowers) o = Outcome::Band;
    if (band && o == Outcome::Lowers) o = Outcome::Band;  // admissibility itself undecided
    combine(o);
  }
  return worst;
}

// 2-D family (one frictionless contact): directions u(φ) = cos φ u1 + sin φ u2
// min over δw ∈ R² of  v0 + b·δw  subject to  c_k + a_k·δw ≥ m_k  (GLPK). nullopt: infeasible;
// −∞: unbounded below.
std::optional<Real> lp2(const std::array<Real, 2>& b, const std::vector<std::array<Real, 2>>& a,
                        const std::vector<Real>& c, const std::vector<Real>& m, Real v0) {
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  glp_add_cols(lp, 2);
  for (int j = 1; j <= 2; ++j) {
    glp_set_col_bnds(lp, j, GLP_FR, 0.0, 0.0);
    glp_set_obj_coef(lp, j, double(b[static_cast<std::size_t>(j - 1)]));
  }
  const int rows = static_cast<int>(a.size());
  glp_add_rows(lp, rows);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int r = 1; r <= rows; ++r) {
    const std::size_t k = static_cast<std::size_t>(r - 1);
    glp_set_row_bnds(lp, r, GLP_LO, double(m[k] - c[k]), 0.0);
    for (int j = 1; j <= 2; ++j) {
      ia.push_back(r);
      ja.push_back(j);
      ar.push_back(double(a[k][static_cast<std::size_t>(j - 1)]));
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  std::optional<Real> out;
  if (glp_simplex(lp, &parm) == 0) {
    const int st = glp_get_status(lp);
    if (st == GLP_OPT) out = v0 + static_cast<Real>(glp_get_obj_val(lp));
    else if (st == GLP_UNBND) out = -std::numeric_limits<Real>::infinity();
  }
  glp_delete_prob(lp);
  return out;
}

// 2-D family (one frictionless contact P = {i}): directions u(φ) = cos φ u1 + sin φ u2 of the null space.
// The first-order form b·u and, where b = 0, the second-order form Q(u) are minimised over the closed cone of
// directions that no other contact penetrates at first order (cone ends and stationary directions). On a
// cone end, contacts K persist at first order; there the curve's second-order term δw ∈ R² (which keeps P) is
// free, and a small LP decides: min V'' = V''_0 + b·δw subject to g''_k + a_k·δw ≥ 0 for k ∈ K (> 0 for a
// frictional k, which would otherwise persist while slipping).
Outcome analyse_2d(const OScene& s, V2 G, const Family& F) {
  const auto& u1 = F.null[0];
  const auto& u2 = F.null[1];
  auto dir = [&](Real phi) {
    std::array<Real, 3> u{};
    for (std::size_t k = 0; k < 3; ++k) u[k] = std::cos(phi) * u1[k] + std::sin(phi) * u2[k];
    return u;
  };
  auto motion = [&](Real phi) {
    auto u = dir(phi);
    return Motion{[&s, &F, u](Real t) { return project(s, F, u, t); }, F.P};
  };
  auto along = [&](Real phi, const std::function<Real(const Pose&)>& f) {
    Motion m = motion(phi);
    return series([m, f](Real t) {
      auto q = m.q(t);
      return q ? f(*q) : std::numeric_limits<Real>::quiet_NaN();
    }, s.step);
  };
  const Real pi = std::acos(-1.0L);
  auto Vf = [&](const Pose& q) { return dV(s, G, q); };
  Series V0 = along(0, Vf), V90 = along(pi / 2, Vf), V45 = along(pi / 4, Vf);
  if (std::isnan(V0.d2) || std::isnan(V90.d2) || std::isnan(V45.d2)) return Outcome::Band;
  const std::array<Real, 2> b{V0.d1, V90.d1};
  // quadratic form Q(u) = A c² + 2 B c s + C s² from three directions (used where b = 0)
  const Real A = V0.d2, C = V90.d2, B = V45.d2 - (A + C) / 2;
  // other contacts: first-order gap rate a_k · (cos φ, sin φ) ≥ 0
  std::vector<std::size_t> others;
  std::vector<std::array<Real, 2>> a;
  for (std::size_t k = 0; k < s.c.size(); ++k) {
    if (in(F.P, k)) continue;
    auto gk = [&, k](const Pose& q) { return gap(s.c[k], q); };
    Real ax = along(0, gk).d1, ay = along(pi / 2, gk).d1;
    if (std::hypot(ax, ay) < kBand) return Outcome::Band;  // k not moved at first order by the family
    others.push_back(k);
    a.push_back({ax, ay});
  }
  auto rate = [&](std::size_t j, Real phi) {
    return (a[j][0] * std::cos(phi) + a[j][1] * std::sin(phi)) / std::hypot(a[j][0], a[j][1]);
  };
  auto admissible = [&](Real phi) {
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (rate(j, phi) < -1e-12L) return false;
    }
    return true;
  };
  const Sign bs = sign_of(std::hypot(b[0], b[1]));
  if (bs == Sign::Band) return Outcome::Band;
  const bool first = bs == Sign::Pos;
  auto value = [&](Real phi) {
    const Real c = std::cos(phi), sn = std::sin(phi);
    return first ? b[0] * c + b[1] * sn : A * c * c + 2 * B * c * sn + C * sn * sn;
  };
  std::vector<Real> cand;
  for (std::size_t j = 0; j < a.size(); ++j) {
    const Real phi = std::atan2(a[j][1], a[j][0]);
    cand.push_back(phi + pi / 2);
    cand.push_back(phi - pi / 2);
  }
  if (first) {
    cand.push_back(std::atan2(-b[1], -b[0]));
  } else {
    const Real theta = 0.5L * std::atan2(2 * B, A - C);  // eigen-directions θ + k π/2
    for (int k = 0; k < 4; ++k) cand.push_back(theta + k * pi / 2);
  }
  Outcome worst = Outcome::Raises;
  auto note = [&](Outcome o) {
    auto rank = [](Outcome x) {
      return x == Outcome::Raises ? 0 : x == Outcome::Neutral ? 1 : x == Outcome::Zero ? 2 : x == Outcome::Band ? 3 : 4;
    };
    if (rank(o) > rank(worst)) worst = o;
  };
  for (Real phi : cand) {
    if (!admissible(phi)) continue;
    std::vector<std::size_t> K;
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (std::abs(rate(j, phi)) <= 1e-9L) K.push_back(j);
    }
    const Sign vs = sign_of(value(phi));
    if (vs == Sign::Pos) continue;
    if (vs == Sign::Band) { note(Outcome::Band); continue; }
    if (K.empty()) {
      if (vs == Sign::Neg) { note(Outcome::Lowers); continue; }
      // zero second order in an interior direction: symmetry or critical
      note(zero_order_motion(s, G, motion(phi), 1));
      continue;
    }
    // a cone end: an admissible interior neighbour with a negative value lowers V
    bool lowered = false;
    for (Real eps : {1e-6L, -1e-6L}) {
      bool inside = true;
      for (std::size_t j : K) inside = inside && rate(j, phi + eps) > 0;
      if (inside && admissible(phi + eps) && value(phi + eps) < -kBand) lowered = true;
    }
    if (lowered && vs == Sign::Neg) { note(Outcome::Lowers); continue; }
    // the second-order LP along the cone end
    std::vector<std::array<Real, 2>> aK;
    std::vector<Real> cK, mK;
    for (std::size_t j : K) {
      const std::size_t k = others[j];
      auto gk = [&, k](const Pose& q) { return gap(s.c[k], q); };
      Series gs = along(phi, gk);
      if (std::isnan(gs.d2)) { note(Outcome::Band); continue; }
      aK.push_back(a[j]);
      cK.push_back(gs.d2);
      mK.push_back(s.c[k].frictional() ? kBand : 0);
    }
    if (aK.size() != K.size()) continue;
    const Series vphi = along(phi, Vf);
    if (vs == Sign::Neg) {
      // first-order decrease: admissible iff the second-order gaps can be made nonnegative
      if (lp2({0, 0}, aK, cK, mK, 0)) note(Outcome::Lowers);
      continue;
    }
    std::optional<Real> v2 = lp2(first ? b : std::array<Real, 2>{0, 0}, aK, cK, mK, vphi.d2);
    if (!v2) continue;  // no admissible curve along this end
    const Sign s2 = *v2 == -std::numeric_limits<Real>::infinity() ? Sign::Neg : sign_of(*v2);
    if (s2 == Sign::Neg) note(Outcome::Lowers);
    else if (s2 == Sign::Zero) {
      // zero second order along the end: with only frictionless contacts in K this is the motion of the larger
      // family P ∪ K (analysed there, where a symmetry is told apart); with a frictional one, which must
      // separate here, it is not a symmetry
      bool frictional = false;
      for (std::size_t j : K) frictional = frictional || s.c[others[j]].frictional();
      if (frictional) note(Outcome::Zero);
    }
    else if (s2 == Sign::Band) note(Outcome::Band);
  }
  return worst;
}

// ---------------------------------------------------------------------------------------------------------
enum class Verdict { None, Stable, Unstable, Critical, Skip };

std::string name(Verdict v) {
  switch (v) {
    case Verdict::None: return "none";
    case Verdict::Stable: return "stable";
    case Verdict::Unstable: return "unstable";
    case Verdict::Critical: return "critical";
    case Verdict::Skip: return "skip";
  }
  return "?";
}

// per-CG equilibrium: 1 in equilibrium with unsaturated forces, 2 clearly only with friction on a cone edge
// (balanced with the cones, clearly not with the cones shrunk by 1e-5), 0 not, −1 in the band
int equilibrium(const OScene& s, V2 G) {
  auto edges = [&](Real shrink) {
    std::vector<poise::test::LpEdge> e;
    for (const OContact& c : s.c) {
      auto add = [&](V2 d) { e.push_back({double(d.x), double(d.y), double(crs(c.C, d))}); };
      if (c.frictional()) {
        const Real mu = c.mu * shrink;
        add(c.n + mu * c.t);
        add(c.n - mu * c.t);
      } else {
        add(c.n);
      }
    }
    return e;
  };
  V2 L = load_cg(s), Ff{0, 0};
  Real mF = 0;
  for (const OForce& f : s.f) {
    if (!f.at_cg) {
      Ff = Ff + f.F;
      mF += crs(f.P, f.F);
    }
  }
  V2 R = Real(-1) * (L + Ff);
  const double target = double(crs(L, G) - mF);
  const double res = poise::test::lp_moment_residual(edges(1), double(R.x), double(R.y), target);
  if (res == -2.0) return -1;
  if (res == -1.0 || res > 1e-6 * s.W) return 0;
  if (res > 1e-9 * s.W) return -1;
  const double res_shrunk = poise::test::lp_moment_residual(edges(1 - 1e-5L), double(R.x), double(R.y), target);
  if (res_shrunk >= 0.0 && res_shrunk <= 1e-9 * s.W) return 1;
  if (res <= 1e-12 * s.W && (res_shrunk == -1.0 || res_shrunk > 1e-8 * s.W)) return 2;
  return -1;  // needs (almost) saturated friction: in the band
}

Verdict oracle(const OScene& scene, V2 G, std::string* why = nullptr) {
  OScene s = scene;
  s.step = fd_step(s);
  int eq = equilibrium(s, G);
  if (eq == 0) return Verdict::None;
  if (eq < 0) {
    if (why) *why = "band: equilibrium";
    return Verdict::Skip;
  }
  // an equilibrium only with friction on a cone edge is at most critical (scene-format.md)
  const bool saturated = eq == 2;
  std::vector<Outcome> outs;
  std::vector<std::string> names;
  const std::size_t n = s.c.size();
  // (i) rolling on one frictional contact
  for (std::size_t i = 0; i < n; ++i) {
    if (!s.c[i].frictional()) continue;
    const OContact& c = s.c[i];
    outs.push_back(analyse_1d(s, G, Motion{[&c](Real t) { return std::optional<Pose>(rolling_pose(c, t)); }, {i}}));
    names.push_back("rolling on c" + std::to_string(i + 1));
  }
  // (ii) frictionless contacts kept by solving g_P = 0 (every nonempty set of frictionless contacts)
  std::vector<std::size_t> frictionless_ids;
  for (std::size_t i = 0; i < n; ++i) {
    if (!s.c[i].frictional()) frictionless_ids.push_back(i);
  }
  REQUIRE(frictionless_ids.size() <= 12);
  for (unsigned mask = 1; mask < (1u << frictionless_ids.size()); ++mask) {
    std::vector<std::size_t> P;
    for (std::size_t b = 0; b < frictionless_ids.size(); ++b) {
      if (mask & (1u << b)) P.push_back(frictionless_ids[b]);
    }
    Family F = make_family(s, P);
    if (!F.ok) {
      if (why) *why = "band: motion";
      return Verdict::Skip;
    }
    if (F.null.size() == 1) {
      auto u = F.null[0];
      outs.push_back(analyse_1d(s, G, Motion{[&s, F, u](Real t) { return project(s, F, u, t); }, P}));
    } else if (F.null.size() == 2) {
      outs.push_back(analyse_2d(s, G, F));
    } else {
      continue;
    }
    std::string nm = "frictionless family keeping";
    for (std::size_t i : P) nm += " c" + std::to_string(i + 1);
    names.push_back(nm);
  }
  bool band = false, zero = false;
  for (std::size_t k = 0; k < outs.size(); ++k) {
    const Outcome o = outs[k];
    if (o == Outcome::Lowers) {
      if (why) *why = names[k] + " lowers V";
      return Verdict::Unstable;
    }
    band = band || o == Outcome::Band;
    zero = zero || o == Outcome::Zero;
    if (why && o == Outcome::Zero) *why = names[k] + " leaves V unchanged to second order";
  }
  if (band) {
    if (why) *why = "band: motion";
    return Verdict::Skip;
  }
  if (saturated) {
    if (why) *why = "friction on a cone edge: at most critical";
    return Verdict::Critical;
  }
  return zero ? Verdict::Critical : Verdict::Stable;
}

Verdict library_verdict(st::Stability s) {
  switch (s) {
    case st::Stability::Stable: return Verdict::Stable;
    case st::Stability::Unstable: return Verdict::Unstable;
    case st::Stability::Critical: return Verdict::Critical;
    case st::Stability::None: return Verdict::None;
  }
  return Verdict::Skip;
}

// ---------------------------------------------------------------------------------------------------------
// random scenes: 1–3 contacts, Pythagorean normals (rational unit directions), corners/lines/arcs on either
// side, with and without friction, sometimes an applied force
class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}
  long uni(long lo, long hi) { return std::uniform_int_distribution<long>(lo, hi)(rng_); }
  bool chance(int percent) { return uni(0, 99) < percent; }
  Rat rat(long lo, long hi, long max_den) {
    long q = uni(1, max_den);
    return {uni(lo * q, hi * q), q};
  }
  // direction leaning to `side` (−1 left, +1 right, 0 either)
  std::pair<long, long> normal(int side) {
    static const long dirs[][2] = {{0, 1}, {3, 4}, {4, 3}, {5, 12}, {12, 5}, {8, 15}, {7, 24}, {1, 0}, {20, 21}};
    const auto& d = dirs[uni(0, 8)];
    long sx = side == 0 ? (chance(50) ? 1 : -1) : side;
    long scale = uni(1, 3);
    long nx = sx * d[0] * scale, ny = d[1] * scale;
    if (chance(4)) ny = -ny;  // a ceiling-like contact
    return {nx, ny};
  }
  RawCurve curve(bool body) {
    static const long radii[][2] = {{1, 2}, {1, 1}, {3, 2}, {2, 1}, {3, 1}, {5, 1}};
    const auto& r = radii[uni(0, 5)];
    int pick = static_cast<int>(uni(0, 99));
    RawCurve c;
    if (body) {
      if (pick < 35) c.shape = Shape::Corner;
      else if (pick < 50) c.shape = Shape::Line;
      else c = {Shape::Arc, {pick < 85 ? r[0] : -r[0], r[1]}};  // convex +r, concave −r
    } else {
      if (pick < 40) c.shape = Shape::Line;
      else if (pick < 55) c.shape = Shape::Corner;
      else c = {Shape::Arc, {pick < 80 ? -r[0] : r[0], r[1]}};  // convex −r, concave +r
    }
    return c;
  }
  static bool valid(const RawCurve& b, const RawCurve& g) {
    // k_m > k_f with corner = +∞ on the body, −∞ on the ground; no corner on corner, no line on line
    if (b.shape == Shape::Corner && g.shape == Shape::Corner) return false;
    if (b.shape == Shape::Line && g.shape == Shape::Line) return false;
    if (b.shape == Shape::Corner || g.shape == Shape::Corner) return true;
    const Real km = b.shape == Shape::Arc ? 1 / b.rho.r() : 0;
    const Real kf = g.shape == Shape::Arc ? 1 / g.rho.r() : 0;
    return km - kf > 1e-9L;
  }
  // 4–32 corners of flat or uneven soles on straight ground: collinear corners, parallel normals, several
  // contacts on one normal line, mixed friction (at most 3 frictionless), sometimes an applied force
  RawScene many_scene() {
    RawScene s;
    s.weight = Rat{1, 1};
    const long k = uni(4, 32);
    const int style = static_cast<int>(uni(0, 3));  // 0 collinear flat soles, 1 uneven, 2 one normal line, 3 mixed
    long frictionless = 0;
    for (long i = 0; i < k; ++i) {
      RawContact c;
      if (style == 2 && i > 0 && chance(50)) {
        c = s.contacts[0];  // on the normal line of contact 1, higher up
        const long t = uni(1, 4);
        c.x = Rat{c.x.p * 4 + t * c.nx * c.x.q, 4 * c.x.q};
        c.y = Rat{c.y.p * 4 + t * c.ny * c.y.q, 4 * c.y.q};
      } else {
        c.x = rat(-2, 2, 4);
        c.y = style == 0 ? Rat{0, 1} : rat(-1, 1, 8);
        auto [nx, ny] = style == 0 ? std::pair<long, long>{0, 1} : normal(0);
        if (ny < 0) ny = -ny;
        c.nx = nx;
        c.ny = ny;
      }
      c.mu = Rat{1, 2};
      if (style == 3 && frictionless < 3 && chance(20)) {
        c.mu = Rat{0, 1};
        ++frictionless;
      } else if (style == 3) {
        c.mu = Rat{uni(1, 12), 10};
      }
      c.body.shape = Shape::Corner;
      c.ground.shape = Shape::Line;
      s.contacts.push_back(c);
    }
    if (chance(15)) {
      RawForce f;
      f.fx = Rat{uni(-20, 20), 100};
      f.fy = Rat{uni(-20, 20), 100};
      f.px = rat(-1, 1, 4);
      f.py = rat(0, 1, 4);
      f.at_cg = chance(40);
      s.applied.push_back(f);
    }
    return s;
  }

  RawScene scene() {
    RawScene s;
    s.weight = chance(50) ? Rat{1, 1} : Rat{981, 100};
    const long k = uni(1, 3);
    for (long i = 0; i < k; ++i) {
      RawContact c;
      c.x = i == 0 ? rat(-1, 1, 2) : rat(-2, 3, 4);
      c.y = rat(-1, 1, 4);
      int side = k == 1 ? 0 : (i == 0 ? 1 : (i == 1 ? -1 : 0));
      auto [nx, ny] = (k == 1 && chance(50)) ? std::pair<long, long>{0, uni(1, 3)} : normal(side);
      c.nx = nx;
      c.ny = ny;
      c.mu = chance(50) ? Rat{0, 1} : Rat{uni(1, 12), 10};
      do {
        c.body = curve(true);
        c.ground = curve(false);
      } while (!valid(c.body, c.ground));
      s.contacts.push_back(c);
    }
    if (chance(12)) {
      RawForce f;
      f.fx = Rat{uni(-20, 20) * s.weight.p, 100 * s.weight.q};
      f.fy = Rat{uni(-20, 20) * s.weight.p, 100 * s.weight.q};
      f.px = rat(-1, 1, 4);
      f.py = rat(0, 1, 4);
      f.at_cg = chance(40);
      s.applied.push_back(f);
    }
    return s;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace

// The oracle itself, on the theory's cases with known answers (statics.md §5, labels R/L there: rolling
// series and exact Lagrangian Hessians): if it missed a lowering motion family, these would fail.
namespace {
RawContact contact(Rat x, Rat y, long nx, long ny, Rat mu, RawCurve body, RawCurve ground) {
  RawContact c;
  c.x = x;
  c.y = y;
  c.nx = nx;
  c.ny = ny;
  c.mu = mu;
  c.body = body;
  c.ground = ground;
  return c;
}
RawCurve arc(long p, long q) { return {Shape::Arc, {p, q}}; }
const RawCurve kCorner{Shape::Corner, {0, 1}};
const RawCurve kLine{Shape::Line, {0, 1}};
Verdict oracle_at(const std::vector<RawContact>& cs, Real x, Real y) {
  RawScene r;
  r.contacts = cs;
  return oracle(oracle_scene(r), V2{x, y});
}
}  // namespace

TEST_CASE("oracle: theory section 5 cases", "[tools][oracle]") {
  const Rat z{0, 1}, mu1{1, 1};
  // T1 hemisphere R = 1 on a floor: stable at h = 5/8 (friction, and frictionless modulo neutral sliding);
  // the boundary is the centre h = 1
  CHECK(oracle_at({contact(z, z, 0, 1, mu1, arc(1, 1), kLine)}, 0, 0.625L) == Verdict::Stable);
  CHECK(oracle_at({contact(z, z, 0, 1, z, arc(1, 1), kLine)}, 0, 0.625L) == Verdict::Stable);
  CHECK(oracle_at({contact(z, z, 0, 1, z, arc(1, 1), kLine)}, 0, 1.1L) == Verdict::Unstable);
  CHECK(oracle_at({contact(z, z, 0, 1, mu1, arc(1, 1), kLine)}, 0, 1.0L) == Verdict::Critical);  // CG at the centre
  CHECK(oracle_at({contact(z, z, 0, 1, mu1, arc(1, 1), arc(-2, 1))}, 0, 2.0L / 3) == Verdict::Critical);  // T2 J_g
  // T2 rocking stone (ρ_m = 1 on ρ_f = −2): friction J_g at 2/3; frictionless unstable for every h
  CHECK(oracle_at({contact(z, z, 0, 1, mu1, arc(1, 1), arc(-2, 1))}, 0, 0.5L) == Verdict::Stable);
  CHECK(oracle_at({contact(z, z, 0, 1, mu1, arc(1, 1), arc(-2, 1))}, 0, 0.75L) == Verdict::Unstable);
  CHECK(oracle_at({contact(z, z, 0, 1, z, arc(1, 1), arc(-2, 1))}, 0, 0.5L) == Verdict::Unstable);
  // T3 tilted n = (−3, 4)/5, μ = 1: J_g at 8/15; μ = 1/2: no equilibrium
  CHECK(oracle_at({contact(z, z, -3, 4, mu1, arc(1, 1), arc(-2, 1))}, 0, 0.5L) == Verdict::Stable);
  CHECK(oracle_at({contact(z, z, -3, 4, mu1, arc(1, 1), arc(-2, 1))}, 0, 0.6L) == Verdict::Unstable);
  CHECK(oracle_at({contact(z, z, -3, 4, {1, 2}, arc(1, 1), arc(-2, 1))}, 0, 0.5L) == Verdict::None);
  // T4 disc in a bowl (ρ_m = 1, ρ_f = 3): frictionless stable iff h < 1; friction d = 3/2
  CHECK(oracle_at({contact(z, z, 0, 1, z, arc(1, 1), arc(3, 1))}, 0, 0.9L) == Verdict::Stable);
  CHECK(oracle_at({contact(z, z, 0, 1, z, arc(1, 1), arc(3, 1))}, 0, 1.1L) == Verdict::Unstable);
  CHECK(oracle_at({contact(z, z, 0, 1, mu1, arc(1, 1), arc(3, 1))}, 0, 1.2L) == Verdict::Stable);
  // T5 ring (ρ_m = −2) on a peg (ρ_f = −1/2): frictionless stable iff h < −2; friction d = 2/3
  CHECK(oracle_at({contact(z, z, 0, 1, z, arc(-2, 1), arc(-1, 2))}, 0, -2.5L) == Verdict::Stable);
  CHECK(oracle_at({contact(z, z, 0, 1, z, arc(-2, 1), arc(-1, 2))}, 0, 0.5L) == Verdict::Unstable);
  CHECK(oracle_at({contact(z, z, 0, 1, mu1, arc(-2, 1), arc(-1, 2))}, 0, 0.5L) == Verdict::Stable);
  // T6 wheel r = 1 on an incline n = (−7, 24)/25, μ = 1/2: J_g at 24/25
  CHECK(oracle_at({contact(z, z, -7, 24, {1, 2}, arc(1, 1), kLine)}, 0, 0.9L) == Verdict::Stable);
  CHECK(oracle_at({contact(z, z, -7, 24, {1, 2}, arc(1, 1), kLine)}, 0, 1.0L) == Verdict::Unstable);
  // T8 frictionless V-groove, rocker feet ρ_m = 5, 4 on flat walls: J_g = (3/2, 9/2)
  const std::vector<RawContact> t8{contact(z, z, 3, 4, z, arc(5, 1), kLine),
                                   contact({3, 1}, z, -3, 4, z, arc(4, 1), kLine)};
  CHECK(oracle_at(t8, 1.5L, 4.4L) == Verdict::Stable);
  CHECK(oracle_at(t8, 1.5L, 4.6L) == Verdict::Unstable);
  CHECK(oracle_at(t8, 1.6L, 4.0L) == Verdict::None);
  // exactly at J_g: zero second order (the CG even runs on a straight horizontal line of the trammel)
  CHECK(oracle_at(t8, 1.5L, 4.5L) == Verdict::Critical);
  // T9 same C, n; ρ_m1 = 1/2 in ρ_f1 = 5, ρ_m2 = 1 on ρ_f2 = −2: J_g = (3/2, −29/288)
  const std::vector<RawContact> t9{contact(z, z, 3, 4, z, arc(1, 2), arc(5, 1)),
                                   contact({3, 1}, z, -3, 4, z, arc(1, 1), arc(-2, 1))};
  CHECK(oracle_at(t9, 1.5L, -0.2L) == Verdict::Stable);
  CHECK(oracle_at(t9, 1.5L, 0.0L) == Verdict::Unstable);
  CHECK(oracle_at(t9, 1.5L, -29.0L / 288) == Verdict::Critical);  // at J_g, V changes at third order
  // T11 90° wedge (flat faces) on two pegs: J_g = (0, 3)
  const std::vector<RawContact> t11{contact({-1, 1}, z, 1, 1, z, kLine, kCorner),
                                    contact({1, 1}, z, -1, 1, z, kLine, kCorner)};
  CHECK(oracle_at(t11, 0, 2.9L) == Verdict::Stable);
  CHECK(oracle_at(t11, 0, 3.1L) == Verdict::Unstable);
  // T13 parallel vertical normals: stable iff x_G < 1, for every height
  const std::vector<RawContact> t13{contact(z, z, 0, 1, z, arc(1, 1), arc(4, 1)),
                                    contact({2, 1}, z, 0, 1, z, arc(1, 1), arc(-2, 1))};
  CHECK(oracle_at(t13, 0.5L, 0.7L) == Verdict::Stable);
  CHECK(oracle_at(t13, 1.5L, 0.7L) == Verdict::Unstable);
  // T16 stairs with μ = 2: first-order stable region (0, 1) inside the strip [−1/2, 3/2]
  const std::vector<RawContact> t16{contact(z, z, 0, 1, {2, 1}, kCorner, kLine),
                                    contact({1, 1}, {1, 1}, 0, 1, {2, 1}, kCorner, kLine)};
  CHECK(oracle_at(t16, 0.5L, 2.0L) == Verdict::Stable);
  CHECK(oracle_at(t16, -0.4L, 2.0L) == Verdict::Unstable);
  CHECK(oracle_at(t16, 1.4L, 2.0L) == Verdict::Unstable);
  CHECK(oracle_at(t16, 1.6L, 2.0L) == Verdict::None);
}

namespace {

struct OracleCounts {
  long agree = 0, skipped = 0, disagree = 0, threw = 0, skipped_equilibrium = 0, saturated = 0;
  long by_verdict[4] = {0, 0, 0, 0};
  long region_agree = 0, region_disagree = 0, certified_boxes = 0, certify_disagree = 0;
  std::map<std::string, long> by_reason;
};

// the oracle against stability_at (every CG), and against the stability region's verdict map and certify
// (scenes with `region_every`-th index and at most `region_max_k` contacts)
OracleCounts run_oracle(Gen& g, int n_scenes, bool many, int region_every, std::size_t region_max_k,
                        std::ostringstream& failures) {
  OracleCounts k;
  long& agree = k.agree;
  long& skipped = k.skipped;
  long& disagree = k.disagree;
  long& threw = k.threw;
  long& skipped_equilibrium = k.skipped_equilibrium;
  long* by_verdict = k.by_verdict;
  int n_fail_printed = 0;

  for (int sc = 0; sc < n_scenes; ++sc) {
    RawScene raw = many ? g.many_scene() : g.scene();
    st::Scene scene = lib_scene(raw);
    std::optional<st::SceneAnalysis> analysis;
    if (sc % region_every == 0 && scene.contacts.size() <= region_max_k) {
      analysis = st::analyse(scene);
    }
    OScene os = oracle_scene(raw);
    st::EquilibriumRegion region = st::equilibrium_region(scene);
    // CGs: on the equilibrium set's interesting lines (as a sampling aid), plus random ones
    const Vector2 L = region.L_W;
    const FT LL = L.squared_length();
    auto cg_at = [&](const FT& s, const FT& u) {
      return Point2(-s * L.y() / LL + u * L.x(), s * L.x() / LL + u * L.y());
    };
    std::vector<FT> s_values;
    if (region.s_lo) s_values.push_back(*region.s_lo);
    if (region.s_hi) s_values.push_back(*region.s_hi);
    if (region.s_lo && region.s_hi) s_values.push_back((*region.s_lo + *region.s_hi) / 2);
    for (const auto& c : scene.contacts) s_values.push_back(region.s_of(c.p_WC));
    for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
      for (std::size_t j = i + 1; j < scene.contacts.size(); ++j) {
        const auto &a = scene.contacts[i], &b = scene.contacts[j];
        FT d = poise::geom::cross(a.n_W, b.n_W);
        if (!CGAL::is_zero(d)) {
          Point2 O = a.p_WC + (poise::geom::cross(b.p_WC - a.p_WC, b.n_W) / d) * a.n_W;
          s_values.push_back(region.s_of(O));
        }
      }
    }
    s_values.push_back(FT(g.uni(-40, 40)) / FT(10) * CGAL::abs(L.y()));
    for (int t = 0; t < 3; ++t) {
      FT s = s_values[static_cast<std::size_t>(g.uni(0, static_cast<long>(s_values.size()) - 1))];
      FT u = FT(g.uni(-24, 12)) / FT(8) / CGAL::abs(L.y());  // heights about −1.5 … 3 above the origin
      Point2 G = cg_at(s, u);
      V2 Go{static_cast<Real>(CGAL::to_double(G.x())), static_cast<Real>(CGAL::to_double(G.y()))};
      std::string why;
      Verdict want = oracle(os, Go, &why);
      const bool saturated_why = why.rfind("friction on a cone edge", 0) == 0;
      ++k.by_reason[want == Verdict::Skip || saturated_why ? why
                                                           : (why.empty() ? name(want) : why.substr(0, why.find(" c")))];
      if (want == Verdict::Skip) {
        ++skipped;
        skipped_equilibrium += why == "band: equilibrium";
        continue;
      }
      Verdict got;
      std::string reason;
      try {
        st::StabilityVerdict v = st::stability_at(scene, G);
        got = library_verdict(v.stability);
        reason = v.reason;
      } catch (const std::exception& e) {
        ++threw;
        if (n_fail_printed++ < 5) failures << "scene " << sc << ": stability_at threw: " << e.what() << "\n";
        continue;
      }
      k.saturated += why == "friction on a cone edge: at most critical";
      if (analysis) {
        // the verdict map of the stability region, and certify on the degenerate box {G}
        const bool region_ok = library_verdict(analysis->classify(G)) == want;
        (region_ok ? k.region_agree : k.region_disagree)++;
        const st::Certificate cert = st::certify(scene, analysis->region, st::CgBox{G.x(), G.y(), G.x(), G.y()});
        k.certified_boxes += cert.certified;
        k.certify_disagree += cert.certified != (want == Verdict::Stable);
        if (!region_ok && n_fail_printed++ < 25) {
          failures << "scene " << sc << ": region verdict map disagrees with the oracle (" << name(want) << ")\n";
        }
      }
      if (got == want) {
        ++agree;
        ++by_verdict[static_cast<int>(want)];
      } else {
        ++disagree;
        if (n_fail_printed++ < 25) {
          failures << "scene " << sc << " CG (" << poise::geom::to_rational_string(G.x()) << ", "
                   << poise::geom::to_rational_string(G.y()) << "): library " << name(got) << " (" << reason
                   << "), oracle " << name(want) << " (" << why << "); contacts:";
          for (const auto& c : raw.contacts) {
            failures << " [C=(" << c.x.p << "/" << c.x.q << "," << c.y.p << "/" << c.y.q << ") n=(" << c.nx << ","
                     << c.ny << ") mu=" << c.mu.p << "/" << c.mu.q << " body=" << int(c.body.shape) << ":"
                     << c.body.rho.p << "/" << c.body.rho.q << " ground=" << int(c.ground.shape) << ":"
                     << c.ground.rho.p << "/" << c.ground.rho.q << "]";
          }
          failures << (raw.applied.empty() ? "" : " +applied force") << "\n";
        }
      }
    }
  }
  return k;
}

std::string counts_text(const OracleCounts& k, int n_scenes) {
  std::ostringstream counts;
  counts << n_scenes << " random scenes, " << (k.agree + k.skipped + k.disagree + k.threw) << " CGs: agree "
         << k.agree << " (none " << k.by_verdict[0] << ", stable " << k.by_verdict[1] << ", unstable "
         << k.by_verdict[2] << ", critical " << k.by_verdict[3] << "; friction-saturated " << k.saturated
         << "), in-band skipped " << k.skipped << " (equilibrium band: friction saturated or CG within the LP "
         << "margin of a bound " << k.skipped_equilibrium << ", motion band " << k.skipped - k.skipped_equilibrium
         << "), disagree " << k.disagree << ", library threw " << k.threw << "; stability region verdict map: agree "
         << k.region_agree << ", disagree " << k.region_disagree << "; certify (boxes {G}): certified "
         << k.certified_boxes << ", disagree " << k.certify_disagree << "; by reason:";
  for (const auto& [r, n] : k.by_reason) counts << " [" << r << ": " << n << "]";
  return counts.str();
}

}  // namespace

TEST_CASE("stability_at: agrees with an independent numerical oracle on random scenes", "[tools][random][oracle]") {
  Gen g(3141592653);
  const int n_scenes = 10000;
  std::ostringstream failures;
  const OracleCounts k = run_oracle(g, n_scenes, false, 10, 3, failures);
  WARN(counts_text(k, n_scenes));
  INFO(failures.str());
  CHECK(k.disagree == 0);
  CHECK(k.threw == 0);
  CHECK(k.region_disagree == 0);
  CHECK(k.certify_disagree == 0);
  CHECK(k.agree >= 10000);
  CHECK(k.by_verdict[1] >= 500);
  CHECK(k.by_verdict[2] >= 500);
}

TEST_CASE("stability_at: the oracle on 4-32 contacts, degenerate arrangements, friction-saturated CGs",
          "[tools][random][oracle]") {
  // POISE_ORACLE_SCENES sets the number of scenes for a reported run (CI: the default)
  const char* env = std::getenv("POISE_ORACLE_SCENES");
  const int n_scenes = env ? std::atoi(env) : 150;
  Gen g(271828182);
  std::ostringstream failures;
  const OracleCounts k = run_oracle(g, n_scenes, true, 1, 8, failures);
  WARN(counts_text(k, n_scenes));
  INFO(failures.str());
  CHECK(k.disagree == 0);
  CHECK(k.threw == 0);
  CHECK(k.region_disagree == 0);
  CHECK(k.certify_disagree == 0);
  CHECK(k.agree >= n_scenes);
}

// ---------------------------------------------------------------------------------------------------------
// the oracle on floating-point contact data (oracle_ld.hpp)
#include "oracle_ld.hpp"

namespace {
OScene scene_of(long double weight, const std::vector<poise_test_oracle::Contact>& contacts,
                const std::vector<poise_test_oracle::Force>& forces = {}) {
  using poise_test_oracle::Contact;
  using poise_test_oracle::Side;
  auto side = [](Side s) { return s == Side::Corner ? Shape::Corner : s == Side::Line ? Shape::Line : Shape::Arc; };
  OScene s;
  s.W = weight;
  for (const Contact& c : contacts) {
    OContact o;
    o.C = {c.cx, c.cy};
    o.n = {c.nx, c.ny};
    o.t = {o.n.y, -o.n.x};
    o.mu = c.mu;
    o.body = {side(c.body), c.rho_body};
    o.ground = {side(c.ground), c.rho_ground};
    s.c.push_back(o);
  }
  for (const poise_test_oracle::Force& f : forces) {
    s.f.push_back({{f.fx, f.fy}, {f.px, f.py}, f.at_cg});
  }
  return s;
}
}  // namespace

std::string poise_test_oracle::verdict(long double weight, const std::vector<Contact>& contacts, long double gx,
                                       long double gy, std::string* why) {
  return name(oracle(scene_of(weight, contacts), V2{gx, gy}, why));
}

std::string poise_test_oracle::verdict(long double weight, const std::vector<Contact>& contacts,
                                       const std::vector<Force>& forces, long double gx, long double gy,
                                       std::string* why) {
  return name(oracle(scene_of(weight, contacts, forces), V2{gx, gy}, why));
}

bool poise_test_oracle::in_equilibrium(long double weight, const std::vector<Contact>& contacts, long double gx,
                                       long double gy) {
  return equilibrium(scene_of(weight, contacts), V2{gx, gy}) > 0;
}
