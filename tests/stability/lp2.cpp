// The 2-variable LP: the floating-point vertex with its certificate (lp2_certified_vertex) against the
// certified lexicographic run with its exact optimum (lp2_minimise), on random LPs built to be degenerate
// (repeated rows, parallel rows, many rows through one point, objectives parallel to a row) and on
// non-dyadic data (thirds, sevenths: no row is exact in floating point).
#include <random>

#include <catch2/catch.hpp>

#include "poise/stability/lp2.hpp"

namespace {

using poise::geom::FT;
using ET = FT::ET;
namespace st = poise::stability;

st::Lp2Source source(const std::vector<std::array<ET, 3>>& rows) {
  st::Lp2Source src;
  for (const auto& r : rows) {
    src.approx.push_back({st::Lp2Source::Interval(CGAL::to_interval(r[0])),
                          st::Lp2Source::Interval(CGAL::to_interval(r[1])),
                          st::Lp2Source::Interval(CGAL::to_interval(r[2]))});
  }
  src.exact = [rows](std::size_t j) { return rows[j]; };
  return src;
}

}  // namespace

TEST_CASE("lp2: the certified floating-point vertex is optimal whenever it is returned", "[stability][lp2]") {
  std::mt19937 rng(7u);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::size_t certified = 0, optimal = 0, other = 0, generic_vertex = 0, generic_certified = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int den = trial % 3 == 0 ? 1 : (trial % 3 == 1 ? 3 : 7);
    const int m = pick(1, 12);
    std::vector<std::array<ET, 3>> rows;
    // a common point for the concurrent style: every row through (px, py)
    const ET px(pick(-3, 3), den), py(pick(-3, 3), den);
    const int style = pick(0, 2);
    for (int j = 0; j < m; ++j) {
      if (j > 0 && pick(0, 4) == 0) {
        rows.push_back(rows[static_cast<std::size_t>(pick(0, j - 1))]);  // a repeated row
        continue;
      }
      ET ax(pick(-4, 4), den), ay(pick(-4, 4), den);
      if (style == 1 && j > 0) {
        ax = rows[0][0];  // parallel to row 0
        ay = rows[0][1];
      }
      ET b = style == 2 ? ET(ax * px + ay * py) : ET(pick(-6, 6), den);
      rows.push_back({ax, ay, b});
    }
    // objective: random, or the normal of a row (a face of optima)
    std::array<ET, 2> c{ET(pick(-3, 3)), ET(pick(-3, 3))};
    const bool face = pick(0, 2) == 0;
    if (face) {
      c = {rows[0][0], rows[0][1]};
    }
    const st::Lp2Source src = source(rows);
    const st::Lp2Result exact = st::lp2_minimise(c, src);
    const auto vertex = st::lp2_certified_vertex(
        {st::Lp2Source::Interval(CGAL::to_interval(c[0])), st::Lp2Source::Interval(CGAL::to_interval(c[1]))},
        [c] { return c; }, src);
    if (exact.status == st::Lp2Result::Status::Optimal) {
      ++optimal;
    } else {
      ++other;
    }
    // generic: no repeated, parallel or concurrent rows by construction, a finite optimal vertex
    const bool generic = style == 0 && !face && exact.status == st::Lp2Result::Status::Optimal && exact.x;
    generic_vertex += generic;
    generic_certified += generic && vertex;
    if (!vertex) {
      continue;
    }
    ++certified;
    INFO("trial " << trial);
    // the claimed optimum: the meeting point of the two rows, exactly (independent of lp2's own algebra)
    REQUIRE(exact.status == st::Lp2Result::Status::Optimal);
    const auto &p = rows[(*vertex)[0]], &q = rows[(*vertex)[1]];
    const ET det = p[0] * q[1] - p[1] * q[0];
    REQUIRE(det != 0);
    const ET y0 = (p[2] * q[1] - q[2] * p[1]) / det, y1 = (p[0] * q[2] - q[0] * p[2]) / det;
    for (const auto& r : rows) {
      REQUIRE(r[0] * y0 + r[1] * y1 >= r[2]);
    }
    REQUIRE(ET(c[0] * y0 + c[1] * y1) == exact.value_exact);
  }
  // both outcomes occur, and the fast path decides most LPs with a finite optimal vertex and no built-in
  // degeneracy (random rows may still be repeated or parallel by chance)
  CHECK(other > 100);
  CHECK(generic_certified * 10 > generic_vertex * 8);
  WARN("lp2: " << certified << " certified of " << optimal << " optimal (" << generic_certified << " of "
               << generic_vertex << " generic with a finite vertex), " << other << " infeasible/unbounded");
}
