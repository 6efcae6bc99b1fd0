// Exact algebraic numbers read from text: the grammar to_exact_string prints, read back exactly, and every
// malformed or oversized text refused with a message. Expected values by hand (in the comments).
#include "poise/geom/algebraic_parse.hpp"

#include <catch2/catch.hpp>

#include "poise/core/limits.hpp"

using poise::geom::FT;
using poise::geom::Root;
namespace g = poise::geom;

namespace {
Root parsed(const std::string& text) {
  std::string error;
  auto r = g::parse_root(text, error);
  INFO(text << ": " << error);
  REQUIRE(r);
  return r->value;
}
std::string refused(const std::string& text) {
  std::string error;
  auto r = g::parse_root(text, error);
  INFO(text);
  CHECK_FALSE(r);
  CHECK_FALSE(error.empty());
  return error;
}
}  // namespace

TEST_CASE("algebraic text: the printed grammar reads back exactly", "[geom]") {
  const Root s5 = g::sqrt_root(FT(5));
  CHECK(parsed("3/5*sqrt(5)") == s5 * (FT(3) / FT(5)));
  CHECK(parsed("1/2 - 3/5*sqrt(5)") == Root(FT(1) / FT(2)) - s5 * (FT(3) / FT(5)));
  CHECK(parsed("-sqrt(5)") == -s5);
  CHECK(parsed("-1/2 + sqrt(5)") == s5 - FT(1) / FT(2));
  CHECK(parsed("7") == Root(7));
  CHECK(parsed("0.25 + 2*sqrt(20)") == Root(FT(1) / FT(4)) + s5 * FT(4));  // √20 = 2√5
  CHECK(parsed("sqrt(4/9)") == Root(FT(2) / FT(3)));                        // a rational square root
  CHECK(parsed("1e-3*sqrt(5) + 1E+2") == Root(100) + s5 * (FT(1) / FT(1000)));
  CHECK(parsed("  1/2   -  sqrt( 5 )  ") == Root(FT(1) / FT(2)) - s5);
  // the radicands that are not squares are reported (one class: √5 and √20)
  std::string error;
  auto r = g::parse_root("sqrt(5) + sqrt(20) + sqrt(9)", error);
  REQUIRE(r);
  CHECK(r->radicands.size() == 2);
  CHECK(r->value == s5 * FT(3) + FT(3));
  // several square classes in one number (a multi-quadratic field): √2 + √3 − √6/2, and its text back
  const Root mixed = parsed("sqrt(2) + sqrt(3) - 1/2*sqrt(6)");
  CHECK(mixed == g::sqrt_root(FT(2)) + g::sqrt_root(FT(3)) - g::sqrt_root(FT(6)) / FT(2));
  CHECK(g::to_exact_string(mixed) == "sqrt(2) + sqrt(3) - 1/2*sqrt(6)");
  // round trip of printed values
  for (const Root& x : {s5 * (FT(-7) / FT(3)) + FT(11) / FT(13), Root(FT(-2) / FT(9)), g::sqrt_root(FT(3) / FT(7))}) {
    CHECK(parsed(g::to_exact_string(x)) == x);
  }
}

TEST_CASE("algebraic text: malformed, negative or oversized texts are refused", "[geom]") {
  CHECK(refused("1/2 + sqrt(").find("malformed") != std::string::npos);
  CHECK(refused("sqrt(5").find("')'") != std::string::npos);
  CHECK(refused("sqrt(-5)").find("negative radicand -5") != std::string::npos);
  CHECK(refused("sqrt(0)").find("m > 0") != std::string::npos);
  CHECK(refused("3sqrt(5)").find("malformed") != std::string::npos);
  CHECK(refused("1/2 +").find("malformed") != std::string::npos);
  CHECK(refused("1/2 3").find("'+', '-' or the end") != std::string::npos);
  CHECK(refused("").find("malformed") != std::string::npos);
  CHECK(refused("abc").find("malformed") != std::string::npos);
  CHECK(refused("1/0").find("a coefficient") != std::string::npos);
  // limits, checked before the value is built
  CHECK(refused(std::string(poise::limits::max_algebraic_chars + 1, '1')).find("characters") != std::string::npos);
  std::string many = "1";
  for (std::size_t i = 0; i < poise::limits::max_algebraic_text_terms; ++i) many += " + 1";
  CHECK(refused(many).find("terms") != std::string::npos);
  CHECK(refused("sqrt(" + std::string(poise::limits::max_radicand_digits + 1, '7') + ")").find("digits") !=
        std::string::npos);
}
