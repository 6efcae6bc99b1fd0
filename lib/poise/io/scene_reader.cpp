#include "poise/io/scene_reader.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>


#include "poise/core/check.hpp"
#include "poise/core/input_file.hpp"
#include "poise/core/limits.hpp"
#include "poise/geom/algebraic_parse.hpp"
#include "poise/geom/curves/jet.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/io/curve_builders.hpp"
#include "poise/io/json_exact.hpp"
#include "poise/io/scene_document.hpp"
#include "poise/io/scene_writer.hpp"
#include "poise/stability/kinematic_disturbance.hpp"

namespace poise::io {

namespace {

using geom::FT;
using geom::Point2;
using geom::Vector2;
using stability::AppliedForce;
using stability::Contact;
using stability::Curve;
using stability::Scene;
using Kind = JsonValue::Kind;

const char* const kFormatTag = "poise-scene/1";
const char* const kWritableExpected =
    "a contact whose exact numbers a scene file can hold (written out: coefficients of at most 1000 digits, "
    "64 terms, 4096 characters)";

std::string join(const std::string& path, const std::string& key) { return json_path_member(path, key); }
std::string index(const std::string& path, std::size_t i) { return json_path_index(path, i); }

// the state of one read: file name for messages, warnings and notes collected on the way
class Reader : public JsonChecker {
 public:
  using JsonChecker::JsonChecker;

  // one side's curve object; `body`: the m-curve (convex → +r), else the f-curve (convex → −r)
  Curve curve(const JsonValue& v, const std::string& path, bool body, const Contact& c) {
    const std::string expected_curve =
        "a curve {\"shape\": \"corner\" | \"line\" | \"arc\", ...}";
    require_object(v, path, expected_curve);
    // "derived": written by poise contacts for people (the exact irrational centre), ignored here
    warn_unknown(v, path, {"shape", "radius", "side", "centre", "kappa", "derived"});
    const JsonValue& shape = require(v, path, "shape", "\"corner\", \"line\" or \"arc\"");
    std::string spath = join(path, "shape");
    if (shape.kind != Kind::String ||
        (shape.text != "corner" && shape.text != "line" && shape.text != "arc")) {
      fail(spath, "\"corner\", \"line\" or \"arc\"", describe_json(shape));
    }
    if (shape.text != "arc") {
      for (const char* k : {"radius", "side", "centre", "kappa"}) {
        if (v.find(k)) {
          warn(join(path, k), std::string("field '") + k + "' is ignored for shape " + quote_json(shape.text));
        }
      }
      return shape.text == "corner" ? Curve::corner() : Curve::line();
    }
    // generic side description (any curve's osculating circle): its centre of curvature, or a signed curvature
    const JsonValue* centre = v.find("centre");
    const JsonValue* kappa = v.find("kappa");
    const int forms = (centre != nullptr) + (kappa != nullptr) + (v.find("radius") != nullptr);
    if (forms > 1) {
      fail(path, "exactly one of radius (with side), centre and kappa", "several");
    }
    if (centre) {
      return centre_curve(*centre, join(path, "centre"), c);
    }
    if (kappa) {
      if (v.find("side")) {
        warn(join(path, "side"), "field 'side' is ignored with kappa (its sign gives the side)");
      }
      return curve_from_kappa(*kappa, join(path, "kappa"));
    }
    FT r = positive(require(v, path, "radius", "a number > 0"), join(path, "radius"));
    const JsonValue& side = require(v, path, "side", "\"convex\" or \"concave\"");
    if (side.kind != Kind::String || (side.text != "convex" && side.text != "concave")) {
      fail(join(path, "side"), "\"convex\" or \"concave\"", describe_json(side));
    }
    bool convex = side.text == "convex";
    // scene.hpp: body convex → +r, concave → −r; ground convex → −r, concave → +r
    return Curve::arc(convex == body ? r : -r);
  }

