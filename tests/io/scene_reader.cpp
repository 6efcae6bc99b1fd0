#include "poise/io/scene_reader.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "poise/geom/exact_input.hpp"

using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Vector2;
using poise::geom::to_rational_string;
using poise::io::read_scene_file;
using poise::io::read_scene_string;
using poise::InputError;
using poise::io::SceneReadResult;

namespace {

constexpr long double kPi = 3.14159265358979323846264338327950288L;

// a valid document with one contact whose body is `contact_fields` (JSON members, no braces)
std::string one_contact(const std::string& contact_fields, const std::string& top_fields = "") {
  return R"({"format": "poise-scene/1", )" + top_fields + R"("contacts": [{)" + contact_fields + "}]}";
}

const std::string kCornerOnLine = R"("body": {"shape": "corner"}, "ground": {"shape": "line"})";
const std::string kPointNormal = R"("point": [0, 0], "normal": [0, 1])";

InputError error_of(const std::string& text, const std::string& file = "t.json") {
  try {
    read_scene_string(text, file);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for: " << text);
  return InputError("", "", "", "");
}

// the four fields each compared, and what() = "FILE: PATH: expected EXPECTED, found FOUND"
void check_error(const std::string& text, const std::string& path, const std::string& expected,
                 const std::string& found) {
  INFO(text);
  InputError e = error_of(text);
  CHECK(e.file() == "t.json");
  CHECK(e.json_path() == path);
  CHECK(e.expected() == expected);
  CHECK(e.found() == found);
  CHECK(std::string(e.what()) ==
        "t.json: " + (path.empty() ? std::string() : path + ": ") + "expected " + expected + ", found " + found);
}

// angle of a vector in long double, for comparisons against the stated degrees
long double angle_of(const Vector2& v) {
  return std::atan2(static_cast<long double>(poise::geom::to_double(v.y())),
                    static_cast<long double>(poise::geom::to_double(v.x())));
}

}  // namespace

TEST_CASE("read_scene_string: numbers are the exact rationals they spell", "[io]") {
  // expected values: the decimal's definition (digits over a power of ten), written by hand
  SceneReadResult r = read_scene_string(
      one_contact(R"("point": [123456789012345678901234567890, -987654321098765432109876543210],
                     "normal": [18446744073709551615, -9223372036854775808], "friction": 0.1, )" + kCornerOnLine,
                  R"("mass": "1/3", "gravity": 1e-3, "cg": ["-2/7", 2.5E+2], )"),
      "t.json");
  const auto& s = r.scene;
  CHECK(s.contacts[0].mu == FT(1) / FT(10));
  CHECK(s.contacts[0].mu != FT(0.1));  // the double nearest 0.1 is not 1/10
  CHECK(s.mass == FT(1) / FT(3));
  CHECK(s.gravity == FT(1) / FT(1000));
  // 30-digit integers arrive from the parser as "float" text: they must keep every digit
  CHECK(to_rational_string(s.contacts[0].p_WC.x()) == "123456789012345678901234567890");
  CHECK(to_rational_string(s.contacts[0].p_WC.y()) == "-987654321098765432109876543210");
  // 2^64 − 1 (unsigned) and −2^63 (signed): the integer events
  CHECK(to_rational_string(s.contacts[0].n_W.x()) == "18446744073709551615");
  CHECK(to_rational_string(s.contacts[0].n_W.y()) == "-9223372036854775808");
  REQUIRE(s.p_WG);
  CHECK(s.p_WG->x() == FT(-2) / FT(7));
  CHECK(s.p_WG->y() == FT(250));
  CHECK(r.warnings.empty());
  CHECK(r.notes.empty());
}

TEST_CASE("read_scene_string: defaults", "[io]") {
  SceneReadResult r = read_scene_string(
      R"({"format": "poise-scene/1", "contacts": [
           {"point": [0, 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}},
           {"point": [1, 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}}]})",
      "some/dir/my_scene.json");
  const auto& s = r.scene;
  CHECK(s.name == "my_scene");  // file name without directory and .json
  CHECK(s.mass == FT(1));
  CHECK(s.gravity == FT(981) / FT(100));  // spec: 9.81
  REQUIRE(s.contacts.size() == 2);
  CHECK(s.contacts[0].id == "c1");
  CHECK(s.contacts[1].id == "c2");
  CHECK(s.contacts[0].mu == FT(0));
  CHECK(s.contacts[0].is_frictionless());
  CHECK_FALSE(s.contacts[0].normal_from_deg);
  CHECK(s.applied.empty());
  CHECK_FALSE(s.p_WG);
  CHECK(r.warnings.empty());
  CHECK(r.notes.empty());
  // contacts may be empty; a name without .json stays as it is
  SceneReadResult e = read_scene_string(R"({"format": "poise-scene/1", "contacts": []})", "scene.txt");
  CHECK(e.scene.contacts.empty());
  CHECK(e.scene.name == "scene.txt");
}

TEST_CASE("read_scene_string: all fields given", "[io]") {
  SceneReadResult r = read_scene_string(
      R"({"format": "poise-scene/1", "name": "two forces", "mass": 2, "gravity": "10",
          "contacts": [{"id": "heel", "point": ["1/2", -0.25], "normal": [-3, 4], "friction": "3/5",
                        "body": {"shape": "arc", "radius": 0.2, "side": "convex"},
                        "ground": {"shape": "arc", "radius": 1, "side": "convex"}}],
          "applied": [{"force": [1, -2], "at": [0, 0.1]}, {"force": ["1/3", 0], "at": "cg"}],
          "cg": [0, 1]})",
      "t.json");
  const auto& s = r.scene;
  CHECK(s.name == "two forces");
  CHECK(s.weight() == FT(20));
  const auto& c = s.contacts.at(0);
  CHECK(c.id == "heel");
  CHECK(c.p_WC == Point2(FT(1) / FT(2), FT(-1) / FT(4)));
  CHECK(c.n_W == Vector2(-3, 4));  // not normalised: need not be unit length
  CHECK(c.mu == FT(3) / FT(5));
  REQUIRE(s.applied.size() == 2);
  CHECK(s.applied[0].f_W == Vector2(1, -2));
  CHECK_FALSE(s.applied[0].at_cg);
  CHECK(s.applied[0].p_WP == Point2(0, FT(1) / FT(10)));
  CHECK(s.applied[1].at_cg);
  CHECK(s.applied[1].f_W == Vector2(FT(1) / FT(3), 0));
  CHECK(r.warnings.empty());
}

