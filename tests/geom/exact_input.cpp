#include "poise/geom/exact_input.hpp"

#include <cmath>
#include <cstdlib>

#include <catch2/catch.hpp>

using poise::geom::FT;
using poise::geom::parse_exact;
using poise::geom::to_rational_string;

TEST_CASE("parse_exact: decimals are the rationals they spell", "[geom]") {
  // expected values: the decimal's definition (digits over a power of ten), reduced by hand
  CHECK(to_rational_string(*parse_exact("0.1")) == "1/10");
  CHECK(to_rational_string(*parse_exact("-0.25")) == "-1/4");
  CHECK(to_rational_string(*parse_exact("981e-2")) == "981/100");
  CHECK(to_rational_string(*parse_exact("2.5E+2")) == "250");
  CHECK(to_rational_string(*parse_exact("12")) == "12");
  CHECK(to_rational_string(*parse_exact("0.30000000000000004")) == "7500000000000001/25000000000000000");
}

TEST_CASE("parse_exact: rationals a/b", "[geom]") {
  CHECK(to_rational_string(*parse_exact("1/3")) == "1/3");
  CHECK(to_rational_string(*parse_exact("-2/7")) == "-2/7");
  CHECK(to_rational_string(*parse_exact("6/4")) == "3/2");
  CHECK_FALSE(parse_exact("1/0"));
  CHECK_FALSE(parse_exact("3/-4"));
  CHECK_FALSE(parse_exact("abc"));
  CHECK_FALSE(parse_exact("1.2.3"));
  CHECK_FALSE(parse_exact(""));
  CHECK_FALSE(parse_exact("1e999999"));
}

TEST_CASE("unit_vector_from_deg: exact unit length, angle within 1e-15 rad", "[geom]") {
  for (const char* d : {"10", "30", "-25", "-155", "36.87", "179.999", "-90", "45", "0.001", "270"}) {
    FT deg = *parse_exact(d);
    poise::geom::Vector2 u = poise::geom::unit_vector_from_deg(deg);
    CHECK(u.squared_length() == FT(1));  // exact: rational point on the unit circle
    // independent route: long double atan2 of the rational components against the angle
    long double want = std::stold(d) * 3.14159265358979323846264338327950288L / 180.0L;
    long double got = std::atan2((long double)poise::geom::to_double(u.y()),
                                 (long double)poise::geom::to_double(u.x()));
    long double diff = std::remainder(got - want, 2.0L * 3.14159265358979323846264338327950288L);
    CHECK(std::fabs((double)diff) < 1e-15);
  }
  CHECK(poise::geom::unit_vector_from_deg(FT(90)) == poise::geom::Vector2(0, 1));
}

TEST_CASE("unit_vector_from_deg: the smallest denominators the 1e-15 rad bound allows", "[geom]") {
  // Independent bound (Dirichlet's approximation theorem): within δ = 0.2e-15 (1 + t²) ≥ 2e-16 of t = tan(θ/2)
  // there is a rational a/b with b ≤ 1/δ, so the simplest one gives components with denominator
  // ≤ a² + b² ≤ 2/δ² ≈ 5·10^31; a fixed 2^-64 grid gives 2^128 ≈ 3.4·10^38 instead.
  for (const char* d : {"10", "30", "-25", "-155", "36.87", "179.999", "0.001", "100", "120"}) {
    poise::geom::Vector2 u = poise::geom::unit_vector_from_deg(*parse_exact(d));
    for (const FT& x : {u.x(), u.y()}) {
      const std::string text = poise::geom::to_rational_string(x);
      const std::size_t slash = text.find('/');
      const std::string den = slash == std::string::npos ? "1" : text.substr(slash + 1);
      INFO(d << " deg: " << text);
      CHECK(den.size() <= 32);  // < 10^32
    }
  }
}

TEST_CASE("unit_vector_from_deg: huge angles reduce exactly modulo 360", "[geom]") {
  // 10^300 mod 360 = 280 (10^k mod 360 = 280 for every k ≥ 3: 1000 = 2·360 + 280 and 280·10 = 7·360 + 280)
  CHECK(poise::geom::unit_vector_from_deg(*parse_exact("1e300")) ==
        poise::geom::unit_vector_from_deg(FT(280)));
  CHECK(poise::geom::unit_vector_from_deg(FT(-240)) == poise::geom::unit_vector_from_deg(FT(120)));
  CHECK(poise::geom::unit_vector_from_deg(FT(-180)) == poise::geom::Vector2(-1, 0));
  CHECK(poise::geom::unit_vector_from_deg(FT(540)) == poise::geom::Vector2(-1, 0));
}

TEST_CASE("to_double: the nearest double, not a truncation", "[geom]") {
  // expected: the C library's correctly rounded strtod of the same decimal text (an independent conversion)
  for (const char* d : {"0.8", "0.1", "-0.3", "1.18", "-0.02", "123456.789", "1e-300", "2.5", "0.7999999999999999"}) {
    CHECK(poise::geom::to_double(*parse_exact(d)) == std::strtod(d, nullptr));
  }
  // 1/3 and 2/3: nearest doubles of the exact values (long double route, 64-bit significand)
  CHECK(poise::geom::to_double(FT(1) / FT(3)) == static_cast<double>(1.0L / 3.0L));
  CHECK(poise::geom::to_double(FT(2) / FT(3)) == static_cast<double>(2.0L / 3.0L));
  // beyond the double range (exact input allows 1e400): strtod's ±HUGE_VAL = ±∞, and ±DBL_MAX just above it
  for (const char* d : {"1e400", "-1e400", "1.7976931348623158e308", "-1.7976931348623158e308", "1e-400"}) {
    CHECK(poise::geom::to_double(*parse_exact(d)) == std::strtod(d, nullptr));
  }
}