  // one coordinate of a centre: an exact number, or an exact algebraic number "a + b*sqrt(m)" (a string in the
  // grammar geom::to_exact_string prints; square roots of any square classes)
  geom::Root coordinate(const JsonValue& v, const std::string& path) const {
    if (v.kind == Kind::String && !exact_number(v.text) && !geom::parse_exact(v.text)) {
      std::string error;
      std::optional<geom::ParsedRoot> r = geom::parse_root(v.text, error);
      if (!r) {
        fail(path, "an exact number, or an algebraic number \"a + b*sqrt(m)\" (rationals a, b; m > 0)",
             describe_json(v) + " (" + error + ")");
      }
      return r->value;
    }
    return geom::Root(number(v, path));
  }

  static bool is_algebraic_text(const JsonValue& x) {
    return x.kind == Kind::String && x.text.find("sqrt") != std::string::npos;
  }

  // a coordinate of a point or normal: a string with "sqrt" is algebraic; any other value is read (and refused)
  // as a number, as before
  geom::Root any_coordinate(const JsonValue& x, const std::string& xpath) const {
    return is_algebraic_text(x) ? coordinate(x, xpath) : geom::Root(number(x, xpath));
  }

  // the contact normal: rational, or with algebraic coordinates of rational squared length (then
  // Contact::n_root, and n_W the rational direction within 1e-15 rad of it for drawing and double modules, a
  // note says so); an algebraic text that is rational gives an ordinary normal
  void contact_normal(const JsonValue& v, const std::string& path, Contact& c) {
    const bool algebraic = v.kind == Kind::Array && v.items.size() == 2 &&
                           (is_algebraic_text(v.items[0]) || is_algebraic_text(v.items[1]));
    if (!algebraic) {
      auto n = pair(v, path, "[nx, ny]");
      if (CGAL::is_zero(n.first) && CGAL::is_zero(n.second)) {
        fail(path, "a nonzero vector [nx, ny]",
             "[" + describe_json(v.items[0]) + ", " + describe_json(v.items[1]) + "]");
      }
      c.n_W = Vector2(n.first, n.second);
      return;
    }
    const geom::RootPoint n{any_coordinate(v.items[0], index(path, 0)), any_coordinate(v.items[1], index(path, 1))};
    const std::string shown = "[" + geom::to_exact_string(n.x) + ", " + geom::to_exact_string(n.y) + "]";
    if (CGAL::is_zero(n.x) && CGAL::is_zero(n.y)) {
      fail(path, "a nonzero vector [nx, ny]", shown);
    }
    if (n.x.is_rational() && n.y.is_rational()) {
      c.n_W = Vector2(n.x.rational_part(), n.y.rational_part());
      return;
    }
    geom::Root q;
    try {  // a product of coordinates with many square classes may exceed the exact type's term limit
      q = n.x * n.x + n.y * n.y;
    } catch (const poise::InvalidArgument& e) {
      fail(path, "a normal whose exact squared length stays within " + std::to_string(limits::max_algebraic_terms) +
                     " terms", e.what());
    }
    // σ = ρ/|n| of the contact's curves stays in a multi-quadratic field only when n·n is rational
    if (!q.is_rational()) {
      fail(path, "a normal whose squared length is rational (e.g. a unit normal, n.n = 1)",
           shown + " (n.n = " + geom::to_exact_string(q) + ")");
    }
    try {
      c.n_W = geom::curves::rational_direction_near(n);
    } catch (const poise::InvalidArgument& e) {
      fail(path, "an algebraic normal within double range and the exact type's term limit (the rational direction "
                 "drawn beside it)", e.what());
    }
    c.n_root = n;
    note(path, "the normal of contact " + c.id + " is algebraic, " + shown + " (n.n = " +
                   geom::to_rational_string(q.rational_part()) + "): the analysis uses it exactly; drawings use the "
                   "rational direction [" + geom::to_decimal_string(c.n_W.x()) + ", " +
                   geom::to_decimal_string(c.n_W.y()) + "] within 1e-15 rad of it");
  }

