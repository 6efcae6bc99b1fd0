// The JSON route (io/stance_reader → build_stance) against the C++ API: for every bundled example with
// terrain + feet, this file maps the JSON fields to TerrainSpec/FootSpec by itself (the field table of
// README.md "Scene builders", written again here as the independent route) and calls build_stance; the
// contacts and the geometry must equal the reader's exactly.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "poise/core/input_file.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/io/json_exact.hpp"
#include "poise/io/stance_builder.hpp"

namespace {

using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Vector2;
using poise::io::FootSpec;
using poise::io::JsonValue;
using poise::io::TerrainPieceSpec;
namespace gc = poise::geom::curves;

// ---- the test's own JSON → spec mapping (only the fields the examples use; anything else fails loudly) -----

FT num(const JsonValue& v) {
  const auto x = poise::io::exact_number(v.text);  // a number's literal, or a string "a/b"
  REQUIRE(x);
  return *x;
}
Point2 pt(const JsonValue& v) { return Point2(num(v.items.at(0)), num(v.items.at(1))); }
const JsonValue* get(const JsonValue& o, const char* k) { return o.find(k); }

void only(const JsonValue& o, std::initializer_list<const char*> keys) {
  for (const auto& m : o.members) {
    INFO("field " << m.first);
    CHECK(std::find_if(keys.begin(), keys.end(), [&](const char* k) { return m.first == k; }) != keys.end());
  }
}

// the rational unit vector of an angle in degrees: the documented conversion (geom::unit_vector_from_deg)
Vector2 deg_unit(const FT& deg) { return poise::geom::unit_vector_from_deg(deg); }

gc::CubicSpline spline_of(const JsonValue& v, const std::string& scene_file) {
  std::vector<FT> xs, ys;
  if (const JsonValue* p = get(v, "points")) {
    for (const JsonValue& q : p->items) {
      xs.push_back(num(q.items.at(0)));
      ys.push_back(num(q.items.at(1)));
    }
  } else {
    // x,y rows relative to the scene file; a header row and '#' comments skipped
    const auto path = std::filesystem::path(scene_file).parent_path() / get(v, "csv")->text;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      const auto comma = line.find(',');
      if (line.empty() || line[0] == '#' || comma == std::string::npos) continue;
      auto x = poise::geom::parse_exact(line.substr(0, comma));
      auto y = poise::geom::parse_exact(line.substr(comma + 1));
      if (!x || !y) continue;  // the header
      xs.push_back(*x);
      ys.push_back(*y);
    }
  }
  REQUIRE(get(v, "ends") == nullptr);
  return gc::make_cubic_spline(xs, ys);
}

gc::PolynomialGraph polynomial_of(const JsonValue& v) {
  std::vector<FT> c;
  for (const JsonValue& x : get(v, "coefficients")->items) c.push_back(num(x));
  return gc::make_polynomial_graph(c, num(*get(v, "from")), num(*get(v, "to")));
}

