// Result JSON: exact strings with decimals beside them; the same document the CLI prints.
#include "poise/io/result_json.hpp"

#include <catch2/catch.hpp>

#include <string>

#include "io/two_feet.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/stability/stability_region.hpp"

using poise::geom::FT;
using poise::geom::Root;
using namespace poise::io;

namespace {

// reads back the exact text of geom::to_exact_string ("3/5", "-sqrt(5)", "1/2 - 2/5*sqrt(5) + sqrt(30)"):
// this test's own parser, terms "c", "c*sqrt(k)", "sqrt(k)" joined by " + " / " - "
Root parse_root(const std::string& text) {
  Root sum(0);
  std::size_t i = 0;
  int sign = 1;
  if (text.rfind("-", 0) == 0) {
    sign = -1;
    i = 1;
  }
  for (;;) {
    std::size_t next = std::string::npos;
    int next_sign = 1;
    for (const char* op : {" + ", " - "}) {
      const std::size_t k = text.find(op, i);
      if (k < next) {
        next = k;
        next_sign = op[1] == '-' ? -1 : 1;
      }
    }
    const std::string term = text.substr(i, next == std::string::npos ? std::string::npos : next - i);
    Root value(1);
    const std::size_t root = term.find("sqrt(");
    if (root != std::string::npos) {
      const std::optional<FT> k = poise::geom::parse_exact(term.substr(root + 5, term.size() - root - 6));
      REQUIRE(k);
      value = poise::geom::sqrt_root(*k);
    }
    const std::string coef = root == std::string::npos ? term : term.substr(0, root == 0 ? 0 : root - 1);
    if (!coef.empty()) {
      const std::optional<FT> c = poise::geom::parse_exact(coef);
      REQUIRE(c);
      value = value * *c;
    }
    sum = sign > 0 ? sum + value : sum - value;
    if (next == std::string::npos) {
      return sum;
    }
    sign = next_sign;
    i = next + 3;
  }
}

}  // namespace


TEST_CASE("result_json: check_json has the verdict, the witness and the exact strip", "[io]") {
  const poise::test::TwoFeet t;
  const auto& [read, region, G, v] = t;
  const nlohmann::json j = check_json(read, "two.json", G, region, v);
  CHECK(j["file"] == "two.json");
  CHECK(j["cg"] == nlohmann::json({"1", "1/3"}));
  CHECK(j["cg_decimal"][1].get<double>() == Approx(1.0 / 3));
  CHECK(j["equilibrium"] == true);
  CHECK(j["stability"] == poise::stability::to_string(v.stability));
  CHECK(j["contacts"].size() == 2);
  CHECK(j["equilibrium_region"]["kind"] == "strip");
  CHECK(j["equilibrium_region"]["x_lo"] == "0");
  CHECK(j["equilibrium_region"]["x_hi"] == "3");
  CHECK(j["margins"].contains("strip_margin_squared"));
}


TEST_CASE("result_json: algebraic region bounds are printed exactly and read back", "[io]") {
  // a disc of radius 1 on a slope of normal (1, 2) (|n| = √5): the region is the half-line x = 0 below
  // J_g = (0, 2√5/5) (stability_region_algebraic.cpp, by hand), its end printed as "2/5*sqrt(5)"
  const poise::test::DiscOnSlope d;
  const auto& [read, r] = d;
  REQUIRE(r.pieces.size() == 1);
  const nlohmann::json j = stability_region_json(read.scene, r);
  CHECK(j["complete"] == true);
  const nlohmann::json& p = j["pieces"][0];
  CHECK(p["kind"] == "half-line");
  CHECK(p["from"].is_null());
  CHECK(p["to"] == nlohmann::json({"0", "2/5*sqrt(5)"}));
  CHECK(p["to_closed"] == false);
  CHECK(p["to_decimal"][1].get<double>() == Approx(0.894427190999916).epsilon(1e-14));
  // the round trip: the printed text is the exact value of the piece (through a dump and a parse)
  const nlohmann::json back = nlohmann::json::parse(j.dump());
  const auto& to = back["pieces"][0]["to"];
  REQUIRE(r.pieces[0].to_root);
  CHECK(parse_root(to[0].get<std::string>()) == r.pieces[0].to_root->x);
  CHECK(parse_root(to[1].get<std::string>()) == r.pieces[0].to_root->y);
  // an end in two square classes: the V-groove of v_groove_two_square_classes.json, stable on x = 3/5 below
  // X_y = (√5/2 + √10/3 − 1)/5 (second_order_algebraic.cpp, by hand: the elliptical trammel)
  const SceneReadResult groove =
      read_scene_file(std::string(POISE_SOURCE_DIR) + "/tests/tools/data/v_groove_two_square_classes.json");
  const nlohmann::json g = nlohmann::json::parse(
      stability_region_json(groove.scene, poise::stability::stability_region(groove.scene)).dump());
  REQUIRE(g["pieces"].size() == 1);
  const Root X_y = (poise::geom::sqrt_root(FT(5)) / FT(2) + poise::geom::sqrt_root(FT(10)) / FT(3) - FT(1)) / FT(5);
  CHECK(parse_root(g["pieces"][0]["to"][1].get<std::string>()) == X_y);
  CHECK(parse_root(g["pieces"][0]["to"][0].get<std::string>()) == Root(FT(3) / 5));
  CHECK(g["pieces"][0]["to_decimal"][1].get<double>() == Approx(0.234425308428).epsilon(1e-11));
  // the parser itself on forms with several terms (values by hand)
  CHECK(parse_root("1/2 - 2/5*sqrt(5)") == Root(FT(1) / 2) - poise::geom::sqrt_root(FT(4) / 25 * 5));
  CHECK(parse_root("-sqrt(5)") * parse_root("-sqrt(5)") == Root(5));
}
