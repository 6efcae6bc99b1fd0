// Curve terrain pieces and curve soles in the scene builders: derived contacts against closed forms, the
// same verdicts as the osculating circles given by hand, CSV profiles, and bad input.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "poise/geom/exact_input.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/io/scene_writer.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/stability/kinematic_disturbance.hpp"
#include "poise/stability/stability_at.hpp"

#include "../stability/same_verdicts.hpp"

using namespace poise;
using geom::FT;
using geom::Point2;
using geom::Vector2;

namespace {

io::BuiltScene build(const std::string& body) {
  return io::read_scene_with_builders_string("{\"format\": \"poise-scene/1\", " + body + "}", "test.json");
}

// ρ = σ|n| in doubles, for a side whose σ may be algebraic
double rho_double(const stability::Contact& c, const stability::Curve& k) {
  return geom::to_double(stability::arc_sigma_root(c, k)) * std::sqrt(geom::to_double(c.n_W.squared_length()));
}

bool any_note_contains(const io::BuiltScene& b, const std::string& s) {
  for (const auto& n : b.read.notes) {
    if (n.find(s) != std::string::npos) return true;
  }
  return false;
}

// y = (3/8) x² at x = ±1: slope ±3/4, |n| = 5/4 rational; ellipse sole a = 3/10, b = 1/5 at its bottom vertex
const char* kValley =
    "\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 0, \"3/8\"], \"from\": -2, \"to\": 2},"
    "\"feet\": [{\"id\": \"L\", \"type\": \"ellipse\", \"semi_axes\": [0.3, 0.2], \"x\": -1, \"friction\": 0.5},"
    "          {\"id\": \"R\", \"type\": \"ellipse\", \"semi_axes\": [0.3, 0.2], \"x\": 1, \"friction\": 0.5}]";

}  // namespace

TEST_CASE("curve builders: polynomial valley and elliptical soles, against closed forms", "[io][curves]") {
  io::BuiltScene b = build(kValley);
  const auto& cs = b.read.scene.contacts;
  REQUIRE(cs.size() == 2);
  const stability::Contact& R = cs[1];
  CHECK(R.p_WC == Point2(1, FT(3) / FT(8)));
  CHECK(CGAL::is_zero(geom::cross(R.n_W, Vector2(FT(-3) / FT(4), 1))));  // (−p', 1)
  CHECK(CGAL::is_positive(R.n_W.y()));
  // ground: the evolute of y = c x² is (−4c² x³, 1/(2c) + 3c x²) (closed form), here (−9/16, 59/24)
  REQUIRE(R.ground.is_arc());
  CHECK(R.p_WC + stability::arc_sigma(R, R.ground) * R.n_W == Point2(FT(-9) / FT(16), FT(59) / FT(24)));
  // radius of curvature (1 + p'²)^{3/2}/p'' = 125/48, concave ground: ρ_f = +125/48
  CHECK(stability::arc_rho(R, R.ground) == FT(125) / FT(48));
  // body: the ellipse's bottom vertex has radius a²/b = 9/20, convex: ρ_m = +9/20 (rotation exact: |n| = 5/4)
  REQUIRE(R.body.is_arc());
  CHECK(stability::arc_rho(R, R.body) == FT(9) / FT(20));
  CHECK_FALSE(any_note_contains(b, "rotation"));
  // the foot frame origin (the ellipse centre) lies on the normal at distance b from the contact
  const auto& fR = b.geometry.feet[1];
  REQUIRE(fR.centre_W);
  CHECK(CGAL::is_zero(geom::cross(*fR.centre_W - R.p_WC, R.n_W)));
  CHECK((*fR.centre_W - R.p_WC).squared_length() == FT(4) / FT(100));
  CHECK(fR.kind == io::FootShape::Kind::Sole);
  CHECK(fR.outline_W.size() > 100);
}

TEST_CASE("curve builders: the real curves and their osculating circles give the same verdicts, modes, J_g",
          "[io][curves]") {
  io::BuiltScene b = build(kValley);
  // the same contacts by hand with the closed-form radii (9/20 body, 125/48 ground)
  stability::Scene hand = io::read_scene_string(R"({"format": "poise-scene/1", "contacts": [
    {"id": "L", "point": [-1, "3/8"], "normal": ["3/4", 1], "friction": 0.5,
     "body": {"shape": "arc", "radius": "9/20", "side": "convex"}, "ground": {"shape": "arc", "radius": "125/48", "side": "concave"}},
    {"id": "R", "point": [1, "3/8"], "normal": ["-3/4", 1], "friction": 0.5,
     "body": {"shape": "arc", "radius": "9/20", "side": "convex"}, "ground": {"shape": "arc", "radius": "125/48", "side": "concave"}}]})",
                                                "hand.json").scene;
  int decided = 0;
  for (const Point2& G : {Point2(0, 1), Point2(FT(1) / FT(10), FT(1) / FT(2)), Point2(0, 3), Point2(FT(-1) / FT(4), 2),
                          Point2(2, 1)}) {
    auto v1 = stability::stability_at(b.read.scene, G);
    auto v2 = stability::stability_at(hand, G);
    CHECK(v1.stability == v2.stability);
    REQUIRE(v1.modes.size() == v2.modes.size());
    for (std::size_t i = 0; i < v1.modes.size(); ++i) {
      CHECK(v1.modes[i].key == v2.modes[i].key);
      CHECK(v1.modes[i].J_g_W == v2.modes[i].J_g_W);
      CHECK(v1.modes[i].inflection_pole_W == v2.modes[i].inflection_pole_W);
    }
    decided += v1.stability != stability::Stability::None;
  }
  CHECK(decided >= 3);
}

TEST_CASE("curve builders: irrational |n|: the ground rational (centre form), the rotated sole's sigma exact",
          "[io][curves]") {
  // y = x²/2 at x = 1/2: n ∥ (−1/2, 1), |n| irrational; evolute (−x³, 1 + 3x²/2) = (−1/8, 11/8)
  io::BuiltScene b = build(
      "\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 0, 0.5], \"from\": -1, \"to\": 1},"
      "\"feet\": [{\"type\": \"ellipse\", \"semi_axes\": [0.3, 0.2], \"x\": 0.5, \"friction\": 1}]");
  const auto& c = b.read.scene.contacts.at(0);
  CHECK(c.p_WC + stability::arc_sigma(c, c.ground) * c.n_W == Point2(FT(-1) / FT(8), FT(11) / FT(8)));
  CHECK(c.ground.sigma);
  // the sole's bottom vertex has radius a²/b = 9/20 (closed form), so σ = ρ/|n| = (9/20)/(√5/2) = 9√5/50,
  // exact although the rotation aligning (0, 1) with (−1/2, 1) is irrational
  REQUIRE(c.body.sigma_root);
  CHECK(stability::arc_sigma_root(c, c.body) == geom::sqrt_root(FT(5)) * (FT(9) / FT(50)));
  CHECK_FALSE(any_note_contains(b, "rotation"));
  // the analysis runs (no refusal) and `poise contacts` writes the centre form, which reads back the same
  // one frictional contact: equilibrium with the CG above the contact point (friction 1 > tan of the tilt)
  auto v = stability::stability_at(b.read.scene, Point2(FT(1) / FT(2), 1));
  CHECK(v.stability != stability::Stability::None);
  stability::Scene back = io::read_scene_string(io::scene_to_json(b.read.scene), "back.json").scene;
  REQUIRE(back.contacts.size() == 1);
  CHECK(*back.contacts[0].body.sigma_root == *c.body.sigma_root);  // the algebraic centre reads back exactly
  CHECK(*back.contacts[0].ground.sigma == *c.ground.sigma);
  CHECK(stability::stability_at(back, Point2(FT(1) / FT(2), 1)).stability == v.stability);
}