TEST_CASE("read_scene_string: curve signs follow scene.hpp", "[io]") {
  // sign table of scene.hpp / spec: body convex +r, body concave −r; ground convex −r, ground concave +r
  auto read = [](const std::string& body, const std::string& ground) {
    return read_scene_string(one_contact(kPointNormal + R"(, "body": )" + body + R"(, "ground": )" + ground),
                             "t.json")
        .scene.contacts.at(0);
  };
  auto convex = [](const char* r) { return std::string(R"({"shape": "arc", "side": "convex", "radius": )") + r + "}"; };
  auto concave = [](const char* r) { return std::string(R"({"shape": "arc", "side": "concave", "radius": )") + r + "}"; };
  // convex foot r = 0.2 on a convex bump r = 1 (the authors' km = 5, kf = −1)
  auto c1 = read(convex("0.2"), convex("1"));
  CHECK(c1.body.is_arc());
  CHECK(c1.body.rho == FT(1) / FT(5));
  CHECK(c1.ground.rho == FT(-1));
  // disc r = 1 in a bowl R = 3 (statics.md T4: k_m = 1, k_f = 1/3)
  auto c2 = read(convex("1"), concave("3"));
  CHECK(c2.body.rho == FT(1));
  CHECK(c2.ground.rho == FT(3));
  // ring (concave body) r = 2 around a bump r = 1
  auto c3 = read(concave("2"), convex("1"));
  CHECK(c3.body.rho == FT(-2));
  CHECK(c3.ground.rho == FT(-1));
  auto c4 = read(R"({"shape": "line"})", R"({"shape": "corner"})");
  CHECK(c4.body.is_line());
  CHECK(c4.ground.is_corner());
}

TEST_CASE("read_scene_string: kappa_m and kappa_f", "[io]") {
  // the spec: kappa_m = +1/r convex body, kappa_f = −1/r convex ground; so km = 5, kf = −1 is the same
  // contact as body convex r = 1/5 on ground convex r = 1 (second route: the curve objects)
  auto by_kappa = read_scene_string(one_contact(kPointNormal + R"(, "kappa_m": 5, "kappa_f": -1)"), "t.json");
  auto by_curve = read_scene_string(
      one_contact(kPointNormal + R"(, "body": {"shape": "arc", "radius": "1/5", "side": "convex"},
                                  "ground": {"shape": "arc", "radius": 1, "side": "convex"})"),
      "t.json");
  const auto& a = by_kappa.scene.contacts[0];
  const auto& b = by_curve.scene.contacts[0];
  CHECK(a.body.is_arc());
  CHECK(a.body.rho == b.body.rho);
  CHECK(a.ground.is_arc());
  CHECK(a.ground.rho == b.ground.rho);
  // kappa 0 is a straight line: a flat body on a convex bump of radius 3 (kappa_f = -1/3 → rho_f = -3)
  auto c = read_scene_string(one_contact(kPointNormal + R"(, "kappa_m": 0, "kappa_f": "-1/3")"), "t.json")
               .scene.contacts[0];
  CHECK(c.body.is_line());
  CHECK(c.ground.is_arc());
  CHECK(c.ground.rho == FT(-3));
  // kappa on one side, a curve object on the other: a convex foot of radius 2 on flat ground
  auto d = read_scene_string(one_contact(kPointNormal + R"(, "kappa_m": 0.5, "ground": {"shape": "line"})"),
                             "t.json")
               .scene.contacts[0];
  CHECK(d.body.rho == FT(2));
  CHECK(d.ground.is_line());
}

TEST_CASE("read_scene_string: normal_deg gives a rational unit vector and a note", "[io]") {
  SceneReadResult r = read_scene_string(
      R"({"format": "poise-scene/1", "contacts": [
           {"point": [0, 0], "normal_deg": 120, "body": {"shape": "corner"}, "ground": {"shape": "line"}},
           {"id": "toe", "point": [1, 0], "normal_deg": "1e300", "body": {"shape": "corner"}, "ground": {"shape": "line"}},
           {"point": [2, 0], "normal_deg": -240, "body": {"shape": "corner"}, "ground": {"shape": "line"}},
           {"point": [3, 0], "normal_deg": 90, "body": {"shape": "corner"}, "ground": {"shape": "line"}}]})",
      "t.json");
  const auto& cs = r.scene.contacts;
  for (const auto& c : cs) {
    CHECK(c.normal_from_deg);
    CHECK(c.n_W.squared_length() == FT(1));  // exact rational point on the unit circle
  }
  // independent route: long double atan2 of the components against the angle as written
  CHECK(std::fabs(static_cast<double>(angle_of(cs[0].n_W) - 120.0L * kPi / 180.0L)) < 1e-15);
  // 10^300 mod 360 = 280 by hand (10^300 ≡ 0 mod 40 and ≡ 1 mod 9), i.e. −80°; −240° ≡ 120°
  CHECK(std::fabs(static_cast<double>(angle_of(cs[1].n_W) + 80.0L * kPi / 180.0L)) < 1e-15);
  CHECK(cs[2].n_W == cs[0].n_W);
  CHECK(cs[3].n_W == Vector2(0, 1));  // an axis angle is exact
  REQUIRE(r.notes.size() == 4);
  CHECK(r.notes[0] ==
        "t.json: contacts[0].normal_deg: the normal of contact c1 is a rational unit vector within 1e-15 rad of "
        "120 degrees");
  CHECK(r.notes[1] ==
        "t.json: contacts[1].normal_deg: the normal of contact toe is a rational unit vector within 1e-15 rad of "
        "1e300 degrees");
  CHECK(r.warnings.empty());
}

