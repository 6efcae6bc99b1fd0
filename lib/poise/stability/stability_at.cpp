#include "poise/stability/stability_at.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>

#include "poise/core/check.hpp"
#include "poise/core/interrupt.hpp"
#include "poise/core/limits.hpp"
#include "poise/stability/loads.hpp"
#include "poise/stability/lp2.hpp"
#include "poise/stability/dynamic_realizability.hpp"
#include "poise/stability/exact_rref.hpp"
#include "poise/stability/kinematic_disturbance.hpp"

// The core routine (statics.md §4.5 generalised to the admissible motions of scene-format.md).
//
// Twist ξ = (v_x, v_y, ω) of the body point at the W origin; twist rate ζ = (a_x, a_y, α). The body point X
// has v_X = v + ω k×X and a_X = a + α k×X − ω² X. Per contact i with (non-unit) normal n and tangent t:
//   normal row  r_i·ξ = v_C·n,   tangent row  t_i·ξ = v_C·t,     r = (n_x, n_y, C×n), t = (t_x, t_y, C×t)
//   second order: a_C·n = r_i·ζ − ω² C·n;  persistence needs a_C·n = |n| a_req(v_C·t, ω)   (§3)
//   rolling (frictional, persisting) adds v_C·t = 0 and a_C·t = 0 (the contact point of pure rolling has a
//   normal acceleration only).
// Potential V = −L·G − Σ F·P (gravity −W ŷ and CG forces in L, fixed-point forces F at P):
//   V̇ = g·ξ with g = −(L + ΣF, L·(k×G) + ΣF·(k×P)),    V̈ = g·ζ + ω² (L·G + ΣF·P).
// For a persisting set S (a motion mode) the first-order motions are T_S = null(rows of S); the other
// contacts must not penetrate: r_j·ξ ≥ 0, and where r_j·ξ = 0, r_j·ζ ≥ ω² C·n + |n| a_req (second order).
// The second-order value along ξ is min_ζ V̈ over these conditions: an exact LP in ζ ∈ ℝ³.

