// Result text: decimals first (12 significant digits), exact rationals only when asked.
#include "poise/io/result_text.hpp"

#include <catch2/catch.hpp>

#include "io/two_feet.hpp"

using poise::geom::FT;
using namespace poise::io;


TEST_CASE("result_text: numbers are 12-digit decimals, the rational only with exact", "[io]") {
  CHECK(number_text(FT(1) / 3, {}) == "0.333333333333");
  CHECK(number_text(FT(1) / 3, {true}) == "0.333333333333 (= 1/3)");
  CHECK(number_text(FT(1) / 2, {true}) == "0.5 (= 1/2)");
  CHECK(number_text(FT(7), {true}) == "7");
  CHECK(point_text(poise::geom::Point2(FT(1) / 4, FT(-2)), {}) == "(0.25, -2)");
  CHECK(point_text(poise::geom::Point2(FT(1) / 4, FT(-2)), {true}) == "(0.25, -2) = (1/4, -2)");
}

TEST_CASE("result_text: check and region print the strip of two feet in decimals", "[io]") {
  const poise::test::TwoFeet t;
  const auto& [read, region, G, v] = t;
  const std::string text = check_text(read, G, region, v, {});
  CHECK_THAT(text, Catch::Contains("cg: (1, 0.333333333333)\n"));
  CHECK_THAT(text, Catch::Contains("equilibrium: yes"));
  CHECK_THAT(text, Catch::Contains("0 <= x_G <= 3   [m]"));
  CHECK_THAT(text, !Catch::Contains("1/3"));
  CHECK_THAT(check_text(read, G, region, v, {true}), Catch::Contains("cg: (1, 0.333333333333) = (1, 1/3)"));
  const auto sr = poise::stability::stability_region(read.scene);
  CHECK_THAT(region_text(read, "two.json", region, sr, {}), Catch::StartsWith("scene: two feet (two.json), 2 contact(s)"));
}

TEST_CASE("result_text: an algebraic end of the region in decimals, exactly with exact", "[io]") {
  // the disc of radius 1 on the (1, 2) slope: stable on x = 0 below J_g = (0, 2√5/5), 2√5/5 = 0.894427190999…
  // (stability_region_algebraic.cpp, by hand)
  const poise::test::DiscOnSlope d;
  const auto& [read, sr] = d;
  const std::string plain = stability_region_text(read.scene, sr, {});
  CHECK_THAT(plain, Catch::Contains("half-line: x_G = 0, from infinitely far below up to (0, 0.894427191) (excluded)"));
  CHECK_THAT(stability_region_text(read.scene, sr, {true}),
             Catch::Contains("up to (0, 0.894427191) = (0, 2/5*sqrt(5)) (excluded)"));
  CHECK_THAT(plain, !Catch::Contains("note:"));
}
