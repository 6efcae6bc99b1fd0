#include "poise/io/stance_reader.hpp"

#include <cmath>

#include "poise/core/input_file.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/io/curve_builders.hpp"
#include "poise/io/scene_document.hpp"

namespace poise::io {

namespace {

using Kind = JsonValue::Kind;
using Type = TerrainPieceSpec::Type;
using geom::FT;
using geom::Point2;
using geom::Vector2;

// paths: json_path_member(path, key), json_path_index(path, i)
const auto join = json_path_member;
const auto index = json_path_index;

// an integer that fits a long easily (the builder checks its range)
long integer(const JsonChecker& j, const JsonValue& v, const std::string& path, const std::string& expected) {
  const FT x = j.number(v, path);
  if (!geom::is_integer(x) || CGAL::abs(x) > FT(1000000000)) {
    j.fail(path, expected, describe_json(v));
  }
  return std::lround(geom::to_double(x));
}

std::string text(const JsonChecker& j, const JsonValue& v, const std::string& path, const std::string& expected) {
  if (v.kind != Kind::String || v.text.empty()) {
    j.fail(path, expected, describe_json(v));
  }
  return v.text;
}

// the rational unit vector of an angle in degrees, with the note that says so
Vector2 unit_deg(JsonChecker& j, const FT& deg, const std::string& path, const JsonValue& v, const std::string& what) {
  if (CGAL::abs(deg) > FT(720)) {
    j.fail(path, "an angle within [-630, 630] degrees", describe_json(v));
  }
  j.note(path, what + " is a rational unit vector within 1e-15 rad of " + describe_json(v) + " degrees (" +
                   geom::to_decimal_string(deg) + " from +x)");
  return geom::unit_vector_from_deg(deg);
}

TerrainPieceSpec read_piece(JsonChecker& j, const JsonValue& v, const std::string& path, std::size_t i) {
  const std::string expected_piece =
      "a terrain piece {\"type\": \"flat\" | \"stairs\" | \"incline\" | \"circle\" | \"polynomial\" | "
      "\"spline\" | \"conic\" | \"ellipse\" | \"polyline\", ...}";
  if (v.kind != Kind::Object) {
    j.fail(path, expected_piece, describe_json(v));
  }
  TerrainPieceSpec p;
  if (const JsonValue* id = v.find("id")) {
    p.id = text(j, *id, join(path, "id"), "a nonempty string");
  }
  const std::string shown_id = p.id.empty() ? "t" + std::to_string(i + 1) : p.id;
  const JsonValue& tv = j.require(v, path, "type", "\"flat\", \"stairs\", \"incline\" or \"circle\"");
  const std::string type = tv.kind == Kind::String ? tv.text : "";
  if (type == "flat") {
    j.warn_unknown(v, path, {"id", "type", "height", "from", "to"});
    p.type = Type::Flat;
    p.height = j.opt_number(v, path, "height").value_or(FT(0));
    p.from = j.opt_number(v, path, "from");
    p.to = j.opt_number(v, path, "to");
  } else if (type == "stairs") {
    j.warn_unknown(v, path, {"id", "type", "origin", "rise", "run", "steps"});
    p.type = Type::Stairs;
    p.origin = v.find("origin") ? j.point(*v.find("origin"), join(path, "origin")) : Point2(0, 0);
    p.rise = j.positive(j.require(v, path, "rise", "a number > 0"), join(path, "rise"));
    p.run = j.positive(j.require(v, path, "run", "a number > 0"), join(path, "run"));
    p.steps = integer(j, j.require(v, path, "steps", "an integer >= 1"), join(path, "steps"), "an integer in [1, 1000]");
  } else if (type == "incline") {
    j.warn_unknown(v, path, {"id", "type", "origin", "rise", "run", "slope_deg", "from", "to"});
    p.type = Type::Incline;
    p.origin = v.find("origin") ? j.point(*v.find("origin"), join(path, "origin")) : Point2(0, 0);
    const JsonValue* deg = v.find("slope_deg");
    const bool has_ratio = v.find("rise") || v.find("run");
    if (deg && has_ratio) {
      j.fail(join(path, "slope_deg"), "either slope_deg or rise and run, not both", "both");
    }
    if (deg) {
      FT d = j.number(*deg, join(path, "slope_deg"));
      if (!(d > FT(-90) && d < FT(90))) {
        j.fail(join(path, "slope_deg"), "an angle in (-90, 90) degrees", describe_json(*deg));
      }
      p.direction_W = unit_deg(j, d, join(path, "slope_deg"), *deg, "the slope direction of piece " + shown_id);
      p.direction_from_deg = true;
    } else {
      FT rise = j.number(j.require(v, path, "rise", "a number (or slope_deg)"), join(path, "rise"));
      FT run = j.positive(j.require(v, path, "run", "a number > 0 (or slope_deg)"), join(path, "run"));
      p.direction_W = Vector2(run, rise);
    }
    p.from = j.opt_number(v, path, "from");
    p.to = j.opt_number(v, path, "to");
  } else if (type == "circle") {
    j.warn_unknown(v, path, {"id", "type", "center", "through", "tilt_deg", "radius", "side"});
    p.type = Type::Circle;
    p.radius = j.positive(j.require(v, path, "radius", "a number > 0"), join(path, "radius"));
    const JsonValue& side = j.require(v, path, "side", "\"hill\" or \"valley\"");
    if (side.kind != Kind::String || (side.text != "hill" && side.text != "valley")) {
      j.fail(join(path, "side"), "\"hill\" or \"valley\"", describe_json(side));
    }
    p.hill = side.text == "hill";
    const JsonValue* centre = v.find("center");
    const JsonValue* through = v.find("through");
    if ((centre != nullptr) == (through != nullptr)) {
      j.fail(join(path, "center"), "exactly one of center and through (with tilt_deg)", centre ? "both" : "neither");
    }
    if (centre) {
      p.centre = j.point(*centre, join(path, "center"));
      if (v.find("tilt_deg")) {
        j.fail(join(path, "tilt_deg"), "tilt_deg only together with through", "tilt_deg with center");
      }
    } else {
      const Point2 q = j.point(*through, join(path, "through"));
      const JsonValue& tdv = j.require(v, path, "tilt_deg", "a number (the normal's tilt from vertical at through)");
      const FT tilt = j.number(tdv, join(path, "tilt_deg"));
      const Vector2 n = unit_deg(j, tilt + FT(90), join(path, "tilt_deg"), tdv,
                                 "the normal at the through point of piece " + shown_id);
      // hill: the normal points away from the centre; valley: towards it
      p.centre = p.hill ? q - p.radius * n : q + p.radius * n;
      p.default_normal_W = n;  // feet without tilt_deg stand where the circle was given through
      p.default_normal_from_deg = true;
    }
  } else if (is_curve_piece_type(type)) {
    p.type = Type::Curve;
    p.curve = read_curve_piece(j, v, path, type, shown_id);
  } else {
    j.fail(join(path, "type"), "\"flat\", \"stairs\", \"incline\", \"circle\", \"polynomial\", \"spline\", "
                               "\"conic\", \"ellipse\" or \"polyline\"", describe_json(tv));
  }
  return p;
}

FootSpec read_foot(JsonChecker& j, const JsonValue& v, const std::string& path, std::size_t i) {
  const std::string expected_foot =
      "a foot {\"type\": \"point\" | \"flat\" | \"arc\" | \"ellipse\" | \"polynomial\" | \"spline\", \"on\": ...}";
  if (v.kind != Kind::Object) {
    j.fail(path, expected_foot, describe_json(v));
  }
  j.warn_unknown(v, path, {"id", "type", "on", "friction", "length", "radius", "x", "step", "at", "tilt_deg", "t",
                           "at_deg", "semi_axes", "center", "coefficients", "from", "to", "points", "csv", "ends",
                           "slopes", "sole", "sole_deg", "sole_t", "sole_x", "tangency", "angle_deg", "vertex"});
  FootSpec f;
  if (const JsonValue* id = v.find("id")) {
    f.id = text(j, *id, join(path, "id"), "a nonempty string");
  }
  const std::string shown_id = f.id.empty() ? "f" + std::to_string(i + 1) : f.id;
  const char* foot_types = "\"point\", \"flat\", \"arc\", \"ellipse\", \"polynomial\" or \"spline\"";
  const JsonValue& tv = j.require(v, path, "type", foot_types);
  if (tv.kind != Kind::String ||
      (tv.text != "point" && tv.text != "flat" && tv.text != "arc" && !is_curve_sole_type(tv.text))) {
    j.fail(join(path, "type"), foot_types, describe_json(tv));
  }
  f.type = tv.text == "point" ? FootSpec::Type::Point
           : tv.text == "flat" ? FootSpec::Type::Flat
           : tv.text == "arc"  ? FootSpec::Type::Arc
                               : FootSpec::Type::Sole;
  f.friction = j.opt_number(v, path, "friction").value_or(FT(0));
  if (CGAL::is_negative(f.friction)) {
    j.fail(join(path, "friction"), "a number >= 0", describe_json(*v.find("friction")));
  }
  if (const JsonValue* l = v.find("length")) {
    f.length = f.type == FootSpec::Type::Flat ? j.positive(*l, join(path, "length")) : j.number(*l, join(path, "length"));
  }
  if (const JsonValue* r = v.find("radius")) {
    f.radius = f.type == FootSpec::Type::Arc ? j.positive(*r, join(path, "radius")) : j.number(*r, join(path, "radius"));
  }
  if (f.type == FootSpec::Type::Sole) {
    f.sole = read_curve_sole(j, v, path, tv.text, shown_id);
  }
  if (const JsonValue* on = v.find("on")) {
    if (on->kind == Kind::String) {
      f.on_id = on->text;
    } else {
      f.on_index = integer(j, *on, join(path, "on"), "the id or index of a terrain piece");
    }
  }
  // placement: which fields its piece takes is the builder's business
  f.x = j.opt_number(v, path, "x");
  if (const JsonValue* s = v.find("step")) {
    f.step = integer(j, *s, join(path, "step"), "a tread index (an integer >= 0)");
  }
  f.at = j.opt_number(v, path, "at");
  if (const JsonValue* k = v.find("vertex")) {
    f.vertex = integer(j, *k, join(path, "vertex"), "the index of an interior vertex with a fillet");
  }
  f.t = j.opt_number(v, path, "t");
  if (const JsonValue* tdv = v.find("tilt_deg")) {
    f.normal_W = unit_deg(j, j.number(*tdv, join(path, "tilt_deg")) + FT(90), join(path, "tilt_deg"), *tdv,
                          "the normal of foot " + shown_id);
    f.normal_from_deg = true;
  }
  if (const JsonValue* dv = v.find("at_deg")) {
    FT deg = j.number(*dv, join(path, "at_deg"));
    if (CGAL::abs(deg) > FT(720)) {
      j.fail(join(path, "at_deg"), "an angle within [-720, 720] degrees", describe_json(*dv));
    }
    f.angle = geom::unit_vector_from_deg(deg);
    j.note(join(path, "at_deg"), "the ellipse point (cos, sin) is a rational unit vector within 1e-15 rad of " +
                                     describe_json(*dv) + " degrees");
  }
  return f;
}

}  // namespace


TerrainSpec read_terrain_spec(JsonChecker& j, const JsonValue& terrain) {
  TerrainSpec t;
  if (terrain.kind == Kind::Array) {
    if (terrain.items.empty()) {
      j.fail("terrain", "at least one terrain piece", "an empty array");
    }
    for (std::size_t i = 0; i < terrain.items.size(); ++i) {
      t.pieces.push_back(read_piece(j, terrain.items[i], index("terrain", i), i));
    }
  } else {
    t.pieces.push_back(read_piece(j, terrain, "terrain", 0));
  }
  return t;
}


std::vector<FootSpec> read_feet_spec(JsonChecker& j, const JsonValue& feet) {
  if (feet.kind != Kind::Array || feet.items.empty()) {
    j.fail("feet", "a nonempty array of feet", describe_json(feet));
  }
  std::vector<FootSpec> out;
  for (std::size_t i = 0; i < feet.items.size(); ++i) {
    out.push_back(read_foot(j, feet.items[i], index("feet", i), i));
  }
  return out;
}


BuiltScene build_scene_document(const JsonValue& root, const std::string& source_name) {
  const JsonValue* terrain = root.kind == Kind::Object ? root.find("terrain") : nullptr;
  const JsonValue* feet = root.kind == Kind::Object ? root.find("feet") : nullptr;
  if (!terrain && !feet) {
    return BuiltScene{read_scene_document(root, source_name), {}};
  }
  JsonChecker j(source_name);
  if (!terrain) {
    j.fail("terrain", "a terrain piece or an array of pieces (feet need terrain)", "missing");
  }
  if (!feet) {
    j.fail("feet", "an array of feet (terrain needs feet)", "missing");
  }
  // the core fields first (the given contacts come before the derived ones)
  BuiltScene out{read_scene_document(root, source_name), {}};
  const TerrainSpec t = read_terrain_spec(j, *terrain);
  const std::vector<FootSpec> f = read_feet_spec(j, *feet);
  BuiltStance stance = build_stance(t, f, source_name, out.read.scene.contacts);
  for (stability::Contact& c : stance.contacts) {
    out.read.scene.contacts.push_back(std::move(c));
  }
  out.geometry = std::move(stance.geometry);
  for (std::string& w : j.warnings) {
    out.read.warnings.push_back(std::move(w));
  }
  for (std::vector<std::string>* notes : {&j.notes, &stance.notes}) {
    for (std::string& n : *notes) {
      out.read.notes.push_back(std::move(n));
    }
  }
  return out;
}


BuiltScene read_scene_with_builders_string(const std::string& text, const std::string& source_name) {
  return build_scene_document(parse_json_exact(text, source_name), source_name);
}


BuiltScene read_scene_with_builders_file(const std::string& path) {
  return read_scene_with_builders_string(read_input_file(path, "a readable scene file"), path);
}

}  // namespace poise::io
