#include "poise/io/stance_builder.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "poise/core/input_file.hpp"
#include "poise/core/limits.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/io/curve_builders.hpp"
#include "poise/io/json_exact.hpp"
#include "poise/io/scene_document.hpp"
#include "poise/stability/kinematic_disturbance.hpp"

namespace poise::io {

namespace {

using geom::FT;
using geom::Point2;
using geom::Vector2;
using stability::Contact;
using stability::Curve;
using Kind = JsonValue::Kind;


std::string join(const std::string& path, const std::string& key) { return json_path_member(path, key); }
std::string index(const std::string& path, std::size_t i) { return json_path_index(path, i); }

// JSON string literal with escapes, in full (a contact id in a message)
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char ch : s) {
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (ch < 0x20) {
          static const char* hex = "0123456789abcdef";
          out += "\\u00";
          out += hex[ch >> 4];
          out += hex[ch & 15];
        } else {
          out += static_cast<char>(ch);
        }
    }
  }
  return out + "\"";
}

// a rational within ~1e-16 (relative) of sqrt(x), x > 0; exact when x is a rational square
FT sqrt_near(const FT& x, bool& exact) {
  FT r;
  if (geom::exact_sqrt(x, r)) {
    exact = true;
    return r;
  }
  exact = false;
  return FT(std::sqrt(geom::to_double(x)));  // FT(double) is exact: the rounding is only in std::sqrt
}

// one straight or circular terrain piece, ready for placing feet
struct Piece {
  TerrainPiece draw;
  // straight pieces: tangent direction (left to right) and normal (into the body), exact, same length
  Vector2 u_W, n_W;
  bool normal_from_deg = false;
  // stairs
  Point2 origin;
  FT rise, run;
  long steps = 0;
  // flat/incline: the line y = y0 + (x − x0)·slope
  FT slope;
  std::optional<FT> from, to;
  // circle given by a point on it: default placement tilt
  std::optional<FT> through_tilt_deg;
  // curve pieces (curve_builders.hpp)
  std::shared_ptr<const CurveTerrain> curve;
};

class Builder : public JsonChecker {
 public:
  using JsonChecker::JsonChecker;