TEST_CASE("read_scene_string: algebraic contact points are exact (p_root), with a rational stand-in and a note", "[io]") {
  using poise::geom::Root;
  using poise::geom::sqrt_root;
  SceneReadResult r = read_scene_string(
      R"J({"format": "poise-scene/1", "contacts": [
           {"point": ["1/2 + 1/5*sqrt(5)", "3"], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}},
           {"point": ["sqrt(4)", "-sqrt(2) + sqrt(3)"], "normal": [1, 2], "body": {"shape": "corner"}, "ground": {"shape": "line"}},
           {"point": ["sqrt(9/4)", 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}}]})J",
      "t.json");
  const auto& cs = r.scene.contacts;
  REQUIRE(cs[0].p_root);
  CHECK(cs[0].p_root->x == FT(1) / FT(2) + sqrt_root(FT(5)) / FT(5));
  CHECK(cs[0].p_root->y == FT(3));
  REQUIRE(cs[1].p_root);
  CHECK(cs[1].p_root->x == FT(2));
  CHECK(cs[1].p_root->y == sqrt_root(FT(3)) - sqrt_root(FT(2)));
  // a text with square roots that is rational is an ordinary point
  CHECK_FALSE(cs[2].p_root);
  CHECK(cs[2].p_WC == Point2(FT(3) / FT(2), 0));
  // the rational stand-in within 1e-15 m, against long double values of the closed forms
  const long double x0 = 0.5L + std::sqrt(5.0L) / 5, y1 = std::sqrt(3.0L) - std::sqrt(2.0L);
  CHECK(std::fabs(static_cast<long double>(poise::geom::to_double(cs[0].p_WC.x())) - x0) < 1e-15L);
  CHECK(cs[0].p_WC.y() == FT(3));
  CHECK(std::fabs(static_cast<long double>(poise::geom::to_double(cs[1].p_WC.y())) - y1) < 1e-15L);
  REQUIRE(r.notes.size() == 2);
  CHECK(r.notes[0].rfind("t.json: contacts[0].point: the point of contact c1 is algebraic, [1/2 + 1/5*sqrt(5), 3]", 0) == 0);
  CHECK(r.notes[0].find("within 1e-15 m") != std::string::npos);
  CHECK(r.scene.has_root_points());
  // a centre of curvature is on the normal line through the exact point: C = P + σ n with σ = 1/10
  SceneReadResult c = read_scene_string(
      R"J({"format": "poise-scene/1", "contacts": [{"point": ["sqrt(5)", 0], "normal": [1, 2],
           "body": {"shape": "arc", "centre": ["1/10 + sqrt(5)", "1/5"]}, "ground": {"shape": "line"}}]})J",
      "t.json");
  REQUIRE(c.scene.contacts[0].body.sigma);
  CHECK(*c.scene.contacts[0].body.sigma == FT(1) / FT(10));
  // the same centre through the rational stand-in would be off the line: the check uses the exact point
  check_error(one_contact(R"J("point": ["sqrt(5)", 0], "normal": [1, 2], "body": {"shape": "arc", "centre": ["1/10", "1/5"]}, "ground": {"shape": "line"})J"),
              "contacts[0].body.centre", "a centre of curvature on the contact's normal line, other than the contact point",
              "[1/10, 1/5] (off the normal line: (C - P) x n = -2*sqrt(5), not 0)");
}