  // the contact point: rational, or with algebraic coordinates (then Contact::p_root, and p_WC a rational point
  // within 1e-15 m of it for drawing and double modules, a note says so)
  void contact_point(const JsonValue& v, const std::string& path, Contact& c) {
    if (v.kind != Kind::Array || v.items.size() != 2) {
      c.p_WC = point(v, path);  // fails with the messages of every [x, y]
    }
    const geom::RootPoint p{any_coordinate(v.items[0], index(path, 0)), any_coordinate(v.items[1], index(path, 1))};
    if (p.x.is_rational() && p.y.is_rational()) {
      c.p_WC = Point2(p.x.rational_part(), p.y.rational_part());
      return;
    }
    try {
      c.p_WC = geom::curves::rational_near(p);
    } catch (const poise::InvalidArgument& e) {
      fail(path, "an algebraic point within double range (the rational point drawn beside it)", e.what());
    }
    c.p_root = p;
    note(path, "the point of contact " + c.id + " is algebraic, [" + geom::to_exact_string(p.x) + ", " +
                   geom::to_exact_string(p.y) + "]: the analysis uses it exactly; drawings use the rational point [" +
                   geom::to_decimal_string(c.p_WC.x()) + ", " + geom::to_decimal_string(c.p_WC.y()) +
                   "] within 1e-15 m of it");
  }

  // the centre form: the centre of curvature C, on the normal line, gives σ = (C − P)·n/(n·n), exactly (in
  // a multi-quadratic field when C is written with square roots)
  Curve centre_curve(const JsonValue& v, const std::string& path, const Contact& c) const {
    if (v.kind != Kind::Array || v.items.size() != 2) {
      fail(path, "[x, y]: an array of 2 numbers (exact, or \"a + b*sqrt(m)\")",
           v.kind == Kind::Array ? "an array of " + std::to_string(v.items.size()) + " elements" : describe_json(v));
    }
    const geom::Root x = coordinate(v.items[0], index(path, 0));
    const geom::Root y = coordinate(v.items[1], index(path, 1));
    const std::string shown = "[" + geom::to_exact_string(x) + ", " + geom::to_exact_string(y) + "]";
    const geom::RootPoint p = c.point_root();  // the exact contact point (algebraic or rational)
    const geom::RootPoint n = c.normal_root();  // the exact normal (algebraic or rational)
    const FT q = c.normal_squared_length();
    const geom::Root dx = x - p.x, dy = y - p.y;
    const bool at_point = CGAL::is_zero(dx) && CGAL::is_zero(dy);
    geom::Root off, sigma;
    try {  // products of an algebraic centre, point and normal may exceed the exact type's term limit
      off = dx * n.y - dy * n.x;  // (C − P) × n
      sigma = (dx * n.x + dy * n.y) / q;
      if (c.n_root) {  // σ·n + P: what the writer prints, built once here
        (void)(sigma * n.x + p.x);
        (void)(sigma * n.y + p.y);
      }
    } catch (const poise::InvalidArgument& e) {
      fail(path, "a centre whose exact values stay within " + std::to_string(limits::max_algebraic_terms) +
                     " terms (square roots of at most about 10 square classes with the point and normal)", e.what());
    }
    if (at_point || !CGAL::is_zero(off)) {
      fail(path, "a centre of curvature on the contact's normal line, other than the contact point",
           shown + (at_point ? " (the contact point)"
                             : " (off the normal line: (C - P) x n = " + geom::to_exact_string(off) + ", not 0)"));
    }
    Curve cv = Curve::centred(sigma);
    FT len;
    if (cv.sigma && geom::exact_sqrt(q, len)) {
      cv.rho = *cv.sigma * len;
    }
    return cv;
  }

  // a signed curvature k along n (kappa_m/kappa_f): 0 is a line, else an arc with rho = 1/k
  Curve curve_from_kappa(const JsonValue& v, const std::string& path) const {
    FT k = number(v, path);
    return CGAL::is_zero(k) ? Curve::line() : Curve::arc(FT(1) / k);
  }