namespace poise::stability {

namespace {

using geom::cross;
using Vec3 = std::array<FT, 3>;
using Vec2 = std::array<FT, 2>;

FT dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 add3(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale3(const FT& s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
FT dot2(const Vec2& a, const Vec2& b) { return a[0] * b[0] + a[1] * b[1]; }
FT cross2(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }
Vec2 perp2(const Vec2& a) { return {-a[1], a[0]}; }
Vec2 neg2(const Vec2& a) { return {-a[0], -a[1]}; }
Vec2 comb2(const FT& s, const Vec2& a, const FT& t, const Vec2& b) {
  return {s * a[0] + t * b[0], s * a[1] + t * b[1]};
}
bool is_zero2(const Vec2& a) { return CGAL::is_zero(a[0]) && CGAL::is_zero(a[1]); }
bool same_direction2(const Vec2& a, const Vec2& b) {
  return CGAL::is_zero(cross2(a, b)) && CGAL::is_positive(dot2(a, b));
}
Vec3 row_of(const Vector2& n, const Point2& C) { return {n.x(), n.y(), cross(C - CGAL::ORIGIN, n)}; }

// --- exact dense linear algebra (3 columns) ---

using detail::rref;

std::size_t rank_of(const std::vector<Vec3>& rows) {
  std::vector<std::vector<FT>> M;
  for (const Vec3& r : rows) {
    M.push_back({r[0], r[1], r[2]});
  }
  return rref(M, 3).size();
}

// basis of {x : rows·x = 0} (rref nullspace: free variable 1, the others solved)
std::vector<Vec3> nullspace(const std::vector<Vec3>& rows) {
  std::vector<std::vector<FT>> M;
  for (const Vec3& r : rows) {
    M.push_back({r[0], r[1], r[2]});
  }
  std::vector<std::size_t> piv = rref(M, 3);
  std::vector<Vec3> basis;
  for (std::size_t f = 0; f < 3; ++f) {
    if (std::find(piv.begin(), piv.end(), f) != piv.end()) {
      continue;
    }
    Vec3 x{FT(0), FT(0), FT(0)};
    x[f] = FT(1);
    for (std::size_t i = 0; i < piv.size(); ++i) {
      x[piv[i]] = -M[i][f];
    }
    basis.push_back(x);
  }
  return basis;
}

// a particular solution of rows·x = rhs (free variables 0), if consistent
std::optional<Vec3> solve_particular(const std::vector<Vec3>& rows, const std::vector<FT>& rhs) {
  std::vector<std::vector<FT>> M;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    M.push_back({rows[i][0], rows[i][1], rows[i][2], rhs[i]});
  }
  std::vector<std::size_t> piv = rref(M, 3);
  for (std::size_t i = piv.size(); i < M.size(); ++i) {
    if (!CGAL::is_zero(M[i][3])) {
      return std::nullopt;
    }
  }
  Vec3 x{FT(0), FT(0), FT(0)};
  for (std::size_t i = 0; i < piv.size(); ++i) {
    x[piv[i]] = M[i][3];
  }
  return x;
}

// --- tiny exact LP in ζ ∈ ℝ³: equalities E ζ = e, inequalities I ζ ≥ h ---

struct LinSys {
  std::vector<Vec3> E, I;
  std::vector<FT> e, h;
};

enum class LpStatus { Infeasible, Unbounded, Optimal };
struct LpResult {
  LpStatus status = LpStatus::Infeasible;
  FT value = FT(0);
};

// min g·ζ over the system: ζ = ζ0 + Σ c_k N_k on the solutions of E ζ = e (E has rank ≥ 1, so at most two
// free coordinates), then the exact 2-variable LP in c over the inequalities
LpResult lp_min(const LinSys& s, const Vec3& g) {
  LpResult out;
  std::optional<Vec3> z0 = solve_particular(s.E, s.e);
  if (!z0) {
    return out;
  }
  const std::vector<Vec3> N = nullspace(s.E);
  POISE_ASSERT(N.size() <= 2);
  auto coord = [&](const Vec3& a, std::size_t k) { return k < N.size() ? dot3(a, N[k]) : FT(0); };
  std::vector<Lp2Row> rows;
  rows.reserve(s.I.size());
  for (std::size_t k = 0; k < s.I.size(); ++k) {
    rows.push_back({coord(s.I[k], 0), coord(s.I[k], 1), s.h[k] - dot3(s.I[k], *z0)});
  }
  const Lp2Result r = lp2_minimise({coord(g, 0), coord(g, 1)}, rows);
  switch (r.status) {
    case Lp2Result::Status::Infeasible: return out;
    case Lp2Result::Status::Unbounded: out.status = LpStatus::Unbounded; return out;
    case Lp2Result::Status::Optimal: break;
  }
  out.status = LpStatus::Optimal;
  out.value = dot3(g, *z0) + r.value;
  return out;
}

bool feasible(const LinSys& s) { return lp_min(s, Vec3{FT(0), FT(0), FT(0)}).status != LpStatus::Infeasible; }

// --- the scene in twist coordinates ---

struct Ctx {
  const Scene& scene;
  Point2 G;
  std::size_t n = 0;
  std::vector<Vec3> rn, rt;             // normal and tangent rows
  std::vector<ContactCurvature> curv;
  Vec3 g{};                             // V̇ = g·ξ
  FT c0 = FT(0);                        // V̈ = g·ζ + ω² c0
  FT W = FT(1);
  std::optional<Vec3> quotient;         // row removing the exact symmetry (neutral slide), if any
  std::string neutral_text;
  bool dynamic = false;                 // Criterion::Dynamic

  Ctx(const Scene& s, const Point2& p) : scene(s), G(p) {}
};

Ctx make_ctx(const Scene& scene, const Point2& G) {
  Ctx c(scene, G);
  c.n = scene.contacts.size();
  POISE_CHECK_ARG(c.n <= limits::max_contacts,
                  "stability_at: " + std::to_string(c.n) + " contacts, more than the limit of " +
                      std::to_string(limits::max_contacts));
  POISE_CHECK_ARG(CGAL::is_positive(scene.weight()), "stability_at: the weight m g must be positive");
  c.W = scene.weight();
  for (const Contact& k : scene.contacts) {
    POISE_CHECK_ARG(!CGAL::is_zero(k.n_W.squared_length()), "contact " + k.id + ": zero normal");
    c.rn.push_back(row_of(k.n_W, k.p_WC));
    c.rt.push_back(row_of(k.t_W(), k.p_WC));
    ContactCurvature cc = contact_curvature(k);
    POISE_CHECK_ARG(cc != ContactCurvature::Invalid,
                    "contact " + k.id + ": the body and ground curves interpenetrate (need k_m - k_f > 0; " +
                        "corner on corner and line on line are not point contacts)");
    c.curv.push_back(cc);
  }
  // loads: L travels with the CG; fixed forces F at P
  const LoadResultants ld = load_resultants(scene);
  const Vector2& L = ld.L_W;
  Vector2 Gv = G - CGAL::ORIGIN;
  Vector2 T = L + ld.F_fixed_W;
  const FT &mom = ld.m_F, &lin = ld.w_F;
  c.g = {-T.x(), -T.y(), -(L * Vector2(-Gv.y(), Gv.x()) + mom)};
  c.c0 = L * Gv + lin;
  // exact symmetry: all contacts frictionless on straight ground with parallel normals, and the total load
  // has no component along the common tangent (scene-format.md `neutral`)
  if (c.n > 0) {
    bool sym = CGAL::is_zero(T * scene.contacts[0].t_W());
    std::string ids;
    for (const Contact& k : scene.contacts) {
      sym = sym && k.is_frictionless() && k.ground.is_line() &&
            CGAL::is_zero(cross(k.n_W, scene.contacts[0].n_W));
      ids += (ids.empty() ? "" : ", ") + k.id;
    }
    if (sym) {
      c.quotient = c.rt[0];
      bool horizontal = CGAL::is_zero(scene.contacts[0].n_W.x());
      c.neutral_text = "slide along the " + std::string(horizontal ? "horizontal " : "") +
                       "straight frictionless ground of " + ids;
    }
  }
  return c;
}

// |n| a_req at contact i along ξ, plus ω² C·n: the value r_i·ζ must reach for persistence
FT persist_rhs(const Ctx& c, std::size_t i, const Vec3& xi) {
  const Contact& k = c.scene.contacts[i];
  FT p = dot3(c.rt[i], xi);
  FT w2 = xi[2] * xi[2];
  return w2 * ((k.p_WC - CGAL::ORIGIN) * k.n_W) + scaled_required_normal_acceleration(k, p, xi[2]);
}
FT rolling_tangent_rhs(const Ctx& c, std::size_t i, const Vec3& xi) {
  const Contact& k = c.scene.contacts[i];
  return xi[2] * xi[2] * ((k.p_WC - CGAL::ORIGIN) * k.t_W());
}

// a persisting set: its contacts ascending, and membership by index
struct Mask {
  std::vector<std::size_t> ids;
  std::vector<char> member;
  Mask(std::size_t n, std::vector<std::size_t> sorted_ids) : ids(std::move(sorted_ids)), member(n, 0) {
    for (std::size_t i : ids) {
      member[i] = 1;
    }
  }
  void insert(std::size_t i) {
    if (!member[i]) {
      member[i] = 1;
      ids.insert(std::lower_bound(ids.begin(), ids.end(), i), i);
    }
  }
};
bool in(const Mask& S, std::size_t i) { return S.member[i] != 0; }

std::vector<Vec3> first_order_rows(const Ctx& c, const Mask& S, bool with_quotient) {
  std::vector<Vec3> rows;
  for (std::size_t i : S.ids) {
    rows.push_back(c.rn[i]);
    if (!c.scene.contacts[i].is_frictionless()) {
      rows.push_back(c.rt[i]);
    }
  }
  if (with_quotient && c.quotient) {
    rows.push_back(*c.quotient);
  }
  return rows;
}

// the second-order conditions on ζ along ξ for mode S (tight: the other contacts with r_j·ξ = 0)
LinSys second_order_system(const Ctx& c, const Mask& S, const Vec3& xi, const std::vector<std::size_t>& tight) {
  LinSys s;
  for (std::size_t i : S.ids) {
    s.E.push_back(c.rn[i]);
    s.e.push_back(persist_rhs(c, i, xi));
    if (!c.scene.contacts[i].is_frictionless()) {
      s.E.push_back(c.rt[i]);
      s.e.push_back(rolling_tangent_rhs(c, i, xi));
    }
  }
  if (c.quotient) {
    s.E.push_back(*c.quotient);
    s.e.push_back(FT(0));
  }
  for (std::size_t j : tight) {
    s.I.push_back(c.rn[j]);
    s.h.push_back(persist_rhs(c, j, xi));
  }
  return s;
}

std::string ids_of(const Ctx& c, const std::vector<std::size_t>& idx) {
  std::string out;
  for (std::size_t i : idx) {
    out += (out.empty() ? "" : ", ") + c.scene.contacts[i].id;
  }
  return out;
}

std::string point_text(const Point2& p) {
  return "(" + geom::to_rational_string(p.x()) + ", " + geom::to_rational_string(p.y()) + ")";
}

// pole of a twist with ω ≠ 0: v + ω k×O = 0
Point2 pole_of(const Vec3& xi) { return Point2(-xi[1] / xi[2], xi[0] / xi[2]); }

std::string mode_name(const Ctx& c, const Mask& S, const Vec3& xi, const std::vector<std::size_t>& lifting) {
  std::vector<std::size_t> rolling, sliding;
  for (std::size_t i : S.ids) {
    (c.scene.contacts[i].is_frictionless() ? sliding : rolling).push_back(i);
  }
  std::string name;
  if (rolling.size() == 1) {
    const Contact& k = c.scene.contacts[rolling[0]];
    bool corner = k.body.is_corner() || k.ground.is_corner();
    name = (corner ? "pivot about " : "roll on ") + k.id;
    if (!sliding.empty()) {
      name += " sliding on " + ids_of(c, sliding);
    }
  } else if (!rolling.empty()) {
    name = "move keeping " + ids_of(c, rolling) + (sliding.empty() ? "" : ", " + ids_of(c, sliding));
  } else if (sliding.size() == 1) {
    const Contact& k = c.scene.contacts[sliding[0]];
    name = CGAL::is_zero(xi[2]) ? "slide on " + k.id : "rock on " + k.id + " about " + point_text(pole_of(xi));
  } else if (sliding.size() == 2 && !CGAL::is_zero(xi[2])) {
    name = "four-bar " + c.scene.contacts[sliding[0]].id + "-" + c.scene.contacts[sliding[1]].id + " about " +
           point_text(pole_of(xi));
  } else {
    name = (CGAL::is_zero(xi[2]) ? "slide on " : "move keeping ") + ids_of(c, sliding);
  }
  if (!lifting.empty()) {
    name += " lifting " + ids_of(c, lifting);
  }
  return name;
}


// --- evaluation of one direction ξ of mode S ---

enum class RayKind { Inadmissible, RisesFirst, LowersFirst, RisesSecond, LowersSecond, FlatSecond, Undecided };

struct RayResult {
  RayKind kind = RayKind::Inadmissible;
  FT value = FT(0);  // V̈ (second order) [N m/s²-ish]
  std::vector<std::size_t> lifting;
  std::vector<std::size_t> tight;  // the other contacts kept at first order (r_j·ξ = 0)
  std::string undecided_why;
};

RayResult eval_ray_kinematic(const Ctx& c, const Mask& S, const Vec3& xi) {
  RayResult r;
  std::vector<std::size_t> tight;
  for (std::size_t j = 0; j < c.n; ++j) {
    if (in(S, j)) {
      continue;
    }
    CGAL::Sign s = CGAL::sign(dot3(c.rn[j], xi));
    if (s == CGAL::NEGATIVE) {
      return r;  // penetrates at first order
    }
    if (s == CGAL::ZERO) {
      tight.push_back(j);
    } else {
      r.lifting.push_back(j);
    }
  }
  r.tight = tight;
  for (std::size_t i = 0; i < c.n; ++i) {
    if ((in(S, i) || std::find(tight.begin(), tight.end(), i) != tight.end()) &&
        c.curv[i] == ContactCurvature::Conforming) {
      CGAL::Sign e = CGAL::sign(dot3(c.g, xi));
      if (e == CGAL::POSITIVE) {
        r.kind = RayKind::RisesFirst;
        return r;
      }
      r.kind = RayKind::Undecided;
      r.undecided_why = "conforming contact " + c.scene.contacts[i].id +
                        " (equal curvatures): second order is inconclusive";
      return r;
    }
  }
  CGAL::Sign e = CGAL::sign(dot3(c.g, xi));
  if (e == CGAL::POSITIVE) {
    r.kind = RayKind::RisesFirst;
    return r;
  }
  LinSys sys = second_order_system(c, S, xi, tight);
  // a frictional contact that slips on its tangent at first order (v_C·t ≠ 0) may not persist: it must
  // separate at second order (strictly); one ζ per such contact with a strict gap suffices (their mean is
  // strict for all, by convexity)
  auto strictly_admissible_in = [&](const LinSys& sy) {
    for (std::size_t k = 0; k < tight.size(); ++k) {
      std::size_t j = tight[k];
      if (c.scene.contacts[j].is_frictionless() || CGAL::is_zero(dot3(c.rt[j], xi))) {
        continue;
      }
      LpResult best = lp_min(sy, scale3(FT(-1), c.rn[j]));
      if (best.status == LpStatus::Infeasible) {
        return false;
      }
      if (best.status == LpStatus::Optimal && !(-best.value > sy.h[k])) {
        return false;
      }
    }
    return true;
  };
  auto strictly_admissible = [&]() { return strictly_admissible_in(sys); };
  if (e == CGAL::NEGATIVE) {
    r.kind = feasible(sys) && strictly_admissible() ? RayKind::LowersFirst : RayKind::Inadmissible;
    return r;
  }
  LpResult lp = lp_min(sys, c.g);
  if (lp.status == LpStatus::Infeasible || !strictly_admissible()) {
    return r;
  }
  if (lp.status == LpStatus::Unbounded) {
    r.kind = RayKind::LowersSecond;
    return r;
  }
  r.value = lp.value + xi[2] * xi[2] * c.c0;
  if (CGAL::is_zero(r.value)) {
    // V̈ = 0 only counts if it is attained with the slipping contacts strictly separating; otherwise every
    // admissible continuation has V̈ > 0
    LinSys opt = sys;
    opt.E.push_back(c.g);
    opt.e.push_back(lp.value);
    if (!strictly_admissible_in(opt)) {
      r.kind = RayKind::RisesSecond;
      return r;
    }
  }
  switch (CGAL::sign(r.value)) {
    case CGAL::POSITIVE: r.kind = RayKind::RisesSecond; break;
    case CGAL::NEGATIVE: r.kind = RayKind::LowersSecond; break;
    default: r.kind = RayKind::FlatSecond; break;
  }
  return r;
}

// whether the contacts kept along ξ (S and the tight ones that may persist) hold the body alone: an exact
// equilibrium of the sub-scene at the CG
bool held_by_kept(const Ctx& c, const Mask& S, const Vec3& xi, const std::vector<std::size_t>& tight) {
  Scene sub = c.scene;
  sub.contacts.clear();
  for (std::size_t i = 0; i < c.n; ++i) {
    bool kept = in(S, i);
    if (!kept && std::find(tight.begin(), tight.end(), i) != tight.end()) {
      kept = c.scene.contacts[i].is_frictionless() || CGAL::is_zero(dot3(c.rt[i], xi));
    }
    if (kept) {
      sub.contacts.push_back(c.scene.contacts[i]);
    }
  }
  return equilibrium_at(sub, equilibrium_region(sub), c.G).equilibrium;
}

// Dynamic criterion: a direction lowering the CG at first order cannot start from rest (the caller has
// found no realizable start), and a first-order neutral direction along which a contact separates that
// every equilibrium needs loaded is not a motion either (at rest its force cannot vanish without an O(1)
// acceleration, which would be a realizable start): such directions are dropped before the second order
RayResult eval_ray(const Ctx& c, const Mask& S, const Vec3& xi) {
  RayResult r = eval_ray_kinematic(c, S, xi);
  if (!c.dynamic) {
    return r;
  }
  if (r.kind == RayKind::LowersFirst) {
    r.kind = RayKind::Inadmissible;
  } else if ((r.kind == RayKind::LowersSecond || r.kind == RayKind::FlatSecond || r.kind == RayKind::Undecided) &&
             !held_by_kept(c, S, xi, r.tight)) {
    r.kind = RayKind::Inadmissible;
  }
  return r;
}

// --- 2-D cones {c : a_j·c ≥ 0} as rays and sectors (angle < π) ---

struct Piece {
  bool sector = false;
  Vec2 u{}, w{};
};

std::vector<Piece> cone_pieces(const std::vector<Vec2>& constraints) {
  std::vector<Vec2> a;
  for (const Vec2& x : constraints) {
    if (!is_zero2(x)) {
      a.push_back(x);
    }
  }
  auto feasible_dir = [&](const Vec2& d) {
    for (const Vec2& x : a) {
      if (CGAL::is_negative(dot2(x, d))) {
        return false;
      }
    }
    return true;
  };
  const Vec2 e1{FT(1), FT(0)}, e2{FT(0), FT(1)};
  if (a.empty()) {
    return {{true, e1, e2}, {true, e2, neg2(e1)}, {true, neg2(e1), neg2(e2)}, {true, neg2(e2), e1}};
  }
  std::vector<Vec2> rays;
  for (const Vec2& x : a) {
    for (const Vec2& d : {perp2(x), neg2(perp2(x))}) {
      if (!feasible_dir(d)) {
        continue;
      }
      bool dup = false;
      for (const Vec2& r : rays) {
        dup = dup || same_direction2(r, d);
      }
      if (!dup) {
        rays.push_back(d);
      }
    }
  }
  POISE_ASSERT(rays.size() <= 2);
  if (rays.empty()) {
    return {};
  }
  if (rays.size() == 1) {
    return {{false, rays[0], rays[0]}};
  }
  const Vec2 &u = rays[0], &w = rays[1];
  if (CGAL::is_zero(cross2(u, w))) {
    // opposite: a line or a half-plane
    for (const Vec2& v : {perp2(u), neg2(perp2(u))}) {
      if (feasible_dir(v)) {
        return {{true, u, v}, {true, v, w}};
      }
    }
    return {{false, u, u}, {false, w, w}};
  }
  return {{true, u, w}};
}

Vec3 lift(const std::vector<Vec3>& B, const Vec2& c) { return add3(scale3(c[0], B[0]), scale3(c[1], B[1])); }

// V̈ along ξ from the equality multipliers μ (g = Σ μ_k rows_k): Σ μ_k rhs_k(ξ) + ω² c0
struct MultiplierForm {
  std::vector<FT> mu;
  std::vector<std::size_t> S;  // the persisting contacts, ascending
};

FT form_value(const Ctx& c, const MultiplierForm& m, const Vec3& xi) {
  FT v = xi[2] * xi[2] * c.c0;
  std::size_t k = 0;
  for (std::size_t i : m.S) {
    v += m.mu[k++] * persist_rhs(c, i, xi);
    if (!c.scene.contacts[i].is_frictionless()) {
      v += m.mu[k++] * rolling_tangent_rhs(c, i, xi);
    }
  }
  return v;  // the quotient row (if any) has a zero multiplier and a zero right-hand side
}

std::optional<MultiplierForm> multipliers(const Ctx& c, const Mask& S, bool with_quotient) {
  std::vector<Vec3> rows = first_order_rows(c, S, with_quotient);
  // solve Σ μ_k rows_k = g: the transposed system, 3 equations in rows.size() unknowns
  std::vector<std::vector<FT>> M(3, std::vector<FT>(rows.size() + 1));
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t k = 0; k < rows.size(); ++k) {
      M[a][k] = rows[k][a];
    }
    M[a][rows.size()] = c.g[a];
  }
  std::vector<std::size_t> piv = rref(M, rows.size());
  if (piv.size() != rows.size()) {
    return std::nullopt;
  }
  for (std::size_t a = piv.size(); a < 3; ++a) {
    if (!CGAL::is_zero(M[a][rows.size()])) {
      return std::nullopt;
    }
  }
  MultiplierForm m;
  m.S = S.ids;
  m.mu.assign(rows.size(), FT(0));
  for (std::size_t a = 0; a < piv.size(); ++a) {
    m.mu[piv[a]] = M[a][rows.size()];
  }
  if (with_quotient && c.quotient) {
    m.mu.pop_back();
  }
  return m;
}

// --- mode enumeration: the persisting sets with independent rows and a nonzero twist space ---

// Every frictional or frictionless contact alone, and every pair of frictionless contacts with distinct
// normal lines (independent rows); larger independent sets have three rows and no motion. Ordered as the
// binary numbers of their membership masks (by the largest index, then the smaller one).
template <class Visit>
void for_each_persisting_set(const Ctx& c, Visit&& visit) {
  std::vector<std::size_t> frictionless_before;
  for (std::size_t hi = 0; hi < c.n; ++hi) {
    visit(Mask(c.n, {hi}));
    if (!c.scene.contacts[hi].is_frictionless()) {
      continue;
    }
    for (std::size_t lo : frictionless_before) {
      const Vec3 &a = c.rn[lo], &b = c.rn[hi];
      const bool parallel_rows = CGAL::is_zero(a[0] * b[1] - a[1] * b[0]) &&
                                 CGAL::is_zero(a[0] * b[2] - a[2] * b[0]) &&
                                 CGAL::is_zero(a[1] * b[2] - a[2] * b[1]);
      if (!parallel_rows) {
        visit(Mask(c.n, {lo, hi}));
      }
    }
    frictionless_before.push_back(hi);
  }
}

// --- the verdict ---

struct Found {
  RayKind kind;
  std::string text;
  std::size_t mode;
};

int rank_of_kind(RayKind k) {
  switch (k) {
    case RayKind::LowersFirst: return 0;
    case RayKind::LowersSecond: return 1;
    case RayKind::Undecided: return 2;
    case RayKind::FlatSecond: return 3;
    default: return 9;
  }
}

double generalized_min_eig_2x2(double a, double b, double cc, const Vec3& u3, const Vec3& w3) {
  // eigenvalues of M relative to the Gram matrix of the basis (u, w): det(M − λ Gm) = 0
  auto d = [](const Vec3& x, const Vec3& y) {
    return geom::to_double(x[0] * y[0] + x[1] * y[1] + x[2] * y[2]);
  };
  double g11 = d(u3, u3), g12 = d(u3, w3), g22 = d(w3, w3);
  double A = g11 * g22 - g12 * g12;
  double Bq = -(a * g22 + cc * g11 - 2 * b * g12);
  double C = a * cc - b * b;
  double disc = std::sqrt(std::max(0.0, Bq * Bq - 4 * A * C));
  return (-Bq - disc) / (2 * A);
}

}  // namespace


