#include "poise/stability/dynamic_realizability.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <type_traits>

#include "poise/core/check.hpp"
#include "poise/stability/exact_rref.hpp"
#include "poise/stability/exact_simplex.hpp"
#include "poise/stability/field_simplex.hpp"

namespace poise::stability {

namespace {

using geom::cross;
using geom::Root;
using ET = FT::ET;
template <class NT>
using Vec3T = std::array<NT, 3>;
using Vec3 = Vec3T<FT>;

template <class NT>
NT dot3(const Vec3T<NT>& a, const Vec3T<NT>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// --- the number type: FT on rational scenes (the fast path, exact_simplex), geom::Root on scenes with
// irrational contact points or normal directions (Contact::p_root, Contact::n_root): the rows (d, (C − G) × d)
// and the force directions n ± μ t lie in the scene's field ---

// a force or witness vector: Vector2 over FT, a pair of field numbers over Root
template <class NT>
struct VecOf {
  using type = Vector2;
};
template <>
struct VecOf<Root> {
  using type = geom::RootPoint;
};
template <class NT>
using Vec = typename VecOf<NT>::type;

Vector2 zero_vec(FT*) { return Vector2(0, 0); }
geom::RootPoint zero_vec(Root*) { return geom::RootPoint{Root(0), Root(0)}; }
Vector2 add_scaled(const Vector2& acc, const FT& x, const Vector2& d) { return acc + x * d; }
geom::RootPoint add_scaled(const geom::RootPoint& acc, const Root& x, const geom::RootPoint& d) {
  return geom::RootPoint{acc.x + x * d.x, acc.y + x * d.y};
}

// the contact point: p_WC on rational scenes; the exact point, on the scene's field, otherwise
const Point2& contact_point(const Contact& c, const geom::FieldPtr&, FT*) { return c.p_WC; }
geom::RootPoint contact_point(const Contact& c, const geom::FieldPtr& F, Root*) {
  const geom::RootPoint p = c.point_root();
  return geom::RootPoint{geom::in_field(p.x, F), geom::in_field(p.y, F)};
}

// the contact normal and tangent: n_W, t_W() on rational scenes; the exact ones (normal_root), on the
// scene's field, otherwise
const Vector2& contact_normal(const Contact& c, const geom::FieldPtr&, FT*) { return c.n_W; }
geom::RootPoint contact_normal(const Contact& c, const geom::FieldPtr& F, Root*) {
  const geom::RootPoint n = c.normal_root();
  return geom::RootPoint{geom::in_field(n.x, F), geom::in_field(n.y, F)};
}
Vector2 tangent_of(const Vector2& n) { return Vector2(n.y(), -n.x()); }
geom::RootPoint tangent_of(const geom::RootPoint& n) { return geom::RootPoint{n.y, -n.x}; }
// the friction-cone edge n + s μ t (s = ±1)
Vector2 cone_edge(const Vector2& n, const FT& mu, int s) { return s > 0 ? n + mu * tangent_of(n) : n - mu * tangent_of(n); }
geom::RootPoint cone_edge(const geom::RootPoint& n, const FT& mu, int s) {
  const geom::RootPoint t = tangent_of(n);
  return geom::RootPoint{n.x + t.x * (FT(s) * mu), n.y + t.y * (FT(s) * mu)};
}

// a_C·d = row·(a_G, α) with row = (d, (C − G) × d)
Vec3 row_at(const Vector2& d, const Point2& C, const Point2& G) { return {d.x(), d.y(), cross(C - G, d)}; }
Vec3T<Root> row_at(const geom::RootPoint& d, const geom::RootPoint& C, const Point2& G) {
  return {d.x, d.y, (C.x - G.x()) * d.y - (C.y - G.y()) * d.x};
}

template <class NT>
Vec3T<NT> lift(const Vec3& r) {
  return {NT(r[0]), NT(r[1]), NT(r[2])};
}

// --- the scene at the CG: rows in CG twist coordinates u = (a_Gx, a_Gy, α) ---

template <class NT>
struct Setup {
  const Scene& scene;
  Point2 G;
  FT m;
  std::vector<Vec3T<NT>> rn, rt;  // a_C·n = rn·ζ_G, a_C·t = rt·ζ_G
  Vec3T<NT> w0{};                 // load wrench at G: (F_x, F_y, τ_G)
  Setup(const Scene& s, const Point2& p) : scene(s), G(p), m(s.mass) {}
};

template <class NT>
Setup<NT> make_setup(const Scene& scene, const Point2& G, const InertiaModel& inertia, const geom::FieldPtr& F) {
  POISE_CHECK_ARG(CGAL::is_positive(scene.mass), "dynamic criterion: the mass must be positive");
  POISE_CHECK_ARG(!inertia.I_G || CGAL::is_positive(*inertia.I_G),
                  "dynamic criterion: the rotational inertia about the CG must be positive");
  Setup<NT> s(scene, G);
  NT* tag = nullptr;
  for (const Contact& c : scene.contacts) {
    POISE_CHECK_ARG(!CGAL::is_zero(c.normal_squared_length()), "contact " + c.id + ": zero normal");
    const auto& C = contact_point(c, F, tag);
    const auto& n = contact_normal(c, F, tag);
    s.rn.push_back(row_at(n, C, G));
    s.rt.push_back(row_at(tangent_of(n), C, G));
  }
  Vector2 Fl(0, -scene.weight());
  NT tau(0);
  for (const AppliedForce& a : scene.applied) {
    Fl = Fl + a.f_W;
    if (a.at_cg) continue;
    if constexpr (std::is_same_v<NT, FT>) {
      POISE_CHECK_ARG(!a.has_root_point(), "internal: the rational dynamic criterion on an irrational force point");
      tau += cross(a.p_WP - G, a.f_W);
    } else {  // (P − G) × F on the exact point (AppliedForce::p_root), never the stand-in p_WP
      const geom::RootPoint P = a.point_root();
      tau += geom::in_field((P.x - G.x()) * a.f_W.y() - (P.y - G.y()) * a.f_W.x(), F);
    }
  }
  s.w0 = {NT(Fl.x()), NT(Fl.y()), tau};
  return s;
}

// force directions a start allows at each contact (0, 1 or 2 generators)
template <class NT>
struct Generator {
  std::size_t contact;
  Vec<NT> f_W;      // unit-multiplier force (rational, or in the field on irrational normals)
  Vec3T<NT> wrench;  // (f, (C − G) × f)
};

template <class NT>
std::vector<Generator<NT>> generators(const Setup<NT>& s, const MotionStart& st, const geom::FieldPtr& F) {
  std::vector<Generator<NT>> out;
  NT* tag = nullptr;
  for (std::size_t i = 0; i < st.contacts.size(); ++i) {
    const Contact& c = s.scene.contacts[i];
    std::vector<Vec<NT>> dirs;
    const auto& n = contact_normal(c, F, tag);
    switch (st.contacts[i]) {
      case ContactStart::Separates: break;
      case ContactStart::Slides: dirs.push_back(n); break;
      case ContactStart::Sticks: dirs = {cone_edge(n, c.mu, 1), cone_edge(n, c.mu, -1)}; break;
      case ContactStart::SlipsPositive: dirs.push_back(cone_edge(n, c.mu, -1)); break;
      case ContactStart::SlipsNegative: dirs.push_back(cone_edge(n, c.mu, 1)); break;
    }
    for (const Vec<NT>& d : dirs) {
      out.push_back({i, d, row_at(d, contact_point(c, F, tag), s.G)});
    }
  }
  return out;
}

// the status cone K of u: equalities p·u = 0 and strict inequalities p·u > 0
template <class NT>
struct StatusCone {
  std::vector<Vec3T<NT>> eq, pos;
};

template <class NT>
StatusCone<NT> status_cone(const Setup<NT>& s, const MotionStart& st) {
  StatusCone<NT> k;
  for (std::size_t i = 0; i < st.contacts.size(); ++i) {
    switch (st.contacts[i]) {
      case ContactStart::Separates: k.pos.push_back(s.rn[i]); break;
      case ContactStart::Slides: k.eq.push_back(s.rn[i]); break;
      case ContactStart::Sticks:
        k.eq.push_back(s.rn[i]);
        k.eq.push_back(s.rt[i]);
        break;
      case ContactStart::SlipsPositive:
        k.eq.push_back(s.rn[i]);
        k.pos.push_back(s.rt[i]);
        break;
      case ContactStart::SlipsNegative: {
        k.eq.push_back(s.rn[i]);
        const Vec3T<NT>& r = s.rt[i];
        k.pos.push_back({-r[0], -r[1], -r[2]});
        break;
      }
    }
  }
  return k;
}

// How the ω component of u is tied to the moment τ_G(α).
enum class OmegaCase { Known, Positive, Negative, Zero };

std::vector<ET> ets(const std::vector<FT>& v) {
  std::vector<ET> out;
  for (const FT& x : v) {
    out.push_back(CGAL::exact(x));
  }
  return out;
}

// one LP row in the solver's form: the fraction-free rational simplex on FT, the field simplex on Root
SimplexRow lp_row(const std::vector<FT>& a, SimplexRow::Rel r, const FT& b) { return {ets(a), r, CGAL::exact(b)}; }
FieldRow<Root> lp_row(const std::vector<Root>& a, SimplexRow::Rel r, const Root& b) { return {a, r, b}; }
template <class NT>
using LpRow = decltype(lp_row(std::vector<NT>(), SimplexRow::Rel::Eq, NT()));

// maximise c·x: (status optimal, value > 0, x) in NT
struct LpResult {
  bool optimal = false, positive = false;
};
LpResult lp_max(std::size_t n, const std::vector<SimplexRow>& rows, const std::vector<FT>& c, std::vector<FT>* x) {
  const SimplexSolution sol = simplex_maximize(n, rows, ets(c));
  LpResult r{sol.status == SimplexSolution::Status::Optimal, sol.status == SimplexSolution::Status::Optimal && sol.value > 0};
  if (x && r.optimal) {
    x->clear();
    for (const ET& v : sol.x) x->push_back(FT(v));
  }
  return r;
}
LpResult lp_max(std::size_t n, const std::vector<FieldRow<Root>>& rows, const std::vector<Root>& c,
                std::vector<Root>* x) {
  FieldSolution<Root> sol = field_simplex_maximize(n, rows, c);
  LpResult r{sol.status == SimplexSolution::Status::Optimal,
             sol.status == SimplexSolution::Status::Optimal && CGAL::is_positive(sol.value)};
  if (x && r.optimal) {
    *x = std::move(sol.x);
  }
  return r;
}

// {x ≥ 0 : rows} is nonempty, exactly. Rational rows: the exact simplex.
bool lp_feasible(std::size_t n, const std::vector<SimplexRow>& rows) {
  return lp_max(n, rows, std::vector<FT>(n, FT(0)), nullptr).optimal;
}

// x satisfies every row exactly (x ≥ 0 is the caller's)
template <class X>
bool satisfies(const std::vector<FieldRow<Root>>& rows, const std::vector<X>& x) {
  for (const FieldRow<Root>& row : rows) {
    Root ax(0);
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (!CGAL::is_zero(x[j])) ax += row.a[j] * x[j];
    }
    const CGAL::Comparison_result c = geom::compare(ax, row.b);
    if (row.rel == SimplexRow::Rel::Eq ? c != CGAL::EQUAL
                                       : (row.rel == SimplexRow::Rel::Le ? c == CGAL::LARGER : c == CGAL::SMALLER)) {
      return false;
    }
  }
  return true;
}

// Rows over the field: first a point proposed by the double simplex and certified exactly — the double point
// itself as a rational (strictly inside every row it does not meet: the common case on the box certificates'
// homogeneous rows), else the vertex of its positive variables P solved in the field from its tight rows (a
// unique solution), checked x_P > 0 and on every row; a proposal that fails says nothing and the field
// simplex decides.
bool lp_feasible(std::size_t n, const std::vector<FieldRow<Root>>& rows) {
  std::vector<FieldRow<double>> drows(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    drows[r].rel = rows[r].rel;
    drows[r].b = geom::to_double(rows[r].b);
    for (const Root& a : rows[r].a) drows[r].a.push_back(geom::to_double(a));
  }
  const FieldSolution<double> d = field_simplex_maximize<double>(n, drows, std::vector<double>(n, 0.0), 8 * (n + rows.size()));
  if (!d.stopped && d.status == SimplexSolution::Status::Optimal && d.x.size() == n) {
    std::vector<FT> xq(n, FT(0));
    for (std::size_t j = 0; j < n; ++j) {
      if (d.x[j] > 0) xq[j] = FT(d.x[j]);  // exact: a double is a rational
    }
    if (satisfies(rows, xq)) return true;
    std::vector<std::size_t> P;
    double scale = 1;
    for (std::size_t j = 0; j < n; ++j) {
      if (d.x[j] > 1e-9) P.push_back(j);
      scale = std::max(scale, std::abs(d.x[j]));
    }
    // the rows the proposal meets with equality (to rounding), as [A_P | b]
    std::vector<std::vector<Root>> M;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      double ax = 0, mag = std::abs(drows[r].b);
      for (std::size_t j : P) {
        ax += drows[r].a[j] * d.x[j];
        mag += std::abs(drows[r].a[j]) * scale;
      }
      if (rows[r].rel == SimplexRow::Rel::Eq || std::abs(ax - drows[r].b) <= 1e-9 * std::max(mag, 1.0)) {
        std::vector<Root> m;
        for (std::size_t j : P) m.push_back(rows[r].a[j]);
        m.push_back(rows[r].b);
        M.push_back(std::move(m));
      }
    }
    const std::vector<std::size_t> piv = detail::rref(M, P.size());
    if (piv.size() == P.size()) {  // unique (and, when the rows agree, consistent: checked below)
      std::vector<Root> x(n, Root(0));
      bool ok = true;
      for (std::size_t i = 0; i < piv.size() && ok; ++i) {
        x[P[piv[i]]] = M[i][P.size()];
        ok = CGAL::is_positive(x[P[piv[i]]]);
      }
      if (ok && satisfies(rows, x)) return true;
    }
  }
  return lp_max(n, rows, std::vector<Root>(n, Root(0)), nullptr).optimal;
}

// One LP: variables α (one per generator), [ω_aux], t. u = (w0_F + Σ α F_k, Ω) with Ω = κ τ_G(α) (known),
// ±ω_aux (unknown, τ_G ≷ 0 strictly, ω_aux > 0), or 0 (unknown, τ_G = 0). Maximise t ≤ 1 over p·u ≥ t on
// the strict rows. Realizable iff max t > 0. Every coefficient is a polynomial in the CG of degree ≤ 2 (the
// rows p and the moments τ_G are affine in G; the known case multiplies them), which the box certificates use.
template <class NT>
struct CaseLp {
  std::size_t na = 0, nv = 0, it = 0;
  std::array<std::vector<NT>, 3> U;  // u_k = u0_k + Σ U[k][j] x_j
  Vec3T<NT> u0{};
  std::vector<NT> tau;  // τ_G(α) − τ0
  NT tau0;
  std::vector<std::vector<NT>> A;  // rows A x (rel) b; the last one is t ≤ 1
  std::vector<SimplexRow::Rel> rel;
  std::vector<NT> b;
};

template <class NT>
CaseLp<NT> build_case(const Setup<NT>& s, const std::vector<Generator<NT>>& gens, const StatusCone<NT>& K,
                      OmegaCase oc, const std::optional<FT>& kappa) {
  CaseLp<NT> L;
  const std::size_t na = gens.size();
  const bool aux = oc == OmegaCase::Positive || oc == OmegaCase::Negative;
  const std::size_t iw = na, it = na + (aux ? 1 : 0), nv = it + 1;
  L.na = na;
  L.nv = nv;
  L.it = it;
  auto& U = L.U;
  Vec3T<NT>& u0 = L.u0;
  u0 = {s.w0[0], s.w0[1], NT(0)};
  for (auto& r : U) {
    r.assign(nv, NT(0));
  }
  std::vector<NT>& tau = L.tau;
  tau.assign(nv, NT(0));
  for (std::size_t j = 0; j < na; ++j) {
    U[0][j] = gens[j].wrench[0];
    U[1][j] = gens[j].wrench[1];
    tau[j] = gens[j].wrench[2];
  }
  const NT tau0 = s.w0[2];
  L.tau0 = tau0;
  switch (oc) {
    case OmegaCase::Known:
      for (std::size_t j = 0; j < na; ++j) {
        U[2][j] = *kappa * tau[j];
      }
      u0[2] = *kappa * tau0;
      break;
    case OmegaCase::Positive: U[2][iw] = NT(1); break;
    case OmegaCase::Negative: U[2][iw] = NT(-1); break;
    case OmegaCase::Zero: break;
  }
  using Rel = SimplexRow::Rel;
  auto add_row = [&](const std::vector<NT>& a, Rel r, const NT& rhs) {
    L.A.push_back(a);
    L.rel.push_back(r);
    L.b.push_back(rhs);
  };
  auto functional = [&](const Vec3T<NT>& p) {  // coefficients and constant of p·u
    std::vector<NT> a(nv, NT(0));
    for (std::size_t j = 0; j < nv; ++j) {
      a[j] = p[0] * U[0][j] + p[1] * U[1][j] + p[2] * U[2][j];
    }
    return std::make_pair(a, dot3(p, u0));
  };
  for (const Vec3T<NT>& p : K.eq) {
    auto [a, c] = functional(p);
    add_row(a, Rel::Eq, -c);
  }
  for (const Vec3T<NT>& p : K.pos) {
    auto [a, c] = functional(p);
    a[it] -= NT(1);
    add_row(a, Rel::Ge, -c);
  }
  if (aux) {
    // ω_aux ≥ t and ±τ_G ≥ t
    std::vector<NT> a(nv, NT(0));
    a[iw] = NT(1);
    a[it] = NT(-1);
    add_row(a, Rel::Ge, NT(0));
    std::vector<NT> bb = tau;
    NT sg = oc == OmegaCase::Positive ? NT(1) : NT(-1);
    for (NT& v : bb) {
      v *= sg;
    }
    bb[it] = NT(-1);
    add_row(bb, Rel::Ge, -sg * tau0);
  } else if (oc == OmegaCase::Zero) {
    add_row(tau, Rel::Eq, -tau0);
  }
  std::vector<NT> tmax(nv, NT(0));
  tmax[it] = NT(1);
  add_row(tmax, Rel::Le, NT(1));
  return L;
}

// the witness fields of a DynamicStart: the rational ones, or their exact mirrors on an algebraic scene
void put_witness(DynamicStart& d, const Vec3& zeta, const std::vector<Vector2>& f, const FT& I) {
  d.zeta_G = zeta;
  d.f_W = f;
  d.I_G = I;
}
void put_witness(DynamicStart& d, const Vec3T<Root>& zeta, const std::vector<geom::RootPoint>& f, const Root& I) {
  d.zeta_G_root = zeta;
  d.f_W_root = f;
  d.I_G_root = I;
  d.f_W.assign(f.size(), Vector2(0, 0));
}

template <class NT>
std::optional<DynamicStart> solve_case(const Setup<NT>& s, const MotionStart& st,
                                       const std::vector<Generator<NT>>& gens, const StatusCone<NT>& K, OmegaCase oc,
                                       const std::optional<FT>& kappa) {
  const CaseLp<NT> L = build_case(s, gens, K, oc, kappa);
  const std::size_t na = L.na, nv = L.nv, it = L.it;
  const auto& U = L.U;
  const auto& tau = L.tau;
  std::vector<LpRow<NT>> rows;
  for (std::size_t r = 0; r < L.A.size(); ++r) {
    rows.push_back(lp_row(L.A[r], L.rel[r], L.b[r]));
  }
  std::vector<NT> c(nv, NT(0));
  c[it] = NT(1);
  std::vector<NT> x;
  if (!lp_max(nv, rows, c, &x).positive) {
    return std::nullopt;
  }
  // the witness: u = m ζ_G for κ = m / I_G
  DynamicStart d;
  d.start = st;
  NT* tag = nullptr;
  std::vector<Vec<NT>> f(s.scene.contacts.size(), zero_vec(tag));
  Vec3T<NT> u = L.u0;
  NT tauG = L.tau0;
  for (std::size_t j = 0; j < nv; ++j) {
    for (std::size_t k = 0; k < 3; ++k) {
      u[k] += U[k][j] * x[j];
    }
    tauG += tau[j] * x[j];
    if (j < na) {
      f[gens[j].contact] = add_scaled(f[gens[j].contact], x[j], gens[j].f_W);
    }
  }
  Vec3T<NT> zeta{u[0] / s.m, u[1] / s.m, u[2] / s.m};
  NT I_G;
  if (oc == OmegaCase::Known) {
    I_G = NT(s.m / *kappa);
  } else if (oc == OmegaCase::Zero) {
    I_G = NT(s.m);  // any inertia: α = 0; one metre of radius of gyration for the record
    zeta[2] = NT(0);
  } else {
    // κ τ_G = u_ω  ⇒  I_G = m τ_G / u_ω
    I_G = s.m * tauG / u[2];
  }
  put_witness(d, zeta, f, I_G);
  return d;
}

// the cases of a pattern's LP in a fixed order (the same shapes at every CG): with no strict row, one per
// signed coordinate of u (u ≠ 0); per cone, the given inertia or the three cases of an unknown one
template <class NT, class Fn>
bool for_each_case(const Setup<NT>& s, const MotionStart& st, const InertiaModel& inertia, const geom::FieldPtr& F,
                   Fn&& fn) {
  std::vector<Generator<NT>> gens = generators(s, st, F);
  StatusCone<NT> K = status_cone(s, st);
  std::vector<StatusCone<NT>> cones;
  if (K.pos.empty()) {
    for (std::size_t k = 0; k < 3; ++k) {
      for (int sg : {1, -1}) {
        StatusCone<NT> c = K;
        Vec3T<NT> p{NT(0), NT(0), NT(0)};
        p[k] = NT(sg);
        c.pos.push_back(p);
        cones.push_back(c);
      }
    }
  } else {
    cones.push_back(K);
  }
  for (const StatusCone<NT>& c : cones) {
    if (inertia.known()) {
      if (fn(gens, c, OmegaCase::Known, std::optional<FT>(s.m / *inertia.I_G))) {
        return true;
      }
      continue;
    }
    for (OmegaCase oc : {OmegaCase::Positive, OmegaCase::Negative, OmegaCase::Zero}) {
      if (fn(gens, c, oc, std::optional<FT>())) {
        return true;
      }
    }
  }
  return false;
}

template <class NT>
std::optional<DynamicStart> solve_pattern(const Setup<NT>& s, const MotionStart& st, const InertiaModel& inertia,
                                          const geom::FieldPtr& F) {
  std::optional<DynamicStart> d;
  for_each_case(s, st, inertia, F,
                [&](const std::vector<Generator<NT>>& gens, const StatusCone<NT>& c, OmegaCase oc,
                    const std::optional<FT>& k) {
                  d = solve_case(s, st, gens, c, oc, k);
                  return d.has_value();
                });
  return d;
}

// whether the scene needs the field path: irrational contact points or normals (Contact::p_root, n_root)
bool algebraic(const Scene& scene) { return scene.has_root_points() || scene.has_root_normals(); }
// the field of such a scene (null on rational scenes: the FT path)
geom::FieldPtr point_field(const Scene& scene) { return algebraic(scene) ? scene_field(scene) : nullptr; }

std::string start_name(const Scene& scene, const MotionStart& st) {
  std::vector<std::string> kept, lifted;
  for (std::size_t i = 0; i < st.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    bool corner = c.body.is_corner() || c.ground.is_corner();
    switch (st.contacts[i]) {
      case ContactStart::Separates: lifted.push_back(c.id); break;
      case ContactStart::Slides: kept.push_back("sliding on " + c.id); break;
      case ContactStart::Sticks: kept.push_back((corner ? "pivoting about " : "rolling on ") + c.id); break;
      case ContactStart::SlipsPositive: kept.push_back("slipping on " + c.id + " along +t"); break;
      case ContactStart::SlipsNegative: kept.push_back("slipping on " + c.id + " along -t"); break;
    }
  }
  std::string name;
  if (kept.empty()) {
    return "free fall clear of every contact";
  }
  for (std::size_t k = 0; k < kept.size(); ++k) {
    name += (k == 0 ? "" : k + 1 == kept.size() ? " and " : ", ") + kept[k];
  }
  if (!lifted.empty()) {
    name += ", lifting ";
    for (std::size_t k = 0; k < lifted.size(); ++k) {
      name += (k == 0 ? "" : ", ") + lifted[k];
    }
  }
  return name;
}

void check_start(const Scene& scene, const MotionStart& st) {
  POISE_CHECK_ARG(st.contacts.size() == scene.contacts.size(),
                  "motion start: one status per contact (" + std::to_string(scene.contacts.size()) + ")");
  for (std::size_t i = 0; i < st.contacts.size(); ++i) {
    const Contact& c = scene.contacts[i];
    ContactStart k = st.contacts[i];
    POISE_CHECK_ARG(k == ContactStart::Separates || (k == ContactStart::Slides) == c.is_frictionless(),
                    "motion start: contact " + c.id + (c.is_frictionless() ? " is frictionless (slides or separates)"
                                                                            : " has friction (sticks, slips or separates)"));
  }
}


template <class NT>
std::optional<DynamicStart> realize_direction_t(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                                const Twist& xi, const geom::FieldPtr& F) {
  const Setup<NT> s = make_setup<NT>(scene, p_WG, inertia, F);
  // ξ at the CG: v_G = v_O + ω k×G
  Vector2 Gv = p_WG - CGAL::ORIGIN;
  Vec3 u{xi.v_W.x() - xi.omega * Gv.y(), xi.v_W.y() + xi.omega * Gv.x(), xi.omega};
  POISE_CHECK_ARG(!(CGAL::is_zero(u[0]) && CGAL::is_zero(u[1]) && CGAL::is_zero(u[2])),
                  "realize_direction: the twist direction must be nonzero");
  MotionStart st;
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    CGAL::Sign sn = CGAL::sign(dot3(s.rn[i], lift<NT>(u)));
    if (sn == CGAL::NEGATIVE) {
      return std::nullopt;  // penetrates
    }
    if (sn == CGAL::POSITIVE) {
      st.contacts.push_back(ContactStart::Separates);
    } else if (scene.contacts[i].is_frictionless()) {
      st.contacts.push_back(ContactStart::Slides);
    } else {
      CGAL::Sign stt = CGAL::sign(dot3(s.rt[i], lift<NT>(u)));
      st.contacts.push_back(stt == CGAL::ZERO       ? ContactStart::Sticks
                            : stt == CGAL::POSITIVE ? ContactStart::SlipsPositive
                                                    : ContactStart::SlipsNegative);
    }
  }
  // ζ ∥ u: the two functionals of u^⊥ (the nullspace of the row u) vanish on ζ
  std::vector<Vec3T<NT>> eq;
  {
    std::vector<std::vector<FT>> M{{u[0], u[1], u[2]}};
    std::vector<std::size_t> piv = detail::rref(M, 3);
    for (std::size_t f = 0; f < 3; ++f) {
      if (f == piv[0]) {
        continue;
      }
      Vec3 x{FT(0), FT(0), FT(0)};
      x[f] = FT(1);
      x[piv[0]] = -M[0][f];
      eq.push_back(lift<NT>(x));
    }
  }
  // the direction itself: u·ζ > 0 (with ζ ∥ u this fixes the sense)
  std::vector<Generator<NT>> gens = generators(s, st, F);
  StatusCone<NT> K = status_cone(s, st);
  K.eq.insert(K.eq.end(), eq.begin(), eq.end());
  K.pos.push_back(lift<NT>(u));
  std::optional<DynamicStart> d;
  if (inertia.known()) {
    d = solve_case(s, st, gens, K, OmegaCase::Known, s.m / *inertia.I_G);
  } else {
    for (OmegaCase oc : {OmegaCase::Positive, OmegaCase::Negative, OmegaCase::Zero}) {
      if ((d = solve_case(s, st, gens, K, oc, std::nullopt))) {
        break;
      }
    }
  }
  if (d) {
    d->name = start_name(scene, st);
  }
  return d;
}