  Contact contact(const JsonValue& v, const std::string& path, std::size_t i,
                  std::map<std::string, std::string>& id_paths) {
    require_object(v, path, "a contact object {\"point\": ..., \"normal\": ..., \"body\": ..., \"ground\": ...}");
    warn_unknown(v, path,
                 {"id", "point", "normal", "normal_deg", "friction", "body", "ground", "kappa_m", "kappa_f", "derived"});
    Contact c;
    // id
    std::string id_path = join(path, "id");
    if (const JsonValue* id = v.find("id")) {
      if (id->kind != Kind::String || id->text.empty()) {
        fail(id_path, "a nonempty string", describe_json(*id));
      }
      c.id = id->text;
    } else {
      c.id = "c" + std::to_string(i + 1);
    }
    auto [it, fresh] = id_paths.emplace(c.id, id_path);
    if (!fresh) {
      std::string what = v.find("id") ? quote_json(c.id) : "missing (default " + quote_json(c.id) + ")";
      fail(id_path, "an id no other contact has", what + ", already the id of " + it->second);
    }
    // point: exact numbers, or algebraic numbers "a + b*sqrt(m)" (the extension sigma4 made for centres)
    contact_point(require(v, path, "point", "[x, y]: an array of 2 numbers"), join(path, "point"), c);
    // normal: exactly one of normal / normal_deg
    const JsonValue* normal = v.find("normal");
    const JsonValue* normal_deg = v.find("normal_deg");
    if (normal && normal_deg) {
      fail(join(path, "normal_deg"), "exactly one of normal and normal_deg", "both");
    }
    if (!normal && !normal_deg) {
      fail(join(path, "normal"), "[nx, ny]: an array of 2 numbers (or normal_deg)", "missing");
    }
    if (normal) {
      // exact numbers, or algebraic numbers "a + b*sqrt(m)" of rational n·n (Contact::n_root)
      contact_normal(*normal, join(path, "normal"), c);
    } else {
      std::string dpath = join(path, "normal_deg");
      FT deg = number(*normal_deg, dpath);
      c.n_W = geom::unit_vector_from_deg(deg);
      c.normal_from_deg = true;
      note(dpath, "the normal of contact " + c.id + " is a rational unit vector within 1e-15 rad of " +
                      (normal_deg->text.size() > 80 ? normal_deg->text.substr(0, 80) + "..." : normal_deg->text) +
                      " degrees");
    }
    // friction
    if (const JsonValue* mu = v.find("friction")) {
      std::string fpath = join(path, "friction");
      c.mu = number(*mu, fpath);
      if (CGAL::is_negative(c.mu)) {
        fail(fpath, "a number >= 0", describe_json(*mu));
      }
    }
    // curves: body or kappa_m, ground or kappa_f
    c.body = side_curve(v, path, "body", "kappa_m", true, c);
    c.ground = side_curve(v, path, "ground", "kappa_f", false, c);
    if (c.n_root) {  // radius and kappa arcs in centre form along the exact normal (σ = ρ/|n|)
      c.body = centred_on_normal(c, c.body);
      c.ground = centred_on_normal(c, c.ground);
    }
    bool kappa_given = v.find("kappa_m") || v.find("kappa_f");
    if (kappa_given && (c.body.is_corner() || c.ground.is_corner())) {
      const char* kfield = v.find("kappa_m") ? "kappa_m" : "kappa_f";
      fail(join(path, kfield),
           "body and ground curves (kappa_m/kappa_f may replace them only when neither side is a corner)",
           std::string(c.body.is_corner() ? "body" : "ground") + " is a corner");
    }
    check_non_penetration(c, path);
    check_writable(c, path);
    return c;
  }

  Curve side_curve(const JsonValue& v, const std::string& path, const char* curve_key, const char* kappa_key,
                   bool body, const Contact& c) {
    const JsonValue* cv = v.find(curve_key);
    const JsonValue* kv = v.find(kappa_key);
    if (cv && kv) {
      fail(join(path, kappa_key), std::string("either ") + curve_key + " or " + kappa_key + ", not both",
           "both");
    }
    if (kv) {
      return curve_from_kappa(*kv, join(path, kappa_key));
    }
    if (!cv) {
      fail(join(path, curve_key),
           std::string("a curve {\"shape\": \"corner\" | \"line\" | \"arc\", ...} (or ") + kappa_key + ")",
           "missing");
    }
    return curve(*cv, join(path, curve_key), body, c);
  }

