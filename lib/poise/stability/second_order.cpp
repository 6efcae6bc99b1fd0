#include "poise/stability/second_order.hpp"

#include <algorithm>

#include "poise/core/check.hpp"
#include "poise/stability/exact_rref.hpp"
#include "poise/stability/lp2.hpp"

namespace poise::stability {

namespace detail {

using geom::Root;

template <>
const RequiredAccelerationT<FT>& req_of<FT>(const TwistModel& c, std::size_t i) {
  POISE_CHECK_ARG(!c.field, "irrational contact curvature terms (square roots): use the algebraic second order");
  return c.req[i];
}

template <>
const RequiredAccelerationT<Root>& req_of<Root>(const TwistModel& c, std::size_t i) {
  POISE_ASSERT(c.field && i < c.req_root.size());
  return c.req_root[i];
}

template <class NT>
NT persist_rhs(const TwistModel& c, std::size_t i, const Vec3& xi) {
  POISE_CHECK_ARG(c.curv[i] == ContactCurvature::Admissible,
                  "contact " + c.scene.contacts[i].id +
                      ": conforming curves (equal curvatures): second order is inconclusive");
  const RequiredAccelerationT<NT>& q = req_of<NT>(c, i);
  const FT p = dot3(c.rt[i], xi);
  const FT& N = xi[2];
  return (q.NN + c.C_n[i]) * (N * N) + (q.pp * p + q.pN * N) * p;
}

FT rolling_tangent_rhs(const TwistModel& c, std::size_t i, const Vec3& xi) { return xi[2] * xi[2] * c.C_t[i]; }

namespace {

// ζ = ζ0 + Σ c_k N_k on the solutions of E ζ = e, then an exact LP in c over the inequalities
template <class NT, class Solve, class Lp>
LpResultT<NT> reduced_lp(const LinSysT<NT>& s, const Vec3& g, Solve solve, Lp lp) {
  LpResultT<NT> out;
  auto z0 = solve(s.E, s.e);
  if (!z0) {
    return out;
  }
  const std::vector<Vec3> N = nullspace(s.E);
  POISE_ASSERT(N.size() <= 2);
  auto coord = [&](const Vec3& a, std::size_t k) { return k < N.size() ? dot3(a, N[k]) : FT(0); };
  std::vector<std::array<FT, 2>> A;
  std::vector<NT> b;
  A.reserve(s.I.size());
  b.reserve(s.I.size());
  for (std::size_t k = 0; k < s.I.size(); ++k) {
    A.push_back({coord(s.I[k], 0), coord(s.I[k], 1)});
    b.push_back(s.h[k] - ((*z0)[0] * s.I[k][0] + (*z0)[1] * s.I[k][1] + (*z0)[2] * s.I[k][2]));
  }
  std::optional<LpResultT<NT>> r = lp(std::array<FT, 2>{coord(g, 0), coord(g, 1)}, A, b);
  if (!r) {
    return out;
  }
  if (r->status == LpStatus::Optimal) {
    r->value = r->value + ((*z0)[0] * g[0] + (*z0)[1] * g[1] + (*z0)[2] * g[2]);
  }
  return *r;
}

// min c·x subject to A_j·x ≥ b_j in ℝ², A and c rational, b algebraic (geom::Root), exactly: a nonempty polyhedron with
// rank A = 2 has a vertex, and a bounded LP attains its minimum at one, on some constraint line; the
// recession cone {A d ≥ 0} is rational, so unboundedness is decided by the rational LP on b = 0
std::optional<LpResultT<Root>> vertex_lp(const std::array<FT, 2>& c, const std::vector<std::array<FT, 2>>& A,
                                         const std::vector<Root>& b) {
  const std::size_t m = A.size();
  auto recession_unbounded = [&]() {
    std::vector<Lp2Row> rows;
    for (const auto& a : A) {
      rows.push_back({a[0], a[1], FT(0)});
    }
    return lp2_minimise(c, rows).status == Lp2Result::Status::Unbounded;
  };
  LpResultT<Root> out;
  // rank of A and a representative nonzero row
  std::optional<std::size_t> j0;
  bool rank2 = false;
  for (std::size_t j = 0; j < m && !rank2; ++j) {
    if (CGAL::is_zero(A[j][0]) && CGAL::is_zero(A[j][1])) {
      continue;
    }
    if (!j0) {
      j0 = j;
    } else {
      rank2 = !CGAL::is_zero(A[*j0][0] * A[j][1] - A[*j0][1] * A[j][0]);
    }
  }
  if (!j0) {  // no variable constrained: 0 ≥ b_j for all j
    for (const Root& bj : b) {
      if (CGAL::is_positive(bj)) {
        return out;
      }
    }
    out.status = CGAL::is_zero(c[0]) && CGAL::is_zero(c[1]) ? LpStatus::Optimal : LpStatus::Unbounded;
    return out;
  }
  if (!rank2) {
    // every row is λ_j a (a = A[j0]): bounds λ_j t ≥ b_j on t = a·x
    const std::array<FT, 2>& a = A[*j0];
    const std::size_t ax = CGAL::is_zero(a[0]) ? 1 : 0;
    std::optional<Root> lo, hi;
    for (std::size_t j = 0; j < m; ++j) {
      const FT lambda = A[j][ax] / a[ax];
      if (CGAL::is_zero(lambda)) {
        if (CGAL::is_positive(b[j])) {
          return out;
        }
        continue;
      }
      const Root t = b[j] / lambda;
      if (CGAL::is_positive(lambda)) {
        lo = !lo || *lo < t ? t : *lo;
      } else {
        hi = !hi || t < *hi ? t : *hi;
      }
    }
    if (lo && hi && *hi < *lo) {
      return out;
    }
    // c = μ a, or the objective runs along a feasible line
    if (!CGAL::is_zero(c[0] * a[1] - c[1] * a[0])) {
      out.status = LpStatus::Unbounded;
      return out;
    }
    const FT mu = c[ax] / a[ax];
    if (CGAL::is_zero(mu)) {
      out.status = LpStatus::Optimal;
      return out;
    }
    const std::optional<Root>& end = CGAL::is_positive(mu) ? lo : hi;
    if (!end) {
      out.status = LpStatus::Unbounded;
      return out;
    }
    out.status = LpStatus::Optimal;
    out.value = *end * mu;
    return out;
  }
  // rank 2: the polyhedron, if nonempty, has a vertex, so some constraint line meets it; along line j
  // (x = x0 + t d, d ⊥ a_j) the others bound t to an interval: O(m) per line, O(m²) in all
  std::optional<Root> best;
  for (std::size_t j = 0; j < m; ++j) {
    const FT aa = A[j][0] * A[j][0] + A[j][1] * A[j][1];
    if (CGAL::is_zero(aa)) {
      if (CGAL::is_positive(b[j])) {
        return out;  // 0 ≥ b_j fails
      }
      continue;
    }
    const Root x0 = b[j] * (A[j][0] / aa), y0 = b[j] * (A[j][1] / aa);
    const FT dx = -A[j][1], dy = A[j][0];
    std::optional<Root> lo, hi;
    bool empty = false;
    for (std::size_t l = 0; l < m && !empty; ++l) {
      if (l == j) {
        continue;
      }
      const FT ad = A[l][0] * dx + A[l][1] * dy;
      const Root slack = b[l] - (x0 * A[l][0] + y0 * A[l][1]);  // need t·ad ≥ slack
      if (CGAL::is_zero(ad)) {
        empty = CGAL::is_positive(slack);
        continue;
      }
      const Root t = slack / ad;
      if (CGAL::is_positive(ad)) {
        lo = !lo || *lo < t ? t : *lo;
      } else {
        hi = !hi || t < *hi ? t : *hi;
      }
      empty = lo && hi && *hi < *lo;
    }
    if (empty) {
      continue;
    }
    const FT cd = c[0] * dx + c[1] * dy;
    const Root base = x0 * c[0] + y0 * c[1];
    const std::optional<Root>& end = CGAL::is_positive(cd) ? lo : hi;
    if (!CGAL::is_zero(cd) && !end) {
      out.status = LpStatus::Unbounded;  // a feasible ray along which c·x decreases
      return out;
    }
    const Root v = CGAL::is_zero(cd) ? base : base + *end * cd;
    best = !best || v < *best ? v : *best;
  }
  if (!best) {
    return out;
  }
  if (recession_unbounded()) {
    out.status = LpStatus::Unbounded;
    return out;
  }
  out.status = LpStatus::Optimal;
  out.value = *best;
  return out;
}

}  // namespace

LpResult lp_min(const LinSys& s, const Vec3& g) {
  auto solve = [](const std::vector<Vec3>& E, const std::vector<FT>& e) { return solve_particular(E, e); };
  auto lp = [](const std::array<FT, 2>& c, const std::vector<std::array<FT, 2>>& A, const std::vector<FT>& b) {
    std::vector<Lp2Row> rows;
    rows.reserve(A.size());
    for (std::size_t k = 0; k < A.size(); ++k) {
      rows.push_back({A[k][0], A[k][1], b[k]});
    }
    const Lp2Result r = lp2_minimise(c, rows);
    LpResult out;
    switch (r.status) {
      case Lp2Result::Status::Infeasible: return std::optional<LpResult>(out);
      case Lp2Result::Status::Unbounded: out.status = LpStatus::Unbounded; return std::optional<LpResult>(out);
      case Lp2Result::Status::Optimal: break;
    }
    out.status = LpStatus::Optimal;
    out.value = r.value;
    return std::optional<LpResult>(out);
  };
  return reduced_lp(s, g, solve, lp);
}

LpResultT<Root> lp_min(const LinSysT<Root>& s, const Vec3& g) {
  auto solve = [](const std::vector<Vec3>& E, const std::vector<Root>& e) { return solve_particular(E, e); };
  return reduced_lp(s, g, solve, vertex_lp);
}

std::optional<std::array<Root, 3>> solve_particular(const std::vector<Vec3>& rows, const std::vector<Root>& rhs) {
  // the row operations depend on the rational rows only: reduce [rows | I] and apply the recorded
  // combinations to the right-hand side
  const std::size_t n = rows.size();
  std::vector<std::vector<FT>> M(n, std::vector<FT>(3 + n, FT(0)));
  for (std::size_t i = 0; i < n; ++i) {
    M[i][0] = rows[i][0];
    M[i][1] = rows[i][1];
    M[i][2] = rows[i][2];
    M[i][3 + i] = FT(1);
  }
  const std::vector<std::size_t> piv = rref(M, 3);
  auto combined = [&](std::size_t a) {
    Root v(0);
    for (std::size_t k = 0; k < n; ++k) {
      if (!CGAL::is_zero(M[a][3 + k])) {
        v = v + rhs[k] * M[a][3 + k];
      }
    }
    return v;
  };
  for (std::size_t a = piv.size(); a < n; ++a) {
    if (!CGAL::is_zero(combined(a))) {
      return std::nullopt;
    }
  }
  std::array<Root, 3> x{Root(0), Root(0), Root(0)};
  for (std::size_t a = 0; a < piv.size(); ++a) {
    x[piv[a]] = combined(a);
  }
  return x;
}

template <class NT>
LinSysT<NT> second_order_system(const TwistModel& c, const Mask& S, const Vec3& xi,
                                const std::vector<std::size_t>& tight) {
  LinSysT<NT> s;
  for (std::size_t i : S.ids) {
    s.E.push_back(c.rn[i]);
    s.e.push_back(persist_rhs<NT>(c, i, xi));
    if (!c.scene.contacts[i].is_frictionless()) {
      s.E.push_back(c.rt[i]);
      s.e.push_back(NT(rolling_tangent_rhs(c, i, xi)));
    }
  }
  if (c.quotient) {
    s.E.push_back(*c.quotient);
    s.e.push_back(NT(0));
  }
  for (std::size_t j : tight) {
    s.I.push_back(c.rn[j]);
    s.h.push_back(persist_rhs<NT>(c, j, xi));
  }
  return s;
}

template <class NT>
NT form_value(const TwistModel& c, const MultiplierForm& m, const Vec3& xi) {
  NT v = NT(xi[2] * xi[2] * c.c0);
  std::size_t k = 0;
  for (std::size_t i : m.S) {
    v = v + persist_rhs<NT>(c, i, xi) * m.mu[k++];
    if (!c.scene.contacts[i].is_frictionless()) {
      v = v + NT(m.mu[k++] * rolling_tangent_rhs(c, i, xi));
    }
  }
  return v;  // the quotient row (if any) has a zero multiplier and a zero right-hand side
}

template FT persist_rhs<FT>(const TwistModel&, std::size_t, const Vec3&);
template Root persist_rhs<Root>(const TwistModel&, std::size_t, const Vec3&);
template LinSysT<FT> second_order_system<FT>(const TwistModel&, const Mask&, const Vec3&,
                                             const std::vector<std::size_t>&);
template LinSysT<Root> second_order_system<Root>(const TwistModel&, const Mask&, const Vec3&,
                                                 const std::vector<std::size_t>&);
template FT form_value<FT>(const TwistModel&, const MultiplierForm&, const Vec3&);
template Root form_value<Root>(const TwistModel&, const MultiplierForm&, const Vec3&);

std::optional<MultiplierForm> multipliers(const TwistModel& c, const Mask& S, bool with_quotient) {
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

}  // namespace detail


namespace {

template <class NT>
SecondOrderFormT<NT> form_of(const detail::TwistModel& c, const std::vector<std::size_t>& persisting) {
  using namespace detail;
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
  SecondOrderFormT<NT> f;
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
  f.matrix.assign(k, std::vector<NT>(k, NT(0)));
  for (std::size_t i = 0; i < k; ++i) {
    f.matrix[i][i] = form_value<NT>(c, *mf, f.basis[i]) / c.W;
  }
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      NT v = form_value<NT>(c, *mf, add3(f.basis[i], f.basis[j])) / c.W;
      f.matrix[i][j] = f.matrix[j][i] = (v - f.matrix[i][i] - f.matrix[j][j]) / FT(2);
    }
  }
  return f;
}

}  // namespace


SecondOrderForm second_order_form(const Scene& scene, const Point2& p_WG,
                                  const std::vector<std::size_t>& persisting) {
  detail::TwistModel c = detail::twist_model(scene, p_WG);
  c.quotient.reset();
  return form_of<FT>(c, persisting);
}


SecondOrderFormT<geom::Root> second_order_form_root(const Scene& scene, const Point2& p_WG,
                                                    const std::vector<std::size_t>& persisting) {
  detail::TwistModel c = detail::twist_model(scene, p_WG);
  c.quotient.reset();
  if (c.field) {
    return form_of<geom::Root>(c, persisting);
  }
  SecondOrderForm r = form_of<FT>(c, persisting);
  SecondOrderFormT<geom::Root> out;
  out.basis = r.basis;
  out.first_order_vanishes = r.first_order_vanishes;
  for (const auto& row : r.matrix) {
    out.matrix.emplace_back(row.begin(), row.end());
  }
  return out;
}

}  // namespace poise::stability
