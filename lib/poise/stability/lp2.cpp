#include "poise/stability/lp2.hpp"

#include <functional>
#include <optional>
#include <cstdint>
#include <type_traits>

#include <CGAL/Interval_nt.h>

#include "poise/core/check.hpp"

namespace poise::stability {

namespace {

using geom::FT;
using Interval = CGAL::Interval_nt<false>;

// a + b M, M larger than any number: compared lexicographically (b first)
template <class NT>
struct Lin {
  NT c, m;
};

template <class NT>
CGAL::Sign sign_of(const NT& x) {
  return CGAL::sign(x);  // intervals: throws Uncertain_conversion_exception when undecided
}

template <class NT>
CGAL::Sign sign_of(const Lin<NT>& x) {
  CGAL::Sign s = sign_of(x.m);
  return s != CGAL::ZERO ? s : sign_of(x.c);
}

template <class NT>
Lin<NT> sub(const Lin<NT>& a, const Lin<NT>& b) {
  return {a.c - b.c, a.m - b.m};
}

template <class NT>
Lin<NT> div(const Lin<NT>& a, const NT& s) {
  return {a.c / s, a.m / s};
}

// The combinatorial answer: feasible or not, and the two constraints (ids ≥ m: box sides) whose lines meet
// at the lexicographic optimum.
struct Combinatorial {
  bool feasible = false;
  std::array<std::size_t, 2> def{};
};

// box sides: m+0: x ≥ −M, m+1: −x ≥ −M, m+2: y ≥ −M, m+3: −y ≥ −M
template <class NT>
struct Problem {
  std::vector<std::array<NT, 3>> rows;  // ax, ay, b of the real constraints
  std::array<NT, 2> c;