template <class NT>
std::vector<MotionStart> candidate_starts_t(const Scene& scene, const geom::FieldPtr& F) {
  const std::size_t n = scene.contacts.size();
  using Vec3 = Vec3T<NT>;
  NT* tag = nullptr;
  // rows in the origin's twist-rate coordinates z = (a_Ox, a_Oy, α): a_C·n = N·z, a_C·t = T·z
  std::vector<Vec3> N, T;
  std::vector<Vec3> planes;
  for (const Contact& c : scene.contacts) {
    POISE_CHECK_ARG(!CGAL::is_zero(c.normal_squared_length()), "contact " + c.id + ": zero normal");
    const Point2 O(0, 0);
    const auto& C = contact_point(c, F, tag);
    const auto& nc = contact_normal(c, F, tag);
    N.push_back(row_at(nc, C, O));
    T.push_back(row_at(tangent_of(nc), C, O));
    planes.push_back(N.back());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!scene.contacts[i].is_frictionless()) {
      planes.push_back(T[i]);
    }
  }
  std::set<std::vector<int>> seen;
  std::vector<MotionStart> out;
  auto pattern_of = [&](const Vec3& z) {
    MotionStart st;
    for (std::size_t j = 0; j < n; ++j) {
      CGAL::Sign sn = CGAL::sign(dot3(N[j], z));
      if (sn == CGAL::NEGATIVE) {
        return false;  // penetrates
      }
      if (sn == CGAL::POSITIVE) {
        st.contacts.push_back(ContactStart::Separates);
      } else if (scene.contacts[j].is_frictionless()) {
        st.contacts.push_back(ContactStart::Slides);
      } else {
        CGAL::Sign stt = CGAL::sign(dot3(T[j], z));
        st.contacts.push_back(stt == CGAL::ZERO       ? ContactStart::Sticks
                              : stt == CGAL::POSITIVE ? ContactStart::SlipsPositive
                                                      : ContactStart::SlipsNegative);
      }
    }
    std::vector<int> key;
    for (ContactStart k : st.contacts) {
      key.push_back(static_cast<int>(k));
    }
    if (seen.insert(key).second) {
      out.push_back(st);
    }
    return true;
  };
  // the open cell clear of every contact
  out.push_back(MotionStart{std::vector<ContactStart>(n, ContactStart::Separates)});
  seen.insert(std::vector<int>(n, static_cast<int>(ContactStart::Separates)));
  // every other start keeps a contact i: z on the plane N_i·z = 0, a great circle of the sphere of directions;
  // the other planes cut it into rays (poles on a second normal line, or at a contact point: stick) and arcs
  // (poles moving along the normal line of i), and the non-penetration of the others cuts it to a 2-D cone
  for (std::size_t i = 0; i < n; ++i) {
    // basis (e1, e2) of the plane: the free coordinates of N_i's echelon form
    // (the first nonzero coordinate of N_i, a normal's: rational and nonzero)
    const std::size_t piv = CGAL::is_zero(N[i][0]) ? 1 : 0;
    const NT inv = NT(1) / N[i][piv];
    std::array<Vec3, 2> e;
    for (std::size_t k = 0, f = 0; f < 3; ++f) {
      if (f == piv) {
        continue;
      }
      e[k] = {NT(0), NT(0), NT(0)};
      e[k][f] = NT(1);
      e[k][piv] = -(N[i][f] * inv);
      ++k;
    }
    using V2 = std::array<NT, 2>;
    auto restrict = [&](const Vec3& r) { return V2{dot3(r, e[0]), dot3(r, e[1])}; };
    auto cross2 = [](const V2& a, const V2& b) { return a[0] * b[1] - a[1] * b[0]; };
    auto dot2 = [](const V2& a, const V2& b) { return a[0] * b[0] + a[1] * b[1]; };
    // the cone {x : a_j·x ≥ 0 for every other contact} of the plane, as Full, Half(h), Line(l), Wedge(r1, r2)
    // (angle < π), Ray(r) or Zero, by intersecting one half-plane at a time
    enum class Cone { Full, Half, Line, Wedge, Ray, Zero } kind = Cone::Full;
    V2 h{}, r1{}, r2{};
    for (std::size_t j = 0; j < n && kind != Cone::Zero; ++j) {
      const V2 a = restrict(N[j]);
      if (j == i || (CGAL::is_zero(a[0]) && CGAL::is_zero(a[1]))) {
        continue;
      }
      const V2 pa{-a[1], a[0]};  // a·pa = 0
      switch (kind) {
        case Cone::Full: kind = Cone::Half; h = a; break;
        case Cone::Half:
          if (CGAL::is_zero(cross2(h, a))) {
            if (CGAL::is_negative(dot2(h, a))) {
              kind = Cone::Line;
              r1 = V2{-h[1], h[0]};
            }
          } else {
            kind = Cone::Wedge;
            r1 = V2{-h[1], h[0]};
            if (CGAL::is_negative(dot2(a, r1))) {
              r1 = V2{-r1[0], -r1[1]};
            }
            r2 = CGAL::is_negative(dot2(h, pa)) ? V2{-pa[0], -pa[1]} : pa;
          }
          break;
        case Cone::Line: {
          CGAL::Sign sg = CGAL::sign(dot2(a, r1));
          if (sg != CGAL::ZERO) {
            kind = Cone::Ray;
            if (sg == CGAL::NEGATIVE) {
              r1 = V2{-r1[0], -r1[1]};
            }
          }
          break;
        }
        case Cone::Wedge: {
          const NT a1 = dot2(a, r1), a2 = dot2(a, r2);
          if (CGAL::is_negative(a1) && CGAL::is_negative(a2)) {
            kind = Cone::Zero;
          } else if (CGAL::is_negative(a1) || CGAL::is_negative(a2)) {
            // the boundary ray of a inside the wedge replaces the violated side
            // ±pa, the sense inside the wedge (a positive combination of r1 and r2); taken from a itself so
            // that the coordinates never grow
            const CGAL::Sign s12 = CGAL::sign(cross2(r1, r2));
            const V2 r = CGAL::sign(cross2(r1, pa)) == s12 || CGAL::sign(cross2(pa, r2)) == s12 ? pa : V2{-pa[0], -pa[1]};
            (CGAL::is_negative(a1) ? r1 : r2) = r;
            if (CGAL::is_zero(cross2(r1, r2))) {
              kind = Cone::Ray;
            }
          }
          break;
        }
        case Cone::Ray:
          if (CGAL::is_negative(dot2(a, r1))) {
            kind = Cone::Zero;
          }
          break;
        case Cone::Zero: break;
      }
    }
    if (kind == Cone::Zero) {
      continue;
    }
    auto inside = [&](const V2& x) {
      switch (kind) {
        case Cone::Full: return true;
        case Cone::Half: return !CGAL::is_negative(dot2(h, x));
        case Cone::Line: return CGAL::is_zero(cross2(r1, x));
        case Cone::Wedge: {
          const CGAL::Sign s12 = CGAL::sign(cross2(r1, r2));
          return CGAL::sign(cross2(r1, x)) != -s12 && CGAL::sign(cross2(x, r2)) != -s12;
        }
        case Cone::Ray: return CGAL::is_zero(cross2(r1, x)) && CGAL::is_positive(dot2(r1, x));
        case Cone::Zero: return false;
      }
      return false;
    };
    // the cut directions inside the cone, both senses, in angular order
    std::vector<V2> cuts;
    for (const Vec3& P : planes) {
      const V2 q = restrict(P);
      if (CGAL::is_zero(q[0]) && CGAL::is_zero(q[1])) {
        continue;
      }
      for (const V2& d : {V2{-q[1], q[0]}, V2{q[1], -q[0]}}) {
        if (inside(d)) {
          cuts.push_back(d);
        }
      }
    }
    auto half = [](const V2& x) { return CGAL::is_positive(x[1]) || (CGAL::is_zero(x[1]) && CGAL::is_positive(x[0])) ? 0 : 1; };
    std::sort(cuts.begin(), cuts.end(), [&](const V2& a, const V2& b) {
      const int ha = half(a), hb = half(b);
      return ha != hb ? ha < hb : CGAL::is_positive(cross2(a, b));
    });
    cuts.erase(std::unique(cuts.begin(), cuts.end(),
                           [&](const V2& a, const V2& b) {
                             return CGAL::is_zero(cross2(a, b)) && CGAL::is_positive(dot2(a, b));
                           }),
               cuts.end());
    auto lift = [&](const V2& x) {
      return Vec3{x[0] * e[0][0] + x[1] * e[1][0], x[0] * e[0][1] + x[1] * e[1][1], x[0] * e[0][2] + x[1] * e[1][2]};
    };
    std::vector<V2> reps = cuts;
    if (cuts.empty()) {
      reps.push_back(kind == Cone::Ray || kind == Cone::Line ? r1 : kind == Cone::Half ? h : V2{NT(1), NT(0)});
    }
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      // the open arc from cuts[k] counter-clockwise to the next one
      const V2& a = cuts[k];
      const V2& b = cuts[(k + 1) % cuts.size()];
      V2 mid;
      if (cuts.size() == 1) {
        mid = V2{-a[0], -a[1]};  // the circle less one point
      } else {
        switch (CGAL::sign(cross2(a, b))) {
          case CGAL::POSITIVE: mid = V2{a[0] + b[0], a[1] + b[1]}; break;        // an arc below π
          case CGAL::NEGATIVE: mid = V2{-(a[0] + b[0]), -(a[1] + b[1])}; break;  // above π
          default: mid = V2{-a[1], a[0]}; break;                                  // a half-circle
        }
      }
      if (inside(mid)) {
        reps.push_back(mid);
      }
    }
    for (const V2& x : reps) {
      pattern_of(lift(x));
    }
  }
  // in the order of the status enumeration: kept sets lexicographically (a prefix first), then stick < slip +t
  // < slip −t per kept contact
  auto key = [](const MotionStart& st) {
    std::vector<std::size_t> kept;
    std::vector<int> how;
    for (std::size_t j = 0; j < st.contacts.size(); ++j) {
      if (st.contacts[j] != ContactStart::Separates) {
        kept.push_back(j);
        how.push_back(static_cast<int>(st.contacts[j]));
      }
    }
    return std::make_pair(kept, how);
  };
  std::stable_sort(out.begin(), out.end(), [&](const MotionStart& a, const MotionStart& b) { return key(a) < key(b); });
  return out;
}