bool operator==(const ModeKey& a, const ModeKey& b) {
  if (a.family != b.family || a.persisting != b.persisting || a.lifting != b.lifting || a.grazing != b.grazing ||
      a.pole_W.has_value() != b.pole_W.has_value()) {
    return false;
  }
  return !a.pole_W || *a.pole_W == *b.pole_W;
}

bool operator<(const ModeKey& a, const ModeKey& b) {
  auto head = [](const ModeKey& k) { return std::tie(k.family, k.persisting, k.lifting, k.grazing); };
  if (head(a) != head(b)) {
    return head(a) < head(b);
  }
  if (a.pole_W.has_value() != b.pole_W.has_value()) {
    return !a.pole_W.has_value();
  }
  return a.pole_W && CGAL::compare_xy(*a.pole_W, *b.pole_W) == CGAL::SMALLER;
}

bool operator<(const StabilityVerdict::SampleKey& a, const StabilityVerdict::SampleKey& b) {
  return std::tie(a.persisting, a.direction, a.piece) < std::tie(b.persisting, b.direction, b.piece);
}

bool operator==(const StabilityVerdict::SampleKey& a, const StabilityVerdict::SampleKey& b) {
  return a.persisting == b.persisting && a.direction == b.direction && a.piece == b.piece;
}