  // an algebraic contact's exact strings must read back (a coefficient "1e-1500" is short to write in, 1501
  // digits written out): refused here, so that writer → reader gives the same scene
  void check_writable(const Contact& c, const std::string& path) const {
    if (!c.p_root && !c.n_root && !c.body.sigma_root && !c.ground.sigma_root) {
      return;  // rational data: as before
    }
    if (std::optional<std::string> why = unwritable_contact(c)) {
      fail(path, kWritableExpected, *why);
    }
  }

  // local non-penetration: k_m − k_f > 0 with k = 1/rho (line 0, body corner +inf, ground corner −inf)
  void check_non_penetration(const Contact& c, const std::string& path) const {
    const std::string expected =
        "locally non-penetrating curves: k_m - k_f > 0 with k = 1/rho signed along the normal (a corner on a "
        "line or an arc, or curvatures with k_m > k_f)";
    if (c.body.is_corner() && c.ground.is_corner()) {
      fail(path, expected, "corner on corner (no contact normal)");
    }
    if (c.body.is_corner() || c.ground.is_corner()) {
      return;
    }
    if (c.body.is_centred() || c.ground.is_centred()) {
      // centre form: k = 1/(σ|n|), so sign(k_m − k_f) = sign(1/σ_m − 1/σ_f) without |n| (a radius-form side
      // on an irrational |n| has σ = ρ/|n| in Q(√(n·n)): exact there)
      using geom::Root;
      Root s_m, s_f, d;
      try {  // 1/σ of a σ with many square classes may exceed the exact type's term limit
        s_m = c.body.is_line() ? Root(0) : Root(1) / stability::arc_sigma_root(c, c.body);
        s_f = c.ground.is_line() ? Root(0) : Root(1) / stability::arc_sigma_root(c, c.ground);
        d = s_m - s_f;
      } catch (const poise::InvalidArgument& e) {
        fail(path, "curvatures whose exact values stay within " + std::to_string(limits::max_algebraic_terms) +
                       " terms (square roots of at most about 10 square classes in one centre)", e.what());
      }
      if (CGAL::is_positive(d)) {
        return;
      }
      std::string ks = "k_m|n| = " + geom::to_exact_string(s_m) + ", k_f|n| = " + geom::to_exact_string(s_f);
      fail(path, expected, std::string(CGAL::is_zero(d) ? "conforming" : "interpenetrating") + " curves, " + ks);
    }
    FT k_m = c.body.is_line() ? FT(0) : FT(1) / c.body.rho;
    FT k_f = c.ground.is_line() ? FT(0) : FT(1) / c.ground.rho;
    FT d = k_m - k_f;
    if (CGAL::is_positive(d)) {
      return;
    }
    std::string ks = "k_m = " + geom::to_rational_string(k_m) + ", k_f = " + geom::to_rational_string(k_f);
    if (c.body.is_line() && c.ground.is_line()) {
      fail(path, expected,
           "line on line (flat-on-flat point contact: model a flush edge as two corner contacts at its ends)");
    }
    if (CGAL::is_zero(d)) {
      fail(path, expected, "conforming curves, " + ks + " (k_m - k_f = 0: the contact is not a point)");
    }
    fail(path, expected, "interpenetrating curves, " + ks + " (k_m - k_f = " + geom::to_rational_string(d) + ")");
  }

  AppliedForce applied(const JsonValue& v, const std::string& path) {
    require_object(v, path, "an applied force {\"force\": [fx, fy], \"at\": [x, y] | \"cg\"}");
    warn_unknown(v, path, {"force", "at"});
    AppliedForce a;
    auto f = pair(require(v, path, "force", "[fx, fy]: an array of 2 numbers"), join(path, "force"), "[fx, fy]");
    a.f_W = Vector2(f.first, f.second);
    std::string apath = join(path, "at");
    const JsonValue& at = require(v, path, "at", "[x, y] or \"cg\"");
    if (at.kind == Kind::String && at.text == "cg") {
      a.at_cg = true;
    } else if (at.kind == Kind::Array) {
      a.p_WP = point(at, apath);
    } else {
      fail(apath, "[x, y] or \"cg\"", describe_json(at));
    }
    return a;
  }