  std::array<NT, 2> a(std::size_t k) const {
    const std::size_t m = rows.size();
    if (k < m) {
      return {rows[k][0], rows[k][1]};
    }
    switch (k - m) {
      case 0: return {NT(1), NT(0)};
      case 1: return {NT(-1), NT(0)};
      case 2: return {NT(0), NT(1)};
      default: return {NT(0), NT(-1)};
    }
  }
  Lin<NT> b(std::size_t k) const { return k < rows.size() ? Lin<NT>{rows[k][2], NT(0)} : Lin<NT>{NT(0), NT(-1)}; }
  // the exact row k (real constraints only), for the interval run's undecided parallelism tests
  std::function<const std::array<geom::FT::ET, 3>&(std::size_t)> exact;
};

// Whether row j is parallel to the line of row k: the sign of α = a_j·perp(a_k) = a_k × a_j, and, when it
// is exactly zero, the sign of the c part of β = b_j − a_j·x0 (x0 = b_k a_k/|a_k|²): positive when row j
// excludes the whole line. Parallel rows are common (equal normals), and their α is exactly zero while its
// enclosure straddles 0 unless the data are dyadic; the interval run then decides exactly this test from
// the exact rows instead of restarting on rationals.
template <class NT>
CGAL::Sign parallel_sign(const Problem<NT>& P, std::size_t j, std::size_t k, const NT& alpha) {
  if constexpr (std::is_same<NT, Interval>::value) {
    if (P.exact && j < P.rows.size() && k < P.rows.size() && alpha.inf() <= 0 && alpha.sup() >= 0 &&
        !(alpha.inf() == 0 && alpha.sup() == 0)) {
      const auto &ak = P.exact(k), &aj = P.exact(j);
      return CGAL::sign(geom::FT::ET(ak[0] * aj[1] - ak[1] * aj[0]));
    }
  }
  return sign_of(alpha);
}

template <class NT>
CGAL::Sign parallel_excludes(const Problem<NT>& P, std::size_t j, std::size_t k, const Lin<NT>& beta) {
  if constexpr (std::is_same<NT, Interval>::value) {
    if (P.exact && j < P.rows.size() && k < P.rows.size() && beta.m.inf() == 0 && beta.m.sup() == 0 &&
        beta.c.inf() <= 0 && beta.c.sup() >= 0) {
      using ET = geom::FT::ET;
      const auto &ak = P.exact(k), &aj = P.exact(j);
      // β |a_k|² = b_j |a_k|² − b_k (a_j·a_k)
      return CGAL::sign(ET(aj[2] * (ak[0] * ak[0] + ak[1] * ak[1]) - ak[2] * (aj[0] * ak[0] + aj[1] * ak[1])));
    }
  }
  return sign_of(beta);
}

// A parameter t = β/α along the current line, with β = β_c + β_m M (β_m ∈ {0, −1}: −1 for a box side) kept
// beside its quotient: the M parts are compared by cross-multiplication of the exact small numbers β_m and α
// (a quotient −1/α computed twice in intervals would overlap itself, leaving a tie undecided).
template <class NT>
struct Param {
  Lin<NT> v;  // β/α
  NT bm, alpha;
};

template <class NT>
CGAL::Sign compare_params(const Param<NT>& a, const Param<NT>& b) {
  CGAL::Sign s = CGAL::Sign(sign_of(NT(a.bm * b.alpha - b.bm * a.alpha)) * sign_of(a.alpha) * sign_of(b.alpha));
  return s != CGAL::ZERO ? s : sign_of(NT(a.v.c - b.v.c));
}

template <class NT>
Combinatorial seidel(const Problem<NT>& P, const std::vector<std::size_t>& order) {
  const std::size_t m = P.rows.size();
  Combinatorial out;
  // optimum over the box alone (lexicographic: c·x, then x, then y): a corner of the box
  const NT cx = sign_of(P.c[0]) == CGAL::NEGATIVE ? NT(1) : NT(-1);
  const NT cy = sign_of(P.c[1]) == CGAL::NEGATIVE ? NT(1) : NT(-1);
  out.def = {cx > NT(0) ? m + 1 : m, cy > NT(0) ? m + 3 : m + 2};
  // later: the optimum is x0 + t d on the line of the last violated constraint, with the slack of a row a
  // computed as a·x0 + t (a·d) − b (a·d is exactly 0 for a parallel row, in intervals too)
  bool at_corner = true;
  std::array<NT, 2> x0{NT(0), NT(0)}, d{NT(0), NT(0)};
  Param<NT> t{{NT(0), NT(0)}, NT(0), NT(1)};
  std::vector<std::size_t> seen = {m, m + 1, m + 2, m + 3};
  seen.reserve(order.size() + 4);
  for (std::size_t k : order) {
    const auto ak = P.a(k);
    const Lin<NT> bk = P.b(k);
    Lin<NT> slack;
    if (at_corner) {
      slack = {-bk.c, ak[0] * cx + ak[1] * cy - bk.m};
    } else {
      const NT akd = ak[0] * d[0] + ak[1] * d[1];
      slack = {ak[0] * x0[0] + ak[1] * x0[1] - bk.c + t.v.c * akd, t.bm * akd / t.alpha - bk.m};
    }
    if (sign_of(slack) != CGAL::NEGATIVE) {
      seen.push_back(k);
      continue;
    }
    // the new optimum lies on the line a_k·x = b_k: x = x0 + t d
    const NT n2 = ak[0] * ak[0] + ak[1] * ak[1];
    x0 = {bk.c * ak[0] / n2, bk.c * ak[1] / n2};
    d = {-ak[1], ak[0]};
    std::optional<Param<NT>> lo, hi;
    std::size_t lo_id = 0, hi_id = 0;
    for (std::size_t j : seen) {
      const auto aj = P.a(j);
      const NT alpha = aj[0] * d[0] + aj[1] * d[1];
      const Lin<NT> bj = P.b(j);
      const Lin<NT> beta = sub(bj, Lin<NT>{aj[0] * x0[0] + aj[1] * x0[1], NT(0)});
      CGAL::Sign s = parallel_sign(P, j, k, alpha);
      if (s == CGAL::ZERO) {
        if (parallel_excludes(P, j, k, beta) == CGAL::POSITIVE) {
          return out;  // parallel constraint excludes the whole line
        }
        continue;
      }
      const Param<NT> tj{div(beta, alpha), bj.m, alpha};
      if (s == CGAL::POSITIVE) {
        if (!lo || compare_params(tj, *lo) == CGAL::POSITIVE) {
          lo = tj;
          lo_id = j;
        }
      } else if (!hi || compare_params(tj, *hi) == CGAL::NEGATIVE) {
        hi = tj;
        hi_id = j;
      }
    }
    POISE_ASSERT(lo && hi);  // the box bounds every line
    if (compare_params(*lo, *hi) == CGAL::POSITIVE) {
      return out;
    }
    CGAL::Sign cd = sign_of(NT(P.c[0] * d[0] + P.c[1] * d[1]));
    if (cd == CGAL::ZERO) {
      cd = sign_of(d[0]) != CGAL::ZERO ? sign_of(d[0]) : sign_of(d[1]);  // then the smallest x, then y
    }
    const bool take_lo = cd == CGAL::POSITIVE;
    t = take_lo ? *lo : *hi;
    at_corner = false;
    out.def = {k, take_lo ? lo_id : hi_id};
    seen.push_back(k);
  }
  out.feasible = true;
  return out;
}

std::vector<std::size_t> shuffled(std::size_t n) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) {
    order[i] = i;
  }
  // fixed seed: the same run for the same input; xorshift64* (a Mersenne twister's 5 KB state costs more to
  // seed than a small LP costs to solve)
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  auto next = [&state] {
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return (state * 0x2545f4914f6cdd1dull) >> 32;
  };
  for (std::size_t i = n; i > 1; --i) {
    std::swap(order[i - 1], order[next() % i]);
  }
  return order;
}

}  // namespace