TEST_CASE("curve builders: polynomial and spline soles, tangency, conic and ellipse pieces", "[io][curves]") {
  // a sole y = x² in the foot frame on flat ground at x = 2: radius 1/2 at its vertex, foot origin on the ground
  io::BuiltScene p = build(
      "\"terrain\": {\"type\": \"flat\"}, \"feet\": [{\"type\": \"polynomial\", \"coefficients\": [0, 0, 1], "
      "\"from\": -0.5, \"to\": 0.5, \"x\": 2}]");
  const auto& cp = p.read.scene.contacts.at(0);
  CHECK(cp.p_WC == Point2(2, 0));
  CHECK(stability::arc_rho(cp, cp.body) == FT(1) / FT(2));
  CHECK(*p.geometry.feet[0].centre_W == Point2(2, 0));
  // the same sole as a clamped spline through points of y = x² (a cubic spline reproduces it exactly)
  io::BuiltScene s = build(
      "\"terrain\": {\"type\": \"flat\"}, \"feet\": [{\"type\": \"spline\", \"points\": [[-0.5, 0.25], [0, 0], "
      "[0.25, 0.0625], [0.5, 0.25]], \"ends\": \"clamped\", \"slopes\": [-1, 1], \"x\": 2}]");
  CHECK(stability::arc_rho(s.read.scene.contacts.at(0), s.read.scene.contacts.at(0).body) == FT(1) / FT(2));
  // tangency: the same sole on an incline 3:4 touches where p'(x) = 3/4, x = 3/8 (rounded within 1e-12)
  io::BuiltScene t = build(
      "\"terrain\": {\"type\": \"incline\", \"rise\": 3, \"run\": 4}, \"feet\": [{\"type\": \"polynomial\", "
      "\"coefficients\": [0, 0, 1], \"from\": -1, \"to\": 1, \"x\": 0, \"tangency\": true}]");
  const auto& ct = t.read.scene.contacts.at(0);
  // radius of curvature of y = x² at x = 3/8: (1 + 4x²)^{3/2}/2 = (25/16)^{3/2}/2 = 125/128
  CHECK(rho_double(ct, ct.body) == Approx(125.0 / 128).epsilon(1e-10));
  CHECK(any_note_contains(t, "tangent sole point"));
  // conic piece: the unit circle arc of half angle θ (cos θ = 3/5) as a hill; t = 1/2 is its top (1, 0)·R
  io::BuiltScene c = build(
      "\"terrain\": {\"type\": \"conic\", \"control\": [[\"-4/5\", \"3/5\"], [0, \"5/3\"], [\"4/5\", \"3/5\"]], "
      "\"weight\": 0.6}, \"feet\": [{\"type\": \"point\", \"t\": 0.5}]");
  const auto& cc = c.read.scene.contacts.at(0);
  CHECK(cc.p_WC == Point2(0, 1));
  CHECK(CGAL::is_positive(cc.n_W.y()));
  CHECK(cc.p_WC + stability::arc_sigma(cc, cc.ground) * cc.n_W == Point2(0, 0));  // convex, centre the origin
  // ellipse hill: at its top (t = 1, θ = 90°) the radius is a²/b, convex
  io::BuiltScene e = build(
      "\"terrain\": {\"type\": \"ellipse\", \"center\": [0, 0], \"semi_axes\": [2, 1], \"side\": \"hill\"}, "
      "\"feet\": [{\"type\": \"point\", \"t\": 1}]");
  const auto& ce = e.read.scene.contacts.at(0);
  CHECK(ce.p_WC == Point2(0, 1));
  CHECK(stability::arc_rho(ce, ce.ground) == FT(-4));
  CHECK(e.geometry.terrain[0].kind == io::TerrainPiece::Kind::Outline);
}

TEST_CASE("curve builders: spline from a CSV profile; bad CSV and bad curves are errors", "[io][curves]") {
  const std::string dir = POISE_BINARY_DIR;
  const std::string csv = dir + "/curve_builders_profile.csv";
  {
    std::ofstream f(csv);
    f << "x,y\n# a measured profile\n-1,0.1\n-0.5,0.05\n\n0,0\n0.5,0.08\n1,0.02\n";
  }
  const std::string scene_path = dir + "/curve_builders_scene.json";
  auto built = io::read_scene_with_builders_string(
      R"({"format": "poise-scene/1", "terrain": {"type": "spline", "csv": "curve_builders_profile.csv"},
          "feet": [{"type": "point", "x": 0.25}]})",
      scene_path);
  auto inline_pts = build(
      "\"terrain\": {\"type\": \"spline\", \"points\": [[-1, 0.1], [-0.5, 0.05], [0, 0], [0.5, 0.08], [1, 0.02]]},"
      "\"feet\": [{\"type\": \"point\", \"x\": 0.25}]");
  const auto &a = built.read.scene.contacts.at(0), &b = inline_pts.read.scene.contacts.at(0);
  CHECK(a.p_WC == b.p_WC);
  CHECK(a.n_W == b.n_W);
  CHECK(*a.ground.sigma == *b.ground.sigma);
  {
    std::ofstream f(csv);
    f << "x,y\n0,0\n1,abc\n";
  }
  CHECK_THROWS_WITH(io::read_scene_with_builders_string(
                        R"({"format": "poise-scene/1", "terrain": {"type": "spline", "csv": "curve_builders_profile.csv"},
                            "feet": [{"type": "point", "x": 0.5}]})",
                        scene_path),
                    Catch::Contains("terrain.csv") && Catch::Contains(":3:"));
  std::remove(csv.c_str());
  CHECK_THROWS_WITH(build("\"terrain\": {\"type\": \"spline\", \"csv\": \"nope.csv\"}, \"feet\": [{\"type\": \"point\", \"x\": 0}]"),
                    Catch::Contains("no such file"));
  // x not increasing
  CHECK_THROWS_AS(build("\"terrain\": {\"type\": \"spline\", \"points\": [[0, 0], [0, 1]]}, \"feet\": [{\"type\": \"point\", \"x\": 0}]"),
                  InputError);
  // placement outside the piece
  CHECK_THROWS_WITH(build("\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 1], \"from\": 0, \"to\": 1},"
                          "\"feet\": [{\"type\": \"point\", \"x\": 2}]"),
                    Catch::Contains("feet[0].x"));
  // too many coefficients (limits.hpp)
  std::string many = "[";
  for (int i = 0; i < 40; ++i) many += std::string(i ? "," : "") + "1";
  CHECK_THROWS_WITH(build("\"terrain\": {\"type\": \"polynomial\", \"coefficients\": " + many +
                          "], \"from\": 0, \"to\": 1}, \"feet\": [{\"type\": \"point\", \"x\": 0.5}]"),
                    Catch::Contains("coefficients"));
  // an ellipse sole flatter than a narrow valley interpenetrates locally: radius a²/b = 4.5 > 1/4
  CHECK_THROWS_WITH(build("\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 0, 2], \"from\": -1, \"to\": 1},"
                          "\"feet\": [{\"type\": \"ellipse\", \"semi_axes\": [0.3, 0.02], \"x\": 0}]"),
                    Catch::Contains("interpenetrating"));
  // a flat foot on a curve piece
  CHECK_THROWS_AS(build("\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 0, 1], \"from\": -1, \"to\": 1},"
                        "\"feet\": [{\"type\": \"flat\", \"length\": 0.2, \"x\": 0}]"),
                  InputError);
}

