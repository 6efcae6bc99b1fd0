// Scene builders (io/stance_builder): derived contacts against hand-computed exact values.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <string>
#include <tuple>

#include "poise/geom/exact_input.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/io/scene_writer.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/stability/equilibrium_region.hpp"

namespace {

using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Vector2;
using poise::io::BuiltScene;
using poise::io::read_scene_with_builders_string;

BuiltScene build(const std::string& terrain, const std::string& feet, const std::string& extra = "") {
  std::string text = "{\"format\": \"poise-scene/1\", \"terrain\": " + terrain + ", \"feet\": " + feet + extra + "}";
  return read_scene_with_builders_string(text, "test.json");
}

bool has_warning(const BuiltScene& b) { return !b.read.warnings.empty(); }

}  // namespace


TEST_CASE("stance_builder: stairs with point and flat feet", "[io]") {
  // hand computation: tread k at height k·rise over [x0 + k·run, x0 + (k+1)·run], x0 = -1/2, run = rise = 1;
  // a point foot at tread position 1/2 of tread 0 is (0, 0), of tread 1 (1, 1); a flat foot of length 3/10
  // centred on tread 1 (default at = run/2) has ends 1 ∓ 3/20 at height 1
  BuiltScene b = build(R"({"type": "stairs", "origin": [-0.5, 0], "rise": 1, "run": 1, "steps": 2})",
                       R"([{"id": "l", "type": "point", "step": 0, "at": 0.5, "friction": 0.4},
                           {"id": "r", "type": "flat", "length": 0.3, "step": 1, "friction": "41/100"}])");
  const auto& c = b.read.scene.contacts;
  REQUIRE(c.size() == 3);
  CHECK(c[0].id == "l");
  CHECK(c[0].p_WC == Point2(0, 0));
  CHECK(c[1].id == "r.heel");
  CHECK(c[1].p_WC == Point2(FT(17) / 20, 1));
  CHECK(c[2].id == "r.toe");
  CHECK(c[2].p_WC == Point2(FT(23) / 20, 1));
  for (const auto& k : c) {
    CHECK(k.n_W == Vector2(0, 1));
    CHECK(k.body.is_corner());
    CHECK(k.ground.is_line());
  }
  CHECK(c[0].mu == FT(2) / 5);
  CHECK(c[2].mu == FT(41) / 100);
  CHECK_FALSE(has_warning(b));
  // drawing geometry: 3 treads and 2 risers → 8 vertices
  REQUIRE(b.geometry.terrain.size() == 1);
  CHECK(b.geometry.terrain[0].points.size() == 8);
  CHECK(b.geometry.terrain[0].points.front() == Point2(FT(-1) / 2, 0));
  CHECK(b.geometry.terrain[0].points.back() == Point2(FT(5) / 2, 2));
  REQUIRE(b.geometry.feet.size() == 2);
  CHECK(b.geometry.feet[1].contacts == std::vector<std::size_t>{1, 2});
}


TEST_CASE("stance_builder: steep stairs give the closed-form strip of T15f", "[io]") {
  // statics.md §2.3: stairs C1 = (0,0), C2 = (L,H), equal μ with μH > L: X = [(L − μH)/2, (L + μH)/2];
  // L = H = 1, μ = 2 → [−1/2, 3/2]
  BuiltScene b = build(R"({"type": "stairs", "origin": [-0.5, 0], "rise": 1, "run": 1, "steps": 1})",
                       R"([{"type": "point", "step": 0, "friction": 2}, {"type": "point", "step": 1, "friction": 2}])");
  auto region = poise::stability::equilibrium_region(b.read.scene);
  REQUIRE(region.x_lo());
  REQUIRE(region.x_hi());
  CHECK(*region.x_lo() == FT(-1) / 2);
  CHECK(*region.x_hi() == FT(3) / 2);
  CHECK(b.read.scene.contacts[0].id == "f1");
  CHECK(b.read.scene.contacts[1].id == "f2");
}