Lp2Result lp2_minimise(const std::array<FT, 2>& c, const std::vector<Lp2Row>& rows) {
  Lp2Source src;
  src.approx.reserve(rows.size());
  for (const Lp2Row& r : rows) {
    src.approx.push_back({Interval(CGAL::to_interval(r.ax)), Interval(CGAL::to_interval(r.ay)),
                          Interval(CGAL::to_interval(r.b))});
  }
  src.exact = [&rows](std::size_t j) {
    return std::array<FT::ET, 3>{CGAL::exact(rows[j].ax), CGAL::exact(rows[j].ay), CGAL::exact(rows[j].b)};
  };
  return lp2_minimise({CGAL::exact(c[0]), CGAL::exact(c[1])}, src);
}


namespace {

// the exact rows of a source, each computed once
struct ExactRows {
  const Lp2Source& src;
  std::vector<std::optional<std::array<FT::ET, 3>>> rows;
  const std::array<FT::ET, 3>& operator()(std::size_t j) {
    if (rows.empty()) {
      rows.resize(src.approx.size());
    }
    if (!rows[j]) {
      rows[j] = src.exact(j);
    }
    return *rows[j];
  }
};

Lp2Vertex vertex_of(const std::array<FT::ET, 2>& c, const Lp2Source& rows, ExactRows& exact_row) {
  using ET = FT::ET;
  Lp2Vertex out;
  const std::size_t n = rows.approx.size();
  // rows with a = 0 hold or fail on their own
  std::vector<std::size_t> real;
  real.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto& r = rows.approx[j];
    if (!r[0].do_overlap(0) || !r[1].do_overlap(0)) {
      real.push_back(j);
      continue;
    }
    const auto& e = exact_row(j);
    if (e[0] == 0 && e[1] == 0) {
      if (e[2] > 0) {
        return out;
      }
      continue;
    }
    real.push_back(j);
  }
  const std::vector<std::size_t> order = shuffled(real.size());
  Combinatorial comb;
  bool decided = false;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    try {
      Problem<Interval> P;
      P.rows.reserve(real.size());
      for (std::size_t j : real) {
        P.rows.push_back(rows.approx[j]);
      }
      P.c = {Interval(CGAL::to_interval(c[0])), Interval(CGAL::to_interval(c[1]))};
      P.exact = [&](std::size_t i) -> const std::array<ET, 3>& { return exact_row(real[i]); };
      comb = seidel(P, order);
      decided = true;
    } catch (CGAL::Uncertain_conversion_exception&) {
    }
  }
  if (!decided) {
    Problem<ET> P;
    P.rows.reserve(real.size());
    for (std::size_t j : real) {
      P.rows.push_back(exact_row(j));
    }
    P.c = c;
    comb = seidel(P, order);
  }
  out.feasible = comb.feasible;
  const std::size_t m = real.size();
  for (std::size_t i = 0; i < 2; ++i) {
    out.def[i] = comb.def[i] < m ? real[comb.def[i]] : n + (comb.def[i] - m);
  }
  return out;
}

