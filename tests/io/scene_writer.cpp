#include "poise/io/scene_writer.hpp"

#include <string>

#include <catch2/catch.hpp>

#include "poise/core/check.hpp"
#include "poise/io/scene_reader.hpp"

using poise::geom::FT;
using poise::io::read_scene_file;
using poise::io::read_scene_string;
using poise::io::scene_to_json;
using poise::stability::Curve;
using poise::stability::Scene;

namespace {

bool same_curve(const Curve& a, const Curve& b) {
  return a.shape == b.shape && (!a.is_arc() || a.rho == b.rho);
}

// field-by-field comparison (the normal's origin flag is compared separately: the writer states the vector)
void check_same_scene(const Scene& a, const Scene& b) {
  CHECK(a.name == b.name);
  CHECK(a.mass == b.mass);
  CHECK(a.gravity == b.gravity);
  REQUIRE(a.contacts.size() == b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    INFO("contact " << i);
    const auto &ca = a.contacts[i], &cb = b.contacts[i];
    CHECK(ca.id == cb.id);
    CHECK(ca.p_WC == cb.p_WC);
    CHECK(ca.n_W == cb.n_W);
    CHECK(ca.mu == cb.mu);
    CHECK(same_curve(ca.body, cb.body));
    CHECK(same_curve(ca.ground, cb.ground));
  }
  REQUIRE(a.applied.size() == b.applied.size());
  for (std::size_t i = 0; i < a.applied.size(); ++i) {
    CHECK(a.applied[i].f_W == b.applied[i].f_W);
    CHECK(a.applied[i].at_cg == b.applied[i].at_cg);
    if (!a.applied[i].at_cg) {
      CHECK(a.applied[i].p_WP == b.applied[i].p_WP);
    }
  }
  REQUIRE(a.p_WG.has_value() == b.p_WG.has_value());
  if (a.p_WG) {
    CHECK(*a.p_WG == *b.p_WG);
  }
}

}  // namespace

TEST_CASE("scene_to_json: read(write(read(x))) equals read(x) field by field", "[io]") {
  // every curve sign combination, kappa input, rationals, both kinds of applied force, a cg, a normal_deg
  const std::string text = R"({"format": "poise-scene/1", "name": "all \"features\" é", "mass": "1/3",
    "gravity": 9.81, "cg": ["-2/7", 0.625],
    "contacts": [
      {"id": "a", "point": [0.1, "1/3"], "normal": [-3, 4], "friction": 0.4,
       "body": {"shape": "arc", "radius": 0.2, "side": "convex"}, "ground": {"shape": "arc", "radius": 1, "side": "convex"}},
      {"point": [1, 0], "normal": [0, 1],
       "body": {"shape": "arc", "radius": 1, "side": "convex"}, "ground": {"shape": "arc", "radius": 3, "side": "concave"}},
      {"point": [2, 0], "normal_deg": 100, "friction": "1/7",
       "body": {"shape": "arc", "radius": 2, "side": "concave"}, "ground": {"shape": "arc", "radius": 1, "side": "convex"}},
      {"point": [3, 0], "normal": [0, 1], "kappa_m": 0, "kappa_f": "-1/3"},
      {"point": [4, 0], "normal": [0, 1], "body": {"shape": "line"}, "ground": {"shape": "corner"}},
      {"point": [5, 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}}],
    "applied": [{"force": ["981/500", 0], "at": [0, 0.1]}, {"force": [0, -1], "at": "cg"}]})";
  auto first = read_scene_string(text, "t.json");
  const std::string written = scene_to_json(first.scene);
  auto second = read_scene_string(written, "written.json");
  CHECK(second.warnings.empty());
  CHECK(second.notes.empty());  // the rational normal is written out: nothing approximated any more
  check_same_scene(first.scene, second.scene);
  CHECK(first.scene.contacts[2].normal_from_deg);
  CHECK_FALSE(second.scene.contacts[2].normal_from_deg);
  // the writer is a fixed point after one round
  CHECK(scene_to_json(second.scene) == written);
}

TEST_CASE("scene_to_json: the examples survive a round trip", "[io]") {
  for (const char* name : {"stairs", "incline", "disc_on_floor"}) {
    INFO(name);
    auto first = read_scene_file(std::string(POISE_SOURCE_DIR) + "/examples/" + name + ".json");
    auto second = read_scene_string(scene_to_json(first.scene), "written.json");
    CHECK(second.warnings.empty());
    check_same_scene(first.scene, second.scene);
  }
}

TEST_CASE("scene_to_json: numbers are exact rational strings", "[io]") {
  Scene s;
  s.name = "n";
  s.mass = FT(1) / FT(3);
  std::string t = scene_to_json(s);
  // the expected text is the spec's layout filled in by hand
  CHECK(t ==
        "{\n"
        "  \"format\": \"poise-scene/1\",\n"
        "  \"name\": \"n\",\n"
        "  \"mass\": \"1/3\",\n"
        "  \"gravity\": \"981/100\",\n"
        "  \"contacts\": [],\n"
        "  \"applied\": []\n"
        "}\n");
  s.contacts.push_back({});
  s.contacts[0].body = Curve::arc(FT(0));  // no reader produces this
  CHECK_THROWS_AS(scene_to_json(s), poise::InvalidArgument);
}
