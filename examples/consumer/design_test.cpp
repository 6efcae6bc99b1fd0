// A user's test suite certifying a design with poise: the stance of stance.json must be stable for every CG
// of the design's CG uncertainty box, on the nominal step and on terrain variants. The expected answers follow
// from the theory (poise's statics.md §4.6): point-like feet on horizontal treads with moderate friction are
// stable for CGs strictly between the feet (0 < x_G < 0.2 here) and tip over outside.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <poise/io/scene_reader.hpp>
#include <poise/io/stance_builder.hpp>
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

TEST_CASE("stance: built in C++ (no JSON), the same design and the same certificate", "[builder]") {
  using poise::geom::FT;
  namespace io = poise::io;
  io::TerrainPieceSpec floor, step;  // flat pieces: the floor y = 0 and the step y = 1/10
  floor.id = "floor";
  step.id = "step";
  step.height = FT(1) / 10;
  io::FootSpec heel, toe;
  heel.id = "heel";
  heel.type = io::FootSpec::Type::Arc;  // a round heel of radius 5 cm
  heel.radius = FT(1) / 20;
  heel.on_id = "floor";
  heel.x = FT(0);
  heel.friction = FT(3) / 5;
  toe.id = "toe";  // a point toe on the step
  toe.on_id = "step";
  toe.x = FT(1) / 5;
  toe.friction = FT(3) / 5;
  const io::BuiltStance stance = io::build_stance(io::TerrainSpec{{floor, step}}, {heel, toe});

  poise::stability::Scene built;
  built.mass = FT(12);
  built.gravity = FT(981) / 100;
  built.contacts = stance.contacts;
  const poise::stability::Scene nominal = design();  // stance.json gives these contacts low-level
  REQUIRE(built.contacts.size() == nominal.contacts.size());
  for (std::size_t i = 0; i < built.contacts.size(); ++i) {
    CHECK(built.contacts[i].id == nominal.contacts[i].id);
    CHECK(built.contacts[i].p_WC == nominal.contacts[i].p_WC);
    CHECK(built.contacts[i].n_W == nominal.contacts[i].n_W);
    CHECK(built.contacts[i].mu == nominal.contacts[i].mu);
    CHECK(built.contacts[i].body.shape == nominal.contacts[i].body.shape);
    CHECK(built.contacts[i].body.rho == nominal.contacts[i].body.rho);
  }
  REQUIRE_THAT(built, poise::IsStableOver(poise::cg_box("0.05", "0.7", "0.15", "0.9")));
}