TerrainPieceSpec piece_of(const JsonValue& v, const std::string& file) {
  TerrainPieceSpec p;
  if (const JsonValue* id = get(v, "id")) p.id = id->text;
  const std::string type = get(v, "type")->text;
  if (type == "flat") {
    only(v, {"id", "type", "height", "from", "to"});
    p.type = TerrainPieceSpec::Type::Flat;
    if (get(v, "height")) p.height = num(*get(v, "height"));
    if (get(v, "from")) p.from = num(*get(v, "from"));
    if (get(v, "to")) p.to = num(*get(v, "to"));
  } else if (type == "stairs") {
    only(v, {"id", "type", "origin", "rise", "run", "steps"});
    p.type = TerrainPieceSpec::Type::Stairs;
    if (get(v, "origin")) p.origin = pt(*get(v, "origin"));
    p.rise = num(*get(v, "rise"));
    p.run = num(*get(v, "run"));
    p.steps = static_cast<long>(poise::geom::to_double(num(*get(v, "steps"))));
  } else if (type == "incline") {
    only(v, {"id", "type", "origin", "rise", "run", "slope_deg"});
    p.type = TerrainPieceSpec::Type::Incline;
    if (get(v, "origin")) p.origin = pt(*get(v, "origin"));
    if (const JsonValue* d = get(v, "slope_deg")) {
      p.direction_W = deg_unit(num(*d));
      p.direction_from_deg = true;
    } else {
      p.direction_W = Vector2(num(*get(v, "run")), num(*get(v, "rise")));
    }
  } else if (type == "circle") {
    only(v, {"id", "type", "center", "through", "tilt_deg", "radius", "side"});
    p.type = TerrainPieceSpec::Type::Circle;
    p.radius = num(*get(v, "radius"));
    p.hill = get(v, "side")->text == "hill";
    if (get(v, "center")) {
      p.centre = pt(*get(v, "center"));
    } else {
      // README: centre = P − R n̂ (hill) or P + R n̂ (valley), n̂ at tilt θ from vertical
      const Vector2 n = deg_unit(num(*get(v, "tilt_deg")) + 90);
      const Point2 q = pt(*get(v, "through"));
      p.centre = p.hill ? q - p.radius * n : q + p.radius * n;
      p.default_normal_W = n;
      p.default_normal_from_deg = true;
    }
  } else if (type == "polynomial") {
    only(v, {"id", "type", "coefficients", "from", "to"});
    p.type = TerrainPieceSpec::Type::Curve;
    p.curve.kind = poise::io::CurveTerrain::Kind::Polynomial;
    p.curve.polynomial = polynomial_of(v);
  } else if (type == "spline") {
    only(v, {"id", "type", "points", "csv"});
    p.type = TerrainPieceSpec::Type::Curve;
    p.curve.kind = poise::io::CurveTerrain::Kind::Spline;
    p.curve.spline = spline_of(v, file);
  } else if (type == "polyline") {
    only(v, {"id", "type", "points", "fillets"});
    p.type = TerrainPieceSpec::Type::Curve;
    p.curve.kind = poise::io::CurveTerrain::Kind::Polyline;
    std::vector<Point2> pts;
    for (const JsonValue& q : get(v, "points")->items) pts.push_back(pt(q));
    std::vector<FT> radii(pts.size() - 2, FT(0));
    if (const JsonValue* f = get(v, "fillets")) {
      for (std::size_t i = 0; i < radii.size(); ++i) radii[i] = num(f->items.at(i));
    }
    p.curve.polyline = gc::make_fillet_polyline(pts, radii);
  } else {
    FAIL("the test's mapping lacks terrain type " << type);
  }
  return p;
}

FootSpec foot_of(const JsonValue& v) {
  only(v, {"id", "type", "on", "friction", "length", "radius", "x", "step", "at", "tilt_deg", "semi_axes", "center",
           "sole_t", "tangency", "vertex", "t"});
  FootSpec f;
  if (const JsonValue* id = get(v, "id")) f.id = id->text;
  const std::string type = get(v, "type")->text;
  f.type = type == "point" ? FootSpec::Type::Point
           : type == "flat" ? FootSpec::Type::Flat
           : type == "arc"  ? FootSpec::Type::Arc
                            : FootSpec::Type::Sole;
  if (type == "ellipse") {
    f.sole.kind = poise::io::CurveSole::Kind::Ellipse;
    const Point2 c = get(v, "center") ? pt(*get(v, "center")) : Point2(0, 0);
    f.sole.ellipse = gc::make_ellipse(c, num(get(v, "semi_axes")->items.at(0)), num(get(v, "semi_axes")->items.at(1)));
    if (const JsonValue* t = get(v, "tangency")) f.sole.tangency = t->boolean;
    if (const JsonValue* t = get(v, "sole_t")) f.sole.point_t = num(*t);
  } else {
    REQUIRE((type == "point" || type == "flat" || type == "arc"));
  }
  if (const JsonValue* x = get(v, "friction")) f.friction = num(*x);
  if (const JsonValue* x = get(v, "length")) f.length = num(*x);
  if (const JsonValue* x = get(v, "radius")) f.radius = num(*x);
  if (const JsonValue* on = get(v, "on")) {
    if (on->kind == JsonValue::Kind::String) {
      f.on_id = on->text;
    } else {
      f.on_index = static_cast<long>(poise::geom::to_double(num(*on)));
    }
  }
  if (const JsonValue* x = get(v, "x")) f.x = num(*x);
  if (const JsonValue* x = get(v, "step")) f.step = static_cast<long>(poise::geom::to_double(num(*x)));
  if (const JsonValue* x = get(v, "at")) f.at = num(*x);
  if (const JsonValue* x = get(v, "vertex")) f.vertex = static_cast<long>(poise::geom::to_double(num(*x)));
  if (const JsonValue* x = get(v, "t")) f.t = num(*x);
  if (const JsonValue* x = get(v, "tilt_deg")) {
    f.normal_W = deg_unit(num(*x) + 90);
    f.normal_from_deg = true;
  }
  return f;
}

