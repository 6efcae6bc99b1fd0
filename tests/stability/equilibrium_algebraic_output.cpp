// The JSON and text output of an algebraic equilibrium region and witness (irrational contact points): the
// exact texts parse back (geom::parse_root) to the engine's values and the *_decimal keys agree with them.
// The scene is the two feet of equilibrium_region_algebraic.cpp, strip [−3 − √2/2, 4/3 √5] by hand there.
#include <cmath>

#include <catch2/catch.hpp>

#include "poise/geom/algebraic_parse.hpp"
#include "poise/io/result_json.hpp"
#include "poise/io/result_text.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::geom::Root;
using poise::geom::RootPoint;
using poise::geom::sqrt_root;

namespace {

Contact at(const RootPoint& P, const FT& nx, const FT& ny, const FT& mu) {
  Contact c = point_contact(FT(poise::geom::to_double(P.x)), FT(poise::geom::to_double(P.y)), nx, ny, mu);
  c.p_root = P;
  return c;
}

Root parsed(const nlohmann::json& j) {
  REQUIRE(j.is_string());
  std::string error;
  const auto p = poise::geom::parse_root(j.get<std::string>(), error);
  INFO(error);
  REQUIRE(p);
  return p->value;
}

void agrees(const nlohmann::json& exact, const nlohmann::json& decimal, const Root& want) {
  const Root x = parsed(exact);
  CHECK(x == want);
  REQUIRE(decimal.is_number());
  CHECK(std::fabs(decimal.get<double>() - poise::geom::to_double(x)) <= 1e-12 * (1 + std::fabs(decimal.get<double>())));
}

}  // namespace

TEST_CASE("algebraic equilibrium output: JSON and text of the region and the witness", "[stability]") {
  Scene s = unit_weight_scene();
  const Root r5 = sqrt_root(5), r2 = sqrt_root(2);
  add(s, point_contact(0, 0, -1, 2, q("1/2")));
  add(s, at({Root(4) / r5, Root(2) / r5}, -1, 2, q("1/2")));
  add(s, at({Root(-3) - r2 / 2, r2 / 2}, 1, 1, 1));
  add(s, point_contact(-3, 0, 1, 1, 1));
  const auto region = poise::stability::equilibrium_region(s);
  REQUIRE(region.algebraic);
  const nlohmann::json j = nlohmann::json::parse(poise::io::equilibrium_region_json(region).dump());
  CHECK(j["kind"] == "strip");
  agrees(j["x_lo"], j["x_lo_decimal"], Root(-3) - r2 / 2);
  agrees(j["x_hi"], j["x_hi_decimal"], Root(4) / 3 * r5);
  // s = L × G = G_x with the unit weight
  agrees(j["s_lo"], j["s_lo_decimal"], *region.lo());
  agrees(j["s_hi"], j["s_hi_decimal"], Root(4) / 3 * r5);
  REQUIRE(j["bounding_lines"].size() == 2);
  for (const auto& l : j["bounding_lines"]) {
    const Root x = parsed(l["point"][0]);
    CHECK(x == (l["side"] == "lo" ? Root(-3) - r2 / 2 : Root(4) / 3 * r5));
  }
  const std::string text = poise::io::equilibrium_region_text(region, {true});
  INFO(text);
  CHECK(text.find("(= -3 - 1/2*sqrt(2)) <= x_G <= 2.98") != std::string::npos);
  CHECK(text.find("(= 4/3*sqrt(5))") != std::string::npos);

  // the witness at G = (1, 1): its exact forces parse back to the verdict's and balance the weight
  const auto v = poise::stability::equilibrium_at(s, region, Point2(1, 1));
  REQUIRE(v.equilibrium);
  const nlohmann::json w = nlohmann::json::parse(poise::io::witness_json(s, v).dump());
  REQUIRE(w.size() == 4);
  Root fy;
  for (std::size_t i = 0; i < 4; ++i) {
    agrees(w[i]["force"][0], w[i]["force_decimal"][0], v.f_root[i].x);
    agrees(w[i]["force"][1], w[i]["force_decimal"][1], v.f_root[i].y);
    fy += v.f_root[i].y;
    CHECK(w[i]["nu"] == poise::stability::nu_text(v.nu_squared_root[i]));
  }
  CHECK(fy == Root(1));  // the unit weight
}

TEST_CASE("algebraic equilibrium output: irrational contact normals", "[stability]") {
  // a flat sole on the 30° incline (d = (√3/2, 1/2), normal u = (−1/2, √3/2)) from H = (1, 2), length 2, μ = 1:
  // the strip x ∈ [1, 1 + √3] (the sole's closed form, equilibrium_root_normals.cpp); the toe is irrational
  Scene s = unit_weight_scene();
  const Root r3 = sqrt_root(3);
  for (const RootPoint& P : {RootPoint{Root(1), Root(2)}, RootPoint{Root(1) + r3, Root(3)}}) {
    Contact c = point_contact(FT(poise::geom::to_double(P.x)), FT(poise::geom::to_double(P.y)), q("-1/2"),
                              FT(poise::geom::to_double(r3 / 2)), 1);
    if (!P.x.is_rational()) c.p_root = P;
    c.n_root = RootPoint{Root(FT(-1) / FT(2)), r3 / 2};
    add(s, c);
  }
  const auto region = poise::stability::equilibrium_region(s);
  REQUIRE(region.algebraic);
  const nlohmann::json j = nlohmann::json::parse(poise::io::equilibrium_region_json(region).dump());
  CHECK(j["kind"] == "strip");
  agrees(j["x_lo"], j["x_lo_decimal"], Root(1));
  agrees(j["x_hi"], j["x_hi_decimal"], Root(1) + r3);
  const std::string text = poise::io::equilibrium_region_text(region, {true});
  INFO(text);
  CHECK(text.find("(= 1 + sqrt(3))") != std::string::npos);
  // the witness at G = (2, 0): exact forces that parse back, balance the unit weight, ν as exact text
  const auto v = poise::stability::equilibrium_at(s, region, Point2(2, 0));
  REQUIRE(v.equilibrium);
  const nlohmann::json w = nlohmann::json::parse(poise::io::witness_json(s, v).dump());
  REQUIRE(w.size() == 2);
  Root fx, fy;
  for (std::size_t i = 0; i < 2; ++i) {
    agrees(w[i]["force"][0], w[i]["force_decimal"][0], v.f_root[i].x);
    agrees(w[i]["force"][1], w[i]["force_decimal"][1], v.f_root[i].y);
    fx += v.f_root[i].x;
    fy += v.f_root[i].y;
    CHECK(w[i]["nu"] == poise::stability::nu_text(v.nu_squared_root[i]));
  }
  CHECK(fx == Root(0));
  CHECK(fy == Root(1));
}