TEST_CASE("stance_builder: incline by rise/run, point and flat feet", "[io]") {
  // slope 3/4: the point at x = 1 is (1, 3/4); normal (−rise, run) = (−3, 4); a flat foot of length 1 centred at
  // x = 0 has its ends at ∓(1/2)(4, 3)/5 = ∓(2/5, 3/10) (|(4,3)| = 5 is rational, so the length is exact)
  BuiltScene b = build(R"({"type": "incline", "rise": 3, "run": 4})",
                       R"([{"id": "p", "type": "point", "x": 1, "friction": 0.8},
                           {"id": "q", "type": "flat", "length": 1, "x": 0}])");
  const auto& c = b.read.scene.contacts;
  REQUIRE(c.size() == 3);
  CHECK(c[0].p_WC == Point2(1, FT(3) / 4));
  CHECK(c[0].n_W == Vector2(-3, 4));
  CHECK(c[1].p_WC == Point2(FT(-2) / 5, FT(-3) / 10));
  CHECK(c[2].p_WC == Point2(FT(2) / 5, FT(3) / 10));
  CHECK(b.read.notes.empty());
  // T15b: μ = 4/5 on slope 3/4 with point feet at x = 0 and 1 gives [0, 1]
  BuiltScene t = build(R"({"type": "incline", "rise": 3, "run": 4})",
                       R"([{"type": "point", "x": 0, "friction": 0.8}, {"type": "point", "x": 1, "friction": 0.8}])");
  auto region = poise::stability::equilibrium_region(t.read.scene);
  CHECK(*region.x_lo() == FT(0));
  CHECK(*region.x_hi() == FT(1));
}


TEST_CASE("stance_builder: incline with an irrational slope length: the sole's ends exact in Q(sqrt 5)", "[io]") {
  // rise/run = 2/1 and 1/2: |u| = √5. Closed form: the ends P ∓ (L/2)·u/|u| of a sole of length L centred at
  // P = (x, slope·x); checked here by what must hold exactly: toe − heel = L·u/|u| (squared length L², parallel
  // to u), both ends on the ground line y = slope·x, and the heel left of P by (L/2)/|u|·u_x = L/(2√5)·u_x
  using poise::geom::Root;
  using poise::geom::sqrt_root;
  for (const auto& [rise, run, x, L] : {std::tuple{2, 1, FT(0), FT(1)}, std::tuple{1, 2, FT(3) / FT(7), FT(2) / FT(5)}}) {
    const std::string terrain = R"({"type": "incline", "rise": )" + std::to_string(rise) + R"(, "run": )" +
                                std::to_string(run) + "}";
    BuiltScene b = build(terrain, R"([{"type": "flat", "length": ")" + poise::geom::to_rational_string(L) +
                                      R"(", "x": ")" + poise::geom::to_rational_string(x) + R"("}])");
    const auto& c = b.read.scene.contacts;
    REQUIRE(c.size() == 2);
    const FT slope = FT(rise) / FT(run);
    const Vector2 u(run, rise);
    for (const auto& k : c) {
      REQUIRE(k.p_root);
      CHECK(k.p_root->y == slope * k.p_root->x);            // on the ground line, exactly
      CHECK(k.n_W * u == FT(0));                            // the normal perpendicular to the slope
      CHECK(std::hypot(poise::geom::to_double(k.p_root->x - k.p_WC.x()),
                       poise::geom::to_double(k.p_root->y - k.p_WC.y())) < 1e-15);  // the drawing point
    }
    const Root dx = c[1].p_root->x - c[0].p_root->x, dy = c[1].p_root->y - c[0].p_root->y;
    CHECK(dx * dx + dy * dy == L * L);                     // exactly L apart
    CHECK(dx * u.y() - dy * u.x() == FT(0));               // along u
    CHECK(CGAL::is_positive(dx));                          // heel left of toe
    CHECK(x - c[0].p_root->x == L * FT(run) / (FT(2) * sqrt_root(FT(5))));
    CHECK(b.read.notes.empty());                           // nothing is rounded any more
    CHECK(b.read.scene.has_root_points());
    // `poise contacts` writes the exact ends; reading them back gives the same points and scene text
    const std::string text = poise::io::scene_to_json(b.read.scene);
    CHECK(text.find("sqrt(5)") != std::string::npos);
    const auto back = poise::io::read_scene_string(text, "back.json");
    REQUIRE(back.scene.contacts.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
      REQUIRE(back.scene.contacts[i].p_root);
      CHECK(back.scene.contacts[i].p_root->x == c[i].p_root->x);
      CHECK(back.scene.contacts[i].p_root->y == c[i].p_root->y);
      CHECK(back.scene.contacts[i].p_WC == c[i].p_WC);
    }
    CHECK(poise::io::scene_to_json(back.scene) == text);
  }
  // a rational direction length (3, 4): the ends stay rational, no p_root
  BuiltScene r = build(R"({"type": "incline", "rise": 4, "run": 3})", R"([{"type": "flat", "length": 1, "x": 0}])");
  REQUIRE(r.read.scene.contacts.size() == 2);
  CHECK_FALSE(r.read.scene.has_root_points());
  CHECK(r.read.scene.contacts[0].p_WC == Point2(FT(-3) / FT(10), FT(-4) / FT(10)));  // −(1/2)(3, 4)/5
}