TEST_CASE("read_scene_string: algebraic contact normals are exact (n_root), of rational n.n, with a note", "[io]") {
  using poise::geom::Root;
  using poise::geom::sqrt_root;
  // u = (√6/3, √3/3) = (√(2/3), √(1/3)): u·u = 6/9 + 3/9 = 1; (√2, √2): n·n = 4 (|n| = 2, a radius r gives
  // σ = r/2); (1, √2): n·n = 3 (σ = r/√3 = (r/3)·√3); [sqrt(4), 0] is the rational (2, 0)
  SceneReadResult r = read_scene_string(
      R"J({"format": "poise-scene/1", "contacts": [
           {"point": [0, 0], "normal": ["1/3*sqrt(6)", "1/3*sqrt(3)"], "body": {"shape": "corner"}, "ground": {"shape": "line"}},
           {"point": [1, 0], "normal": ["sqrt(2)", "sqrt(2)"], "body": {"shape": "arc", "radius": 0.2, "side": "convex"}, "ground": {"shape": "line"}},
           {"point": [2, 0], "normal": [1, "sqrt(2)"], "body": {"shape": "arc", "radius": 0.2, "side": "convex"}, "kappa_f": -1},
           {"point": [3, 0], "normal": ["sqrt(4)", 0], "body": {"shape": "corner"}, "ground": {"shape": "line"}},
           {"point": ["sqrt(2)", 0], "normal": ["1/3*sqrt(6)", "1/3*sqrt(3)"],
            "body": {"shape": "arc", "centre": ["sqrt(2) + 1/6*sqrt(6)", "1/6*sqrt(3)"]}, "ground": {"shape": "line"}}]})J",
      "t.json");
  const auto& cs = r.scene.contacts;
  REQUIRE(cs.size() == 5);
  REQUIRE(cs[0].n_root);
  CHECK(cs[0].n_root->x == sqrt_root(FT(6)) / FT(3));
  CHECK(cs[0].n_root->y == sqrt_root(FT(3)) / FT(3));
  CHECK(cs[0].normal_squared_length() == FT(1));
  CHECK_FALSE(cs[0].p_root);
  // the rational stand-in: a unit vector within 1e-15 rad, against the angle atan(1/√2) in long double
  CHECK(cs[0].n_W.squared_length() == FT(1));
  CHECK(std::fabs(std::atan2(static_cast<long double>(poise::geom::to_double(cs[0].n_W.y())),
                             static_cast<long double>(poise::geom::to_double(cs[0].n_W.x()))) -
                  std::atan(1 / std::sqrt(2.0L))) < 1e-15L);
  // radius and kappa arcs on an algebraic normal are in centre form along it: σ = ρ/|n|
  REQUIRE(cs[1].n_root);
  CHECK(cs[1].normal_squared_length() == FT(4));
  CHECK(cs[1].n_W.squared_length() == FT(4));  // the stand-in has the length 2 too
  REQUIRE(cs[1].body.sigma);
  CHECK(*cs[1].body.sigma == FT(1) / FT(10));
  CHECK(cs[1].body.rho == FT(1) / FT(5));
  REQUIRE(cs[2].body.sigma_root);
  CHECK(*cs[2].body.sigma_root == sqrt_root(FT(3)) / FT(15));
  REQUIRE(cs[2].ground.sigma_root);
  CHECK(*cs[2].ground.sigma_root == -sqrt_root(FT(3)) / FT(3));  // k = −1: ρ = −1, σ = −1/√3
  CHECK_FALSE(cs[3].n_root);
  CHECK(cs[3].n_W == Vector2(2, 0));
  // a centre on the exact normal line through the exact point: C − P = (1/2) u, so σ = 1/2
  REQUIRE(cs[4].n_root);
  REQUIRE(cs[4].p_root);
  REQUIRE(cs[4].body.sigma);
  CHECK(*cs[4].body.sigma == FT(1) / FT(2));
  CHECK(cs[4].body.rho == FT(1) / FT(2));
  CHECK(r.scene.has_root_normals());
  // one note per algebraic normal, one for the algebraic point
  REQUIRE(r.notes.size() == 5);
  CHECK(r.notes[0].rfind("t.json: contacts[0].normal: the normal of contact c1 is algebraic, [1/3*sqrt(6), "
                         "1/3*sqrt(3)] (n.n = 1): the analysis uses it exactly; drawings use the rational direction",
                         0) == 0);
  CHECK(r.notes[0].find("within 1e-15 rad of it") != std::string::npos);
  CHECK(r.warnings.empty());
}

TEST_CASE("read_scene_string: bad algebraic normals: irrational n.n, zero, malformed", "[io]") {
  auto nl = [](const std::string& n) { return one_contact(R"J("point": [0, 0], "normal": )J" + n + ", " + kCornerOnLine); };
  // (1 + √2)² + 1 = 4 + 2√2: σ = ρ/|n| would need a square root of an irrational number
  check_error(nl(R"J(["1 + sqrt(2)", 1])J"), "contacts[0].normal",
              "a normal whose squared length is rational (e.g. a unit normal, n.n = 1)",
              "[1 + sqrt(2), 1] (n.n = 4 + 2*sqrt(2))");
  check_error(nl(R"J(["sqrt(2) - sqrt(2)", 0])J"), "contacts[0].normal", "a nonzero vector [nx, ny]", "[0, 0]");
  check_error(nl(R"J([0, "sqrt(2"])J"), "contacts[0].normal[1]",
              "an exact number, or an algebraic number \"a + b*sqrt(m)\" (rationals a, b; m > 0)",
              "\"sqrt(2\" (malformed at character 7: expected ')' closing sqrt()");
  // the old messages for rational normals are unchanged
  check_error(nl("[0, 0]"), "contacts[0].normal", "a nonzero vector [nx, ny]", "[0, 0]");
  InputError e = error_of(nl(R"J(["sqrt(2)"])J"));
  CHECK(e.json_path() == "contacts[0].normal");
}

TEST_CASE("read_scene_string: bad algebraic points name the coordinate, as for centres", "[io]") {
  const std::string alg = "an exact number, or an algebraic number \"a + b*sqrt(m)\" (rationals a, b; m > 0)";
  auto pt = [](const std::string& x) {
    return one_contact(R"J("point": [)J" + x + R"J(, 0], "normal": [0, 1], )J" + kCornerOnLine);
  };
  check_error(pt(R"J("1/2 + sqrt(")J"), "contacts[0].point[0]", alg,
              "\"1/2 + sqrt(\" (malformed at character 12: expected a radicand (a number > 0) after 'sqrt(')");
  check_error(pt(R"J("sqrt(-5)")J"), "contacts[0].point[0]", alg,
              "\"sqrt(-5)\" (a radicand m > 0, found the negative radicand -5)");
  check_error(pt(R"J("sqrt(2) sqrt(3)")J"), "contacts[0].point[0]", alg,
              "\"sqrt(2) sqrt(3)\" (malformed at character 9: expected '+', '-' or the end)");
  std::string many = "sqrt(2)";
  for (int i = 0; i < 64; ++i) {
    many += " + 1";
  }
  InputError e = error_of(pt("\"" + many + "\""));
  CHECK(e.json_path() == "contacts[0].point[0]");
  CHECK(e.found().find("(at most 64 terms)") != std::string::npos);
  std::string longer = "sqrt(2)" + std::string(5000, ' ');
  InputError l = error_of(pt("\"" + longer + "\""));
  CHECK(l.json_path() == "contacts[0].point[0]");
  CHECK(l.found().find("(at most 4096 characters, found 5007)") != std::string::npos);
  // the second coordinate too; and a string without sqrt is a number as before
  check_error(one_contact(R"J("point": [0, "sqrt(2"], "normal": [0, 1], )J" + kCornerOnLine), "contacts[0].point[1]",
              alg, "\"sqrt(2\" (malformed at character 7: expected ')' closing sqrt()");
}

TEST_CASE("read_scene_string: unknown fields are warnings and never errors", "[io]") {
  SceneReadResult r = read_scene_string(
      R"({"format": "poise-scene/1", "comment": "hi", "my key": 1, "contacts": [
           {"point": [0, 0], "normal": [0, 1], "colour": "red",
            "body": {"shape": "corner", "sharp": true}, "ground": {"shape": "line", "radius": 2}}],
          "applied": [{"force": [1, 0], "at": "cg", "label": 1}]})",
      "t.json");
  REQUIRE(r.warnings.size() == 6);
  CHECK(r.warnings[0] == "t.json: comment: unknown field 'comment' (ignored)");
  CHECK(r.warnings[1] == "t.json: [\"my key\"]: unknown field '\"my key\"' (ignored)");
  CHECK(r.warnings[2] == "t.json: contacts[0].colour: unknown field 'colour' (ignored)");
  CHECK(r.warnings[3] == "t.json: contacts[0].body.sharp: unknown field 'sharp' (ignored)");
  CHECK(r.warnings[4] == "t.json: contacts[0].ground.radius: field 'radius' is ignored for shape \"line\"");
  CHECK(r.warnings[5] == "t.json: applied[0].label: unknown field 'label' (ignored)");
  CHECK(r.scene.contacts.at(0).ground.is_line());
}

