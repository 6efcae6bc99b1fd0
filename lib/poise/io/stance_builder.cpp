#include "poise/io/stance_builder.hpp"

#include <cmath>
#include <initializer_list>
#include <set>

#include "poise/core/check.hpp"
#include "poise/core/limits.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/io/curve_builders.hpp"
#include "poise/io/json_exact.hpp"
#include "poise/io/scene_writer.hpp"
#include "poise/stability/kinematic_disturbance.hpp"

namespace poise::io {

namespace {

using geom::FT;
using geom::Point2;
using geom::Vector2;
using stability::Contact;
using stability::Curve;
using Type = TerrainPieceSpec::Type;

std::string join(const std::string& path, const std::string& key) { return json_path_member(path, key); }
std::string index(const std::string& path, std::size_t i) { return json_path_index(path, i); }

// one terrain piece, ready for placing feet
struct Piece {
  const TerrainPieceSpec* spec = nullptr;
  TerrainPiece draw;
  // straight pieces: tangent direction (left to right) and normal (into the body), exact, same length
  Vector2 u_W, n_W;
  // flat/incline: the line y = y0 + (x − x0)·slope through origin = (x0, y0)
  Point2 origin;
  FT slope;
};

std::string piece_type(const TerrainPieceSpec& s) {
  switch (s.type) {
    case Type::Flat: return "flat";
    case Type::Stairs: return "stairs";
    case Type::Incline: return "incline";
    case Type::Circle: return "circle";
    case Type::Curve: return curve_piece_type(s.curve);
  }
  return "";
}

// y of a straight (flat/incline) piece at x
FT line_y(const Piece& p, const FT& x) { return p.origin.y() + (x - p.origin.x()) * p.slope; }

class Builder : public Diagnostics {
 public:
  using Diagnostics::Diagnostics;

  // the body side of an arc sole of radius r on the normal n: exact, σ = r/|n| (in the scene's field of
  // square roots when |n| is irrational, geom::Root)
  Curve arc_sole(const Vector2&, const FT& r, const std::string&, const std::string&) { return Curve::arc(r); }

  Piece piece(const TerrainPieceSpec& s, const std::string& path, std::size_t i) const {
    Piece p;
    p.spec = &s;
    p.draw.id = s.id.empty() ? "t" + std::to_string(i + 1) : s.id;
    p.draw.type = piece_type(s);
    p.u_W = Vector2(1, 0);
    p.n_W = Vector2(0, 1);
    p.origin = s.origin;
    switch (s.type) {
      case Type::Flat:
        p.origin = Point2(0, s.height);
        p.slope = FT(0);
        break;
      case Type::Stairs:
        if (!CGAL::is_positive(s.rise)) fail(join(path, "rise"), "a number > 0", exact_text(s.rise));
        if (!CGAL::is_positive(s.run)) fail(join(path, "run"), "a number > 0", exact_text(s.run));
        if (s.steps < 1 || s.steps > 1000) fail(join(path, "steps"), "an integer in [1, 1000]", std::to_string(s.steps));
        // tread k at height y0 + k·rise over [x0 + k·run, x0 + (k+1)·run]; risers in between
        for (long k = 0; k <= s.steps; ++k) {
          FT y = s.origin.y() + FT(k) * s.rise;
          FT xa = s.origin.x() + FT(k) * s.run;
          if (k > 0) {
            p.draw.points.emplace_back(xa, y - s.rise);
          }
          p.draw.points.emplace_back(xa, y);
          p.draw.points.emplace_back(xa + s.run, y);
        }
        break;
      case Type::Incline:
        if (!CGAL::is_positive(s.direction_W.x())) {
          fail(join(path, "run"), "a number > 0 (an incline rising or falling to the right)",
               exact_text(s.direction_W.x()));
        }
        p.u_W = s.direction_W;
        p.n_W = Vector2(-p.u_W.y(), p.u_W.x());
        p.slope = p.u_W.y() / p.u_W.x();
        break;
      case Type::Circle:
        if (!CGAL::is_positive(s.radius)) fail(join(path, "radius"), "a number > 0", exact_text(s.radius));
        if (s.default_normal_W && s.default_normal_W->squared_length() != FT(1)) {
          fail(join(path, "tilt_deg"), "a rational unit normal", "a vector of squared length " +
                                                                   geom::to_rational_string(s.default_normal_W->squared_length()));
        }
        p.draw.kind = TerrainPiece::Kind::Circle;
        p.draw.radius = s.radius;
        p.draw.hill = s.hill;
        p.draw.centre = s.centre;
        break;
      case Type::Curve:
        draw_curve_piece(s.curve, p.draw);
        break;
    }
    return p;
  }