  Scene scene(const JsonValue& root, const std::string& default_name) {
    require_object(root, "", "a JSON object (a poise-scene/1 document)");
    const JsonValue* format = root.find("format");
    std::string tag = std::string("\"") + kFormatTag + "\"";
    if (!format) {
      fail("format", tag, "missing");
    }
    if (format->kind != Kind::String || format->text != kFormatTag) {
      fail("format", tag, describe_json(*format));
    }
    warn_unknown(root, "", {"format", "name", "mass", "gravity", "inertia", "contacts", "applied", "cg", "terrain", "feet"});
    Scene s;
    s.name = default_name;
    if (const JsonValue* name = root.find("name")) {
      if (name->kind != Kind::String) {
        fail("name", "a string", describe_json(*name));
      }
      s.name = name->text;
    }
    if (const JsonValue* m = root.find("mass")) {
      s.mass = positive(*m, "mass");
    }
    if (const JsonValue* g = root.find("gravity")) {
      s.gravity = positive(*g, "gravity");
    }
    if (const JsonValue* in = root.find("inertia")) {
      s.inertia = positive(*in, "inertia");  // rotational inertia about the CG [kg m²], dynamic criterion
    }
    // with terrain + feet the builder derives the contacts, so the given ones may be left out
    static const JsonValue no_contacts = [] {
      JsonValue v;
      v.kind = Kind::Array;
      return v;
    }();
    const bool builders = root.find("terrain") || root.find("feet");
    const JsonValue& contacts = builders && !root.find("contacts")
                                    ? no_contacts
                                    : require(root, "", "contacts", "an array of contacts (may be empty)");
    if (contacts.kind != Kind::Array) {
      fail("contacts", "an array of contacts (may be empty)", describe_json(contacts));
    }
    if (contacts.items.size() > limits::max_contacts) {
      fail("contacts", "at most " + std::to_string(limits::max_contacts) + " contacts",
           std::to_string(contacts.items.size()));
    }
    std::map<std::string, std::string> id_paths;
    for (std::size_t i = 0; i < contacts.items.size(); ++i) {
      s.contacts.push_back(contact(contacts.items[i], index("contacts", i), i, id_paths));
    }
    if (const JsonValue* applied_v = root.find("applied")) {
      if (applied_v->kind != Kind::Array) {
        fail("applied", "an array of applied forces", describe_json(*applied_v));
      }
      for (std::size_t i = 0; i < applied_v->items.size(); ++i) {
        s.applied.push_back(applied(applied_v->items[i], index("applied", i)));
      }
    }
    if (const JsonValue* cg = root.find("cg")) {
      s.p_WG = point(*cg, "cg");
    }
    return s;
  }

};

// "dir/stairs.json" → "stairs"
std::string default_scene_name(const std::string& source_name) {
  std::string n = source_name;
  std::size_t slash = n.find_last_of('/');
  if (slash != std::string::npos) {
    n = n.substr(slash + 1);
  }
  const std::string ext = ".json";
  if (n.size() > ext.size() && n.compare(n.size() - ext.size(), ext.size(), ext) == 0) {
    n = n.substr(0, n.size() - ext.size());
  }
  return n;
}

}  // namespace


SceneReadResult read_scene_document(const JsonValue& root, const std::string& source_name) {
  Reader reader(source_name);
  SceneReadResult r;
  r.scene = reader.scene(root, default_scene_name(source_name));
  r.warnings = std::move(reader.warnings);
  r.notes = std::move(reader.notes);
  return r;
}


SceneReadResult read_scene_string(const std::string& text, const std::string& source_name) {
  // terrain + feet (stance_builder.hpp) are read on the same parsed document
  return build_scene_document(parse_json_exact(text, source_name), source_name).read;
}


SceneReadResult read_scene_file(const std::string& path) {
  return read_scene_string(read_input_file(path, "a readable scene file"), path);
}

}  // namespace poise::io