TEST_CASE("stance_builder: 256 flat soles on an irrational incline: 512 algebraic points, written and read back", "[io]") {
  // the size users reach (k = 512 contacts with irrational points): every end exact on the line y = x/2 and
  // L = 1/10 from its partner (closed form as above), the scene text a fixed point of write ∘ read
  std::string feet = "[";
  for (int i = 0; i < 256; ++i) {
    feet += std::string(i ? "," : "") + R"({"type": "flat", "length": "1/10", "x": ")" + std::to_string(i) + "/5\"}";
  }
  feet += "]";
  const auto t0 = std::chrono::steady_clock::now();
  BuiltScene b = build(R"({"type": "incline", "rise": 1, "run": 2})", feet);
  const auto& c = b.read.scene.contacts;
  REQUIRE(c.size() == 512);
  for (std::size_t i = 0; i < c.size(); i += 2) {
    REQUIRE(c[i].p_root);
    CHECK(c[i].p_root->y * 2 == c[i].p_root->x);
    const poise::geom::Root dx = c[i + 1].p_root->x - c[i].p_root->x, dy = c[i + 1].p_root->y - c[i].p_root->y;
    CHECK(dx * dx + dy * dy == FT(1) / FT(100));
  }
  const std::string text = poise::io::scene_to_json(b.read.scene);
  const auto back = poise::io::read_scene_string(text, "back.json");
  CHECK(poise::io::scene_to_json(back.scene) == text);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("512 algebraic contact points built, written, read and written again in " << s << " s");
  CHECK(s < 60);  // generous: a few seconds on a shared CI core; a hang or quadratic blow-up fails
}


TEST_CASE("stance_builder: incline by slope_deg", "[io]") {
  // the slope direction is the rational unit vector of 30°: the foot at x = 1 is at height s/c ≈ tan 30°
  BuiltScene b = build(R"({"type": "incline", "slope_deg": 30})", R"([{"type": "point", "x": 1}])");
  const auto& c = b.read.scene.contacts.at(0);
  Vector2 u = poise::geom::unit_vector_from_deg(FT(30));
  CHECK(c.p_WC.y() == u.y() / u.x());
  CHECK(poise::geom::to_double(c.p_WC.y()) == Approx(1.0 / std::sqrt(3.0)).margin(1e-14));
  CHECK(c.n_W == Vector2(-u.y(), u.x()));
  CHECK(c.n_W.squared_length() == FT(1));
  CHECK(c.normal_from_deg);
  CHECK_FALSE(b.read.notes.empty());
}


