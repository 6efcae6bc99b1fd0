#pragma once
// A dense two-phase simplex over an exact ordered field NT: maximise c·x subject to rows a·x (=, ≥, ≤) b and
// x ≥ 0 (Dantzig's pricing, Bland's rule against cycling). Its users: the dynamic criterion on scenes with
// irrational contact points, whose LP coefficients lie in a multi-quadratic field (geom::Root: exact field
// arithmetic and signs), and the equilibrium region's strip ends on irrational contact normals (there also
// on doubles, as a proposal that an exact check certifies). Rational LPs keep exact_simplex.hpp
// (fraction-free integers, far faster); this one only needs +, −, ×, ÷ and an exact sign, and is checked
// against exact_simplex on rational LPs (tests/stability/dynamic_algebraic.cpp).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "poise/geom/algebraic.hpp"
#include "poise/stability/exact_simplex.hpp"

namespace poise::stability {

/// Replaces the lazy rationals inside x by their exact values (fresh leaves): a tableau entry is the end of a
/// chain of pivots, and lazy expression DAGs would grow with every pivot and be re-evaluated by exact signs.
inline void field_normalize(geom::FT& x) { x = geom::FT(CGAL::exact(x)); }
/// double: nothing to normalise (a floating-point run proposes a basis that an exact check certifies).
inline void field_normalize(double&) {}
inline void field_normalize(geom::Root& x) {
  if (x.is_rational()) {
    x = geom::Root(geom::FT(CGAL::exact(x.rational_part())));
    return;
  }
  geom::Root::Terms t = x.terms();
  for (geom::Root::Term& term : t) {
    term.c = geom::FT(CGAL::exact(term.c));
  }
  x = geom::Root::from_parts(geom::FT(CGAL::exact(x.rational_part())), std::move(t), x.field());
}

/// One row a·x (rel) b over NT.
template <class NT>
struct FieldRow {
  std::vector<NT> a;
  SimplexRow::Rel rel = SimplexRow::Rel::Eq;
  NT b = NT(0);
};

/// Solution of one LP over NT (as SimplexSolution).
template <class NT>
struct FieldSolution {
  SimplexSolution::Status status = SimplexSolution::Status::Infeasible;
  std::vector<NT> x;  ///< an optimal vertex when Optimal
  NT value = NT(0);   ///< c·x
  /// When Optimal: the reduced costs c_B B⁻¹A_j − c_j ≥ 0 of the n variables at the optimal basis. By
  /// complementary slackness the optimal face is the feasible x with x_j = 0 wherever reduced[j] > 0.
  std::vector<NT> reduced;
  /// When Unbounded: a recession direction over the n variables (d ≥ 0, slacks dropped) with c·d > 0.
  std::vector<NT> ray;
  /// When Optimal: the basic column of each (kept) row; ≥ n for a slack or an artificial.
  std::vector<std::size_t> basis;
  /// max_pivots was reached: status and the other fields say nothing.
  bool stopped = false;
};

/// Maximises c·x over {x ≥ 0 : rows}, exactly over NT (NT = double: a floating-point proposal only, which
/// max_pivots bounds).
template <class NT>
FieldSolution<NT> field_simplex_maximize(std::size_t n, const std::vector<FieldRow<NT>>& all_rows,
                                         const std::vector<NT>& c,
                                         std::size_t max_pivots = static_cast<std::size_t>(-1)) {
  using Rel = SimplexRow::Rel;
  // repeated rows (frequent in the box certificates: the Bernstein coefficients of an entry constant on the
  // box are all equal) say nothing new; each costs a tableau row and, for ≥ and =, an artificial
  std::vector<FieldRow<NT>> rows;
  for (const FieldRow<NT>& r : all_rows) {
    const bool repeated = std::any_of(rows.begin(), rows.end(), [&](const FieldRow<NT>& q) {
      if (q.rel != r.rel || q.b != r.b) return false;
      for (std::size_t j = 0; j < n; ++j) {
        if (q.a[j] != r.a[j]) return false;
      }
      return true;
    });
    if (!repeated) rows.push_back(r);
  }
  const std::size_t m = rows.size();
  // columns: x (n), one slack or surplus per inequality row, one artificial per ≥ or = row (rows with b ≥ 0)
  std::vector<int> sgn(m, 1);
  std::vector<Rel> rel(m);
  std::size_t ns = 0, na = 0;
  for (std::size_t i = 0; i < m; ++i) {
    rel[i] = rows[i].rel;
    if (CGAL::is_negative(rows[i].b)) {
      sgn[i] = -1;
      rel[i] = rel[i] == Rel::Le ? Rel::Ge : rel[i] == Rel::Ge ? Rel::Le : Rel::Eq;
    }
    ns += rel[i] != Rel::Eq;
    na += rel[i] != Rel::Le;
  }
  const std::size_t first_art = n + ns, width = n + ns + na, rhs = width;
  std::vector<std::vector<NT>> T(m, std::vector<NT>(width + 1, NT(0)));
  std::vector<std::size_t> basis(m);
  for (std::size_t i = 0, s = n, a = first_art; i < m; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (!CGAL::is_zero(rows[i].a[j])) T[i][j] = sgn[i] < 0 ? -rows[i].a[j] : rows[i].a[j];
    }
    T[i][rhs] = sgn[i] < 0 ? -rows[i].b : rows[i].b;
    for (std::size_t j = 0; j < n; ++j) field_normalize(T[i][j]);
    field_normalize(T[i][rhs]);
    if (rel[i] == Rel::Le) {
      T[i][s] = NT(1);
      basis[i] = s++;
    } else {
      if (rel[i] == Rel::Ge) T[i][s++] = NT(-1);
      T[i][a] = NT(1);
      basis[i] = a++;
    }
  }
  std::vector<NT> z(width + 1, NT(0));  // reduced costs c_B B⁻¹A_j − c_j, and the objective value
  std::size_t pivots = 0;
  auto pivot = [&](std::size_t r, std::size_t col) {
    ++pivots;
    const NT p = T[r][col];
    for (NT& v : T[r]) {
      if (!CGAL::is_zero(v)) {
        v /= p;
        field_normalize(v);
      }
    }
    auto eliminate = [&](std::vector<NT>& row) {
      if (CGAL::is_zero(row[col])) return;
      const NT f = row[col];
      for (std::size_t k = 0; k <= width; ++k) {
        if (!CGAL::is_zero(T[r][k])) {
          row[k] -= f * T[r][k];
          field_normalize(row[k]);
        }
      }
    };
    for (std::size_t i = 0; i < m; ++i) {
      if (i != r) eliminate(T[i]);
    }
    eliminate(z);
    basis[r] = col;
  };
  std::size_t unbounded_col = width;  // the entering column that found the objective unbounded
  // maximises obj over the columns below `allowed`; false when unbounded
  auto optimize = [&](const std::vector<NT>& obj, std::size_t allowed) {
    for (std::size_t j = 0; j <= width; ++j) {
      NT v = j < width ? -obj[j] : NT(0);
      for (std::size_t i = 0; i < m; ++i) {
        if (!CGAL::is_zero(obj[basis[i]]) && !CGAL::is_zero(T[i][j])) v += obj[basis[i]] * T[i][j];
      }
      z[j] = v;
    }
    // pricing: Dantzig's most negative reduced cost (chosen on double approximations: the choice is free,
    // every sign is exact) while the objective improves; after a run of degenerate pivots Bland's rule (the
    // first negative one) until it improves again, which rules out cycling
    int degenerate = 0;
    for (;;) {
      std::size_t e = allowed;
      if (degenerate < 8) {
        double best = 0;
        for (std::size_t j = 0; j < allowed; ++j) {
          if (!CGAL::is_negative(z[j])) continue;
          const double v = CGAL::to_interval(z[j]).first;  // a filter bound: cheap, any choice is correct
          if (e == allowed || v < best) {
            e = j;
            best = v;
          }
        }
      } else {
        for (std::size_t j = 0; j < allowed && e == allowed; ++j) {
          if (CGAL::is_negative(z[j])) e = j;
        }
      }
      if (e == allowed) return true;
      if (pivots >= max_pivots) return true;  // stopped: the caller reads `stopped`
      std::size_t r = m;
      for (std::size_t i = 0; i < m; ++i) {
        if (!CGAL::is_positive(T[i][e])) continue;
        if (r == m) {
          r = i;
          continue;
        }
        // T[i][rhs]/T[i][e] against T[r][rhs]/T[r][e], both denominators positive; ties: lower basis index
        const CGAL::Sign d = CGAL::sign(T[i][rhs] * T[r][e] - T[r][rhs] * T[i][e]);
        if (d == CGAL::NEGATIVE || (d == CGAL::ZERO && basis[i] < basis[r])) r = i;
      }
      if (r == m) {
        unbounded_col = e;
        return false;
      }
      degenerate = CGAL::is_zero(T[r][rhs]) ? degenerate + 1 : 0;
      pivot(r, e);
    }
  };
  FieldSolution<NT> out;
  if (na > 0) {
    std::vector<NT> phase1(width, NT(0));
    for (std::size_t j = first_art; j < width; ++j) phase1[j] = NT(-1);
    optimize(phase1, width);
    if (pivots >= max_pivots) {
      out.stopped = true;
      return out;
    }
    if (CGAL::is_negative(z[rhs])) {
      return out;  // infeasible
    }
    // drive the artificials (at zero) out of the basis; a row with none of the other columns is redundant
    for (std::size_t i = 0; i < m; ++i) {
      if (basis[i] < first_art) continue;
      for (std::size_t j = 0; j < first_art; ++j) {
        if (!CGAL::is_zero(T[i][j])) {
          pivot(i, j);
          break;
        }
      }
    }
  }
  std::vector<NT> obj(width, NT(0));
  for (std::size_t j = 0; j < n; ++j) obj[j] = c[j];
  const bool bounded = optimize(obj, first_art);
  if (pivots >= max_pivots) {
    out.stopped = true;
    return out;
  }
  if (!bounded) {
    out.status = SimplexSolution::Status::Unbounded;
    // the entering column of the last ratio test had no positive entry: raising it keeps every row
    out.ray.assign(n, NT(0));
    if (unbounded_col < n) out.ray[unbounded_col] = NT(1);
    for (std::size_t i = 0; i < m; ++i) {
      if (basis[i] < n) out.ray[basis[i]] = -T[i][unbounded_col];
    }
    return out;
  }
  out.status = SimplexSolution::Status::Optimal;
  out.x.assign(n, NT(0));
  for (std::size_t i = 0; i < m; ++i) {
    if (basis[i] < n) out.x[basis[i]] = T[i][rhs];
  }
  out.reduced.assign(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(n));
  out.basis = basis;
  for (std::size_t j = 0; j < n; ++j) {
    if (!CGAL::is_zero(c[j])) out.value += c[j] * out.x[j];
  }
  return out;
}

}  // namespace poise::stability