// Bernstein coefficients of bidegree (3, 3) on the box from the values on the 4×4 grid of parameters i/3:
// every LP coefficient is a polynomial of degree ≤ 2 in the CG and a bilinear witness raises it to (3, 3), so
// the grid determines it and the coefficients bound it on the box (convex hull property).
const std::array<std::array<FT, 4>, 4>& grid_to_bernstein() {
  static const std::array<std::array<FT, 4>, 4> Binv = [] {
    // B[i][k] = C(3,k) s_i^k (1 − s_i)^(3−k), s_i = i/3; invert exactly
    const FT binom[4] = {FT(1), FT(3), FT(3), FT(1)};
    std::vector<std::vector<FT>> M(4, std::vector<FT>(8, FT(0)));
    for (int i = 0; i < 4; ++i) {
      const FT si = FT(i) / FT(3);
      for (int k = 0; k < 4; ++k) {
        FT v = binom[k];
        for (int e = 0; e < k; ++e) v *= si;
        for (int e = 0; e < 3 - k; ++e) v *= FT(1) - si;
        M[i][k] = v;
      }
      M[i][4 + i] = FT(1);
    }
    detail::rref(M, 4);
    std::array<std::array<FT, 4>, 4> out;
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 4; ++i) out[k][i] = M[k][4 + i];
    return out;
  }();
  return Binv;
}