TEST_CASE("stance_builder: arc foot on a circular hill (rocking stone)", "[io]") {
  // hill of radius 2 centred at (0, −2), foot radius 1 at tilt 0: C = (0, 0), n = (0, 1);
  // signed radii along n (scene.hpp): body convex +1, ground convex −2 → k_m = 1, k_f = −1/2 as T2
  BuiltScene b = build(R"({"type": "circle", "side": "hill", "radius": 2, "center": [0, -2]})",
                       R"([{"type": "arc", "radius": 1, "tilt_deg": 0, "friction": 0.5}])");
  const auto& c = b.read.scene.contacts.at(0);
  CHECK(c.p_WC == Point2(0, 0));
  CHECK(c.n_W == Vector2(0, 1));
  CHECK(c.body.is_arc());
  CHECK(c.body.rho == FT(1));
  CHECK(c.ground.is_arc());
  CHECK(c.ground.rho == FT(-2));
  REQUIRE(b.geometry.feet.at(0).centre_W);
  CHECK(*b.geometry.feet[0].centre_W == Point2(0, 1));
}


TEST_CASE("stance_builder: circle through a point with a tilt (the authors' curve)", "[io]") {
  // through (1, 3/5) with the normal tilted 30° CCW from vertical: the foot placed without its own tilt touches
  // exactly at (1, 3/5), the hill's centre is C − R n̂ at distance exactly R = 1
  BuiltScene b = build(R"([{"id": "h", "type": "circle", "side": "hill", "radius": 1, "through": [1, 0.6], "tilt_deg": 30}])",
                       R"([{"type": "arc", "radius": 0.2, "on": "h"}])");
  const auto& c = b.read.scene.contacts.at(0);
  CHECK(c.p_WC == Point2(1, FT(3) / 5));
  CHECK(c.n_W == poise::geom::unit_vector_from_deg(FT(120)));
  const auto& piece = b.geometry.terrain.at(0);
  CHECK((c.p_WC - piece.centre).squared_length() == FT(1));
  CHECK(c.ground.rho == FT(-1));
  CHECK(c.body.rho == FT(1) / 5);
}


TEST_CASE("stance_builder: feet in a circular valley", "[io]") {
  // valley of radius 8 centred (0, 8): the normal points to the centre, C = centre − 8 n̂, ground concave +8;
  // at tilt 0 the contact is (0, 0)
  BuiltScene b = build(R"({"type": "circle", "side": "valley", "radius": 8, "center": [0, 8]})",
                       R"([{"type": "point", "tilt_deg": 0}, {"type": "arc", "radius": 0.2, "tilt_deg": 12}])");
  const auto& c = b.read.scene.contacts;
  REQUIRE(c.size() == 2);
  CHECK(c[0].p_WC == Point2(0, 0));
  CHECK(c[0].ground.rho == FT(8));
  CHECK((c[1].p_WC - Point2(0, 8)).squared_length() == FT(64));
  CHECK(c[1].n_W == poise::geom::unit_vector_from_deg(FT(102)));
  // an arc foot as large as the valley would conform: rejected
  CHECK_THROWS_AS(build(R"({"type": "circle", "side": "valley", "radius": 8, "center": [0, 8]})",
                        R"([{"type": "arc", "radius": 8, "tilt_deg": 0}])"),
                  poise::InputError);
}


TEST_CASE("stance_builder: piecewise terrain and bad input", "[io]") {
  // two pieces: feet must say which; ids and indices both work
  BuiltScene b = build(R"([{"type": "flat"}, {"id": "up", "type": "flat", "height": 0.5}])",
                       R"([{"type": "point", "on": 0, "x": 0}, {"type": "point", "on": "up", "x": 1}])");
  CHECK(b.read.scene.contacts[1].p_WC == Point2(1, FT(1) / 2));
  try {
    build(R"([{"type": "flat"}, {"type": "flat"}])", R"([{"type": "point", "x": 0}])");
    FAIL("expected a InputError");
  } catch (const poise::InputError& e) {
    CHECK(e.json_path() == "feet[0].on");
  }
  // a flat foot that does not fit on its tread
  try {
    build(R"({"type": "stairs", "rise": 1, "run": 1, "steps": 1})", R"([{"type": "flat", "length": 0.5, "step": 0, "at": 0.1}])");
    FAIL("expected a InputError");
  } catch (const poise::InputError& e) {
    CHECK(e.json_path() == "feet[0].at");
  }
  // unknown fields inside the builder's objects warn; the builder's own top-level fields do not
  BuiltScene w = build(R"({"type": "flat", "colour": "red"})", R"([{"type": "point", "x": 0}])");
  REQUIRE(w.read.warnings.size() == 1);
  CHECK(w.read.warnings[0].find("terrain.colour") != std::string::npos);
  // a contact id used twice
  CHECK_THROWS_AS(build(R"({"type": "flat"})", R"([{"id": "a", "type": "point", "x": 0}, {"id": "a", "type": "point", "x": 1}])"),
                  poise::InputError);
}