TEST_CASE("scene reader: a side given by its centre of curvature (generic side description)", "[io][curves]") {
  auto read = [](const std::string& ground) {
    return io::read_scene_string(R"({"format": "poise-scene/1", "contacts": [{"point": [0, 0], "normal": [1, 2],
      "body": {"shape": "arc", "centre": ["1/10", "1/5"]}, "ground": )" + ground + "}]}",
                                 "c.json");
  };
  auto r = read(R"({"shape": "line"})");
  const auto& c = r.scene.contacts.at(0);
  CHECK(*c.body.sigma == FT(1) / FT(10));  // C + σ n = (1/10, 2/10)
  CHECK(CGAL::is_zero(c.body.rho));         // |n| = √5: no rational radius
  CHECK_THROWS_WITH(read(R"({"shape": "arc", "centre": [1, 0]})"), Catch::Contains("off the normal line"));
  CHECK_THROWS_WITH(read(R"({"shape": "arc", "centre": ["1/20", "1/10"]})"), Catch::Contains("interpenetrating"));
  // a concave ground farther out than the body's centre is fine; signed curvature per side too
  CHECK_NOTHROW(read(R"({"shape": "arc", "centre": [1, 2]})"));
  // a signed curvature per side (1/rho along n): kappa 5 on the body, −1 on the ground
  auto k = io::read_scene_string(R"({"format": "poise-scene/1", "contacts": [{"point": [0, 0], "normal": [0, 2],
      "body": {"shape": "arc", "kappa": 5}, "ground": {"shape": "arc", "kappa": -1}}]})",
                                 "k.json");
  CHECK(k.scene.contacts.at(0).body.rho == FT(1) / FT(5));
  CHECK(k.scene.contacts.at(0).ground.rho == FT(-1));
}

namespace {
// a V valley |legs| = 5 with a fillet of radius 2 at its bottom: tan(φ/2) = 3/4 (cos φ = 7/25), centre (0, 5/2),
// bottom point (0, 1/2) at t = tan(φ/4)/tan(φ/2) = (1/3)/(3/4) = 4/9; an arc foot of radius 1 there, and a point
// foot on the right leg
const char* kFilletValley =
    "\"terrain\": {\"type\": \"polyline\", \"points\": [[-4, 3], [0, 0], [4, 3]], \"fillets\": [2]},"
    "\"feet\": [{\"id\": \"W\", \"type\": \"arc\", \"radius\": 1, \"vertex\": 1, \"t\": \"4/9\", \"friction\": 0.5}]";
}  // namespace

TEST_CASE("curve builders: polyline with a fillet, against closed forms and the same circle given by hand",
          "[io][curves]") {
  io::BuiltScene b = build(kFilletValley);
  REQUIRE(b.read.scene.contacts.size() == 1);
  const stability::Contact& c = b.read.scene.contacts[0];
  CHECK(c.p_WC == Point2(0, FT(1) / FT(2)));
  CHECK(c.n_W == Vector2(0, 1));
  REQUIRE(c.ground.is_arc());
  CHECK(stability::arc_rho(c, c.ground) == FT(2));  // concave ground of radius 2
  CHECK(stability::arc_rho(c, c.body) == FT(1));
  REQUIRE(b.geometry.terrain.size() == 1);
  CHECK(b.geometry.terrain[0].points.size() > 10);  // the legs and the sampled fillet
  // rolling a disc of radius 1 in a circular valley of radius 2: stable iff the CG is less than
  // 1/(k_m − k_f) = 1/(1 − 1/2) = 2 above the contact (closed form); the same contact given as a circle piece
  stability::Scene hand = io::read_scene_with_builders_string(R"({"format": "poise-scene/1",
    "terrain": {"type": "circle", "center": [0, 2.5], "radius": 2, "side": "valley"},
    "feet": [{"id": "W", "type": "arc", "radius": 1, "tilt_deg": 0, "friction": 0.5}]})", "hand.json").read.scene;
  for (const auto& [G, want] : {std::pair{Point2(0, 2), stability::Stability::Stable},
                                std::pair{Point2(0, 3), stability::Stability::Unstable},
                                std::pair{Point2(FT(1) / FT(10), FT(3) / FT(2)), stability::Stability::None}}) {
    auto v1 = stability::stability_at(b.read.scene, G);
    auto v2 = stability::stability_at(hand, G);
    CHECK(v1.stability == want);
    CHECK(v2.stability == want);
    if (want != stability::Stability::None) {
      REQUIRE(v1.s_lim_minus_s);
      CHECK(*v1.s_lim_minus_s == FT(5) / FT(2) - G.y());
      REQUIRE(v1.modes.size() == v2.modes.size());
      for (std::size_t i = 0; i < v1.modes.size(); ++i) {
        CHECK(v1.modes[i].key == v2.modes[i].key);
        CHECK(v1.modes[i].J_g_W == v2.modes[i].J_g_W);
      }
    }
  }
  // two point feet on the legs: the left normal of each leg, exact points
  io::BuiltScene legs = build(
      "\"terrain\": {\"type\": \"polyline\", \"points\": [[-4, 3], [0, 0], [4, 3]], \"fillets\": [2]},"
      "\"feet\": [{\"type\": \"point\", \"x\": -2}, {\"type\": \"point\", \"x\": 2}]");
  REQUIRE(legs.read.scene.contacts.size() == 2);
  CHECK(legs.read.scene.contacts[1].p_WC == Point2(2, FT(3) / FT(2)));
  CHECK(legs.read.scene.contacts[1].n_W == Vector2(-3, 4));
  CHECK(legs.read.scene.contacts[1].ground.is_line());
  CHECK(legs.read.notes.empty());
}

