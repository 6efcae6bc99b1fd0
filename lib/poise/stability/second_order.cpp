#include "poise/stability/second_order.hpp"

#include <algorithm>

#include "poise/core/check.hpp"
#include "poise/stability/exact_rref.hpp"
#include "poise/stability/lp2.hpp"

namespace poise::stability {

namespace detail {

FT persist_rhs(const TwistModel& c, std::size_t i, const Vec3& xi) {
  POISE_CHECK_ARG(c.curv[i] == ContactCurvature::Admissible,
                  "contact " + c.scene.contacts[i].id +
                      ": conforming curves (equal curvatures): second order is inconclusive");
  const RequiredAcceleration& q = c.req[i];
  const FT p = dot3(c.rt[i], xi);
  const FT& N = xi[2];
  return N * N * (c.C_n[i] + q.NN) + p * (q.pp * p + q.pN * N);
}

FT rolling_tangent_rhs(const TwistModel& c, std::size_t i, const Vec3& xi) { return xi[2] * xi[2] * c.C_t[i]; }

// ζ = ζ0 + Σ c_k N_k on the solutions of E ζ = e, then the exact 2-variable LP in c over the inequalities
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

LinSys second_order_system(const TwistModel& c, const Mask& S, const Vec3& xi, const std::vector<std::size_t>& tight) {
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

FT form_value(const TwistModel& c, const MultiplierForm& m, const Vec3& xi) {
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


SecondOrderForm second_order_form(const Scene& scene, const Point2& p_WG,
                                  const std::vector<std::size_t>& persisting) {
  using namespace detail;
  TwistModel c = twist_model(scene, p_WG);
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
