#include "poise/geom/kernel.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <utility>
#include <sstream>

#include <CGAL/Fraction_traits.h>

namespace poise::geom {

namespace {
using ET = FT::ET;
using FracTraits = CGAL::Fraction_traits<ET>;
using Integer = FracTraits::Numerator_type;

void decompose(const FT& x, Integer& num, Integer& den) {
  FracTraits::Decompose()(CGAL::exact(x), num, den);
  // normalise the sign onto the numerator
  if (CGAL::is_negative(den)) {
    num = -num;
    den = -den;
  }
}

std::string integer_text(const Integer& z) {
  std::ostringstream os;
  os << z;
  return os.str();
}

// exact integer square root when z is a perfect square
bool integer_sqrt(const Integer& z, Integer& r) {
  if (CGAL::is_negative(z)) {
    return false;
  }
  Integer s = CGAL::sqrt(z);  // floor sqrt for GMP integers
  if (s * s != z) {
    return false;
  }
  r = s;
  return true;
}
}  // namespace


std::string to_rational_string(const FT& x) {
  Integer num, den;
  decompose(x, num, den);
  if (den == Integer(1)) {
    return integer_text(num);
  }
  return integer_text(num) + "/" + integer_text(den);
}


double to_double(const FT& x) {
  // the nearest double (ties to even): the tight enclosing interval of the exact value, then an exact
  // comparison with its midpoint (CGAL::to_double of a GMP rational truncates: 4/5 would print 0.7999...)
  const ET& e = CGAL::exact(x);
  std::pair<double, double> iv = CGAL::to_interval(e);
  if (iv.first == iv.second) {
    return iv.first;
  }
  if (!std::isfinite(iv.first) || !std::isfinite(iv.second)) {
    // beyond ±DBL_MAX: the nearest is ±DBL_MAX below the overflow threshold DBL_MAX + ulp/2 = DBL_MAX + 2^970,
    // else ±∞ (ET(∞) would be a GMP floating-point exception)
    const double max = std::numeric_limits<double>::max();
    const ET threshold = ET(max) + ET(std::ldexp(1.0, 970));
    if (CGAL::is_positive(e)) {
      return e < threshold ? max : std::numeric_limits<double>::infinity();
    }
    return -e < threshold ? -max : -std::numeric_limits<double>::infinity();
  }
  ET mid = (ET(iv.first) + ET(iv.second)) / ET(2);
  if (e < mid) {
    return iv.first;
  }
  if (e > mid) {
    return iv.second;
  }
  // tie: the one with an even last bit of the significand
  std::int64_t bits;
  std::memcpy(&bits, &iv.first, sizeof bits);
  return (bits & 1) == 0 ? iv.first : iv.second;
}


std::string to_decimal_string(const FT& x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", to_double(x));
  return buf;
}


bool is_integer(const FT& x) {
  Integer num, den;
  decompose(x, num, den);
  return den == Integer(1);
}


bool exact_sqrt(const FT& x, FT& r) {
  Integer num, den, rn, rd;
  decompose(x, num, den);
  if (!integer_sqrt(num, rn) || !integer_sqrt(den, rd)) {
    return false;
  }
  r = FT(FracTraits::Compose()(rn, rd));
  return true;
}

}  // namespace poise::geom
