#include "poise/geom/exact_input.hpp"

#include "poise/core/limits.hpp"

#include <cctype>
#include <cstdlib>
#include <sstream>

#include <CGAL/Fraction_traits.h>
#include <mpfr.h>

namespace poise::geom {

namespace {
using ET = FT::ET;
using FracTraits = CGAL::Fraction_traits<ET>;
using Integer = FracTraits::Numerator_type;

// bound on decimal exponents: anything larger is not a physical quantity and would only blow up memory
constexpr long kMaxExponent = limits::max_decimal_exponent;

bool all_digits(const std::string& s) {
  if (s.empty()) {
    return false;
  }
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) {
      return false;
    }
  }
  return true;
}

// decimal digit string → integer; GMP's string constructors would read a leading 0 as octal
Integer decimal_integer(std::string digits) {
  std::size_t nz = digits.find_first_not_of('0');
  digits = nz == std::string::npos ? "0" : digits.substr(nz);
  return Integer(digits.c_str());
}

Integer pow10(long k) {
  Integer r(1);
  for (long i = 0; i < k; ++i) {
    r *= Integer(10);
  }
  return r;
}

FT make_fraction(const Integer& num, const Integer& den) { return FT(FracTraits::Compose()(num, den)); }

std::string integer_text(const Integer& z) {
  std::ostringstream os;
  os << z;
  return os.str();
}

// decimal literal in JSON grammar (optionally with a leading '+'): -?int(.frac)?([eE][+-]?exp)?
std::optional<FT> parse_decimal(const std::string& text) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) {
    negative = text[i] == '-';
    ++i;
  }
  std::size_t e = text.find_first_of("eE", i);
  std::string mantissa = text.substr(i, e == std::string::npos ? std::string::npos : e - i);
  long exponent = 0;
  if (e != std::string::npos) {
    std::string ex = text.substr(e + 1);
    std::size_t j = 0;
    bool eneg = false;
    if (j < ex.size() && (ex[j] == '-' || ex[j] == '+')) {
      eneg = ex[j] == '-';
      ++j;
    }
    std::string digits = ex.substr(j);
    if (!all_digits(digits) || digits.size() > 6) {
      return std::nullopt;
    }
    exponent = std::strtol(digits.c_str(), nullptr, 10);
    if (eneg) {
      exponent = -exponent;
    }
  }
  std::size_t dot = mantissa.find('.');
  std::string int_part = mantissa.substr(0, dot);
  std::string frac_part = dot == std::string::npos ? "" : mantissa.substr(dot + 1);
  if (!all_digits(int_part) || (dot != std::string::npos && !all_digits(frac_part))) {
    return std::nullopt;
  }
  exponent -= static_cast<long>(frac_part.size());
  if (exponent > kMaxExponent || exponent < -kMaxExponent) {
    return std::nullopt;
  }
  Integer num = decimal_integer(int_part + frac_part);
  if (negative) {
    num = -num;
  }
  if (exponent >= 0) {
    return make_fraction(num * pow10(exponent), Integer(1));
  }
  return make_fraction(num, pow10(-exponent));
}
}  // namespace


std::optional<FT> parse_exact(const std::string& text) {
  std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    return parse_decimal(text);
  }
  // "a/b": a a signed integer, b a positive integer
  std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  std::string a_digits = (!a.empty() && (a[0] == '-' || a[0] == '+')) ? a.substr(1) : a;
  if (!all_digits(a_digits) || !all_digits(b)) {
    return std::nullopt;
  }
  Integer den = decimal_integer(b);
  if (den == Integer(0)) {
    return std::nullopt;
  }
  Integer num = decimal_integer(a_digits);
  if (!a.empty() && a[0] == '-') {
    num = -num;
  }
  return make_fraction(num, den);
}


namespace {

// floor of a rational ≥ 0
Integer floor_nonnegative(const ET& x) {
  Integer n, d;
  FracTraits::Decompose()(x, n, d);
  return n / d;  // truncation = floor for x ≥ 0, d > 0
}

// the rational with the smallest denominator in [lo, hi] (lo ≤ hi), by continued fractions
ET simplest_rational(const ET& lo, const ET& hi) {
  if (lo <= 0 && 0 <= hi) {
    return ET(0);
  }
  if (hi < 0) {
    return -simplest_rational(-hi, -lo);
  }
  const Integer fl = floor_nonnegative(lo);
  const ET f = FracTraits::Compose()(fl, Integer(1));
  if (f == lo) {
    return lo;
  }
  const ET c = f + 1;
  if (c <= hi) {
    return c;
  }
  // fl < lo ≤ hi < fl + 1: x = fl + 1/y with y ∈ [1/(hi − fl), 1/(lo − fl)]
  return f + ET(1) / simplest_rational(ET(1) / (hi - f), ET(1) / (lo - f));
}

}  // namespace