  long integer(const JsonValue& v, const std::string& path, long lo, long hi) const {
    FT x = number(v, path);
    std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!geom::is_integer(x) || x < FT(lo) || x > FT(hi)) {
      fail(path, expected, describe_json(v));
    }
    return std::lround(geom::to_double(x));
  }

  std::string text(const JsonValue& v, const std::string& path, const std::string& expected) const {
    if (v.kind != Kind::String || v.text.empty()) {
      fail(path, expected, describe_json(v));
    }
    return v.text;
  }


  Vector2 unit_deg(const FT& deg, const std::string& path, const JsonValue& v, const std::string& what) {
    if (CGAL::abs(deg) > FT(720)) {
      fail(path, "an angle within [-630, 630] degrees", describe_json(v));
    }
    note(path, what + " is a rational unit vector within 1e-15 rad of " + describe_json(v) + " degrees (" +
                   geom::to_decimal_string(deg) + " from +x)");
    return geom::unit_vector_from_deg(deg);
  }

  // ---- terrain -------------------------------------------------------------------------------------------

  Piece piece(const JsonValue& v, const std::string& path, std::size_t i) {
    const std::string expected_piece =
        "a terrain piece {\"type\": \"flat\" | \"stairs\" | \"incline\" | \"circle\" | \"polynomial\" | "
        "\"spline\" | \"conic\" | \"ellipse\" | \"polyline\", ...}";
    if (v.kind != Kind::Object) {
      fail(path, expected_piece, describe_json(v));
    }
    Piece p;
    p.draw.id = "t" + std::to_string(i + 1);
    if (const JsonValue* id = v.find("id")) {
      p.draw.id = text(*id, join(path, "id"), "a nonempty string");
    }
    const JsonValue& tv = require(v, path, "type", "\"flat\", \"stairs\", \"incline\" or \"circle\"");
    std::string type = tv.kind == Kind::String ? tv.text : "";
    p.draw.type = type;
    p.u_W = Vector2(1, 0);
    p.n_W = Vector2(0, 1);
    if (type == "flat") {
      warn_unknown(v, path, {"id", "type", "height", "from", "to"});
      FT y0 = opt_number(v, path, "height").value_or(FT(0));
      p.origin = Point2(0, y0);
      p.slope = FT(0);
      p.from = opt_number(v, path, "from");
      p.to = opt_number(v, path, "to");
    } else if (type == "stairs") {
      warn_unknown(v, path, {"id", "type", "origin", "rise", "run", "steps"});
      p.origin = v.find("origin") ? point(*v.find("origin"), join(path, "origin")) : Point2(0, 0);
      p.rise = positive(require(v, path, "rise", "a number > 0"), join(path, "rise"));
      p.run = positive(require(v, path, "run", "a number > 0"), join(path, "run"));
      p.steps = integer(require(v, path, "steps", "an integer >= 1"), join(path, "steps"), 1, 1000);
      // tread k at height y0 + k·rise over [x0 + k·run, x0 + (k+1)·run]; risers in between
      for (long k = 0; k <= p.steps; ++k) {
        FT y = p.origin.y() + FT(k) * p.rise;
        FT xa = p.origin.x() + FT(k) * p.run;
        if (k > 0) {
          p.draw.points.emplace_back(xa, y - p.rise);
        }
        p.draw.points.emplace_back(xa, y);
        p.draw.points.emplace_back(xa + p.run, y);
      }
    } else if (type == "incline") {
      warn_unknown(v, path, {"id", "type", "origin", "rise", "run", "slope_deg", "from", "to"});
      p.origin = v.find("origin") ? point(*v.find("origin"), join(path, "origin")) : Point2(0, 0);
      const JsonValue* deg = v.find("slope_deg");
      bool has_ratio = v.find("rise") || v.find("run");
      if (deg && has_ratio) {
        fail(join(path, "slope_deg"), "either slope_deg or rise and run, not both", "both");
      }
      if (deg) {
        FT d = number(*deg, join(path, "slope_deg"));
        if (!(d > FT(-90) && d < FT(90))) {
          fail(join(path, "slope_deg"), "an angle in (-90, 90) degrees", describe_json(*deg));
        }
        p.u_W = unit_deg(d, join(path, "slope_deg"), *deg, "the slope direction of piece " + p.draw.id);
        p.normal_from_deg = true;
      } else {
        FT rise = number(require(v, path, "rise", "a number (or slope_deg)"), join(path, "rise"));
        FT run = positive(require(v, path, "run", "a number > 0 (or slope_deg)"), join(path, "run"));
        p.u_W = Vector2(run, rise);
      }
      p.n_W = Vector2(-p.u_W.y(), p.u_W.x());
      p.slope = p.u_W.y() / p.u_W.x();
      p.from = opt_number(v, path, "from");
      p.to = opt_number(v, path, "to");
    } else if (type == "circle") {
      warn_unknown(v, path, {"id", "type", "center", "through", "tilt_deg", "radius", "side"});
      p.draw.kind = TerrainPiece::Kind::Circle;
      p.draw.radius = positive(require(v, path, "radius", "a number > 0"), join(path, "radius"));
      const JsonValue& side = require(v, path, "side", "\"hill\" or \"valley\"");
      if (side.kind != Kind::String || (side.text != "hill" && side.text != "valley")) {
        fail(join(path, "side"), "\"hill\" or \"valley\"", describe_json(side));
      }
      p.draw.hill = side.text == "hill";
      const JsonValue* centre = v.find("center");
      const JsonValue* through = v.find("through");
      if ((centre != nullptr) == (through != nullptr)) {
        fail(join(path, "center"), "exactly one of center and through (with tilt_deg)",
             centre ? "both" : "neither");
      }
      if (centre) {
        p.draw.centre = point(*centre, join(path, "center"));
        if (v.find("tilt_deg")) {
          fail(join(path, "tilt_deg"), "tilt_deg only together with through", "tilt_deg with center");
        }
      } else {
        Point2 q = point(*through, join(path, "through"));
        const JsonValue& tdv = require(v, path, "tilt_deg", "a number (the normal's tilt from vertical at through)");
        FT tilt = number(tdv, join(path, "tilt_deg"));
        Vector2 n = unit_deg(tilt + FT(90), join(path, "tilt_deg"), tdv,
                             "the normal at the through point of piece " + p.draw.id);
        // hill: the normal points away from the centre; valley: towards it
        p.draw.centre = p.draw.hill ? q - p.draw.radius * n : q + p.draw.radius * n;
        p.through_tilt_deg = tilt;
      }
    } else if (is_curve_piece_type(type)) {
      p.curve = read_curve_piece(*this, v, path, p.draw);
    } else {
      fail(join(path, "type"), "\"flat\", \"stairs\", \"incline\", \"circle\", \"polynomial\", \"spline\", "
                               "\"conic\", \"ellipse\" or \"polyline\"", describe_json(tv));
    }
    return p;
  }

  // ---- feet ----------------------------------------------------------------------------------------------

  // y of a straight (flat/incline) piece at x
  static FT line_y(const Piece& p, const FT& x) { return p.origin.y() + (x - p.origin.x()) * p.slope; }

  void foot(const JsonValue& v, const std::string& path, std::size_t i, std::vector<Piece>& pieces,
            stability::Scene& scene, StanceGeometry& geometry, std::set<std::string>& ids) {
    const std::string expected_foot =
        "a foot {\"type\": \"point\" | \"flat\" | \"arc\" | \"ellipse\" | \"polynomial\" | \"spline\", \"on\": ...}";
    if (v.kind != Kind::Object) {
      fail(path, expected_foot, describe_json(v));
    }
    warn_unknown(v, path, {"id", "type", "on", "friction", "length", "radius", "x", "step", "at", "tilt_deg", "t",
                           "at_deg", "semi_axes", "center", "coefficients", "from", "to", "points", "csv", "ends",
                           "slopes", "sole", "sole_deg", "sole_t", "sole_x", "tangency", "angle_deg", "vertex"});
    FootShape f;
    f.id = "f" + std::to_string(i + 1);
    if (const JsonValue* id = v.find("id")) {
      f.id = text(*id, join(path, "id"), "a nonempty string");
    }
    const char* foot_types = "\"point\", \"flat\", \"arc\", \"ellipse\", \"polynomial\" or \"spline\"";
    const JsonValue& tv = require(v, path, "type", foot_types);
    if (tv.kind != Kind::String ||
        (tv.text != "point" && tv.text != "flat" && tv.text != "arc" && !is_curve_sole_type(tv.text))) {
      fail(join(path, "type"), foot_types, describe_json(tv));
    }
    f.kind = tv.text == "point" ? FootShape::Kind::Point
             : tv.text == "flat" ? FootShape::Kind::Flat
             : tv.text == "arc"  ? FootShape::Kind::Arc
                                 : FootShape::Kind::Sole;
    FT mu = opt_number(v, path, "friction").value_or(FT(0));
    if (CGAL::is_negative(mu)) {
      fail(join(path, "friction"), "a number >= 0", describe_json(*v.find("friction")));
    }
    FT length, radius;
    if (f.kind == FootShape::Kind::Flat) {
      length = positive(require(v, path, "length", "a number > 0 (the sole length [m])"), join(path, "length"));
    } else if (v.find("length")) {
      fail(join(path, "length"), "length only for a flat foot", "length on a " + tv.text + " foot");
    }
    if (f.kind == FootShape::Kind::Arc) {
      radius = positive(require(v, path, "radius", "a number > 0 (the sole radius [m])"), join(path, "radius"));
      f.radius = radius;
    } else if (v.find("radius")) {
      fail(join(path, "radius"), "radius only for an arc foot", "radius on a " + tv.text + " foot");
    }
    // which piece
    std::size_t k = 0;
    std::string on_path = join(path, "on");
    if (const JsonValue* on = v.find("on")) {
      if (on->kind == Kind::String) {
        bool found = false;
        for (std::size_t j = 0; j < pieces.size(); ++j) {
          if (pieces[j].draw.id == on->text) {
            k = j;
            found = true;
          }
        }
        if (!found) {
          fail(on_path, "the id or index of a terrain piece", describe_json(*on));
        }
      } else {
        k = static_cast<std::size_t>(integer(*on, on_path, 0, static_cast<long>(pieces.size()) - 1));
      }
    } else if (pieces.size() != 1) {
      fail(on_path, "the terrain piece the foot stands on (id or index; required with several pieces)",
           "missing");
    }
    const Piece& p = pieces[k];
    const std::string type = p.draw.type;
    auto forbid = [&](std::initializer_list<const char*> keys) {
      for (const char* key : keys) {
        if (v.find(key)) {
          fail(join(path, key), "no " + std::string(key) + " on a " + type + " piece (see README.md, section Scene builders)",
               describe_json(*v.find(key)));
        }
      }
    };
    // placement point, normal and ground curve
    Curve ground = Curve::line();
    bool from_deg = p.normal_from_deg;
    Vector2 n = p.n_W, u = p.u_W;
    if (p.curve) {
      if (f.kind == FootShape::Kind::Flat) {
        fail(join(path, "type"), "a point, arc or curve-sole foot on a curve piece (a flat sole's contacts are its "
                                 "two ends: give them as two point feet)", "\"flat\"");
      }
      GroundPlacement g = place_on_curve(*this, *p.curve, v, path);
      f.p_W = g.p_W;
      n = g.n_W;
      u = Vector2(n.y(), -n.x());
      ground = g.ground;
      from_deg = false;
    } else if (type == "flat" || type == "incline") {
      forbid({"step", "at", "tilt_deg"});
      FT x = number(require(v, path, "x", "a number (the placement abscissa [m])"), join(path, "x"));
      f.p_W = Point2(x, line_y(p, x));
    } else if (type == "stairs") {
      forbid({"x", "tilt_deg"});
      long step = integer(require(v, path, "step", "a tread index"), join(path, "step"), 0, p.steps);
      FT at = p.run / FT(2);
      if (const JsonValue* a = v.find("at")) {
        at = number(*a, join(path, "at"));
        if (CGAL::is_negative(at) || at > p.run) {
          fail(join(path, "at"), "a tread position in [0, run] = [0, " + geom::to_rational_string(p.run) + "]",
               describe_json(*a));
        }
      }
      f.p_W = Point2(p.origin.x() + FT(step) * p.run + at, p.origin.y() + FT(step) * p.rise);
      if (f.kind == FootShape::Kind::Flat) {
        FT lo = p.origin.x() + FT(step) * p.run, hi = lo + p.run;
        if (f.p_W.x() - length / FT(2) < lo || f.p_W.x() + length / FT(2) > hi) {
          fail(join(path, "at"), "a flat foot that fits on its tread (both ends within [" +
                                     geom::to_rational_string(lo) + ", " + geom::to_rational_string(hi) + "])",
               "an end off the tread");
        }
      }
    } else {  // circle
      forbid({"x", "step", "at"});
      std::string tpath = join(path, "tilt_deg");
      if (const JsonValue* tdv = v.find("tilt_deg")) {
        n = unit_deg(number(*tdv, tpath) + FT(90), tpath, *tdv, "the normal of foot " + f.id);
      } else if (p.through_tilt_deg) {
        // the same rational unit vector as the piece's through normal
        n = geom::unit_vector_from_deg(*p.through_tilt_deg + FT(90));
      } else {
        fail(tpath, "the normal's tilt from vertical [deg] (CCW positive)", "missing");
      }
      from_deg = true;
      u = Vector2(n.y(), -n.x());
      f.p_W = p.draw.hill ? p.draw.centre + p.draw.radius * n : p.draw.centre - p.draw.radius * n;
      ground = Curve::arc(p.draw.hill ? -p.draw.radius : p.draw.radius);
    }
    f.n_W = n;
    // the contacts
    auto add = [&](const std::string& id, const Point2& c, const Curve& body) {
      if (!ids.insert(id).second) {
        fail(join(path, "id"), "a contact id no other contact has", json_string(id) + ", already used");
      }
      if (scene.contacts.size() >= limits::max_contacts) {
        fail(path, "at most " + std::to_string(limits::max_contacts) + " contacts (given plus derived from feet)",
             "more");
      }
      Contact ct;
      ct.id = id;
      ct.p_WC = c;
      ct.n_W = n;
      ct.mu = mu;
      ct.body = body;
      ct.ground = ground;
      ct.normal_from_deg = from_deg;
      f.contacts.push_back(scene.contacts.size());
      scene.contacts.push_back(ct);
    };
    // curve sides: the builder checks local non-penetration itself (k_m − k_f > 0 on the centre form)
    auto check_curvature = [&]() {
      const Contact& ct = scene.contacts.back();
      if (stability::contact_curvature(ct) != stability::ContactCurvature::Admissible) {
        fail(path, "a foot that touches the terrain without interpenetrating it locally (k_m - k_f > 0)",
             "conforming or interpenetrating curvatures at the contact point");
      }
    };
    if (f.kind == FootShape::Kind::Sole) {
      add(f.id, f.p_W, place_sole(*this, v, path, GroundPlacement{f.p_W, n, ground}, f));
      check_curvature();
    } else if (f.kind == FootShape::Kind::Point) {
      add(f.id, f.p_W, Curve::corner());
    } else if (f.kind == FootShape::Kind::Arc && p.curve) {
      // centre C + (r/|n|) n: rational when |n| is, else σ rounded (the sole radius then within 1e-15 relative)
      bool exact = false;
      FT len = sqrt_near(n.squared_length(), exact);
      Curve body = Curve::centred(radius / len);
      if (exact) {
        body.rho = radius;
      } else {
        note(join(path, "radius"), "foot " + f.id + ": |n| is irrational, so the arc sole's centre is rounded to a "
                                   "rational on the normal: its radius is within 1e-15 (relative) of " +
                                   geom::to_rational_string(radius));
      }
      add(f.id, f.p_W, body);
      f.centre_W = f.p_W + (radius / len) * n;
      check_curvature();
    } else if (f.kind == FootShape::Kind::Arc) {
      if (ground.is_arc() && !p.draw.hill && !(radius < p.draw.radius)) {
        fail(join(path, "radius"), "an arc foot smaller than the valley (radius < " +
                                       geom::to_rational_string(p.draw.radius) + ")",
             describe_json(*v.find("radius")) + (radius == p.draw.radius ? " (conforming)" : " (interpenetrating)"));
      }
      add(f.id, f.p_W, Curve::arc(radius));
      FT nn = n.squared_length();
      bool exact = false;
      FT len = sqrt_near(nn, exact);
      if (exact) {
        f.centre_W = f.p_W + (radius / len) * n;
      }
    } else {  // flat
      if (type == "circle") {
        if (!p.draw.hill) {
          fail(join(path, "type"), "a point or arc foot in a valley (a flat sole touches a valley at its two "
                                   "ends: give them as two point feet)", "\"flat\"");
        }
        // a flat sole tangent to a hill: one line-on-arc contact at the placement point
        add(f.id, f.p_W, Curve::line());
        f.heel_W = f.p_W - (length / FT(2)) * u;
        f.toe_W = f.p_W + (length / FT(2)) * u;
      } else {
        bool exact = false;
        FT len = sqrt_near(u.squared_length(), exact);
        if (!exact) {
          note(join(path, "length"), "foot " + f.id + ": |slope direction| is irrational, so the sole's ends lie "
                                     "exactly on the ground but the sole length is within 1e-15 m of " +
                                     geom::to_rational_string(length));
        }
        Vector2 half = (length / (FT(2) * len)) * u;
        f.heel_W = f.p_W - half;
        f.toe_W = f.p_W + half;
        add(f.id + ".heel", f.heel_W, Curve::corner());
        add(f.id + ".toe", f.toe_W, Curve::corner());
      }
    }
    geometry.feet.push_back(f);
  }

};