TEST_CASE("stance_builder: the reader accepts terrain + feet and the writer round-trips them", "[io]") {
  std::string text = R"({"format": "poise-scene/1", "name": "n", "mass": 2,
    "terrain": {"type": "incline", "rise": 3, "run": 4},
    "feet": [{"type": "point", "x": 0, "friction": 0.5}, {"type": "arc", "radius": 0.25, "x": 1}],
    "contacts": [{"id": "hand", "point": [3, 3], "normal": [-1, 0], "body": {"shape": "corner"}, "ground": {"shape": "line"}}]})";
  BuiltScene b = read_scene_with_builders_string(text, "t.json");
  poise::io::SceneReadResult r = poise::io::read_scene_string(text, "t.json");
  CHECK(r.warnings.empty());
  REQUIRE(r.scene.contacts.size() == 3);
  CHECK(r.scene.contacts[0].id == "hand");  // given contacts first, then the derived ones
  CHECK(r.scene.mass == FT(2));
  // the written low-level scene reads back to the same contacts (poise contacts)
  poise::io::SceneReadResult again = poise::io::read_scene_string(poise::io::scene_to_json(b.read.scene), "again");
  REQUIRE(again.scene.contacts.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(again.scene.contacts[i].p_WC == b.read.scene.contacts[i].p_WC);
    CHECK(again.scene.contacts[i].n_W == b.read.scene.contacts[i].n_W);
    CHECK(again.scene.contacts[i].mu == b.read.scene.contacts[i].mu);
    CHECK(again.scene.contacts[i].body.rho == b.read.scene.contacts[i].body.rho);
  }
  CHECK(b.read.scene.contacts[2].p_WC == Point2(1, FT(3) / 4));
  CHECK(b.read.scene.contacts[2].body.rho == FT(1) / 4);
}


// ---- the C++ API (build_stance on hand-built specs, no JSON) ------------------------------------------------

namespace {
using poise::io::build_stance;
using poise::io::FootSpec;
using poise::io::TerrainPieceSpec;
using poise::io::TerrainSpec;
using poise::stability::CurveShape;

TerrainSpec one(const TerrainPieceSpec& p) { return TerrainSpec{{p}}; }

std::string path_of(const TerrainSpec& t, const std::vector<FootSpec>& f) {
  try {
    build_stance(t, f);
  } catch (const poise::InputError& e) {
    CHECK(e.file() == "stance");
    return e.json_path();
  }
  return "(no error)";
}
}  // namespace