TEST_CASE("curve builders: a fillet between legs of irrational length is exact; bad polylines", "[io][curves]") {
  // the valley |x| with r = 1/2: legs of length √2, closed form centre (0, r√2) = (0, √2/2). A point foot at
  // t = 1/2 stands at the exact fillet point with the exact normal (no note); a foot on a leg is rational.
  // By hand: tan(φ/2) = tan 45° = 1, τ = 1/2 turns the left leg's normal (1, 1)/√2 by (cos θ, sin θ) =
  // (3/5, 4/5): u = (−1, 7)/(5√2) = (−√2/10, 7√2/10) (u·u = 50/50 = 1), P = C − r u = (√2/20, 3√2/20)
  io::BuiltScene b = build(
      "\"terrain\": {\"type\": \"polyline\", \"points\": [[-1, 1], [0, 0], [1, 1]], \"fillets\": [\"1/2\"]},"
      "\"feet\": [{\"type\": \"point\", \"vertex\": 1, \"t\": \"1/2\"}, {\"type\": \"point\", \"x\": \"9/10\"}]");
  CHECK(b.read.notes.empty());
  const stability::Contact& c = b.read.scene.contacts.at(0);
  const geom::Root s2 = geom::sqrt_root(FT(2));
  REQUIRE(c.n_root);
  REQUIRE(c.p_root);
  CHECK(c.n_root->x == -s2 / FT(10));
  CHECK(c.n_root->y == FT(7) * s2 / FT(10));
  CHECK(c.normal_squared_length() == FT(1));
  CHECK(c.p_root->x == s2 / FT(20));
  CHECK(c.p_root->y == FT(3) * s2 / FT(20));
  REQUIRE(c.ground.is_arc());
  REQUIRE(c.ground.sigma);
  CHECK(*c.ground.sigma == FT(1) / FT(2));  // concave, |u| = 1: σ = ρ = r
  CHECK(c.ground.rho == FT(1) / FT(2));
  // the drawing stand-in: a rational unit vector within 1e-15 rad of u, in long double (atan2(7, −1))
  CHECK(c.n_W.squared_length() == FT(1));
  CHECK(std::fabs(std::atan2(static_cast<long double>(geom::to_double(c.n_W.y())),
                             static_cast<long double>(geom::to_double(c.n_W.x()))) - std::atan2(7.0L, -1.0L)) < 1e-15L);
  const stability::Contact& leg = b.read.scene.contacts.at(1);
  CHECK_FALSE(leg.p_root);
  CHECK(leg.p_WC == Point2(FT(9) / FT(10), FT(9) / FT(10)));
  CHECK(leg.n_W == Vector2(-1, 1));
  // an arc foot and a curve sole on the same fillet: the exact point too; the written scene reads back the same
  io::BuiltScene s = build(
      "\"terrain\": {\"type\": \"polyline\", \"points\": [[-1, 1], [0, 0], [2, 1]], \"fillets\": [\"1/3\"]},"
      "\"feet\": [{\"type\": \"arc\", \"radius\": \"1/10\", \"vertex\": 1, \"t\": \"1/3\"},"
      "           {\"type\": \"ellipse\", \"semi_axes\": [0.05, 0.04], \"vertex\": 1, \"t\": \"2/3\"}]");
  REQUIRE(s.read.scene.contacts.size() == 2);
  const std::string text = io::scene_to_json(s.read.scene);
  const stability::Scene back = io::read_scene_string(text, "back.json").scene;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& k = s.read.scene.contacts[i];
    REQUIRE(k.p_root);
    REQUIRE(back.contacts[i].p_root);
    CHECK(back.contacts[i].p_root->x == k.p_root->x);
    CHECK(back.contacts[i].p_root->y == k.p_root->y);
    REQUIRE(k.n_root);
    REQUIRE(back.contacts[i].n_root);
    CHECK(back.contacts[i].n_root->x == k.n_root->x);
    CHECK(back.contacts[i].n_root->y == k.n_root->y);
    CHECK(back.contacts[i].n_W == k.n_W);
    CHECK(stability::arc_sigma_root(back.contacts[i], back.contacts[i].body) == stability::arc_sigma_root(k, k.body));
    CHECK(stability::arc_sigma_root(back.contacts[i], back.contacts[i].ground) == stability::arc_sigma_root(k, k.ground));
  }
  // an ellipse sole by tangency on the same fillet: the tangent point of the rational stand-in (a note), σ the
  // ellipse's radius of curvature where its outward normal is −u, a²b²/(a²u_x² + b²u_y²)^{3/2} (closed form,
  // long double; the stand-in moves it by a relative 1e-15 at most)
  io::BuiltScene tg = build(
      "\"terrain\": {\"type\": \"polyline\", \"points\": [[-1, 1], [0, 0], [2, 1]], \"fillets\": [\"1/3\"]},"
      "\"feet\": [{\"type\": \"ellipse\", \"semi_axes\": [0.05, 0.04], \"tangency\": true, \"vertex\": 1, \"t\": \"1/3\"}]");
  CHECK(any_note_contains(tg, "feet[0].tangency: foot f1: the terrain normal here is irrational"));
  const stability::Contact& tc = tg.read.scene.contacts.at(0);
  REQUIRE(tc.n_root);
  {
    const long double ux = geom::to_double(tc.n_root->x), uy = geom::to_double(tc.n_root->y), a = 0.05L, bb = 0.04L;
    const long double rho = a * a * bb * bb / std::pow(a * a * ux * ux + bb * bb * uy * uy, 1.5L);
    CHECK(std::fabs(geom::to_double(stability::arc_sigma_root(tc, tc.body)) - rho) < 1e-12L);
  }
  // the arc foot r = 1/10 on |u| = 1: σ = 1/10; the concave fillet r = 1/3: σ = 1/3
  CHECK(*s.read.scene.contacts[0].body.sigma == FT(1) / FT(10));
  CHECK(*s.read.scene.contacts[0].ground.sigma == FT(1) / FT(3));
  CHECK(io::scene_to_json(back) == text);
  auto err = [&](const std::string& body, const std::string& what) {
    try {
      build(body);
      FAIL("no error for " << body);
    } catch (const poise::InputError& e) {
      CHECK_THAT(e.what(), Catch::Contains(what));
    }
  };
  const std::string piece = "\"terrain\": {\"type\": \"polyline\", \"points\": [[-4, 3], [0, 0], [4, 3]], \"fillets\": [2]},";
  err(piece + "\"feet\": [{\"type\": \"point\", \"x\": \"-1/2\"}]", "feet[0].x: expected an abscissa on a straight leg");
  err(piece + "\"feet\": [{\"type\": \"point\", \"x\": \"-6/5\"}]", "the curvature jumps there");
  err(piece + "\"feet\": [{\"type\": \"point\", \"vertex\": 1, \"t\": 1}]", "feet[0].t");
  err(piece + "\"feet\": [{\"type\": \"point\", \"vertex\": 2, \"t\": 0.5}]", "feet[0].vertex");
  err(piece + "\"feet\": [{\"type\": \"point\", \"x\": 1, \"vertex\": 1}]", "exactly one of x");
  err("\"terrain\": {\"type\": \"polyline\", \"points\": [[-4, 3], [0, 0], [4, 3]], \"fillets\": [2, 3]},"
      "\"feet\": [{\"type\": \"point\", \"x\": 3}]", "terrain.fillets: expected one fillet radius");
  err("\"terrain\": {\"type\": \"polyline\", \"points\": [[-4, 3], [0, 0], [4, 3]], \"fillets\": [20]},"
      "\"feet\": [{\"type\": \"point\", \"x\": 3}]", "fillets that fit on their legs");
  err("\"terrain\": {\"type\": \"polyline\", \"points\": [[0, 3], [0, 0], [4, 3]]},"
      "\"feet\": [{\"type\": \"point\", \"x\": 3}]", "strictly increasing");
  err("\"terrain\": {\"type\": \"polyline\", \"points\": [[-4, 3], [0, 0], [4, 3]]},"
      "\"feet\": [{\"type\": \"point\", \"x\": 0}]", "sharp vertex");
}