Lp2Result finish(const std::array<FT::ET, 2>& c, const Lp2Source& rows, const Lp2Vertex& vertex,
                 ExactRows& exact_row) {
  using ET = FT::ET;
  Lp2Result out;
  if (!vertex.feasible) {
    return out;
  }
  // the optimum, exactly (GMP, no lazy nodes): the meeting point of the two defining lines, as P + Q M
  const std::size_t n = rows.approx.size();
  auto line = [&](std::size_t k, std::array<ET, 2>& a, Lin<ET>& b) {
    if (k < n) {
      const auto& r = exact_row(k);
      a = {r[0], r[1]};
      b = {r[2], ET(0)};
      return;
    }
    const int sgn = (k - n) % 2 == 0 ? 1 : -1;
    a = (k - n) < 2 ? std::array<ET, 2>{ET(sgn), ET(0)} : std::array<ET, 2>{ET(0), ET(sgn)};
    b = {ET(0), ET(-1)};
  };
  std::array<ET, 2> a1, a2;
  Lin<ET> b1, b2;
  line(vertex.def[0], a1, b1);
  line(vertex.def[1], a2, b2);
  const ET det = a1[0] * a2[1] - a1[1] * a2[0];
  POISE_ASSERT(det != 0);
  const Lin<ET> x = div(sub(Lin<ET>{b1.c * a2[1], b1.m * a2[1]}, Lin<ET>{b2.c * a1[1], b2.m * a1[1]}), det);
  const Lin<ET> y = div(sub(Lin<ET>{a1[0] * b2.c, a1[0] * b2.m}, Lin<ET>{a2[0] * b1.c, a2[0] * b1.m}), det);
  const ET &cx = c[0], &cy = c[1];
  const Lin<ET> value{cx * x.c + cy * y.c, cx * x.m + cy * y.m};
  if (value.m < 0) {
    out.status = Lp2Result::Status::Unbounded;
    return out;
  }
  POISE_ASSERT(value.m == 0);
  out.status = Lp2Result::Status::Optimal;
  out.value = FT(value.c);
  for (std::size_t k : vertex.def) {
    if (k < n) {
      out.basis.push_back(k);
    }
  }
  if (x.m == 0 && y.m == 0) {
    out.x = std::array<FT, 2>{FT(x.c), FT(y.c)};
    out.x_exact = std::array<ET, 2>{x.c, y.c};
  }
  out.value_exact = value.c;
  return out;
}

}  // namespace