void same_curve(const poise::stability::Curve& a, const poise::stability::Curve& b) {
  CHECK(a.shape == b.shape);
  CHECK(a.rho == b.rho);
  CHECK(a.sigma.has_value() == b.sigma.has_value());
  if (a.sigma && b.sigma) CHECK(*a.sigma == *b.sigma);
}

}  // namespace


TEST_CASE("stance_reader: every bundled example builds the same through the C++ API", "[io]") {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(POISE_SOURCE_DIR) + "/examples")) {
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  int compared = 0;
  for (const std::string& file : files) {
    const JsonValue doc = poise::io::parse_json_exact(poise::read_input_file(file, "a file"), file);
    if (doc.kind != JsonValue::Kind::Object || !doc.find("terrain")) continue;
    INFO(file);
    ++compared;
    const poise::io::BuiltScene json = poise::io::read_scene_with_builders_file(file);

    poise::io::TerrainSpec terrain;
    const JsonValue& t = *doc.find("terrain");
    if (t.kind == JsonValue::Kind::Array) {
      for (const JsonValue& p : t.items) terrain.pieces.push_back(piece_of(p, file));
    } else {
      terrain.pieces.push_back(piece_of(t, file));
    }
    std::vector<FootSpec> feet;
    for (const JsonValue& f : doc.find("feet")->items) feet.push_back(foot_of(f));
    const std::size_t n_given = doc.find("contacts") ? doc.find("contacts")->items.size() : 0;
    const auto& all = json.read.scene.contacts;
    REQUIRE(all.size() >= n_given);
    const std::vector<poise::stability::Contact> given(all.begin(), all.begin() + static_cast<long>(n_given));
    const poise::io::BuiltStance api = poise::io::build_stance(terrain, feet, file, given);

    REQUIRE(api.contacts.size() + n_given == all.size());
    for (std::size_t i = 0; i < api.contacts.size(); ++i) {
      const auto &a = api.contacts[i], &b = all[n_given + i];
      INFO("contact " << b.id);
      CHECK(a.id == b.id);
      CHECK(a.p_WC == b.p_WC);
      CHECK(a.n_W == b.n_W);
      CHECK(a.mu == b.mu);
      CHECK(a.normal_from_deg == b.normal_from_deg);
      same_curve(a.body, b.body);
      same_curve(a.ground, b.ground);
    }
    const auto &ga = api.geometry, &gb = json.geometry;
    REQUIRE(ga.terrain.size() == gb.terrain.size());
    for (std::size_t i = 0; i < ga.terrain.size(); ++i) {
      const auto &a = ga.terrain[i], &b = gb.terrain[i];
      CHECK(a.kind == b.kind);
      CHECK(a.id == b.id);
      CHECK(a.type == b.type);
      CHECK(a.points == b.points);
      CHECK(a.centre == b.centre);
      CHECK(a.radius == b.radius);
      CHECK(a.hill == b.hill);
    }
    REQUIRE(ga.feet.size() == gb.feet.size());
    for (std::size_t i = 0; i < ga.feet.size(); ++i) {
      const auto &a = ga.feet[i], &b = gb.feet[i];
      CHECK(a.kind == b.kind);
      CHECK(a.id == b.id);
      CHECK(a.p_W == b.p_W);
      CHECK(a.n_W == b.n_W);
      CHECK(a.heel_W == b.heel_W);
      CHECK(a.toe_W == b.toe_W);
      CHECK(a.radius == b.radius);
      CHECK(a.centre_W == b.centre_W);
      CHECK(a.contacts == b.contacts);
      CHECK(a.outline_W == b.outline_W);  // doubles from the same exact pose: equal to the bit
      CHECK(a.outline_closed == b.outline_closed);
    }
    // the builder's notes are among the reader's (which adds those of its degree conversions)
    for (const std::string& n : api.notes) {
      CHECK(std::find(json.read.notes.begin(), json.read.notes.end(), n) != json.read.notes.end());
    }
  }
  CHECK(compared >= 18);  // the examples with terrain + feet when this test was written
}