TEST_CASE("curve builders: 512 feet on fillets between irrational legs: 512 exact normals, written and read back",
          "[io][curves]") {
  // the size users reach (k = 512 contacts with irrational normals): a zigzag x = i/10, y = (i mod 2)/20 (legs
  // (1/10, ±1/20) of length √5/20) with r = 1/100 at each of its 512 interior vertices and a point foot at t = 1/2
  // on each. Closed forms: u·u = 1; σ = ±r (|u| = 1: the centre P + σu is r from the point, the sign by the
  // turn); the scene text is a fixed point of write ∘ read
  std::string pts = "[", radii = "[", feet = "[";
  for (int i = 0; i < 514; ++i) {
    pts += std::string(i ? "," : "") + "[\"" + std::to_string(i) + "/10\", \"" + std::to_string(i % 2) + "/20\"]";
  }
  for (int i = 1; i <= 512; ++i) {
    radii += std::string(i > 1 ? "," : "") + "\"1/100\"";
    feet += std::string(i > 1 ? "," : "") + "{\"type\": \"point\", \"vertex\": " + std::to_string(i) + ", \"t\": \"1/2\"}";
  }
  const auto t0 = std::chrono::steady_clock::now();
  io::BuiltScene b = build("\"terrain\": {\"type\": \"polyline\", \"points\": " + pts + "], \"fillets\": " + radii +
                           "]}, \"feet\": " + feet + "]");
  const auto& c = b.read.scene.contacts;
  REQUIRE(c.size() == 512);
  const FT r = FT(1) / FT(100);
  for (const auto& k : c) {
    REQUIRE(k.n_root);
    REQUIRE(k.p_root);
    CHECK(k.normal_squared_length() == FT(1));
    REQUIRE(k.ground.sigma);
    CHECK(CGAL::abs(*k.ground.sigma) == r);
  }
  CHECK(b.read.notes.empty());
  const std::string text = io::scene_to_json(b.read.scene);
  const auto back = io::read_scene_string(text, "back.json");
  CHECK(io::scene_to_json(back.scene) == text);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("512 contacts with exact irrational normals built, written, read and written again in " << s << " s");
  CHECK(s < 60);  // generous: a hang or a quadratic blow-up fails
  CHECK(back.scene.has_root_normals());
}

TEST_CASE("curve builders: an exact contact a scene file cannot hold is an input error (fuzz finding)", "[io][curves]") {
  // tests/fuzz/regressions/scene-fillet-long-decimal-vertex.json: a vertex y of 120 decimals makes the legs
  // irrational and the fillet point's coefficients 1539 digits long; the reader refuses more than 1000, so the
  // builder refuses the foot (before: a scene whose written text did not read back)
  try {
    io::read_scene_with_builders_file(std::string(POISE_SOURCE_DIR) +
                                      "/tests/fuzz/regressions/scene-fillet-long-decimal-vertex.json");
    FAIL("no error");
  } catch (const poise::InputError& e) {
    CHECK(e.json_path() == "feet[1]");
    CHECK_THAT(e.found(), Catch::StartsWith("point[0]: a coefficient of at most 1000 digits, found 1539"));
  }
  // the same ridge with a short vertex reads, and its text reads back
  io::BuiltScene b = build(
      "\"terrain\": {\"type\": \"polyline\", \"points\": [[-1, 0], [0, 0], [0.15, \"1/3\"], [1, 0.2]], \"fillets\": [0.1, 0.1]},"
      "\"feet\": [{\"type\": \"arc\", \"radius\": 0.06, \"vertex\": 2, \"t\": 0.5}]");
  REQUIRE(b.read.scene.contacts.at(0).n_root);
  const std::string text = io::scene_to_json(b.read.scene);
  CHECK(io::scene_to_json(io::read_scene_string(text, "back.json").scene) == text);
}

TEST_CASE("scene writer: centre-form sides are written as v1 radius + side where the radius is rational",
          "[io][curves]") {
  // a body arc given by its centre (0, 1/4) over the contact (0, 0) with n = (0, 2): σ = 1/8, ρ = σ|n| = 1/4;
  // a second contact with n = (1, 1) (|n| = √2) keeps the centre form
  stability::Scene s = io::read_scene_string(R"({"format": "poise-scene/1", "contacts": [
    {"id": "a", "point": [0, 0], "normal": [0, 2], "body": {"shape": "arc", "centre": [0, "1/4"]}, "ground": {"shape": "line"}},
    {"id": "b", "point": [1, 0], "normal": [1, 1], "body": {"shape": "arc", "centre": ["5/4", "1/4"]}, "ground": {"shape": "line"}}]})",
                                             "w.json").scene;
  const std::string out = io::scene_to_json(s);
  CHECK_THAT(out, Catch::Contains("\"radius\": \"1/4\"") && Catch::Contains("\"side\": \"convex\""));
  CHECK(out.find("\"centre\"") == out.rfind("\"centre\""));  // exactly one centre-form side left
  stability::Scene back = io::read_scene_string(out, "back.json").scene;
  CHECK(stability::arc_rho(back.contacts[0], back.contacts[0].body) == FT(1) / FT(4));
  CHECK(*back.contacts[1].body.sigma == FT(1) / FT(4));
}

TEST_CASE("curve builders: a tangency at an irrational root says where the sole touches, with a certified bound",
          "[io][curves]") {
  // sole y = x² + x³ in F, upright, on an incline of slope 3/4: p'(x) = 2x + 3x² = 3/4 has the root
  // x* = (−2 + √(4 + 9))/6 = (√13 − 2)/6 (closed form, irrational)
  io::BuiltScene t = build(
      "\"terrain\": {\"type\": \"incline\", \"rise\": 3, \"run\": 4}, \"feet\": [{\"id\": \"s\", \"type\": \"polynomial\", "
      "\"coefficients\": [0, 0, 1, 1], \"from\": -0.3, \"to\": 0.5, \"x\": 0, \"tangency\": true}]");
  CHECK(any_note_contains(t, "foot s: the tangent sole point is a root of a higher-degree equation; the sole touches "
                             "instead at the rational x = "));
  CHECK(any_note_contains(t, "certified within 1e-12 m of the exact tangent point"));
  // the placed geometry is the one the note names: the body side is the sole's osculating circle at that x
  std::string xs;
  for (const auto& n : t.read.notes) {
    auto a = n.find("rational x = ");
    if (a != std::string::npos) xs = n.substr(a + 13, n.find(' ', a + 13) - a - 13);
  }
  auto xr = geom::parse_exact(xs);
  REQUIRE(xr);
  const long double xstar = (std::sqrt(13.0L) - 2) / 6;
  CHECK(std::fabs(static_cast<long double>(geom::to_double(*xr)) - xstar) < 1e-12L);
  const FT p1 = 2 * *xr + 3 * *xr * *xr, p2 = 2 + 6 * *xr;
  // radius of curvature (1 + p'²)^{3/2}/p'' of the named point
  const auto& c = t.read.scene.contacts.at(0);
  CHECK(rho_double(c, c.body) == Approx(std::pow(1 + geom::to_double(p1 * p1), 1.5) / geom::to_double(p2)).epsilon(1e-12));
  // the rotation after it is exact: σ = λ|N_F|/|n| with N_F = (−p', 1), λ = (1 + p'²)/p'', |n| = 5 (3:4 incline),
  // so σ² = λ²(1 + p'²)/25 exactly (closed form of the graph's centre of curvature)
  const FT lam = (1 + p1 * p1) / p2;
  const geom::Root sigma = stability::arc_sigma_root(c, c.body);
  CHECK(sigma * sigma == geom::Root(lam * lam * (1 + p1 * p1) / (c.n_W.squared_length())));
  CHECK(CGAL::is_positive(sigma));
  CHECK_FALSE(any_note_contains(t, "rotation aligning"));
}