FT simplest_rational(const FT& lo, const FT& hi) {
  return FT(simplest_rational(CGAL::exact(lo), CGAL::exact(hi)));
}


Vector2 unit_vector_from_deg(const FT& deg_in) {
  // reduce exactly to (-180, 180]: deg − 360·floor(deg/360) ∈ [0, 360), then shift the upper half
  Integer tn, td;
  FracTraits::Decompose()(CGAL::exact(deg_in / FT(360)), tn, td);
  if (CGAL::is_negative(td)) {
    tn = -tn;
    td = -td;
  }
  Integer fl = tn / td;  // truncates towards zero
  if (CGAL::is_negative(tn) && fl * td != tn) {
    fl -= Integer(1);
  }
  FT deg = deg_in - FT(360) * make_fraction(fl, Integer(1));
  if (deg > FT(180)) {
    deg -= FT(360);
  }
  // exact axis directions
  if (deg == FT(0)) return Vector2(1, 0);
  if (deg == FT(90)) return Vector2(0, 1);
  if (deg == FT(180)) return Vector2(-1, 0);
  if (deg == FT(-90)) return Vector2(0, -1);
  // keep |θ| ≤ 90° so that t = tan(θ/2) ∈ [-1, 1]; otherwise flip by 180° and negate at the end
  bool flip = false;
  if (deg > FT(90)) {
    deg -= FT(180);
    flip = true;
  } else if (deg < FT(-90)) {
    deg += FT(180);
    flip = true;
  }
  Integer num, den;
  FracTraits::Decompose()(CGAL::exact(deg), num, den);
  // t = tan(θ/2) in 256-bit floating point, θ = deg·π/180
  mpfr_t t, d, pi;
  mpfr_inits2(256, t, d, pi, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_str(t, integer_text(num).c_str(), 10, MPFR_RNDN);
  mpfr_set_str(d, integer_text(den).c_str(), 10, MPFR_RNDN);
  mpfr_div(t, t, d, MPFR_RNDN);
  mpfr_const_pi(pi, MPFR_RNDN);
  mpfr_mul(t, t, pi, MPFR_RNDN);
  mpfr_div_ui(t, t, 360, MPFR_RNDN);
  mpfr_tan(t, t, MPFR_RNDN);
  // θ = 2 atan t, dθ/dt = 2/(1 + t²): every q with |q − t| ≤ δ = 0.2e-15 (1 + t²) is within 0.4e-15 rad
  // (plus the 2^-80 of the rounding below); of those, the one with the smallest denominator (continued
  // fractions), so that the unit vector ((1 − q²), 2q)/(1 + q²) has small terms
  mpfr_t delta, lo, hi;
  mpfr_inits2(256, delta, lo, hi, static_cast<mpfr_ptr>(nullptr));
  mpfr_sqr(delta, t, MPFR_RNDN);
  mpfr_add_ui(delta, delta, 1, MPFR_RNDN);
  mpfr_mul_d(delta, delta, 0.2e-15, MPFR_RNDD);
  mpfr_sub(lo, t, delta, MPFR_RNDU);
  mpfr_add(hi, t, delta, MPFR_RNDD);
  // the bounds as rationals with denominator 2^80, rounded inwards
  auto scaled_integer = [](mpfr_t x, mpfr_rnd_t rnd) {
    mpfr_mul_2ui(x, x, 80, MPFR_RNDN);  // exact: a power of two
    mpfr_rint(x, x, rnd);
    mpfr_exp_t ex;
    char* str = mpfr_get_str(nullptr, &ex, 10, 0, x, MPFR_RNDN);
    std::string digits(str);
    mpfr_free_str(str);
    bool neg = !digits.empty() && digits[0] == '-';
    if (neg) {
      digits.erase(0, 1);
    }
    long nd = static_cast<long>(digits.size());
    if (ex >= nd) {
      digits += std::string(static_cast<std::size_t>(ex - nd), '0');
    } else {
      digits = digits.substr(0, static_cast<std::size_t>(ex > 0 ? ex : 0));
      if (digits.empty()) {
        digits = "0";
      }
    }
    Integer z = decimal_integer(digits);
    return neg ? Integer(-z) : z;
  };
  Integer two80(1);
  for (int i = 0; i < 80; ++i) {
    two80 *= Integer(2);
  }
  const ET q_lo = CGAL::exact(make_fraction(scaled_integer(lo, MPFR_RNDU), two80));
  const ET q_hi = CGAL::exact(make_fraction(scaled_integer(hi, MPFR_RNDD), two80));
  mpfr_clears(t, d, pi, delta, lo, hi, static_cast<mpfr_ptr>(nullptr));
  const FT q = FT(simplest_rational(q_lo, q_hi));
  FT one_q2 = FT(1) + q * q;
  Vector2 u((FT(1) - q * q) / one_q2, FT(2) * q / one_q2);
  return flip ? -u : u;
}

}  // namespace poise::geom