template <class NT>
using Grid = std::array<std::array<NT, 4>, 4>;  // values at (x_i, y_j)

template <class NT>
std::array<NT, 16> bernstein(const Grid<NT>& v) {
  const auto& B = grid_to_bernstein();
  std::array<NT, 16> out;
  for (int k = 0; k < 4; ++k) {
    for (int l = 0; l < 4; ++l) {
      NT acc(0);
      for (int i = 0; i < 4; ++i) {
        if (CGAL::is_zero(B[k][i])) continue;
        for (int j = 0; j < 4; ++j) {
          acc += B[k][i] * B[l][j] * v[i][j];
        }
      }
      out[4 * k + l] = acc;
    }
  }
  return out;
}

// the case LPs of one pattern at the 16 grid CGs of the box (same order and shapes at every CG)
template <class NT>
using GridCases = std::array<std::array<CaseLp<NT>, 4>, 4>;

template <class NT>
std::vector<GridCases<NT>> grid_cases(const Scene& scene, const CgRect& box, const InertiaModel& inertia,
                                      const MotionStart& st, const geom::FieldPtr& F) {
  std::vector<GridCases<NT>> out;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const Point2 G(box.x_lo + (box.x_hi - box.x_lo) * FT(i) / FT(3), box.y_lo + (box.y_hi - box.y_lo) * FT(j) / FT(3));
      const Setup<NT> s = make_setup<NT>(scene, G, inertia, F);
      std::size_t k = 0;
      for_each_case(s, st, inertia, F,
                    [&](const std::vector<Generator<NT>>& gens, const StatusCone<NT>& c, OmegaCase oc,
                        const std::optional<FT>& kp) {
                      if (k == out.size()) out.emplace_back();
                      out[k++][i][j] = build_case(s, gens, c, oc, kp);
                      return false;
                    });
    }
  }
  return out;
}