// extents of flat/incline pieces for drawing: given from/to, else the feet's span plus a margin
void finish_lines(std::vector<Piece>& pieces, const StanceGeometry& g) {
  for (Piece& p : pieces) {
    if (p.draw.type != "flat" && p.draw.type != "incline") {
      continue;
    }
    std::optional<FT> lo, hi;
    for (const FootShape& f : g.feet) {
      for (const Point2& q : {f.p_W, f.heel_W, f.toe_W}) {
        if (f.kind != FootShape::Kind::Flat && !(q == f.p_W)) {
          continue;
        }
        lo = lo ? CGAL::min(*lo, q.x()) : q.x();
        hi = hi ? CGAL::max(*hi, q.x()) : q.x();
      }
    }
    if (!lo) {
      lo = p.origin.x() - FT(1);
      hi = p.origin.x() + FT(1);
    }
    FT margin = CGAL::max(FT(1), *hi - *lo);
    FT a = p.from.value_or(*lo - margin), b = p.to.value_or(*hi + margin);
    p.draw.points = {Point2(a, Builder::line_y(p, a)), Point2(b, Builder::line_y(p, b))};
  }
}

}  // namespace


BuiltScene build_scene_document(const JsonValue& root, const std::string& source_name) {
  const JsonValue* terrain = root.kind == Kind::Object ? root.find("terrain") : nullptr;
  const JsonValue* feet = root.kind == Kind::Object ? root.find("feet") : nullptr;
  if (!terrain && !feet) {
    return BuiltScene{read_scene_document(root, source_name), {}};
  }
  Builder b(source_name);
  if (!terrain) {
    b.fail("terrain", "a terrain piece or an array of pieces (feet need terrain)", "missing");
  }
  if (!feet) {
    b.fail("feet", "an array of feet (terrain needs feet)", "missing");
  }
  // the core fields first (the given contacts come before the derived ones)
  BuiltScene out{read_scene_document(root, source_name), {}};
  // terrain: one piece or an array of pieces
  std::vector<Piece> pieces;
  if (terrain->kind == Kind::Array) {
    if (terrain->items.empty()) {
      b.fail("terrain", "at least one terrain piece", "an empty array");
    }
    for (std::size_t i = 0; i < terrain->items.size(); ++i) {
      pieces.push_back(b.piece(terrain->items[i], index("terrain", i), i));
    }
  } else {
    pieces.push_back(b.piece(*terrain, "terrain", 0));
  }
  if (feet->kind != Kind::Array || feet->items.empty()) {
    b.fail("feet", "a nonempty array of feet", describe_json(*feet));
  }
  std::set<std::string> ids;
  for (const Contact& c : out.read.scene.contacts) {
    ids.insert(c.id);
  }
  for (std::size_t i = 0; i < feet->items.size(); ++i) {
    b.foot(feet->items[i], index("feet", i), i, pieces, out.read.scene, out.geometry, ids);
  }
  finish_lines(pieces, out.geometry);
  for (Piece& p : pieces) {
    out.geometry.terrain.push_back(std::move(p.draw));
  }
  for (std::string& w : b.warnings) {
    out.read.warnings.push_back(std::move(w));
  }
  for (std::string& n : b.notes) {
    out.read.notes.push_back(std::move(n));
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