TEST_CASE("read_scene_string: bad documents name file and path and what was expected and found", "[io]") {
  const std::string num = "a number or a rational string \"a/b\"";
  const std::string valid_json = "valid JSON";
  SECTION("not JSON") {
    InputError e = error_of("{\"format\": \"poise-scene/1\",\n \"contacts\": [}");
    CHECK(e.file() == "t.json");
    CHECK(e.json_path() == "");
    CHECK(e.expected() == valid_json);
    // the '}' is byte 42 (0-based; line 1 is 27 bytes with its newline), i.e. line 2, column 15; counted by hand
    CHECK(e.found() ==
          "invalid JSON at line 2, column 15 (byte offset 42): syntax error while parsing value - unexpected '}'; "
          "expected '[', '{', or a literal");
    CHECK(error_of("").found().rfind("invalid JSON at line 1, column 1 (byte offset 0): ", 0) == 0);
    CHECK(error_of("{}\n\n x").found().rfind("invalid JSON at line 3, column 2 (byte offset 5): ", 0) == 0);
    CHECK(error_of("{} x").expected() == valid_json);                  // trailing garbage
    CHECK(error_of("{\"a\": 1e400}").json_path() == "format");  // beyond the double range, still a number
    CHECK(error_of("{\"a\": \"\xff\"}").expected() == valid_json);     // not UTF-8
    CHECK(error_of("{\"a\": 1, // c\n}").expected() == valid_json);    // no comments
  }
  SECTION("top level and format") {
    check_error("[1, 2]", "", "a JSON object (a poise-scene/1 document)", "an array");
    check_error(R"({"contacts": []})", "format", "\"poise-scene/1\"", "missing");
    check_error(R"({"format": "poise-scene/2", "contacts": []})", "format", "\"poise-scene/1\"",
                "\"poise-scene/2\"");
    check_error(R"({"format": 1, "contacts": []})", "format", "\"poise-scene/1\"", "1");
    check_error(R"({"format": "poise-scene/1"})", "contacts", "an array of contacts (may be empty)", "missing");
    check_error(R"({"format": "poise-scene/1", "contacts": {}})", "contacts", "an array of contacts (may be empty)",
                "an object");
    check_error(R"({"format": "poise-scene/1", "name": 3, "contacts": []})", "name", "a string", "3");
    check_error(R"({"format": "poise-scene/1", "contacts": [], "applied": null})", "applied",
                "an array of applied forces", "null");
  }
  SECTION("duplicate keys and deep nesting") {
    check_error(R"({"format": "poise-scene/1", "contacts": [{"point": [0, 0], "point": [1, 1]}]})",
                "contacts[0].point", "each key at most once in an object", "a second \"point\"");
    check_error(R"({"format": "poise-scene/1", "format": "poise-scene/1", "contacts": []})", "format",
                "each key at most once in an object", "a second \"format\"");
    std::string deep = R"({"format": "poise-scene/1", "contacts": [], "x": )" + std::string(100, '[') +
                       std::string(100, ']') + "}";
    // the root object is container 1 and x container 2: the 65th, refused, is x followed by 63 indices
    std::string path = "x";
    for (int i = 0; i < 63; ++i) {
      path += "[0]";
    }
    check_error(deep, path, "arrays/objects nested at most 64 deep", "deeper nesting");
  }
  SECTION("numbers") {
    check_error(one_contact(R"("point": [0, "abc"], "normal": [0, 1], )" + kCornerOnLine), "contacts[0].point[1]",
                num, "\"abc\"");
    check_error(one_contact(R"("point": [[0], 0], "normal": [0, 1], )" + kCornerOnLine), "contacts[0].point[0]",
                num, "an array");
    check_error(one_contact(R"("point": [true, 0], "normal": [0, 1], )" + kCornerOnLine), "contacts[0].point[0]",
                num, "true");
    check_error(one_contact(R"("point": ["1/0", 0], "normal": [0, 1], )" + kCornerOnLine), "contacts[0].point[0]",
                num, "\"1/0\"");
    check_error(one_contact(R"("point": [1e-999, 0], "normal": [0, 1], )" + kCornerOnLine),
                "contacts[0].point[0]", "a number of at most 1000 significant digits and a decimal exponent within +-400", "1e-999");
    check_error(one_contact(R"("point": [0, 0, 0], "normal": [0, 1], )" + kCornerOnLine), "contacts[0].point",
                "[x, y]: an array of 2 numbers", "an array of 3 elements");
    check_error(one_contact(R"("point": {"x": 0}, "normal": [0, 1], )" + kCornerOnLine), "contacts[0].point",
                "[x, y]: an array of 2 numbers", "an object");
    check_error(one_contact(kPointNormal + ", " + kCornerOnLine, R"("cg": [1], )"), "cg",
                "[x, y]: an array of 2 numbers", "an array of 1 element");
    check_error(one_contact(kPointNormal + ", " + kCornerOnLine, R"("cg": [0, "0.5.1"], )"), "cg[1]", num,
                "\"0.5.1\"");
  }
  SECTION("mass, gravity, friction, radius") {
    check_error(one_contact(kPointNormal + ", " + kCornerOnLine, R"("mass": 0, )"), "mass", "a number > 0", "0");
    check_error(one_contact(kPointNormal + ", " + kCornerOnLine, R"("mass": "-1/2", )"), "mass", "a number > 0",
                "\"-1/2\"");
    check_error(one_contact(kPointNormal + ", " + kCornerOnLine, R"("gravity": -9.81, )"), "gravity",
                "a number > 0", "-9.81");
    check_error(R"({"format": "poise-scene/1", "contacts": [
                     {"point": [0, 0], "normal": [0, 1], "friction": 0.4, "body": {"shape": "corner"}, "ground": {"shape": "line"}},
                     {"point": [1, 0], "normal": [0, 1], "friction": -0.2, "body": {"shape": "corner"}, "ground": {"shape": "line"}}]})",
                "contacts[1].friction", "a number >= 0", "-0.2");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "arc", "radius": 0, "side": "convex"},
                                            "ground": {"shape": "line"})"),
                "contacts[0].body.radius", "a number > 0", "0");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "corner"},
                                            "ground": {"shape": "arc", "radius": -1, "side": "convex"})"),
                "contacts[0].ground.radius", "a number > 0", "-1");
  }
  SECTION("normals") {
    check_error(one_contact(R"("point": [0, 0], "normal": [0, 0.0], )" + kCornerOnLine), "contacts[0].normal",
                "a nonzero vector [nx, ny]", "[0, 0.0]");
    check_error(one_contact(R"("point": [0, 0], "normal": [0, 1], "normal_deg": 90, )" + kCornerOnLine),
                "contacts[0].normal_deg", "exactly one of normal and normal_deg", "both");
    check_error(one_contact(R"("point": [0, 0], )" + kCornerOnLine), "contacts[0].normal",
                "[nx, ny]: an array of 2 numbers (or normal_deg)", "missing");
    check_error(one_contact(R"("point": [0, 0], "normal_deg": [90], )" + kCornerOnLine), "contacts[0].normal_deg",
                num, "an array");
    check_error(one_contact(R"("normal": [0, 1], )" + kCornerOnLine), "contacts[0].point",
                "[x, y]: an array of 2 numbers", "missing");
  }
  SECTION("curves") {
    const std::string curve = "a curve {\"shape\": \"corner\" | \"line\" | \"arc\", ...}";
    check_error(one_contact(kPointNormal + R"(, "ground": {"shape": "line"})"), "contacts[0].body",
                curve + " (or kappa_m)", "missing");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "corner"})"), "contacts[0].ground",
                curve + " (or kappa_f)", "missing");
    check_error(one_contact(kPointNormal + R"(, "body": "corner", "ground": {"shape": "line"})"),
                "contacts[0].body", curve, "\"corner\"");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "circle"}, "ground": {"shape": "line"})"),
                "contacts[0].body.shape", "\"corner\", \"line\" or \"arc\"", "\"circle\"");
    check_error(one_contact(kPointNormal + R"(, "body": {}, "ground": {"shape": "line"})"),
                "contacts[0].body.shape", "\"corner\", \"line\" or \"arc\"", "missing");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "arc", "radius": 1}, "ground": {"shape": "line"})"),
                "contacts[0].body.side", "\"convex\" or \"concave\"", "missing");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "arc", "side": "convex"}, "ground": {"shape": "line"})"),
                "contacts[0].body.radius", "a number > 0", "missing");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "arc", "radius": 1, "side": "round"},
                                            "ground": {"shape": "line"})"),
                "contacts[0].body.side", "\"convex\" or \"concave\"", "\"round\"");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "corner"}, "kappa_m": 1, "ground": {"shape": "line"})"),
                "contacts[0].kappa_m", "either body or kappa_m, not both", "both");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "corner"}, "kappa_f": 1)"), "contacts[0].kappa_f",
                "body and ground curves (kappa_m/kappa_f may replace them only when neither side is a corner)",
                "body is a corner");
    check_error(one_contact(kPointNormal + R"(, "kappa_m": "x", "ground": {"shape": "line"})"),
                "contacts[0].kappa_m", num, "\"x\"");
  }
  SECTION("interpenetration, conforming contact, corner on corner") {
    const std::string expected =
        "locally non-penetrating curves: k_m - k_f > 0 with k = 1/rho signed along the normal (a corner on a "
        "line or an arc, or curvatures with k_m > k_f)";
    // body convex r = 0.3 in ground concave r = 0.2: k_m = 10/3, k_f = 5, k_m − k_f = −5/3 (by hand)
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "arc", "radius": 0.3, "side": "convex"},
                                            "ground": {"shape": "arc", "radius": 0.2, "side": "concave"})"),
                "contacts[0]", expected, "interpenetrating curves, k_m = 10/3, k_f = 5 (k_m - k_f = -5/3)");
    // the same through kappa fields
    check_error(one_contact(kPointNormal + R"(, "kappa_m": "10/3", "kappa_f": 5)"), "contacts[0]", expected,
                "interpenetrating curves, k_m = 10/3, k_f = 5 (k_m - k_f = -5/3)");
    // a flat body on a concave bowl of radius 2 dips into it: k_m = 0 < k_f = 1/2
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "line"},
                                            "ground": {"shape": "arc", "radius": 2, "side": "concave"})"),
                "contacts[0]", expected, "interpenetrating curves, k_m = 0, k_f = 1/2 (k_m - k_f = -1/2)");
    // equal arcs: a ball of radius 1/2 in a cup of radius 1/2
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "arc", "radius": 0.5, "side": "convex"},
                                            "ground": {"shape": "arc", "radius": "1/2", "side": "concave"})"),
                "contacts[0]", expected,
                "conforming curves, k_m = 2, k_f = 2 (k_m - k_f = 0: the contact is not a point)");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "line"}, "ground": {"shape": "line"})"),
                "contacts[0]", expected,
                "line on line (flat-on-flat point contact: model a flush edge as two corner contacts at its ends)");
    check_error(one_contact(kPointNormal + R"(, "kappa_m": 0, "kappa_f": 0)"), "contacts[0]", expected,
                "line on line (flat-on-flat point contact: model a flush edge as two corner contacts at its ends)");
    check_error(one_contact(kPointNormal + R"(, "body": {"shape": "corner"}, "ground": {"shape": "corner"})"),
                "contacts[0]", expected, "corner on corner (no contact normal)");
  }
  SECTION("ids") {
    check_error(R"({"format": "poise-scene/1", "contacts": [
                     {"id": "a", "point": [0, 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}},
                     {"id": "a", "point": [1, 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}}]})",
                "contacts[1].id", "an id no other contact has", "\"a\", already the id of contacts[0].id");
    check_error(R"({"format": "poise-scene/1", "contacts": [
                     {"id": "c2", "point": [0, 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}},
                     {"point": [1, 0], "normal": [0, 1], "body": {"shape": "corner"}, "ground": {"shape": "line"}}]})",
                "contacts[1].id", "an id no other contact has",
                "missing (default \"c2\"), already the id of contacts[0].id");
    check_error(one_contact(R"("id": 7, )" + kPointNormal + ", " + kCornerOnLine), "contacts[0].id",
                "a nonempty string", "7");
    check_error(one_contact(R"("id": "", )" + kPointNormal + ", " + kCornerOnLine), "contacts[0].id",
                "a nonempty string", "\"\"");
    check_error(R"({"format": "poise-scene/1", "contacts": [3]})", "contacts[0]",
                "a contact object {\"point\": ..., \"normal\": ..., \"body\": ..., \"ground\": ...}", "3");
  }
  SECTION("applied forces") {
    const std::string base = R"({"format": "poise-scene/1", "contacts": [], "applied": [)";
    check_error(base + R"({"force": [1, 0], "at": "CG"}]})", "applied[0].at", "[x, y] or \"cg\"", "\"CG\"");
    check_error(base + R"({"force": [1, 0]}]})", "applied[0].at", "[x, y] or \"cg\"", "missing");
    check_error(base + R"({"at": "cg"}]})", "applied[0].force", "[fx, fy]: an array of 2 numbers", "missing");
    check_error(base + R"({"force": [1, 0], "at": "cg"}, {"force": [1, 0], "at": [0, null]}]})",
                "applied[1].at[1]", num, "null");
    check_error(base + R"([1, 0]]})", "applied[0]",
                "an applied force {\"force\": [fx, fy], \"at\": [x, y] | \"cg\"}", "an array");
  }
}