// Dual certificate on the box: multipliers π (π ≥ 0 on ≤ rows, ≤ 0 on ≥ rows, free on = rows), the same for
// every CG, with Σ_r π_r A_rj(G) ≥ c_j and Σ_r π_r b_r(G) ≤ 0 for all G in the box (Bernstein coefficients):
// weak duality then bounds max t ≤ 0 at every CG, so the case is not realizable anywhere in the box.
template <class NT>
bool dual_certificate(const GridCases<NT>& g) {
  const CaseLp<NT>& L0 = g[0][0];
  const std::size_t R = L0.A.size(), nv = L0.nv;
  // dual variables: per row one (sign-fixed) or two (free)
  std::vector<std::pair<std::size_t, int>> vars;  // (row, sign of π in this variable)
  for (std::size_t r = 0; r < R; ++r) {
    switch (L0.rel[r]) {
      case SimplexRow::Rel::Le: vars.push_back({r, 1}); break;
      case SimplexRow::Rel::Ge: vars.push_back({r, -1}); break;
      case SimplexRow::Rel::Eq:
        vars.push_back({r, 1});
        vars.push_back({r, -1});
        break;
    }
  }
  std::vector<LpRow<NT>> rows;
  auto coeffs = [&](auto value_of) {  // Bernstein coefficients of one LP entry per dual variable
    std::vector<std::array<NT, 16>> per_row(R);
    for (std::size_t r = 0; r < R; ++r) {
      Grid<NT> v;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) v[i][j] = value_of(g[i][j], r);
      per_row[r] = bernstein(v);
    }
    return per_row;
  };
  for (std::size_t j = 0; j < nv; ++j) {
    const auto per_row = coeffs([&](const CaseLp<NT>& L, std::size_t r) { return L.A[r][j]; });
    for (int b = 0; b < 16; ++b) {
      std::vector<NT> a;
      for (const auto& [r, sg] : vars) a.push_back(sg > 0 ? per_row[r][b] : -per_row[r][b]);
      rows.push_back(lp_row(a, SimplexRow::Rel::Ge, j == L0.it ? NT(1) : NT(0)));
    }
  }
  const auto per_row = coeffs([&](const CaseLp<NT>& L, std::size_t r) { return L.b[r]; });
  for (int b = 0; b < 16; ++b) {
    std::vector<NT> a;
    for (const auto& [r, sg] : vars) a.push_back(sg > 0 ? per_row[r][b] : -per_row[r][b]);
    rows.push_back(lp_row(a, SimplexRow::Rel::Le, NT(0)));
  }
  return lp_feasible(vars.size(), rows);
}

