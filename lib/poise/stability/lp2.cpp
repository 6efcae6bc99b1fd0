#include "poise/stability/lp2.hpp"

#include <optional>
#include <random>

#include <CGAL/Interval_nt.h>

#include "poise/core/check.hpp"

namespace poise::stability {

namespace {

using geom::FT;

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
};

template <class NT>
Combinatorial seidel(const Problem<NT>& P, const std::vector<std::size_t>& order) {
  const std::size_t m = P.rows.size();
  Combinatorial out;
  // optimum over the box alone (lexicographic: c·x, then x, then y)
  Lin<NT> vx{NT(0), sign_of(P.c[0]) == CGAL::NEGATIVE ? NT(1) : NT(-1)};
  Lin<NT> vy{NT(0), sign_of(P.c[1]) == CGAL::NEGATIVE ? NT(1) : NT(-1)};
  out.def = {vx.m > NT(0) ? m + 1 : m, vy.m > NT(0) ? m + 3 : m + 2};
  std::vector<std::size_t> seen = {m, m + 1, m + 2, m + 3};
  seen.reserve(order.size() + 4);
  for (std::size_t k : order) {
    const auto ak = P.a(k);
    const Lin<NT> bk = P.b(k);
    Lin<NT> slack{ak[0] * vx.c + ak[1] * vy.c - bk.c, ak[0] * vx.m + ak[1] * vy.m - bk.m};
    if (sign_of(slack) != CGAL::NEGATIVE) {
      seen.push_back(k);
      continue;
    }
    // the new optimum lies on the line a_k·x = b_k: x = x0 + t d
    const NT n2 = ak[0] * ak[0] + ak[1] * ak[1];
    const std::array<NT, 2> x0{bk.c * ak[0] / n2, bk.c * ak[1] / n2};
    const std::array<NT, 2> d{-ak[1], ak[0]};
    std::optional<Lin<NT>> lo, hi;
    std::size_t lo_id = 0, hi_id = 0;
    for (std::size_t j : seen) {
      const auto aj = P.a(j);
      const NT alpha = aj[0] * d[0] + aj[1] * d[1];
      const Lin<NT> beta = sub(P.b(j), Lin<NT>{aj[0] * x0[0] + aj[1] * x0[1], NT(0)});
      CGAL::Sign s = sign_of(alpha);
      if (s == CGAL::ZERO) {
        if (sign_of(beta) == CGAL::POSITIVE) {
          return out;  // parallel constraint excludes the whole line
        }
        continue;
      }
      Lin<NT> t = div(beta, alpha);
      if (s == CGAL::POSITIVE) {
        if (!lo || sign_of(sub(t, *lo)) == CGAL::POSITIVE) {
          lo = t;
          lo_id = j;
        }
      } else if (!hi || sign_of(sub(t, *hi)) == CGAL::NEGATIVE) {
        hi = t;
        hi_id = j;
      }
    }
    POISE_ASSERT(lo && hi);  // the box bounds every line
    if (sign_of(sub(*lo, *hi)) == CGAL::POSITIVE) {
      return out;
    }
    CGAL::Sign cd = sign_of(NT(P.c[0] * d[0] + P.c[1] * d[1]));
    if (cd == CGAL::ZERO) {
      cd = sign_of(d[0]) != CGAL::ZERO ? sign_of(d[0]) : sign_of(d[1]);  // then the smallest x, then y
    }
    const bool take_lo = cd == CGAL::POSITIVE;
    const Lin<NT>& t = take_lo ? *lo : *hi;
    vx = {x0[0] + t.c * d[0], t.m * d[0]};
    vy = {x0[1] + t.c * d[1], t.m * d[1]};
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
  std::mt19937 rng(0x5eed1u);  // fixed seed: the same run for the same input
  for (std::size_t i = n; i > 1; --i) {
    std::swap(order[i - 1], order[rng() % i]);
  }
  return order;
}

}  // namespace


Lp2Result lp2_minimise(const std::array<FT, 2>& c, const std::vector<Lp2Row>& rows) {
  Lp2Result out;
  // rows with a = 0 hold or fail on their own
  std::vector<std::size_t> real;
  real.reserve(rows.size());
  for (std::size_t j = 0; j < rows.size(); ++j) {
    if (CGAL::is_zero(rows[j].ax) && CGAL::is_zero(rows[j].ay)) {
      if (CGAL::is_positive(rows[j].b)) {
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
    using IT = CGAL::Interval_nt<false>;
    CGAL::Protect_FPU_rounding<true> guard;
    try {
      Problem<IT> P;
      P.rows.reserve(real.size());
      for (std::size_t j : real) {
        P.rows.push_back({IT(CGAL::to_interval(rows[j].ax)), IT(CGAL::to_interval(rows[j].ay)),
                          IT(CGAL::to_interval(rows[j].b))});
      }
      P.c = {IT(CGAL::to_interval(c[0])), IT(CGAL::to_interval(c[1]))};
      comb = seidel(P, order);
      decided = true;
    } catch (CGAL::Uncertain_conversion_exception&) {
    }
  }
  if (!decided) {
    using ET = FT::ET;
    Problem<ET> P;
    P.rows.reserve(real.size());
    for (std::size_t j : real) {
      P.rows.push_back({CGAL::exact(rows[j].ax), CGAL::exact(rows[j].ay), CGAL::exact(rows[j].b)});
    }
    P.c = {CGAL::exact(c[0]), CGAL::exact(c[1])};
    comb = seidel(P, order);
  }
  if (!comb.feasible) {
    return out;
  }
  // the optimum, exactly: the meeting point of the two defining lines, as P + Q M
  const std::size_t m = real.size();
  auto line = [&](std::size_t k, std::array<FT, 2>& a, Lin<FT>& b) {
    if (k < m) {
      const Lp2Row& r = rows[real[k]];
      a = {r.ax, r.ay};
      b = {r.b, FT(0)};
      return;
    }
    const int sgn = (k - m) % 2 == 0 ? 1 : -1;
    a = (k - m) < 2 ? std::array<FT, 2>{FT(sgn), FT(0)} : std::array<FT, 2>{FT(0), FT(sgn)};
    b = {FT(0), FT(-1)};
  };
  std::array<FT, 2> a1, a2;
  Lin<FT> b1, b2;
  line(comb.def[0], a1, b1);
  line(comb.def[1], a2, b2);
  const FT det = a1[0] * a2[1] - a1[1] * a2[0];
  POISE_ASSERT(!CGAL::is_zero(det));
  const Lin<FT> x = div(sub(Lin<FT>{b1.c * a2[1], b1.m * a2[1]}, Lin<FT>{b2.c * a1[1], b2.m * a1[1]}), det);
  const Lin<FT> y = div(sub(Lin<FT>{a1[0] * b2.c, a1[0] * b2.m}, Lin<FT>{a2[0] * b1.c, a2[0] * b1.m}), det);
  const Lin<FT> value{c[0] * x.c + c[1] * y.c, c[0] * x.m + c[1] * y.m};
  if (CGAL::is_negative(value.m)) {
    out.status = Lp2Result::Status::Unbounded;
    return out;
  }
  POISE_ASSERT(CGAL::is_zero(value.m));
  out.status = Lp2Result::Status::Optimal;
  out.value = value.c;
  for (std::size_t k : comb.def) {
    if (k < m) {
      out.basis.push_back(real[k]);
    }
  }
  if (CGAL::is_zero(x.m) && CGAL::is_zero(y.m)) {
    out.x = std::array<FT, 2>{x.c, y.c};
  }
  return out;
}

}  // namespace poise::stability