std::string to_string(Stability s) {
  switch (s) {
    case Stability::Stable: return "stable";
    case Stability::Unstable: return "unstable";
    case Stability::Critical: return "critical";
    case Stability::None: return "none";
  }
  return "?";
}


StabilityVerdict stability_at(const Scene& scene, const Point2& p_WG) {
  return stability_at(scene, equilibrium_region(scene), p_WG);
}


StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG) {
  return stability_at(scene, region, p_WG, Criterion::Kinematic);
}


StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG,
                              Criterion criterion) {
  StabilityVerdict out;
  out.p_WG = p_WG;
  out.criterion = criterion;
  out.equilibrium = equilibrium_at(scene, region, p_WG);
  const bool dynamic = criterion == Criterion::Dynamic;
  const Ctx c = [&] {
    Ctx k = make_ctx(scene, p_WG);
    k.dynamic = dynamic;
    return k;
  }();
  if (dynamic) {
    out.inertia_basis = scene.inertia ? "the scene's inertia I_G = " + geom::to_rational_string(*scene.inertia) +
                                            " kg m^2"
                                      : "every positive mass and rotational inertia";
  }
  if (!out.equilibrium.equilibrium) {
    out.stability = Stability::None;
    out.reason = out.equilibrium.reason;
    return out;
  }
  if (dynamic) {
    // a start from rest that admissible forces realize lowers the potential at first order
    std::vector<DynamicStart> starts = realizable_starts(scene, p_WG, inertia_of(scene), true);
    if (!starts.empty()) {
      out.stability = Stability::Unstable;
      out.reason = starts.front().name + " starts from rest (dynamically realizable for " +
                   (scene.inertia ? "the given inertia"
                                  : "I_G = " + geom::to_rational_string(starts.front().I_G) + " kg m^2") +
                   ")";
      return out;
    }
  }
  if (c.quotient) {
    out.neutral.push_back(c.neutral_text);
  }

  // margins (statics.md §6.1): distance to the strip ends
  if (region.kind == EquilibriumRegion::Kind::Strip || region.kind == EquilibriumRegion::Kind::HalfPlane) {
    FT s = region.s_of(p_WG), L2 = region.L_W.squared_length();
    for (const std::optional<FT>& b : {region.s_lo, region.s_hi}) {
      if (b) {
        FT d2 = (s - *b) * (s - *b) / L2;
        if (!out.strip_margin_squared || d2 < *out.strip_margin_squared) {
          out.strip_margin_squared = d2;
        }
      }
    }
  }

  std::vector<Found> found;
  std::optional<double> min_eig;
  auto consider = [&](RayKind k, const std::string& text, std::size_t mode) {
    if (rank_of_kind(k) < 9) {
      found.push_back({k, text, mode});
    }
  };
  const FT W = c.W;
  FT L2 = region.L_W.squared_length();
  FT Llen;
  const bool L_rational = geom::exact_sqrt(L2, Llen);

  // record a 1-D motion mode with its inflection circle; returns its index in out.modes
  auto record_mode = [&](const Mask& S0, const Vec3& xi, const RayResult& rr) {
    // the contacts kept at first order along ξ belong to the motion's persisting set
    // (frictionless ones slide, frictional ones only if they roll; a frictional one slipping on its
    // tangent must separate at second order and is named as such)
    Mask S = S0;
    std::vector<std::size_t> slipping;
    for (std::size_t j : rr.tight) {
      if (c.scene.contacts[j].is_frictionless() || CGAL::is_zero(dot3(c.rt[j], xi))) {
        S.insert(j);
      } else {
        slipping.push_back(j);
      }
    }
    MotionMode m;
    m.key.persisting = S.ids;
    m.key.lifting = rr.lifting;
    m.key.grazing = slipping;
    if (!CGAL::is_zero(xi[2])) {
      m.key.pole_W = pole_of(xi);
    }
    for (std::size_t k = 0; k < out.modes.size(); ++k) {
      if (out.modes[k].key == m.key) {
        return k;
      }
    }
    m.name = mode_name(c, S, xi, rr.lifting);
    if (!slipping.empty()) {
      m.name += " grazing " + ids_of(c, slipping);
    }
    m.persisting = S.ids;
    if (!CGAL::is_zero(xi[2])) {
      Point2 O = *m.key.pole_W;
      m.pole_W = O;
      bool conf = false;
      for (std::size_t i : m.persisting) {
        conf = conf || c.curv[i] == ContactCurvature::Conforming;
      }
      if (!conf) {
        LinSys sys = second_order_system(c, S, xi, {});
        if (rank_of(sys.E) == 2) {
          std::optional<Vec3> z = solve_particular(sys.E, sys.e);
          if (z) {
            // a_O = a + α k×O − ω² O, J = a_O/ω²
            FT w2 = xi[2] * xi[2];
            Vector2 Ov = O - CGAL::ORIGIN;
            Vector2 aO = Vector2((*z)[0], (*z)[1]) + (*z)[2] * Vector2(-Ov.y(), Ov.x()) - w2 * Ov;
            Vector2 J = aO / w2;
            m.inflection_pole_W = O + J;
            m.inflection_circle_W = geom::Circle2(O + J / FT(2), J.squared_length() / FT(4));
            if (CGAL::is_zero(cross(p_WG - O, region.L_W))) {
              m.J_g_W = O + ((J * region.L_W) / L2) * region.L_W;
            }
          }
        }
      }
    }
    out.modes.push_back(m);
    return out.modes.size() - 1;
  };

  using Dir = StabilityVerdict::SampleKey::Direction;
  for_each_persisting_set(c, [&](const Mask& S) {
    check_interrupt();  // O(k^2) sets on k contacts
    std::vector<Vec3> rows_q = first_order_rows(c, S, true);
    std::vector<Vec3> B = nullspace(rows_q);
    if (B.empty()) {
      return;  // immobile in this mode
    }
    auto key_of = [&](Dir d, std::size_t piece = 0) { return StabilityVerdict::SampleKey{S.ids, d, piece}; };
    auto handle_ray = [&](const Vec3& xi, const StabilityVerdict::SampleKey& key) {
      RayResult rr = eval_ray(c, S, xi);
      if (rr.kind == RayKind::Inadmissible) {
        return;
      }
      std::size_t mi = record_mode(S, xi, rr);
      std::string name = out.modes[mi].name;
      switch (rr.kind) {
        case RayKind::LowersFirst: consider(rr.kind, name + " lowers the CG at first order", mi); break;
        case RayKind::LowersSecond: consider(rr.kind, name + " lowers the CG at second order", mi); break;
        case RayKind::FlatSecond:
          consider(rr.kind,
                   name + " leaves the CG unchanged at second order (the CG is on a stability boundary)", mi);
          break;
        case RayKind::Undecided: consider(rr.kind, name + ": " + rr.undecided_why, mi); break;
        default: break;
      }
      if (rr.kind == RayKind::RisesSecond || rr.kind == RayKind::LowersSecond || rr.kind == RayKind::FlatSecond) {
        StabilityVerdict::SecondOrderSample smp;
        smp.key = key;
        smp.dim = 1;
        smp.value = rr.value / W;
        out.second_order.push_back(smp);
        double nn = geom::to_double(dot3(xi, xi));
        double ev = geom::to_double(rr.value / W) / nn;
        if (!min_eig || ev < *min_eig) {
          min_eig = ev;
        }
        // s_lim − s along the load line for a rotation mode whose load line passes through the pole
        if (!CGAL::is_zero(xi[2]) && L_rational) {
          const MotionMode& m = out.modes[mi];
          if (m.J_g_W && m.pole_W) {
            // V̈ = ω² W' (s_lim − s) · |L| / W' ... measured upwards along −L: (J_g − G)·(−L)/|L|
            FT d = ((*m.J_g_W - p_WG) * (-region.L_W)) / Llen;
            if (!out.s_lim_minus_s || d < *out.s_lim_minus_s) {
              out.s_lim_minus_s = d;
            }
          }
        }
      }
    };
    if (B.size() == 1) {
      handle_ray(B[0], key_of(Dir::Plus));
      handle_ray(scale3(FT(-1), B[0]), key_of(Dir::Minus));
      return;
    }
    POISE_ASSERT(B.size() == 2);
    std::vector<Vec2> a;
    bool degenerate = false;
    for (std::size_t j = 0; j < c.n; ++j) {
      if (!in(S, j)) {
        Vec2 aj{dot3(c.rn[j], B[0]), dot3(c.rn[j], B[1])};
        degenerate = degenerate || is_zero2(aj);
        a.push_back(aj);
      }
    }
    std::vector<Piece> pieces = cone_pieces(a);
    const Vec2 gB{dot3(c.g, B[0]), dot3(c.g, B[1])};
    if (!is_zero2(gB)) {
      // first order: negative somewhere on a piece iff negative on one of its edges; step off the edge
      // into the piece so that the contacts tight only on that edge separate
      for (const Piece& p : pieces) {
        // interior candidates first, so that the reported motion separates the other contacts strictly
        std::vector<Vec2> cand;
        if (p.sector) {
          FT gu = dot2(gB, p.u), gw = dot2(gB, p.w);
          FT au = CGAL::abs(gu), aw = CGAL::abs(gw);
          if (CGAL::is_negative(gu)) {
            cand.push_back(comb2(FT(1), p.u, au / (FT(2) * (au + aw)), p.w));
          }
          if (CGAL::is_negative(gw)) {
            cand.push_back(comb2(aw / (FT(2) * (au + aw)), p.u, FT(1), p.w));
          }
          cand.push_back(p.w);
        }
        cand.push_back(p.u);
        for (const Vec2& d : cand) {
          if (CGAL::is_negative(dot2(gB, d))) {
            handle_ray(lift(B, d), key_of(Dir::FirstOrder));
          }
        }
      }
      // zero first order only along ±perp(gB)
      const Vec2 z = perp2(gB);
      std::size_t idx = 0;
      for (const Vec2& d : {z, neg2(z)}) {
        bool ok = true;
        for (const Vec2& aj : a) {
          ok = ok && !CGAL::is_negative(dot2(aj, d));
        }
        if (ok) {
          handle_ray(lift(B, d), key_of(idx == 0 ? Dir::ZeroPlus : Dir::ZeroMinus));
        }
        ++idx;
      }
      return;
    }
    // V̇ ≡ 0 on the twist plane: second-order quadratic form from the multipliers
    std::optional<MultiplierForm> mf = multipliers(c, S, true);
    if (!mf || degenerate) {
      consider(RayKind::Undecided,
               "degenerate contact arrangement (contacts on one normal line): second order not decided",
               static_cast<std::size_t>(-1));
      return;
    }
    bool conf = false;
    for (std::size_t i : S.ids) {
      conf = conf || c.curv[i] == ContactCurvature::Conforming;
    }
    if (conf) {
      handle_ray(B[0], key_of(Dir::Conforming));
      return;
    }
    std::size_t fam_index = 0;
    {
      // the family itself as a mode (poles on the normal line), for the report
      MotionMode fam;
      const std::vector<std::size_t>& pers = S.ids;
      fam.key.family = ModeKey::Family::TwoParameter;
      fam.key.persisting = pers;
      fam.name = "slide and rock on " + ids_of(c, pers) + " (two-parameter family, poles on the normal)";
      fam.persisting = pers;
      out.modes.push_back(fam);
      fam_index = out.modes.size() - 1;
      // its critical member (statics.md §4.3): the spin about the body curve's centre of curvature A_m,
      // where J·n̂ = w(ρ_m) = 0, so J_g = A_m (the tangential part of J is free in the family)
      const Contact& k = c.scene.contacts[pers[0]];
      if (pers.size() == 1 && (k.body.is_corner() || k.body.is_arc())) {
        FT sigma = k.body.is_arc() ? arc_sigma(k, k.body) : FT(0);
        Point2 A = k.p_WC + sigma * k.n_W;
        MotionMode spin;
        spin.key.family = ModeKey::Family::CriticalMember;
        spin.key.persisting = pers;
        spin.key.pole_W = A;
        spin.name = "spin about the centre of curvature of the body at " + k.id + " (critical member)";
        spin.persisting = pers;
        spin.pole_W = A;
        if (CGAL::is_zero(cross(p_WG - A, region.L_W))) {
          spin.J_g_W = A;
          if (L_rational) {
            FT d = ((A - p_WG) * (-region.L_W)) / Llen;  // ρ_m − h for a vertical normal
            if (!out.s_lim_minus_s || d < *out.s_lim_minus_s) {
              out.s_lim_minus_s = d;
            }
          }
        }
        out.modes.push_back(spin);
      }
    }
    std::size_t pidx = 0;
    for (const Piece& p : pieces) {
      const std::size_t piece = pidx++;
      const StabilityVerdict::SampleKey key = key_of(Dir::Sector, piece);
      if (!p.sector) {
        handle_ray(lift(B, p.u), key);
        continue;
      }
      Vec3 U = lift(B, p.u), Wv = lift(B, p.w);
      FT A = form_value(c, *mf, U), C = form_value(c, *mf, Wv);
      FT Bc = (form_value(c, *mf, add3(U, Wv)) - A - C) / FT(2);
      StabilityVerdict::SecondOrderSample smp;
      smp.key = key;
      smp.dim = 2;
      smp.form = {A / W, Bc / W, C / W};
      out.second_order.push_back(smp);
      double ev = generalized_min_eig_2x2(geom::to_double(A / W), geom::to_double(Bc / W),
                                          geom::to_double(C / W), U, Wv);
      if (!min_eig || ev < *min_eig) {
        min_eig = ev;
      }
      // copositivity of A a² + 2B ab + C b² on a, b ≥ 0; lowering directions are confirmed by eval_ray
      auto lowering = [&](const Vec2& d) {
        RayResult rr = eval_ray(c, S, lift(B, d));
        if (rr.kind == RayKind::LowersSecond || rr.kind == RayKind::LowersFirst) {
          std::size_t mi = record_mode(S, lift(B, d), rr);
          consider(RayKind::LowersSecond, out.modes[mi].name + " lowers the CG at second order", mi);
        } else if (rr.kind != RayKind::Inadmissible) {
          consider(RayKind::Undecided, "second-order form and direct evaluation disagree (degenerate)",
                   fam_index);
        }
      };
      CGAL::Sign sa = CGAL::sign(A), sc = CGAL::sign(C), sb = CGAL::sign(Bc);
      FT aA = CGAL::abs(A), aB = CGAL::abs(Bc), aC = CGAL::abs(C);
      if (sa == CGAL::NEGATIVE) {
        lowering(comb2(FT(1), p.u, aA / (FT(2) * (FT(2) * aB + aC + aA)), p.w));
      } else if (sc == CGAL::NEGATIVE) {
        lowering(comb2(aC / (FT(2) * (FT(2) * aB + aC + aA)), p.u, FT(1), p.w));
      } else if (sa == CGAL::ZERO || sc == CGAL::ZERO) {
        if (sb == CGAL::NEGATIVE) {
          // near the zero edge the form is 2B ab < 0
          Vec2 d = sa == CGAL::ZERO ? comb2(FT(1), p.u, aB / (aB + aC + FT(1)), p.w)
                                    : comb2(aB / (aB + aA + FT(1)), p.u, FT(1), p.w);
          lowering(d);
        } else {
          if (sa == CGAL::ZERO) handle_ray(U, key_of(Dir::SectorEdgeU, piece));
          if (sc == CGAL::ZERO) handle_ray(Wv, key_of(Dir::SectorEdgeW, piece));
        }
      } else if (sb == CGAL::NEGATIVE) {
        FT disc = Bc * Bc - A * C;
        if (CGAL::is_positive(disc)) {
          lowering(comb2(-Bc / A, p.u, FT(1), p.w));
        } else if (CGAL::is_zero(disc)) {
          handle_ray(lift(B, comb2(-Bc / A, p.u, FT(1), p.w)), key_of(Dir::SectorDoubleRoot, piece));
        }
      }
    }
  });

  out.min_eigenvalue = min_eig;
  if (!found.empty()) {
    auto best = std::min_element(found.begin(), found.end(), [](const Found& x, const Found& y) {
      return rank_of_kind(x.kind) < rank_of_kind(y.kind);
    });
    out.reason = best->text;
    out.deciding_mode = best->mode < out.modes.size() ? std::optional<std::size_t>(best->mode) : std::nullopt;
    out.stability = rank_of_kind(best->kind) <= 1 ? Stability::Unstable : Stability::Critical;
    if (out.stability == Stability::Critical && out.equilibrium.friction_saturated) {
      out.reason += "; and the equilibrium needs a contact force on a friction-cone edge";
    }
    return out;
  }
  if (out.equilibrium.friction_saturated) {
    out.stability = Stability::Critical;
    out.reason = "every admissible motion raises the CG, but the equilibrium needs a contact force on a "
                 "friction-cone edge (impending slip)";
    return out;
  }
  out.stability = Stability::Stable;
  out.reason = out.modes.empty() ? "no admissible motion: the body is immobilised at first order"
                                 : "every admissible motion raises the CG";
  if (dynamic) {
    out.reason = "no motion can start from rest (none is dynamically realizable), and every first-order "
                 "neutral motion that the loaded contacts allow raises the CG at second order";
  }
  if (!out.neutral.empty()) {
    out.reason += " (modulo the neutral slide)";
  }
  return out;
}