TEST_CASE("read_scene_file: unreadable files", "[io]") {
  const std::string missing = "/nonexistent-poise-dir/x.json";
  try {
    read_scene_file(missing);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == missing);
    CHECK(e.json_path() == "");
    CHECK(e.expected() == "a readable scene file");
    CHECK(e.found() == "a file that cannot be opened (No such file or directory)");
  }
  try {
    read_scene_file(POISE_SOURCE_DIR "/examples");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.expected() == "a readable scene file");
    CHECK(e.found() == "a directory");
  }
}

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// what a successful read promises, whatever the input was (spec's validity rules)
bool scene_is_valid(const poise::stability::Scene& s) {
  if (!CGAL::is_positive(s.mass) || !CGAL::is_positive(s.gravity)) {
    return false;
  }
  for (const auto& c : s.contacts) {
    if (c.n_W == Vector2(0, 0) || CGAL::is_negative(c.mu) || c.id.empty()) {
      return false;
    }
    if (c.body.is_corner() && c.ground.is_corner()) {
      return false;
    }
    if (!c.body.is_corner() && !c.ground.is_corner()) {
      FT km = c.body.is_line() ? FT(0) : FT(1) / c.body.rho;
      FT kf = c.ground.is_line() ? FT(0) : FT(1) / c.ground.rho;
      if (!(km > kf)) {
        return false;
      }
    }
  }
  return true;
}