std::optional<std::array<std::size_t, 2>> lp2_certified_vertex(
    const std::array<Interval, 2>& c, const std::function<std::array<FT::ET, 2>()>& c_exact,
    const Lp2Source& rows) {
  using ET = FT::ET;
  const std::size_t n = rows.approx.size();
  // 1. a candidate vertex by Seidel's algorithm in floating point (midpoints of the enclosures); rows whose
  // a may be zero are left to the check
  std::array<std::size_t, 2> def;
  {
    Problem<double> P;
    std::vector<std::size_t> real;
    real.reserve(n);
    P.rows.reserve(n);
    for (std::size_t j = 0; j < n; ++j) {
      const auto& r = rows.approx[j];
      if (r[0].do_overlap(0) && r[1].do_overlap(0)) {
        continue;
      }
      real.push_back(j);
      P.rows.push_back({CGAL::to_double(r[0]), CGAL::to_double(r[1]), CGAL::to_double(r[2])});
    }
    P.c = {CGAL::to_double(c[0]), CGAL::to_double(c[1])};
    const Combinatorial comb = seidel(P, shuffled(real.size()));
    if (!comb.feasible || comb.def[0] >= real.size() || comb.def[1] >= real.size()) {
      return std::nullopt;
    }
    def = {real[comb.def[0]], real[comb.def[1]]};
  }
  // 2. the check
  ExactRows exact_row{rows, {}};
  std::optional<std::array<ET, 2>> y_exact;
  auto exact_y = [&]() -> const std::array<ET, 2>& {
    if (!y_exact) {
      const auto &p = exact_row(def[0]), &q = exact_row(def[1]);
      const ET det = p[0] * q[1] - p[1] * q[0];
      y_exact = std::array<ET, 2>{ET((p[2] * q[1] - q[2] * p[1]) / det), ET((p[0] * q[2] - q[0] * p[2]) / det)};
    }
    return *y_exact;
  };
  CGAL::Protect_FPU_rounding<true> guard;
  const auto &p = rows.approx[def[0]], &q = rows.approx[def[1]];
  const Interval det = p[0] * q[1] - p[1] * q[0];
  if (det.do_overlap(0)) {
    const auto &pe = exact_row(def[0]), &qe = exact_row(def[1]);
    if (ET(pe[0] * qe[1] - pe[1] * qe[0]) == 0) {
      return std::nullopt;
    }
  }
  // the enclosure of y* is only as good as det's; an undecided row falls back to the exact y*
  const bool y_bounded = !det.do_overlap(0);
  Interval y0(0), y1(0);
  if (y_bounded) {
    y0 = (p[2] * q[1] - q[2] * p[1]) / det;
    y1 = (p[0] * q[2] - q[0] * p[2]) / det;
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (j == def[0] || j == def[1]) {
      continue;
    }
    const auto& r = rows.approx[j];
    if (y_bounded) {
      const Interval slack = r[0] * y0 + r[1] * y1 - r[2];
      if (slack.inf() >= 0) {
        continue;
      }
      if (slack.sup() < 0) {
        return std::nullopt;
      }
    }
    const auto& e = exact_row(j);
    const auto& y = exact_y();
    if (ET(e[0] * y[0] + e[1] * y[1] - e[2]) < 0) {
      return std::nullopt;
    }
  }
  // c = λ_p a_p + λ_q a_q: λ_p = (c × a_q)/det, λ_q = (a_p × c)/det
  const Interval lp = c[0] * q[1] - c[1] * q[0], lq = p[0] * c[1] - p[1] * c[0];
  const bool decided = !det.do_overlap(0) && (!lp.do_overlap(0) || (lp.inf() == 0 && lp.sup() == 0)) &&
                       (!lq.do_overlap(0) || (lq.inf() == 0 && lq.sup() == 0));
  if (decided) {
    const int sd = det.inf() > 0 ? 1 : -1;
    if ((lp.sup() < 0 && sd > 0) || (lp.inf() > 0 && sd < 0) || (lq.sup() < 0 && sd > 0) || (lq.inf() > 0 && sd < 0)) {
      return std::nullopt;
    }
    return def;
  }
  const auto &pe = exact_row(def[0]), &qe = exact_row(def[1]);
  const std::array<ET, 2> ce = c_exact();
  const int sd = CGAL::sign(ET(pe[0] * qe[1] - pe[1] * qe[0]));
  const int sp = CGAL::sign(ET(ce[0] * qe[1] - ce[1] * qe[0])), sq = CGAL::sign(ET(pe[0] * ce[1] - pe[1] * ce[0]));
  if (sp * sd < 0 || sq * sd < 0) {
    return std::nullopt;
  }
  return def;
}


Lp2Vertex lp2_vertex(const std::array<FT::ET, 2>& c, const Lp2Source& rows) {
  ExactRows exact_row{rows, {}};
  return vertex_of(c, rows, exact_row);
}


Lp2Result lp2_finish(const std::array<FT::ET, 2>& c, const Lp2Source& rows, const Lp2Vertex& vertex) {
  ExactRows exact_row{rows, {}};
  return finish(c, rows, vertex, exact_row);
}


Lp2Result lp2_minimise(const std::array<FT::ET, 2>& c, const Lp2Source& rows) {
  ExactRows exact_row{rows, {}};
  return finish(c, rows, vertex_of(c, rows, exact_row), exact_row);
}

}  // namespace poise::stability