TEST_CASE("stance_builder: C++ API, stairs and an incline against hand computation", "[io]") {
  // stairs: tread k at height k·rise over [x0 + k·run, x0 + (k+1)·run]; x0 = (1, 0), rise 1/5, run 3/10
  TerrainPieceSpec stairs;
  stairs.type = TerrainPieceSpec::Type::Stairs;
  stairs.origin = Point2(1, 0);
  stairs.rise = FT(1) / 5;
  stairs.run = FT(3) / 10;
  stairs.steps = 2;
  FootSpec toe;  // tread 1 at 1/10: (1 + 3/10 + 1/10, 1/5)
  toe.id = "toe";
  toe.step = 1;
  toe.at = FT(1) / 10;
  toe.friction = FT(1) / 2;
  FootSpec heel;  // flat sole 1/5 centred on tread 0 (at = run/2 = 3/20): ends 1 + 3/20 ∓ 1/10
  heel.type = FootSpec::Type::Flat;
  heel.step = 0;
  heel.length = FT(1) / 5;
  const poise::io::BuiltStance s = build_stance(one(stairs), {toe, heel});
  REQUIRE(s.contacts.size() == 3);
  CHECK(s.contacts[0].id == "toe");
  CHECK(s.contacts[0].p_WC == Point2(FT(14) / 10, FT(1) / 5));
  CHECK(s.contacts[0].n_W == Vector2(0, 1));
  CHECK(s.contacts[0].mu == FT(1) / 2);
  CHECK(s.contacts[0].body.is_corner());
  CHECK(s.contacts[0].ground.is_line());
  CHECK(s.contacts[1].id == "f2.heel");
  CHECK(s.contacts[1].p_WC == Point2(FT(21) / 20, 0));
  CHECK(s.contacts[2].id == "f2.toe");
  CHECK(s.contacts[2].p_WC == Point2(FT(5) / 4, 0));
  REQUIRE(s.geometry.feet.size() == 2);
  CHECK(s.geometry.feet[1].contacts == std::vector<std::size_t>{1, 2});
  CHECK(s.geometry.terrain.at(0).points.size() == 8);  // 3 treads (2 points each) and 2 risers (1 more each)
  CHECK(s.notes.empty());

  // incline with direction (4, 3): the 3-4-5 triangle; a flat sole of length 2 at x = 0 has its ends at
  // ∓ (2/2)·(4, 3)/5, and the normal is (−3, 4)
  TerrainPieceSpec incline;
  incline.type = TerrainPieceSpec::Type::Incline;
  incline.direction_W = Vector2(4, 3);
  FootSpec sole;
  sole.type = FootSpec::Type::Flat;
  sole.id = "s";
  sole.x = FT(0);
  sole.length = FT(2);
  const poise::io::BuiltStance i = build_stance(one(incline), {sole});
  REQUIRE(i.contacts.size() == 2);
  CHECK(i.contacts[0].p_WC == Point2(FT(-4) / 5, FT(-3) / 5));
  CHECK(i.contacts[1].p_WC == Point2(FT(4) / 5, FT(3) / 5));
  CHECK(i.contacts[0].n_W == Vector2(-3, 4));
  CHECK(!i.contacts[0].normal_from_deg);
}