// reads `text`; returns "" when it gave a InputError or a valid scene, else what went wrong
std::string robust_outcome(const std::string& text, int& accepted, int& refused) {
  try {
    SceneReadResult r = read_scene_string(text, "fuzz.json");
    ++accepted;
    return scene_is_valid(r.scene) ? "" : "an invalid scene was accepted";
  } catch (const InputError& e) {
    ++refused;
    return std::string(e.what()).rfind("fuzz.json: ", 0) == 0 ? "" : "a message without the file name";
  } catch (const std::exception& e) {
    return std::string("exception other than InputError: ") + e.what();
  } catch (...) {
    return "a non-std exception";
  }
}

const char* const kExamples[] = {"stairs", "incline", "disc_on_floor"};

}  // namespace

TEST_CASE("read_scene_string: truncated and garbled input never crashes and is never silently accepted", "[io]") {
  std::mt19937 rng(20261212);  // fixed seed: the same inputs every run
  const std::string alphabet = "{}[],:\"\\ 0123456789-+./eEtrufalsn\n\t\xff\xc3";
  std::vector<std::string> problems;
  int accepted = 0, refused = 0;
  auto run = [&](const std::string& text) {
    std::string p = robust_outcome(text, accepted, refused);
    if (!p.empty()) {
      problems.push_back(p + " for input: " + text);
    }
  };
  for (const char* name : kExamples) {
    const std::string full = slurp(std::string(POISE_SOURCE_DIR) + "/examples/" + name + ".json");
    REQUIRE(full.size() > 100);
    // every proper prefix: only the document without its trailing whitespace may read
    for (std::size_t n = 0; n < full.size(); ++n) {
      std::string prefix = full.substr(0, n);
      bool complete = full.find_first_not_of(" \n\r\t", n) == std::string::npos;
      try {
        read_scene_string(prefix, "fuzz.json");
        if (!complete) {
          problems.push_back("a truncated document was accepted: " + prefix);
        }
      } catch (const InputError&) {
        if (complete) {
          problems.push_back("a complete document was refused: " + prefix);
        }
      } catch (...) {
        problems.push_back("exception other than InputError for prefix: " + prefix);
      }
    }
    // single-byte replacements, deletions, insertions
    for (int k = 0; k < 1500; ++k) {
      std::string t = full;
      std::size_t pos = std::uniform_int_distribution<std::size_t>(0, t.size() - 1)(rng);
      char ch = alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
      switch (k % 3) {
        case 0: t[pos] = ch; break;
        case 1: t.erase(pos, 1); break;
        default: t.insert(pos, 1, ch); break;
      }
      run(t);
    }
  }
  // random byte strings
  for (int k = 0; k < 500; ++k) {
    std::size_t len = std::uniform_int_distribution<std::size_t>(0, 200)(rng);
    std::string t;
    for (std::size_t i = 0; i < len; ++i) {
      t += static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    }
    run(t);
  }
  INFO((problems.empty() ? std::string() : problems.front()));
  CHECK(problems.empty());
  // not vacuous: some mutants stay valid (e.g. a digit changed), most are refused
  CHECK(accepted > 0);
  CHECK(refused > accepted);
}

