// The exact simplex (lib/poise/stability/exact_simplex.hpp). Expected optima come from an independent
// route: the enumeration of every basic solution (every choice of as many columns as rows, solved exactly
// by Gaussian elimination), whose best feasible value is the optimum of a bounded LP.
#include "poise/stability/exact_simplex.hpp"

#include <catch2/catch.hpp>

#include <random>

#include "poise/stability/exact_rref.hpp"

namespace {

using poise::geom::FT;
using poise::stability::ExactSimplex;
using poise::stability::SimplexRow;
using poise::stability::SimplexSolution;
using ET = FT::ET;

// max c·x over {x ≥ 0 : A x = b} by enumerating the bases (A: m × n, full row rank not required);
// nullopt when infeasible
std::optional<ET> best_basic_value(const std::vector<std::vector<ET>>& A, const std::vector<ET>& b,
                                   const std::vector<ET>& c) {
  const std::size_t m = A.size(), n = c.size();
  std::optional<ET> best;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    std::vector<std::size_t> cols;
    for (std::size_t j = 0; j < n; ++j) {
      if (mask & (1u << j)) cols.push_back(j);
    }
    if (cols.size() > m) continue;
    std::vector<std::vector<FT>> M(m, std::vector<FT>(cols.size() + 1));
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t k = 0; k < cols.size(); ++k) M[i][k] = FT(A[i][cols[k]]);
      M[i][cols.size()] = FT(b[i]);
    }
    const std::vector<std::size_t> piv = poise::stability::detail::rref(M, cols.size());
    if (piv.size() != cols.size()) continue;  // dependent columns
    bool ok = true;
    for (std::size_t i = piv.size(); i < m; ++i) ok = ok && CGAL::is_zero(M[i][cols.size()]);
    if (!ok) continue;
    ET v = 0;
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const ET x = CGAL::exact(M[k][cols.size()]);
      ok = ok && x >= 0;
      v += c[cols[k]] * x;
    }
    if (ok && (!best || v > *best)) best = v;
  }
  return best;
}

}  // namespace

TEST_CASE("exact simplex: optima of random bounded LPs equal the best basic solution", "[stability][simplex]") {
  std::mt19937 rng(20261216);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int optimal = 0, infeasible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = static_cast<std::size_t>(uni(1, 6));
    // two equality rows with rational data, and Σ x ≤ bound (bounded feasible set)
    std::vector<SimplexRow> rows(3);
    std::vector<std::vector<ET>> A(3, std::vector<ET>(n + 1, ET(0)));
    std::vector<ET> b(3);
    for (std::size_t i = 0; i < 2; ++i) {
      rows[i].a.resize(n);
      for (std::size_t j = 0; j < n; ++j) {
        rows[i].a[j] = ET(uni(-4, 4)) / ET(uni(1, 3));
        A[i][j] = rows[i].a[j];
      }
      rows[i].b = ET(uni(-3, 3)) / ET(uni(1, 2));
      b[i] = rows[i].b;
    }
    rows[2].a.assign(n, ET(1));
    rows[2].rel = SimplexRow::Rel::Le;
    rows[2].b = ET(uni(1, 5));
    for (std::size_t j = 0; j < n; ++j) A[2][j] = 1;
    A[2][n] = 1;  // the slack of the ≤ row
    b[2] = rows[2].b;
    std::vector<ET> c(n);
    for (ET& x : c) x = ET(uni(-3, 3)) / ET(uni(1, 4));
    std::vector<ET> c_slack = c;
    c_slack.push_back(0);
    const std::optional<ET> want = best_basic_value(A, b, c_slack);
    const SimplexSolution got = poise::stability::simplex_maximize(n, rows, c);
    if (!want) {
      CHECK(got.status == SimplexSolution::Status::Infeasible);
      ++infeasible;
      continue;
    }
    REQUIRE(got.status == SimplexSolution::Status::Optimal);
    CHECK(got.value == *want);
    // the point is feasible
    for (std::size_t i = 0; i < 2; ++i) {
      ET lhs = 0;
      for (std::size_t j = 0; j < n; ++j) lhs += rows[i].a[j] * got.x[j];
      CHECK(lhs == rows[i].b);
    }
    ET sum = 0;
    for (const ET& x : got.x) {
      CHECK(x >= 0);
      sum += x;
    }
    CHECK(sum <= rows[2].b);
    ++optimal;
  }
  CHECK(optimal > 100);
  CHECK(infeasible > 10);
}

TEST_CASE("exact simplex: an unbounded LP gives a recession ray, and objectives in turn keep the basis",
          "[stability][simplex]") {
  // x0 − x1 = 1, x ≥ 0: max x1 is unbounded along (1, 1); max −x0 is −1 at (1, 0) (by hand)
  std::vector<SimplexRow> rows(1);
  rows[0].a = {ET(1), ET(-1)};
  rows[0].b = 1;
  ExactSimplex lp(2, rows);
  REQUIRE(lp.find_feasible());
  std::vector<ET> ray;
  CHECK(lp.maximize({ET(0), ET(1)}, &ray) == ExactSimplex::Result::Unbounded);
  REQUIRE(ray.size() == 2);
  CHECK(ray[0] == 1);
  CHECK(ray[1] == 1);
  CHECK(lp.maximize({ET(-1), ET(0)}) == ExactSimplex::Result::Optimal);
  const std::vector<ET> x = lp.point();
  CHECK(x[0] == 1);
  CHECK(x[1] == 0);
  // infeasible: x0 + x1 = −1
  rows[0].a = {ET(1), ET(1)};
  rows[0].b = -1;
  CHECK(poise::stability::simplex_maximize(2, rows, {ET(1), ET(1)}).status == SimplexSolution::Status::Infeasible);
}