TEST_CASE("curve builders: the examples in examples/curves read without warnings", "[io][curves]") {
  const std::string dir = std::string(POISE_SOURCE_DIR) + "/examples/curves/";
  for (const char* name : {"ellipse_soles_sinusoid", "rock_profile_biped", "elliptic_wheel_parabolic_valley",
                           "thesis_curved_ground_ellipse", "filleted_curb_biped"}) {
    INFO(name);
    io::BuiltScene b = io::read_scene_with_builders_file(dir + name + ".json");
    CHECK(b.read.warnings.empty());
    CHECK_FALSE(b.read.scene.contacts.empty());
    CHECK(b.read.scene.p_WG);
  }
  // the curb: the elliptical sole (a = 0.12, b = 0.05) upright on the flat leg touches at its bottom vertex,
  // radius a²/b = 0.288 (closed form); the arc foot of radius 0.06 on the convex fillet of radius 0.1
  io::BuiltScene c = io::read_scene_with_builders_file(dir + "filleted_curb_biped.json");
  const auto& L = c.read.scene.contacts.at(0);
  CHECK(L.p_WC == Point2(FT(-35) / FT(100), 0));
  CHECK(stability::arc_rho(L, L.body) == FT(288) / FT(1000));
  CHECK(L.ground.is_line());
  const auto& R = c.read.scene.contacts.at(1);
  CHECK(stability::arc_rho(R, R.body) == FT(6) / FT(100));
  CHECK(stability::arc_rho(R, R.ground) == FT(-1) / FT(10));
  CHECK(c.read.notes.empty());  // legs of rational length, an exact tangency and an exact rotation
  // the ridge on irrational legs: both feet on fillets at t, exact unit normals and points, no note
  io::BuiltScene ridge = io::read_scene_with_builders_file(dir + "filleted_irrational_legs.json");
  CHECK(ridge.read.warnings.empty());
  CHECK(ridge.read.notes.empty());
  for (const auto& k : ridge.read.scene.contacts) {
    REQUIRE(k.n_root);
    REQUIRE(k.p_root);
    CHECK(k.normal_squared_length() == FT(1));
  }
  // the groove: algebraic unit normals u = (±√3/3, √6/3) (u·u = 3/9 + 6/9 = 1) at the points
  // (∓√6/6, √3/6) of the faces through the origin (P·u = ∓√18/18 ± √18/18 = 0); σ = ρ = 1/20 on |u| = 1
  io::BuiltScene groove = io::read_scene_with_builders_file(dir + "groove_algebraic_normals.json");
  CHECK(groove.read.warnings.empty());
  CHECK(groove.read.notes.size() == 4);  // two algebraic points, two algebraic normals
  REQUIRE(groove.read.scene.contacts.size() == 2);
  for (const auto& k : groove.read.scene.contacts) {
    REQUIRE(k.n_root);
    REQUIRE(k.p_root);
    CHECK(k.normal_squared_length() == FT(1));
    CHECK(CGAL::is_zero(k.p_root->x * k.n_root->x + k.p_root->y * k.n_root->y));
    REQUIRE(k.body.sigma);
    CHECK(*k.body.sigma == FT(1) / FT(20));
  }
  CHECK(groove.read.scene.contacts[0].n_root->x == geom::sqrt_root(FT(3)) / FT(3));
  CHECK(groove.read.scene.contacts[1].n_root->y == geom::sqrt_root(FT(6)) / FT(3));
}

TEST_CASE("curve builders: numbers beyond double range give a scene or an input error, nothing else",
          "[io][curves]") {
  for (const std::string& body :
       {std::string("\"terrain\": {\"type\": \"polyline\", \"points\": [[-1, \"1e300\"], [0, 0], [1, \"1e-300\"]], "
                    "\"fillets\": [\"1e-320\"]}, \"feet\": [{\"type\": \"point\", \"vertex\": 1, \"t\": 0.5}]"),
        std::string("\"terrain\": {\"type\": \"polyline\", \"points\": [[-1, \"1e400\"], [0, 0], [\"1e-400\", 1]], "
                    "\"fillets\": [1]}, \"feet\": [{\"type\": \"point\", \"x\": -0.5}]"),
        std::string("\"terrain\": {\"type\": \"incline\", \"rise\": 1, \"run\": 2}, \"feet\": [{\"type\": \"ellipse\", "
                    "\"semi_axes\": [\"1e-390\", \"1e390\"], \"x\": 0, \"tangency\": true}]"),
        std::string("\"terrain\": {\"type\": \"incline\", \"rise\": 1, \"run\": 2}, \"feet\": [{\"type\": \"polynomial\", "
                    "\"coefficients\": [0, 0, \"1e390\", 1], \"from\": \"-1e-390\", \"to\": \"1e390\", \"x\": 0, "
                    "\"tangency\": true}]")}) {
    INFO(body);
    try {
      build(body);
    } catch (const poise::InputError&) {
    }
  }
}