TEST_CASE("read_scene_file: the example scenes read without warnings", "[io]") {
  const std::string dir = std::string(POISE_SOURCE_DIR) + "/examples/";
  SECTION("stairs") {
    SceneReadResult r = read_scene_file(dir + "stairs.json");
    CHECK(r.warnings.empty());
    CHECK(r.notes.empty());
    const auto& s = r.scene;
    CHECK(s.name == "Biped on stairs (thesis Fig. 5.27 data)");
    CHECK(s.mass == FT(1));
    REQUIRE(s.contacts.size() == 2);
    CHECK(s.contacts[0].p_WC == Point2(0, 0));
    CHECK(s.contacts[1].p_WC == Point2(1, 1));
    for (const auto& c : s.contacts) {
      CHECK(c.n_W == Vector2(0, 1));
      CHECK(c.body.is_corner());
      CHECK(c.ground.is_line());
    }
    CHECK(s.contacts[0].mu == FT(2) / FT(5));
    CHECK(s.contacts[1].mu == FT(41) / FT(100));
    REQUIRE(s.applied.size() == 1);
    // F = 0.2 W with W = 1 kg · 9.81 m/s²: the horizontal force is 0.2 · 9.81 = 1.962 N = 981/500
    CHECK(s.applied[0].f_W == Vector2(FT(2) / FT(10) * s.weight(), 0));
    CHECK(s.applied[0].p_WP == Point2(0, FT(1) / FT(10)));
  }
  SECTION("incline") {
    SceneReadResult r = read_scene_file(dir + "incline.json");
    CHECK(r.warnings.empty());
    CHECK(r.notes.size() == 2);
    const auto& s = r.scene;
    REQUIRE(s.contacts.size() == 2);
    const Point2 c1 = s.contacts[0].p_WC, c2 = s.contacts[1].p_WC;
    CHECK(c1 == Point2(0, 0));
    // C2 is exactly on the line through C1 along the rational unit vector of 30°, at x = 1
    CHECK(c2.x() == FT(1));
    CHECK(poise::geom::cross(c2 - c1, poise::geom::unit_vector_from_deg(FT(30))) == FT(0));
    // independent route: its height is tan 30° = 1/√3 to double precision
    CHECK(std::fabs(poise::geom::to_double(c2.y()) - 1.0 / std::sqrt(3.0)) < 1e-15);
    for (const auto& c : s.contacts) {
      CHECK(c.normal_from_deg);
      // normal (−sin 30°, cos 30°): angle 120° within 1e-15 rad (long double atan2)
      CHECK(std::fabs(static_cast<double>(angle_of(c.n_W) - 120.0L * kPi / 180.0L)) < 1e-15);
      CHECK(c.body.is_corner());
      CHECK(c.ground.is_line());
    }
    CHECK(s.contacts[0].mu == FT(3) / FT(5));
    CHECK(s.contacts[1].mu == FT(61) / FT(100));
    REQUIRE(s.applied.size() == 1);
    CHECK(s.applied[0].f_W == Vector2(FT(2) / FT(10) * s.weight(), 0));
    CHECK(s.applied[0].p_WP == Point2(0, FT(1) / FT(10)));
  }
  SECTION("disc on floor") {
    SceneReadResult r = read_scene_file(dir + "disc_on_floor.json");
    CHECK(r.warnings.empty());
    CHECK(r.notes.empty());
    const auto& s = r.scene;
    REQUIRE(s.contacts.size() == 1);
    const auto& c = s.contacts[0];
    CHECK(c.p_WC == Point2(0, 0));
    CHECK(c.n_W == Vector2(0, 1));
    CHECK(c.body.is_arc());
    CHECK(c.body.rho == FT(1));  // convex body of radius 1: centre of curvature C + 1·n = (0, 1)
    CHECK(c.ground.is_line());
    CHECK(c.mu == FT(1) / FT(2));
    REQUIRE(s.p_WG);
    CHECK(*s.p_WG == Point2(0, FT(5) / FT(8)));
    CHECK(s.applied.empty());
  }
}
