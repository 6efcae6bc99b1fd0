#include "poise/geom/algebraic.hpp"

#include <cmath>
#include <cstdio>

#include <CGAL/Fraction_traits.h>

#include "poise/core/check.hpp"

namespace poise::geom {

namespace {
using ET = FT::ET;
using FracTraits = CGAL::Fraction_traits<ET>;
using Integer = FracTraits::Numerator_type;

// z = k²·r with r free of square factors p² for p < 1000 (trial division: canonical enough to make equal
// classes share their root in practice; on_root checks the class exactly)
void split_square(Integer z, Integer& k, Integer& r) {
  k = Integer(1);
  for (long p = 2; p < 1000; ++p) {
    const Integer pp = Integer(p) * Integer(p);
    if (pp > z) {
      break;
    }
    while (CGAL::is_zero(CGAL::mod(z, pp))) {
      z = CGAL::integral_division(z, pp);
      k = k * Integer(p);
    }
  }
  r = z;
}
}  // namespace


RootForm root_form(const FT& q) {
  POISE_CHECK_ARG(CGAL::is_positive(q), "root_form: a positive number is needed");
  FT r;
  if (exact_sqrt(q, r)) {
    return {r, FT(1)};
  }
  Integer num, den;
  FracTraits::Decompose()(CGAL::exact(q), num, den);
  // √(num/den) = √(num·den)/den = (k/den)·√m
  Integer k, m;
  split_square(num * den, k, m);
  return {FT(FracTraits::Compose()(k, den)), FT(FracTraits::Compose()(m, Integer(1)))};
}


Root sqrt_root(const FT& q) {
  const RootForm f = root_form(q);
  if (f.m == FT(1)) {
    return Root(f.s);
  }
  return Root(FT(0), f.s, f.m);
}


std::optional<Root> on_root(const Root& x, const FT& m) {
  if (!x.is_extended() || CGAL::is_zero(x.a1())) {
    return Root(x.a0());
  }
  if (x.root() == m) {
    return x;
  }
  FT s;
  if (!exact_sqrt(x.root() / m, s)) {
    return std::nullopt;
  }
  return Root(x.a0(), x.a1() * s, m);
}


std::optional<FT> rational_value(const Root& x) {
  if (!x.is_extended() || CGAL::is_zero(x.a1())) {
    return x.a0();
  }
  return std::nullopt;
}


std::string to_exact_string(const Root& x) {
  std::optional<FT> r = rational_value(x);
  if (r) {
    return to_rational_string(*r);
  }
  const FT& b = x.a1();
  const std::string root = "sqrt(" + to_rational_string(x.root()) + ")";
  const FT ab = CGAL::abs(b);
  const std::string term = ab == FT(1) ? root : to_rational_string(ab) + "*" + root;
  if (CGAL::is_zero(x.a0())) {
    return (CGAL::is_negative(b) ? "-" : "") + term;
  }
  return to_rational_string(x.a0()) + (CGAL::is_negative(b) ? " - " : " + ") + term;
}


double to_double(const Root& x) {
  std::optional<FT> r = rational_value(x);
  if (r) {
    return to_double(*r);
  }
  const FT &a = x.a0(), &b = x.a1();
  const double sm = std::sqrt(to_double(x.root()));
  if (CGAL::sign(a) == CGAL::sign(b) || CGAL::is_zero(a)) {
    return to_double(a) + to_double(b) * sm;  // no cancellation
  }
  // a + b√m = (a² − b² m)/(a − b√m), a and −b√m of one sign
  return to_double(a * a - b * b * x.root()) / (to_double(a) - to_double(b) * sm);
}


std::string to_decimal_string(const Root& x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", to_double(x));
  return buf;
}


FT rational_in_bound(const Root& x) {
  POISE_ASSERT(CGAL::is_positive(x));
  if (std::optional<FT> r = rational_value(x)) {
    return *r;
  }
  return rational_between(Root(0), x);
}


FT rational_between(const Root& lo, const Root& hi) {
  POISE_ASSERT(lo < hi);
  // bisection on rational brackets of [lo, hi]: each step halves the bracket, so it ends inside (lo, hi)
  FT a(std::nextafter(to_double(lo), -HUGE_VAL)), b(std::nextafter(to_double(hi), HUGE_VAL));
  while (!(Root(a) <= lo)) {
    a = a - (CGAL::abs(a) + FT(1));
  }
  while (!(hi <= Root(b))) {
    b = b + (CGAL::abs(b) + FT(1));
  }
  for (;;) {
    const FT mid = (a + b) / FT(2);
    const Root m(mid);
    if (lo < m && m < hi) {
      return mid;
    }
    (m <= lo ? a : b) = mid;
  }
}

}  // namespace poise::geom