TEST_CASE("curve builders: an arc foot on an irrational |n| is exact in Q(sqrt m); another class is rounded, noted",
          "[io][curves]") {
  // y = x²/2: at x = 1/2 the normal is (−1/2, 1), |n| = √5/2; an arc foot of radius 1/4 has
  // σ = ρ/|n| = (1/4)·(2/√5) = √5/10 (by hand), its centre C + σ n exact in Q(√5), no rounding note
  io::BuiltScene b = build(
      "\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 0, 0.5], \"from\": -2, \"to\": 2},"
      "\"feet\": [{\"id\": \"A\", \"type\": \"arc\", \"radius\": 0.25, \"x\": 0.5, \"friction\": 1}]");
  const auto& c = b.read.scene.contacts.at(0);
  CHECK(c.n_W.squared_length() == FT(5) / FT(4));
  CHECK(c.body.rho == FT(1) / FT(4));
  CHECK_FALSE(c.body.sigma.has_value());
  CHECK(stability::arc_sigma_root(c, c.body) == geom::Root(FT(0), FT(1) / FT(10), FT(5)));
  CHECK_FALSE(any_note_contains(b, "rounded"));
  // poise contacts writes the radius (the exact input) and, for people, σ and the centre in Q(√5)
  const std::string json = io::scene_to_json(b.read.scene);
  CHECK(json.find("\"sigma\": \"1/10*sqrt(5)\"") != std::string::npos);
  stability::Scene back = io::read_scene_string(json, "back.json").scene;
  REQUIRE(back.contacts.size() == 1);
  CHECK(back.contacts[0].body.rho == FT(1) / FT(4));
  CHECK_FALSE(back.contacts[0].body.sigma.has_value());
  const Point2 G(FT(1) / FT(2), FT(1));
  CHECK(stability::stability_at(back, G).stability == stability::stability_at(b.read.scene, G).stability);

  // a second arc foot at x = 1 (normal (−1, 1), |n| = √2): σ_B = (1/4)/√2 = √2/8, exact in Q(√2, √5)
  // beside foot A's Q(√5), no rounding
  io::BuiltScene two = build(
      "\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 0, 0.5], \"from\": -2, \"to\": 2},"
      "\"feet\": [{\"id\": \"A\", \"type\": \"arc\", \"radius\": 0.25, \"x\": 0.5, \"friction\": 1},"
      "{\"id\": \"B\", \"type\": \"arc\", \"radius\": 0.25, \"x\": 1, \"friction\": 1}]");
  CHECK_FALSE(any_note_contains(two, "rounded"));
  CHECK_FALSE(two.read.scene.contacts.at(1).body.sigma.has_value());
  CHECK(stability::arc_sigma_root(two.read.scene.contacts.at(1), two.read.scene.contacts.at(1).body) ==
        geom::Root(FT(0), FT(1) / FT(8), FT(2)));
  CHECK_NOTHROW(stability::stability_at(two.read.scene, Point2(FT(3) / FT(4), FT(1))));
}

namespace {
// the verdicts at several CGs, modes and J_g of two scenes are identical (exactly)
void same_verdicts(const stability::Scene& a, const stability::Scene& b, const std::vector<Point2>& cgs) {
  for (const Point2& G : cgs) {
    poise::test::check_same_verdict(a, b, G);
  }
}
}  // namespace

TEST_CASE("curve builders: a rotated circular sole has sigma = r/|n| exactly, as the arc foot", "[io][curves]") {
  // y = x²/2 at x = 1/2: n = (−1/2, 1), q = 5/4. A circle of radius 1/4 given as an ellipse a = b = 1/4 is
  // rotated (irrationally) so its bottom normal meets n; its centre lies r from P along n̂:
  // σ = r/|n| = (1/4)/(√5/2) = √5/10 (closed form), the same number as the arc foot's (ρ/q)·√q
  const std::string terrain = "\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 0, 0.5], \"from\": -2, \"to\": 2},";
  io::BuiltScene e = build(terrain + "\"feet\": [{\"id\": \"A\", \"type\": \"ellipse\", \"semi_axes\": [0.25, 0.25], "
                                     "\"x\": 0.5, \"friction\": 1}]");
  io::BuiltScene a = build(terrain + "\"feet\": [{\"id\": \"A\", \"type\": \"arc\", \"radius\": 0.25, \"x\": 0.5, "
                                     "\"friction\": 1}]");
  const auto& ce = e.read.scene.contacts.at(0);
  REQUIRE(ce.body.sigma_root);
  CHECK(*ce.body.sigma_root == geom::sqrt_root(FT(5)) * (FT(1) / FT(10)));
  CHECK(e.read.notes.empty());
  // the arc foot (radius form, σ from arc_sigma_root) is an independent route to the same contact
  same_verdicts(e.read.scene, a.read.scene,
                {Point2(FT(1) / FT(2), 1), Point2(FT(1) / FT(2), FT(1) / FT(5)), Point2(FT(3) / FT(5), FT(1) / FT(2)),
                 Point2(0, 1)});
}

TEST_CASE("curve builders: an ellipse sole at its tangent point has the exact sigma (a^2 b^2 q / D^2) sqrt(D)",
          "[io][curves]") {
  // incline rise 1, run 2: n = (−1, 2), q = 5. Ellipse a = 2/5, b = 1/5 upright (angle 0), tangency: the
  // outward normal m = −n = (1, −2) is met where (cos θ, sin θ) ∥ (a m_x, b m_y) = (2/5, −2/5), θ = −45°
  // (irrational point), D = a²m_x² + b²m_y² = 8/25. By hand: σ = a²b²q/D^{3/2} = (4/125)/(16√2/125) = √2/8.
  io::BuiltScene b = build(
      "\"terrain\": {\"type\": \"incline\", \"rise\": 1, \"run\": 2}, \"feet\": [{\"id\": \"E\", \"type\": \"ellipse\", "
      "\"semi_axes\": [\"2/5\", \"1/5\"], \"x\": 1, \"tangency\": true, \"friction\": 1}]");
  const auto& c = b.read.scene.contacts.at(0);
  CHECK(c.p_WC == Point2(1, FT(1) / FT(2)));  // the terrain's point and normal, exact
  CHECK(c.n_W == Vector2(-1, 2));
  REQUIRE(c.body.sigma_root);
  CHECK(*c.body.sigma_root == geom::sqrt_root(FT(2)) * (FT(1) / FT(8)));
  CHECK(b.read.notes.empty());
  // second route: the parametric radius of curvature (a² sin²θ + b² cos²θ)^{3/2}/(ab) at θ = atan2(b m_y, a m_x),
  // in long double
  const long double a = 0.4L, bb = 0.2L, th = std::atan2(-0.4L, 0.4L);
  const long double rho = std::pow(a * a * std::sin(th) * std::sin(th) + bb * bb * std::cos(th) * std::cos(th), 1.5L) /
                          (a * bb);
  CHECK(static_cast<long double>(geom::to_double(*c.body.sigma_root)) * std::sqrt(5.0L) ==
        Approx(static_cast<double>(rho)).epsilon(1e-14));
  // the drawn foot frame: its origin (the ellipse centre) at P − S, S = (a cos θ, b sin θ), in doubles
  const auto& f = b.geometry.feet.at(0);
  REQUIRE(f.centre_W);
  CHECK(geom::to_double(f.centre_W->x()) == Approx(1 - 0.4 * std::cos(-M_PI / 4)).epsilon(1e-14));
  CHECK(geom::to_double(f.centre_W->y()) == Approx(0.5 - 0.2 * std::sin(-M_PI / 4)).epsilon(1e-14));
  // the analysis runs in Q(√2) (friction 1 > the incline's 1/2: the CG above P balances)
  CHECK(stability::stability_at(b.read.scene, Point2(1, 2)).stability != stability::Stability::None);
}