// Primal certificate on the box: a witness bilinear in the CG (its values at the 4 corners ≥ 0) of the
// homogenised LP, A(G) x(G) (rel) b(G) σ(G), with σ ≥ τ and t ≥ τ at the corners, the = rows zero on the
// whole 4×4 grid (hence identically) and the ≥ rows' Bernstein coefficients ≥ 0; τ > 0 makes x/σ a strict
// solution at every CG of the box.
template <class NT>
bool primal_certificate(const GridCases<NT>& g) {
  const CaseLp<NT>& L0 = g[0][0];
  const std::size_t R = L0.A.size() - 1, nv = L0.nv;  // the last row (t ≤ 1) is left out
  const std::size_t nx = 4 * (nv + 1), itau = nx, nvar = nx + 1;
  auto var = [&](std::size_t j, int corner) { return 4 * j + static_cast<std::size_t>(corner); };  // j = nv: σ
  auto weights = [](int i, int j) {
    const FT u = FT(i) / FT(3), v = FT(j) / FT(3);
    return std::array<FT, 4>{(FT(1) - u) * (FT(1) - v), u * (FT(1) - v), (FT(1) - u) * v, u * v};
  };
  std::vector<LpRow<NT>> rows;
  for (std::size_t r = 0; r < R; ++r) {
    // the grid values of row r as linear forms in the corner coefficients
    std::array<std::array<std::vector<NT>, 4>, 4> val;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        std::vector<NT> a(nvar, NT(0));
        const auto w = weights(i, j);
        const CaseLp<NT>& L = g[i][j];
        for (std::size_t c = 0; c < nv; ++c) {
          if (CGAL::is_zero(L.A[r][c])) continue;
          for (int k = 0; k < 4; ++k) a[var(c, k)] += L.A[r][c] * w[k];
        }
        for (int k = 0; k < 4; ++k) a[var(nv, k)] -= L.b[r] * w[k];
        val[i][j] = std::move(a);
      }
    }
    if (L0.rel[r] == SimplexRow::Rel::Eq) {
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
          rows.push_back(lp_row(val[i][j], SimplexRow::Rel::Eq, NT(0)));
        }
      }
      continue;
    }
    const FT sg = L0.rel[r] == SimplexRow::Rel::Ge ? FT(1) : FT(-1);
    const auto& B = grid_to_bernstein();
    for (int k = 0; k < 4; ++k) {
      for (int l = 0; l < 4; ++l) {
        std::vector<NT> a(nvar, NT(0));
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) {
            const FT w = B[k][i] * B[l][j];
            if (CGAL::is_zero(w)) continue;
            for (std::size_t c = 0; c < nvar; ++c) a[c] += sg * w * val[i][j][c];
          }
        rows.push_back(lp_row(a, SimplexRow::Rel::Ge, NT(0)));
      }
    }
  }
  for (std::size_t j : {L0.it, nv}) {  // t and σ at least τ at the corners
    for (int k = 0; k < 4; ++k) {
      std::vector<NT> a(nvar, NT(0));
      a[var(j, k)] = NT(1);
      a[itau] = NT(-1);
      rows.push_back(lp_row(a, SimplexRow::Rel::Ge, NT(0)));
    }
  }
  std::vector<NT> a(nvar, NT(0));
  a[itau] = NT(1);
  rows.push_back(lp_row(a, SimplexRow::Rel::Le, NT(1)));
  std::vector<NT> c(nvar, NT(0));
  c[itau] = NT(1);
  return lp_max(nvar, rows, c, nullptr).positive;
}


