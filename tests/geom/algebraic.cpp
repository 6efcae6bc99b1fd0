// Numbers of Q(√m): canonical roots, exact texts, decimals without cancellation, rationals inside bounds.
// Expected values by hand (squares and square roots in the comments), decimals against long double.
#include "poise/geom/algebraic.hpp"

#include <cmath>

#include <catch2/catch.hpp>

using poise::geom::FT;
using poise::geom::Root;
namespace g = poise::geom;

TEST_CASE("algebraic: canonical roots of a rational", "[geom]") {
  auto f = g::root_form(FT(20));  // √20 = 2√5
  CHECK(f.s == FT(2));
  CHECK(f.m == FT(5));
  f = g::root_form(FT(5) / FT(4));  // √(5/4) = (1/2)√5
  CHECK(f.s == FT(1) / FT(2));
  CHECK(f.m == FT(5));
  f = g::root_form(FT(2) / FT(9));  // √(2/9) = √18/9 = (3/9)√2 = (1/3)√2
  CHECK(f.s == FT(1) / FT(3));
  CHECK(f.m == FT(2));
  f = g::root_form(FT(25) / FT(16));  // a square
  CHECK(f.s == FT(5) / FT(4));
  CHECK(f.m == FT(1));
  CHECK(g::sqrt_root(FT(20)) * g::sqrt_root(FT(5)) == Root(FT(10)));  // 2√5·√5 = 10
}

TEST_CASE("algebraic: exact texts and a change of root", "[geom]") {
  CHECK(g::to_exact_string(Root(FT(0), FT(3) / FT(5), FT(5))) == "3/5*sqrt(5)");
  CHECK(g::to_exact_string(Root(FT(1) / FT(2), FT(-1), FT(5))) == "1/2 - sqrt(5)");
  CHECK(g::to_exact_string(Root(FT(-7) / FT(3))) == "-7/3");
  // 1 + √20 written on √5: 1 + 2√5
  auto r = g::on_root(Root(FT(1), FT(1), FT(20)), FT(5));
  REQUIRE(r);
  CHECK(r->a1() == FT(2));
  CHECK(r->root() == FT(5));
  CHECK_FALSE(g::on_root(Root(FT(0), FT(1), FT(10)), FT(5)).has_value());  // √10 ∉ Q(√5)
}

TEST_CASE("algebraic: decimals without cancellation", "[geom]") {
  // 99/70 − √2 ≈ 7.2e-5: the Pell approximation, where a0 + a1·√m in doubles loses ~5 digits
  const Root x(FT(99) / FT(70), FT(-1), FT(2));
  const long double want = 99.0L / 70.0L - std::sqrt(2.0L);
  CHECK(g::to_double(x) == Approx(static_cast<double>(want)).epsilon(1e-14));
  CHECK(CGAL::is_positive(x));
  CHECK(g::to_decimal_string(Root(FT(0), FT(2) / FT(5), FT(5))) == "0.894427191");  // 2/√5
}

TEST_CASE("algebraic: rationals inside irrational bounds", "[geom]") {
  const Root s2 = g::sqrt_root(FT(2));
  const FT t = g::rational_in_bound(s2 - Root(FT(1)));  // 0 < t ≤ √2 − 1
  CHECK(CGAL::is_positive(t));
  CHECK(Root(t) <= s2 - Root(FT(1)));
  // between √2 and 99/70 (a gap of 7.2e-5)
  const FT u = g::rational_between(s2, Root(FT(99) / FT(70)));
  CHECK(s2 < Root(u));
  CHECK(Root(u) < Root(FT(99) / FT(70)));
}