TEST_CASE("curve builders: rotated soles decide as the same contacts given by their algebraic centres",
          "[io][curves]") {
  // ellipse soles a = 3/10, b = 1/5 at their bottom vertices on y = x²/2 at x = ∓1/2: n = (±1/2, 1), q = 5/4,
  // σ = (a²/b)/|n| = 9√5/50 on both (by hand), centre C = P + σ n; the ground's evolute (−x³, 1 + 3x²/2)
  io::BuiltScene b = build(
      "\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 0, 0.5], \"from\": -2, \"to\": 2},"
      "\"feet\": [{\"id\": \"L\", \"type\": \"ellipse\", \"semi_axes\": [0.3, 0.2], \"x\": -0.5, \"friction\": 0.5},"
      "           {\"id\": \"R\", \"type\": \"ellipse\", \"semi_axes\": [0.3, 0.2], \"x\": 0.5, \"friction\": 0.5}]");
  CHECK(b.read.notes.empty());
  const std::string hand_text = R"J({"format": "poise-scene/1", "contacts": [
    {"id": "L", "point": ["-1/2", "1/8"], "normal": ["1/2", 1], "friction": 0.5,
     "body": {"shape": "arc", "centre": ["-1/2 + 9/100*sqrt(5)", "1/8 + 9/50*sqrt(5)"]},
     "ground": {"shape": "arc", "centre": ["1/8", "11/8"]}},
    {"id": "R", "point": ["1/2", "1/8"], "normal": ["-1/2", 1], "friction": 0.5,
     "body": {"shape": "arc", "centre": ["1/2 - 9/100*sqrt(5)", "1/8 + 9/50*sqrt(5)"]},
     "ground": {"shape": "arc", "centre": ["-1/8", "11/8"]}}]})J";
  stability::Scene hand = io::read_scene_string(hand_text, "hand.json").scene;
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(*hand.contacts[i].body.sigma_root == *b.read.scene.contacts[i].body.sigma_root);
    CHECK(*hand.contacts[i].ground.sigma == *b.read.scene.contacts[i].ground.sigma);
  }
  same_verdicts(b.read.scene, hand,
                {Point2(0, 1), Point2(FT(1) / FT(10), FT(1) / FT(2)), Point2(0, FT(3) / FT(10)), Point2(FT(-1) / FT(4), 2),
                 Point2(2, 1), Point2(0, FT(1) / FT(4))});
  // reader → writer → reader: the algebraic centres are written in the same grammar and read back identical
  const std::string json = io::scene_to_json(hand);
  CHECK(json.find("\"-1/2 + 9/100*sqrt(5)\"") != std::string::npos);
  stability::Scene back = io::read_scene_string(json, "back.json").scene;
  stability::Scene again = io::read_scene_string(io::scene_to_json(back), "again.json").scene;
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(*back.contacts[i].body.sigma_root == *hand.contacts[i].body.sigma_root);
    CHECK(*again.contacts[i].body.sigma_root == *hand.contacts[i].body.sigma_root);
  }
  CHECK(io::scene_to_json(again) == json);
}

TEST_CASE("scene reader: algebraic centres off the normal line or malformed are errors, of several classes exact", "[io][curves]") {
  auto read_body = [](const std::string& centre) {
    return io::read_scene_string(R"J({"format": "poise-scene/1", "contacts": [{"point": [0, 0], "normal": [1, 2],
      "body": {"shape": "arc", "centre": )J" + centre + R"J(}, "ground": {"shape": "line"}}]})J",
                          "bad.json")
        .scene.contacts.at(0)
        .body;
  };
  auto message = [&](const std::string& centre) {
    try {
      read_body(centre);
    } catch (const poise::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // on the line of n = (1, 2): C = t(1, 2) has σ = C·n/(n·n) = t; t = √5/5 is a centre
  CHECK_NOTHROW(read_body(R"J(["1/5*sqrt(5)", "2/5*sqrt(5)"])J"));
  CHECK(message(R"J(["1/5*sqrt(5)", "1/5*sqrt(5)"])J").find("contacts[0].body.centre: expected a centre of curvature "
                                                          "on the contact's normal line") != std::string::npos);
  CHECK(message(R"J(["1/5*sqrt(5)", "1/5*sqrt(5)"])J").find("off the normal line") != std::string::npos);
  CHECK(message(R"J(["1/2 + sqrt(", 1])J").find("contacts[0].body.centre[0]: expected an exact number, or an algebraic "
                                            "number") != std::string::npos);
  CHECK(message(R"J(["sqrt(-5)", 1])J").find("negative radicand") != std::string::npos);
  // two square classes on the normal line: C = t(1, 2), t = (√2 + √3)/10, σ = t exactly (formerly refused)
  CHECK(*read_body(R"J(["1/10*sqrt(2) + 1/10*sqrt(3)", "1/5*sqrt(2) + 1/5*sqrt(3)"])J").sigma_root ==
        (geom::sqrt_root(FT(2)) + geom::sqrt_root(FT(3))) / FT(10));
  CHECK(message(R"J(["sqrt(2)", "sqrt(3)"])J").find("off the normal line") != std::string::npos);  // 2√2 − √3 ≠ 0
  CHECK(message(R"J([0, 0])J").find("(the contact point)") != std::string::npos);
}

TEST_CASE("curve builders: rotated soles on two square classes are both exact (the second was rounded before)",
          "[io][curves]") {
  // y = x²/2 at x = −1/2 and x = 1: n = (1/2, 1) and (−1, 1), |n| = √5/2 and √2. Both ellipse soles touch at
  // their bottom vertex, radius a²/b = 9/20 (closed form): σ = (9/20)/|n| = 9√5/50 and 9√2/40 (by hand)
  io::BuiltScene b = build(
      "\"terrain\": {\"type\": \"polynomial\", \"coefficients\": [0, 0, 0.5], \"from\": -2, \"to\": 2},"
      "\"feet\": [{\"id\": \"L\", \"type\": \"ellipse\", \"semi_axes\": [0.3, 0.2], \"x\": -0.5, \"friction\": 1},"
      "{\"id\": \"R\", \"type\": \"ellipse\", \"semi_axes\": [0.3, 0.2], \"x\": 1, \"friction\": 1}]");
  const auto& l = b.read.scene.contacts.at(0);
  const auto& r = b.read.scene.contacts.at(1);
  REQUIRE(l.body.sigma_root);
  REQUIRE(r.body.sigma_root);
  CHECK(*l.body.sigma_root == geom::sqrt_root(FT(5)) * (FT(9) / FT(50)));
  CHECK(*r.body.sigma_root == geom::sqrt_root(FT(2)) * (FT(9) / FT(40)));
  CHECK_FALSE(any_note_contains(b, "rotation"));
  CHECK(geom::to_string(stability::scene_field(b.read.scene)) == "Q(sqrt(2), sqrt(5))");
  // the same contacts written by `poise contacts` (algebraic centres of two classes) read back identical and
  // give the same verdicts, modes and J_g
  const stability::Scene back = io::read_scene_string(io::scene_to_json(b.read.scene), "back.json").scene;
  CHECK(*back.contacts.at(0).body.sigma_root == *l.body.sigma_root);
  CHECK(*back.contacts.at(1).body.sigma_root == *r.body.sigma_root);
  same_verdicts(b.read.scene, back, {Point2(FT(1) / FT(4), 1), Point2(0, FT(1) / FT(2)), Point2(FT(1) / FT(2), 2)});
  CHECK(stability::stability_at(b.read.scene, Point2(FT(1) / FT(4), 1)).stability != stability::Stability::None);
}