std::vector<FT> first_order_breakpoints(const Scene& scene) {
  const Ctx c = make_ctx(scene, Point2(0, 0));
  std::vector<FT> out;
  // g(s) = g(0) + s e_ω for a CG with L × G = s
  const Vec3& g0 = c.g;
  for_each_persisting_set(c, [&](const Mask& S) {
    check_interrupt();  // O(k^2) sets on k contacts
    std::vector<Vec3> B = nullspace(first_order_rows(c, S, true));
    auto root = [&](const FT& a0, const FT& a1) {  // a0 + s a1 = 0
      if (!CGAL::is_zero(a1)) {
        out.push_back(-a0 / a1);
      }
    };
    if (B.size() == 1) {
      root(dot3(g0, B[0]), B[0][2]);
    } else if (B.size() == 2) {
      FT p0 = dot3(g0, B[0]), p1 = B[0][2], q0 = dot3(g0, B[1]), q1 = B[1][2];
      root(p0, p1);
      root(q0, q1);
      for (std::size_t j = 0; j < c.n; ++j) {
        if (!in(S, j)) {
          FT a1 = dot3(c.rn[j], B[0]), a2 = dot3(c.rn[j], B[1]);
          root(p0 * a2 - q0 * a1, p1 * a2 - q1 * a1);
        }
      }
    }
  });
  return out;
}


