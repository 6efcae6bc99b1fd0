// A user's test suite certifying a design with poise: the stance of stance.json must be stable for every CG
// of the design's CG uncertainty box, on the nominal step and on terrain variants. The expected answers follow
// from the theory (poise's statics.md §4.6): point-like feet on horizontal treads with moderate friction are
// stable for CGs strictly between the feet (0 < x_G < 0.2 here) and tip over outside.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <poise/io/scene_reader.hpp>
#include <poise/testing.hpp>

namespace {
poise::stability::Scene design() {
  return poise::io::read_scene_file(std::string(DESIGN_DIR) + "/stance.json").scene;
}
}  // namespace

TEST_CASE("stance: stable over the CG box, nominal and on a higher step", "[stance]") {
  const poise::stability::Scene nominal = design();
  REQUIRE_THAT(nominal, poise::IsStableAt(poise::cg("0.1", "0.8")));
  const auto box = poise::cg_box("0.05", "0.7", "0.15", "0.9");  // xmin, ymin, xmax, ymax [m]
  REQUIRE_THAT(nominal, poise::IsStableOver(box));

  poise::stability::Scene higher = nominal;  // terrain variant: the toe on a step 5 cm higher
  higher.name = "higher step";
  higher.contacts[1].p_WC = poise::cg("0.2", "0.15");
  REQUIRE_THAT((std::vector<poise::stability::Scene>{nominal, higher}), poise::AreStableOver(box));
}

TEST_CASE("stance: a CG box reaching past the toe is not certified", "[rejected]") {
  const poise::stability::Scene nominal = design();
  const auto box = poise::cg_box("0.1", "0.7", "0.25", "0.9");
  REQUIRE_THAT(nominal, !poise::IsStableOver(box));
  // the certificate names an exact counterexample inside the box
  const poise::stability::Certificate c = poise::stability::certify(nominal, box);
  REQUIRE(c.counterexample);
  CHECK(box.contains(c.counterexample->p_WG));
  CHECK(c.counterexample->stability != poise::stability::Stability::Stable);
}