  // the placement fields a foot has, by their JSON names, that its piece's type does not take
  void forbid(const FootSpec& v, const std::string& path, const std::string& piece, const std::string& where,
              std::initializer_list<const char*> keys) const {
    for (const char* key : keys) {
      std::optional<std::string> shown = placement_field(v, key);
      if (shown) {
        fail(join(path, key), "no " + std::string(key) + " on " + piece + " (see README.md, " + where + ")", *shown);
      }
    }
  }

  void foot(const FootSpec& v, const std::string& path, std::size_t i, const std::vector<Piece>& pieces,
            std::size_t given, BuiltStance& out, std::set<std::string>& ids) {
    FootShape f;
    f.id = v.id.empty() ? "f" + std::to_string(i + 1) : v.id;
    f.kind = v.type == FootSpec::Type::Point ? FootShape::Kind::Point
             : v.type == FootSpec::Type::Flat ? FootShape::Kind::Flat
             : v.type == FootSpec::Type::Arc  ? FootShape::Kind::Arc
                                              : FootShape::Kind::Sole;
    const std::string type_name = foot_type_name(v);
    const FT mu = v.friction;
    if (CGAL::is_negative(mu)) {
      fail(join(path, "friction"), "a number >= 0", exact_text(mu));
    }
    FT length, radius;
    if (f.kind == FootShape::Kind::Flat) {
      if (!v.length) fail(join(path, "length"), "a number > 0 (the sole length [m])", "missing");
      if (!CGAL::is_positive(*v.length)) fail(join(path, "length"), "a number > 0", exact_text(*v.length));
      length = *v.length;
    } else if (v.length) {
      fail(join(path, "length"), "length only for a flat foot", "length on a " + type_name + " foot");
    }
    if (f.kind == FootShape::Kind::Arc) {
      if (!v.radius) fail(join(path, "radius"), "a number > 0 (the sole radius [m])", "missing");
      if (!CGAL::is_positive(*v.radius)) fail(join(path, "radius"), "a number > 0", exact_text(*v.radius));
      radius = f.radius = *v.radius;
    } else if (v.radius) {
      fail(join(path, "radius"), "radius only for an arc foot", "radius on a " + type_name + " foot");
    }
    // which piece
    std::size_t k = 0;
    const std::string on_path = join(path, "on");
    if (v.on_id) {
      bool found = false;
      for (std::size_t j = 0; j < pieces.size(); ++j) {
        if (pieces[j].draw.id == *v.on_id) {
          k = j;
          found = true;
        }
      }
      if (!found) {
        fail(on_path, "the id or index of a terrain piece", quote_json(*v.on_id));
      }
    } else if (v.on_index) {
      if (*v.on_index < 0 || *v.on_index >= static_cast<long>(pieces.size())) {
        fail(on_path, "an integer in [0, " + std::to_string(static_cast<long>(pieces.size()) - 1) + "]",
             std::to_string(*v.on_index));
      }
      k = static_cast<std::size_t>(*v.on_index);
    } else if (pieces.size() != 1) {
      fail(on_path, "the terrain piece the foot stands on (id or index; required with several pieces)",
           "missing");
    }
    const Piece& p = pieces[k];
    const TerrainPieceSpec& s = *p.spec;
    const std::string on_piece = "a " + p.draw.type + " piece";
    // placement point, normal and ground curve
    Curve ground = Curve::line();
    std::optional<geom::RootPoint> p_root;  // the exact placement point when irrational (f.p_W: near it)
    std::optional<geom::RootPoint> n_root;  // the exact normal when irrational (n: its rational stand-in)
    bool from_deg = s.type == Type::Incline && s.direction_from_deg;
    Vector2 n = p.n_W, u = p.u_W;
    if (s.type == Type::Curve) {
      if (f.kind == FootShape::Kind::Flat) {
        fail(join(path, "type"), "a point, arc or curve-sole foot on a curve piece (a flat sole's contacts are its "
                                 "two ends: give them as two point feet)", "\"flat\"");
      }
      GroundPlacement g = place_on_curve(*this, s.curve, v, path);
      f.p_W = g.p_W;
      p_root = g.p_root;
      if (!g.note.empty()) {
        note(join(path, "t"), "foot " + f.id + ": " + g.note);
      }
      n = g.n_W;
      n_root = g.n_root;
      u = Vector2(n.y(), -n.x());
      ground = g.ground;
      from_deg = false;
    } else if (s.type == Type::Flat || s.type == Type::Incline) {
      forbid(v, path, on_piece, "section Scene builders", {"step", "at", "tilt_deg"});
      if (!v.x) fail(join(path, "x"), "a number (the placement abscissa [m])", "missing");
      f.p_W = Point2(*v.x, line_y(p, *v.x));
    } else if (s.type == Type::Stairs) {
      forbid(v, path, on_piece, "section Scene builders", {"x", "tilt_deg"});
      if (!v.step) fail(join(path, "step"), "a tread index", "missing");
      if (*v.step < 0 || *v.step > s.steps) {
        fail(join(path, "step"), "an integer in [0, " + std::to_string(s.steps) + "]", std::to_string(*v.step));
      }
      const long step = *v.step;
      FT at = s.run / FT(2);
      if (v.at) {
        at = *v.at;
        if (CGAL::is_negative(at) || at > s.run) {
          fail(join(path, "at"), "a tread position in [0, run] = [0, " + geom::to_rational_string(s.run) + "]",
               exact_text(at));
        }
      }
      f.p_W = Point2(s.origin.x() + FT(step) * s.run + at, s.origin.y() + FT(step) * s.rise);
      if (f.kind == FootShape::Kind::Flat) {
        FT lo = s.origin.x() + FT(step) * s.run, hi = lo + s.run;
        if (f.p_W.x() - length / FT(2) < lo || f.p_W.x() + length / FT(2) > hi) {
          fail(join(path, "at"), "a flat foot that fits on its tread (both ends within [" +
                                     geom::to_rational_string(lo) + ", " + geom::to_rational_string(hi) + "])",
               "an end off the tread");
        }
      }
    } else {  // circle
      forbid(v, path, on_piece, "section Scene builders", {"x", "step", "at"});
      const std::string tpath = join(path, "tilt_deg");
      if (v.normal_W) {
        if (v.normal_W->squared_length() != FT(1)) {
          fail(tpath, "a rational unit normal", "a vector of squared length " +
                                                   geom::to_rational_string(v.normal_W->squared_length()));
        }
        n = *v.normal_W;
      } else if (s.default_normal_W) {
        n = *s.default_normal_W;
      } else {
        fail(tpath, "the normal's tilt from vertical [deg] (CCW positive)", "missing");
      }
      from_deg = v.normal_W ? v.normal_from_deg : s.default_normal_from_deg;
      u = Vector2(n.y(), -n.x());
      f.p_W = s.hill ? s.centre + s.radius * n : s.centre - s.radius * n;
      ground = Curve::arc(s.hill ? -s.radius : s.radius);
    }
    f.n_W = n;
    // the contacts
    // c: the contact point, rational, or within 1e-15 m of c_root when that is given (irrational)
    auto add = [&](const std::string& id, const Point2& c, const Curve& body,
                   const std::optional<geom::RootPoint>& c_root) {
      if (!ids.insert(id).second) {
        fail(join(path, "id"), "a contact id no other contact has", quote_json(id) + ", already used");
      }
      if (given + out.contacts.size() >= limits::max_contacts) {
        fail(path, "at most " + std::to_string(limits::max_contacts) + " contacts (given plus derived from feet)",
             "more");
      }
      Contact ct;
      ct.id = id;
      ct.p_WC = c;
      ct.p_root = c_root;
      ct.n_W = n;
      ct.n_root = n_root;
      ct.mu = mu;
      ct.body = body;
      ct.ground = ground;
      if (n_root) {  // radius-form arcs (an arc foot) in centre form along the exact normal
        ct.body = centred_on_normal(ct, ct.body);
        ct.ground = centred_on_normal(ct, ct.ground);
      }
      // an algebraic contact must survive writer → reader (long input decimals give long exact coefficients)
      if (ct.p_root || ct.n_root || ct.body.sigma_root || ct.ground.sigma_root) {
        if (std::optional<std::string> why = unwritable_contact(ct)) {
          fail(path, "a foot whose exact contact a scene file can hold (written out: coefficients of at most "
                     "1000 digits, 64 terms, 4096 characters)", *why);
        }
      }
      ct.normal_from_deg = from_deg;
      f.contacts.push_back(given + out.contacts.size());
      out.contacts.push_back(ct);
    };
    // curve sides: the builder checks local non-penetration itself (k_m − k_f > 0 on the centre form)
    auto check_curvature = [&]() {
      if (stability::contact_curvature(out.contacts.back()) != stability::ContactCurvature::Admissible) {
        fail(path, "a foot that touches the terrain without interpenetrating it locally (k_m - k_f > 0)",
             "conforming or interpenetrating curvatures at the contact point");
      }
    };
    if (f.kind == FootShape::Kind::Sole) {
      const GroundPlacement g{f.p_W, p_root, n, n_root, ground, ""};
      add(f.id, f.p_W, place_sole(*this, v, f.id, path, g, f), p_root);
      check_curvature();
    } else if (f.kind == FootShape::Kind::Point) {
      add(f.id, f.p_W, Curve::corner(), p_root);
    } else if (f.kind == FootShape::Kind::Arc && s.type == Type::Curve) {
      // the radius is exact on any |n|: the centre C + (r/|n|) n is rational when |n| is, else in Q(√(n·n)),
      // where the second order is decided exactly (kinematic_disturbance.hpp arc_sigma_root)
      add(f.id, f.p_W, arc_sole(n, radius, path, f.id), p_root);
      FT len;
      if (geom::exact_sqrt(n.squared_length(), len)) {
        f.centre_W = f.p_W + (radius / len) * n;
      }
      check_curvature();
    } else if (f.kind == FootShape::Kind::Arc) {
      if (ground.is_arc() && !s.hill && !(radius < s.radius)) {
        fail(join(path, "radius"), "an arc foot smaller than the valley (radius < " +
                                       geom::to_rational_string(s.radius) + ")",
             exact_text(radius) + (radius == s.radius ? " (conforming)" : " (interpenetrating)"));
      }
      add(f.id, f.p_W, arc_sole(n, radius, path, f.id), p_root);
      FT len;
      if (geom::exact_sqrt(n.squared_length(), len)) {
        f.centre_W = f.p_W + (radius / len) * n;
      }
    } else {  // flat
      if (s.type == Type::Circle) {
        if (!s.hill) {
          fail(join(path, "type"), "a point or arc foot in a valley (a flat sole touches a valley at its two "
                                   "ends: give them as two point feet)", "\"flat\"");
        }
        // a flat sole tangent to a hill: one line-on-arc contact at the placement point
        add(f.id, f.p_W, Curve::line(), p_root);
        f.heel_W = f.p_W - (length / FT(2)) * u;
        f.toe_W = f.p_W + (length / FT(2)) * u;
      } else {
        // the ends P ∓ (L/2)·u/|u|: rational when |u| is, else exact in Q(√(u·u)) (on the ground line exactly,
        // L apart exactly); heel_W/toe_W (drawing) are rational points within 1e-15 m of them
        const geom::Root k = geom::Root(length / FT(2)) / geom::sqrt_root(u.squared_length());
        const geom::RootPoint heel{f.p_W.x() - k * u.x(), f.p_W.y() - k * u.y()};
        const geom::RootPoint toe{f.p_W.x() + k * u.x(), f.p_W.y() + k * u.y()};
        const bool rational = k.is_rational();
        try {
          f.heel_W = geom::curves::rational_near(heel);
          f.toe_W = geom::curves::rational_near(toe);
        } catch (const poise::InvalidArgument& e) {
          fail(join(path, "x"), "a flat foot within double range (its ends are drawn as rational points near them)",
               e.what());
        }
        add(f.id + ".heel", f.heel_W, Curve::corner(), rational ? std::nullopt : std::optional<geom::RootPoint>(heel));
        add(f.id + ".toe", f.toe_W, Curve::corner(), rational ? std::nullopt : std::optional<geom::RootPoint>(toe));
      }
    }
    out.geometry.feet.push_back(f);
  }
};

// extents of flat/incline pieces for drawing: given from/to, else the feet's span plus a margin
void finish_lines(std::vector<Piece>& pieces, const StanceGeometry& g) {
  for (Piece& p : pieces) {
    if (p.spec->type != Type::Flat && p.spec->type != Type::Incline) {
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
    FT a = p.spec->from.value_or(*lo - margin), b = p.spec->to.value_or(*hi + margin);
    p.draw.points = {Point2(a, line_y(p, a)), Point2(b, line_y(p, b))};
  }
}

}  // namespace


std::optional<std::string> placement_field(const FootSpec& v, const std::string& key) {
  auto vec = [](const Vector2& d) {
    return "(" + geom::to_rational_string(d.x()) + ", " + geom::to_rational_string(d.y()) + ")";
  };
  if (key == "x" && v.x) return exact_text(*v.x);
  if (key == "step" && v.step) return std::to_string(*v.step);
  if (key == "at" && v.at) return exact_text(*v.at);
  if (key == "vertex" && v.vertex) return std::to_string(*v.vertex);
  if (key == "t" && v.t) return exact_text(*v.t);
  if (key == "tilt_deg" && v.normal_W) return "the normal " + vec(*v.normal_W);
  if (key == "at_deg" && v.angle) return "the angle (cos, sin) = " + vec(*v.angle);
  return std::nullopt;
}


std::string exact_text(const geom::FT& x) {
  const std::string decimal = geom::to_decimal_string(x);
  const std::optional<FT> back = geom::parse_exact(decimal);
  return back && *back == x ? decimal : geom::to_rational_string(x);
}


std::string foot_type_name(const FootSpec& v) {
  switch (v.type) {
    case FootSpec::Type::Point: return "point";
    case FootSpec::Type::Flat: return "flat";
    case FootSpec::Type::Arc: return "arc";
    case FootSpec::Type::Sole: return curve_sole_type(v.sole);
  }
  return "";
}


BuiltStance build_stance(const TerrainSpec& terrain, const std::vector<FootSpec>& feet, const std::string& source,
                         const std::vector<stability::Contact>& given) {
  Builder b(source);
  const bool several = terrain.pieces.size() != 1;
  if (terrain.pieces.empty()) {
    b.fail("terrain", "at least one terrain piece", "none");
  }
  if (feet.empty()) {
    b.fail("feet", "a nonempty array of feet", "none");
  }
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < terrain.pieces.size(); ++i) {
    pieces.push_back(b.piece(terrain.pieces[i], several ? index("terrain", i) : "terrain", i));
  }
  BuiltStance out;
  std::set<std::string> ids;
  for (const Contact& c : given) {
    ids.insert(c.id);
  }
  for (std::size_t i = 0; i < feet.size(); ++i) {
    b.foot(feet[i], index("feet", i), i, pieces, given.size(), out, ids);
  }
  finish_lines(pieces, out.geometry);
  for (Piece& p : pieces) {
    out.geometry.terrain.push_back(std::move(p.draw));
  }
  out.notes = std::move(b.notes);
  return out;
}

}  // namespace poise::io