SecondOrderForm second_order_form(const Scene& scene, const Point2& p_WG,
                                  const std::vector<std::size_t>& persisting) {
  Ctx c = make_ctx(scene, p_WG);
  c.quotient.reset();
  std::vector<std::size_t> ids = persisting;
  for (std::size_t i : ids) {
    POISE_CHECK_ARG(i < c.n, "second_order_form: contact index out of range");
  }
  std::sort(ids.begin(), ids.end());
  POISE_CHECK_ARG(std::adjacent_find(ids.begin(), ids.end()) == ids.end(),
                  "second_order_form: a contact is listed twice");
  const Mask S(c.n, ids);
  std::vector<Vec3> rows = first_order_rows(c, S, false);
  POISE_CHECK_ARG(rank_of(rows) == rows.size(), "second_order_form: dependent persisting constraints");
  SecondOrderForm f;
  f.basis = nullspace(rows);
  f.first_order_vanishes = true;
  for (const Vec3& b : f.basis) {
    f.first_order_vanishes = f.first_order_vanishes && CGAL::is_zero(dot3(c.g, b));
  }
  if (!f.first_order_vanishes) {
    return f;
  }
  std::optional<MultiplierForm> mf = multipliers(c, S, false);
  POISE_ASSERT(mf.has_value());
  const std::size_t k = f.basis.size();
  f.matrix.assign(k, std::vector<FT>(k, FT(0)));
  for (std::size_t i = 0; i < k; ++i) {
    f.matrix[i][i] = form_value(c, *mf, f.basis[i]) / c.W;
  }
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      FT v = form_value(c, *mf, add3(f.basis[i], f.basis[j])) / c.W;
      f.matrix[i][j] = f.matrix[j][i] = (v - f.matrix[i][i] - f.matrix[j][j]) / FT(2);
    }
  }
  return f;
}

}  // namespace poise::stability