template <class NT>
std::vector<DynamicStart> realizable_starts_t(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                              bool first_only, const geom::FieldPtr& F) {
  const std::vector<MotionStart> candidates = candidate_starts_t<NT>(scene, F);
  const Setup<NT> s = make_setup<NT>(scene, p_WG, inertia, F);
  std::vector<DynamicStart> out;
  for (const MotionStart& st : candidates) {
    if (std::optional<DynamicStart> d = solve_pattern(s, st, inertia, F)) {
      d->name = start_name(scene, st);
      out.push_back(*d);
      if (first_only) {
        break;
      }
    }
  }
  return out;
}

template <class NT>
BoxStarts start_on_box_t(const Scene& scene, const CgRect& box, const InertiaModel& inertia, const MotionStart& start,
                         bool try_realizable, const geom::FieldPtr& F) {
  const auto g = grid_cases<NT>(scene, box, inertia, start, F);
  if (try_realizable) {
    for (const auto& c : g) {
      if (primal_certificate(c)) {
        return BoxStarts::RealizableEverywhere;
      }
    }
    return BoxStarts::Undecided;
  }
  for (const auto& c : g) {
    if (!dual_certificate(c)) {
      return BoxStarts::Undecided;
    }
  }
  return BoxStarts::Nowhere;
}

}  // namespace