TEST_CASE("stance_builder: C++ API, circle, curve piece and ellipse sole against closed forms", "[io]") {
  // hill of radius 1 about (0, −1), foot normal (3/5, 4/5): C = centre + R n̂ = (3/5, −1/5); ground ρ = −R;
  // an arc sole of radius 1/2 has its centre at C + (1/2) n̂ = (9/10, 1/5)
  TerrainPieceSpec hill;
  hill.type = TerrainPieceSpec::Type::Circle;
  hill.centre = Point2(0, -1);
  hill.radius = FT(1);
  FootSpec wheel;
  wheel.type = FootSpec::Type::Arc;
  wheel.radius = FT(1) / 2;
  wheel.normal_W = Vector2(FT(3) / 5, FT(4) / 5);
  const poise::io::BuiltStance h = build_stance(one(hill), {wheel});
  REQUIRE(h.contacts.size() == 1);
  CHECK(h.contacts[0].p_WC == Point2(FT(3) / 5, FT(-1) / 5));
  CHECK(h.contacts[0].ground.is_arc());
  CHECK(h.contacts[0].ground.rho == FT(-1));
  CHECK(h.contacts[0].body.rho == FT(1) / 2);
  CHECK(h.geometry.feet.at(0).centre_W == Point2(FT(9) / 10, FT(1) / 5));

  // y = x²/2 at x = 1: P = (1, 1/2), p' = 1, p'' = 1; normal ∥ (−p', 1); centre of curvature
  // P + (1 + p'²)/p'' · (−p', 1) = (−1, 5/2) (README "Generic curves")
  TerrainPieceSpec bowl;
  bowl.type = TerrainPieceSpec::Type::Curve;
  bowl.curve.kind = poise::io::CurveTerrain::Kind::Polynomial;
  bowl.curve.polynomial = poise::geom::curves::make_polynomial_graph({FT(0), FT(0), FT(1) / 2}, FT(-2), FT(2));
  FootSpec point;
  point.x = FT(1);
  const poise::io::BuiltStance b = build_stance(one(bowl), {point});
  REQUIRE(b.contacts.size() == 1);
  const poise::stability::Contact& c = b.contacts[0];
  CHECK(c.p_WC == Point2(1, FT(1) / 2));
  CHECK(poise::geom::cross(c.n_W, Vector2(-1, 1)) == FT(0));
  CHECK(c.n_W.y() > 0);
  REQUIRE(c.ground.sigma);
  CHECK(c.p_WC + *c.ground.sigma * c.n_W == Point2(-1, FT(5) / 2));

  // an ellipse sole (a, b) = (1/2, 1/4) on flat ground at x = 1, touching at its bottom vertex (the default):
  // radius of curvature a²/b = 1, so the centre of curvature is (1, 1) and the foot frame origin (1, 1/4)
  TerrainPieceSpec ground;
  FootSpec egg;
  egg.type = FootSpec::Type::Sole;
  egg.sole.kind = poise::io::CurveSole::Kind::Ellipse;
  egg.sole.ellipse = poise::geom::curves::make_ellipse(Point2(0, 0), FT(1) / 2, FT(1) / 4);
  egg.x = FT(1);
  const poise::io::BuiltStance e = build_stance(one(ground), {egg});
  REQUIRE(e.contacts.size() == 1);
  CHECK(e.contacts[0].p_WC == Point2(1, 0));
  REQUIRE(e.contacts[0].body.sigma);
  CHECK(e.contacts[0].p_WC + *e.contacts[0].body.sigma * e.contacts[0].n_W == Point2(1, 1));
  CHECK(e.contacts[0].body.rho == FT(1));
  CHECK(e.geometry.feet.at(0).centre_W == Point2(1, FT(1) / 4));
}


TEST_CASE("stance_builder: C++ API errors are InputError with the field's path", "[io]") {
  TerrainPieceSpec stairs;
  stairs.type = TerrainPieceSpec::Type::Stairs;
  stairs.rise = stairs.run = FT(1);
  stairs.steps = 1;
  FootSpec f;
  f.step = 2;  // treads 0..1
  CHECK(path_of(one(stairs), {f}) == "feet[0].step");
  f.step = 0;
  f.x = FT(0);  // no x on stairs
  CHECK(path_of(one(stairs), {f}) == "feet[0].x");
  stairs.run = FT(0);
  CHECK(path_of(one(stairs), {FootSpec()}) == "terrain.run");  // one piece: "terrain", as in JSON

  TerrainPieceSpec valley;
  valley.type = TerrainPieceSpec::Type::Circle;
  valley.hill = false;
  valley.radius = FT(1);
  FootSpec big;
  big.type = FootSpec::Type::Arc;
  big.radius = FT(1);  // conforming with the valley
  big.normal_W = Vector2(0, 1);
  CHECK(path_of(one(valley), {big}) == "feet[0].radius");
  big.radius = FT(1) / 2;
  big.normal_W = Vector2(1, 1);  // not a unit vector
  CHECK(path_of(one(valley), {big}) == "feet[0].tilt_deg");

  FootSpec on_missing;
  on_missing.x = FT(0);
  on_missing.on_id = std::string("nowhere");
  CHECK(path_of(one(TerrainPieceSpec()), {on_missing}) == "feet[0].on");
  CHECK(path_of(TerrainSpec{{TerrainPieceSpec(), TerrainPieceSpec()}}, {FootSpec{}}) == "feet[0].on");

  // an id taken by a given contact
  poise::stability::Contact hand;
  hand.id = "f1";
  FootSpec at0;
  at0.x = FT(0);
  CHECK_THROWS_WITH(build_stance(one(TerrainPieceSpec()), {at0}, "robot", {hand}),
                    Catch::StartsWith("robot: feet[0].id: expected a contact id no other contact has"));
}
