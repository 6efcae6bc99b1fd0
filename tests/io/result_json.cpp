// Result JSON: exact strings with decimals beside them; the same document the CLI prints.
#include "poise/io/result_json.hpp"

#include <catch2/catch.hpp>

#include "io/two_feet.hpp"

using poise::geom::FT;
using namespace poise::io;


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