std::string to_string(ContactStart s) {
  switch (s) {
    case ContactStart::Separates: return "separates";
    case ContactStart::Slides: return "slides";
    case ContactStart::Sticks: return "sticks";
    case ContactStart::SlipsPositive: return "slips +t";
    case ContactStart::SlipsNegative: return "slips -t";
  }
  return "?";
}


std::optional<DynamicStart> realize_start(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                          const MotionStart& start) {
  check_start(scene, start);
  std::optional<DynamicStart> d;
  if (algebraic(scene)) {
    const geom::FieldPtr F = point_field(scene);
    d = solve_pattern(make_setup<Root>(scene, p_WG, inertia, F), start, inertia, F);
  } else {
    d = solve_pattern(make_setup<FT>(scene, p_WG, inertia, nullptr), start, inertia, nullptr);
  }
  if (d) {
    d->name = start_name(scene, start);
  }
  return d;
}


std::optional<DynamicStart> realize_direction(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                              const Twist& xi) {
  return algebraic(scene) ? realize_direction_t<Root>(scene, p_WG, inertia, xi, point_field(scene))
                                 : realize_direction_t<FT>(scene, p_WG, inertia, xi, nullptr);
}


std::vector<MotionStart> candidate_starts(const Scene& scene) {
  const std::size_t n = scene.contacts.size();
  POISE_CHECK_ARG(n <= max_dynamic_contacts,
                  "dynamic criterion: at most " + std::to_string(max_dynamic_contacts) + " contacts, got " +
                      std::to_string(n));
  return algebraic(scene) ? candidate_starts_t<Root>(scene, point_field(scene))
                                 : candidate_starts_t<FT>(scene, nullptr);
}


std::vector<DynamicStart> realizable_starts(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                            bool first_only) {
  POISE_CHECK_ARG(scene.contacts.size() <= max_dynamic_contacts,
                  "dynamic criterion: at most " + std::to_string(max_dynamic_contacts) + " contacts, got " +
                      std::to_string(scene.contacts.size()));
  return algebraic(scene) ? realizable_starts_t<Root>(scene, p_WG, inertia, first_only, point_field(scene))
                                 : realizable_starts_t<FT>(scene, p_WG, inertia, first_only, nullptr);
}


BoxStarts start_on_box(const Scene& scene, const CgRect& box, const InertiaModel& inertia, const MotionStart& start,
                       bool try_realizable) {
  check_start(scene, start);
  POISE_CHECK_ARG(box.x_lo <= box.x_hi && box.y_lo <= box.y_hi, "start_on_box: the box needs lo <= hi");
  return algebraic(scene)
             ? start_on_box_t<Root>(scene, box, inertia, start, try_realizable, point_field(scene))
             : start_on_box_t<FT>(scene, box, inertia, start, try_realizable, nullptr);
}


geom::Root DynamicStart::inertia() const { return I_G_root ? *I_G_root : geom::Root(I_G); }

}  // namespace poise::stability
