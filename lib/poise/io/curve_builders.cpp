#include "poise/io/curve_builders.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"
#include "poise/core/limits.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/stability/kinematic_disturbance.hpp"

namespace poise::io {

namespace {

using geom::FT;
using geom::Point2;
using geom::Vector2;
using Kind = JsonValue::Kind;
namespace gc = geom::curves;

std::string join(const std::string& path, const std::string& key) { return json_path_member(path, key); }
std::string index(const std::string& path, std::size_t i) { return json_path_index(path, i); }

constexpr int kSamples = 240;

// library checks (poise::InvalidArgument) become bad-input errors at the JSON path
template <class F>
auto checked(JsonChecker& j, const std::string& path, const std::string& expected, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InvalidArgument& e) {
    j.fail(path, expected, e.what());
  }
}

std::vector<FT> numbers(JsonChecker& j, const JsonValue& v, const std::string& path, const std::string& expected,
                        std::size_t max_count) {
  if (v.kind != Kind::Array || v.items.empty() || v.items.size() > max_count) {
    j.fail(path, expected, v.kind == Kind::Array ? std::to_string(v.items.size()) + " items" : describe_json(v));
  }
  std::vector<FT> out;
  for (std::size_t i = 0; i < v.items.size(); ++i) {
    out.push_back(j.number(v.items[i], index(path, i)));
  }
  return out;
}

// x,y rows of a CSV profile (an optional header row, '#' comments, blank lines), exact decimals
void read_csv(JsonChecker& j, const std::string& path, const std::string& file, std::vector<FT>& xs,
              std::vector<FT>& ys) {
  namespace fs = std::filesystem;
  fs::path p(file);
  if (p.is_relative()) {
    p = fs::path(j.file()).parent_path() / p;
  }
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    j.fail(path, "a readable CSV file of x,y rows (relative to the scene file)", quote_json(p.string()) + " (no such file)");
  }
  auto size = fs::file_size(p, ec);
  if (ec || size > limits::max_csv_bytes) {
    j.fail(path, "a CSV file of at most " + std::to_string(limits::max_csv_bytes) + " bytes",
           quote_json(p.string()) + (ec ? " (unreadable)" : " of " + std::to_string(size) + " bytes"));
  }
  std::ifstream in(p, std::ios::binary);
  std::string line;
  std::size_t row = 0;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    auto trim = [](std::string s) {
      std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
      return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    };
    std::string t = trim(line);
    if (t.empty() || t[0] == '#') {
      continue;
    }
    std::size_t comma = t.find(',');
    std::optional<FT> x, y;
    if (comma != std::string::npos && t.find(',', comma + 1) == std::string::npos) {
      x = geom::parse_exact(trim(t.substr(0, comma)));
      y = geom::parse_exact(trim(t.substr(comma + 1)));
    }
    if (!x || !y) {
      if (xs.empty() && row == 1 && comma != std::string::npos) {
        continue;  // a header row
      }
      j.fail(path, "CSV rows x,y of two exact decimals", p.string() + ":" + std::to_string(row) + ": " +
                                                             quote_json(t.size() > 60 ? t.substr(0, 60) + "..." : t));
    }
    if (xs.size() >= limits::max_spline_points) {
      j.fail(path, "at most " + std::to_string(limits::max_spline_points) + " CSV rows", "more rows in " + p.string());
    }
    xs.push_back(*x);
    ys.push_back(*y);
  }
}

// a spline from `points` or `csv`, `ends` natural (default) or clamped with `slopes` [s_0, s_n]
gc::CubicSpline read_spline(JsonChecker& j, const JsonValue& v, const std::string& path) {
  const JsonValue* pts = v.find("points");
  const JsonValue* csv = v.find("csv");
  if ((pts != nullptr) == (csv != nullptr)) {
    j.fail(join(path, "points"), "exactly one of points ([[x, y], ...]) and csv (a file of x,y rows)",
           pts ? "both" : "neither");
  }
  std::vector<FT> xs, ys;
  if (pts) {
    std::string pp = join(path, "points");
    if (pts->kind != Kind::Array || pts->items.size() < 2 || pts->items.size() > limits::max_spline_points) {
      j.fail(pp, "an array of 2 to " + std::to_string(limits::max_spline_points) + " points [x, y]",
             pts->kind == Kind::Array ? std::to_string(pts->items.size()) + " points" : describe_json(*pts));
    }
    for (std::size_t i = 0; i < pts->items.size(); ++i) {
      Point2 q = j.point(pts->items[i], index(pp, i));
      xs.push_back(q.x());
      ys.push_back(q.y());
    }
  } else {
    if (csv->kind != Kind::String || csv->text.empty()) {
      j.fail(join(path, "csv"), "a file name (a string)", describe_json(*csv));
    }
    read_csv(j, join(path, "csv"), csv->text, xs, ys);
  }
  std::optional<FT> s0, s1;
  std::string ends = "natural";
  if (const JsonValue* e = v.find("ends")) {
    if (e->kind != Kind::String || (e->text != "natural" && e->text != "clamped")) {
      j.fail(join(path, "ends"), "\"natural\" or \"clamped\"", describe_json(*e));
    }
    ends = e->text;
  }
  if (ends == "clamped") {
    auto s = j.pair(j.require(v, path, "slopes", "[s_from, s_to]: the end slopes dy/dx"), join(path, "slopes"),
                    "[s_from, s_to]");
    s0 = s.first;
    s1 = s.second;
  } else if (v.find("slopes")) {
    j.fail(join(path, "slopes"), "slopes only with \"ends\": \"clamped\"", describe_json(*v.find("slopes")));
  }
  return checked(j, pts ? join(path, "points") : join(path, "csv"),
                 "2 or more points with strictly increasing x",
                 [&] { return gc::make_cubic_spline(xs, ys, s0, s1); });
}

gc::PolynomialGraph read_polynomial(JsonChecker& j, const JsonValue& v, const std::string& path) {
  std::vector<FT> c = numbers(j, j.require(v, path, "coefficients", "[c0, c1, ...]: p(x) = c0 + c1 x + ..."),
                              join(path, "coefficients"),
                              "1 to " + std::to_string(limits::max_polynomial_degree + 1) + " coefficients [c0, c1, ...]",
                              limits::max_polynomial_degree + 1);
  FT from = j.number(j.require(v, path, "from", "a number (the left end [m])"), join(path, "from"));
  FT to = j.number(j.require(v, path, "to", "a number > from (the right end [m])"), join(path, "to"));
  return checked(j, join(path, "to"), "from < to", [&] { return gc::make_polynomial_graph(c, from, to); });
}

std::vector<Point2> exact_points(const std::vector<gc::Sample>& s) {
  std::vector<Point2> out;
  for (const auto& q : s) {
    if (std::isfinite(q[0]) && std::isfinite(q[1])) {
      out.emplace_back(FT(q[0]), FT(q[1]));  // FT(double) is exact: drawing only (beyond double range: not drawn)
    }
  }
  return out;
}

// the side in centre form along n, with ρ as well when |n| is rational
stability::Curve side(const gc::Osculating& o, const Vector2& n) {
  std::optional<FT> s = gc::sigma_along(o, n);
  if (!s) {
    return stability::Curve::line();
  }
  stability::Curve c = stability::Curve::centred(*s);
  FT len;
  if (geom::exact_sqrt(n.squared_length(), len)) {
    c.rho = *s * len;
  }
  return c;
}

// rotation (cos, sin) taking direction a onto direction b: exact when |a||b| is rational, else a rational
// rotation within 1e-14 rad of it
Vector2 aligning_rotation(const Vector2& a, const Vector2& b, bool& exact) {
  const FT c = a * b, s = geom::cross(a, b);
  FT L;
  if (geom::exact_sqrt(a.squared_length() * b.squared_length(), L)) {
    exact = true;
    return Vector2(c / L, s / L);
  }
  exact = false;
  const double phi = std::atan2(geom::to_double(s), geom::to_double(c));
  return geom::unit_vector_from_deg(FT(phi * 180.0 / kPi));
}

FT geom_pow10(int k) {
  FT p(1);
  for (int i = 0; i < k; ++i) {
    p *= FT(10);
  }
  return p;
}

// (10^−k)², the squared sine bound of a certified angle
FT bound_sq(int k) {
  const FT e = FT(1) / geom_pow10(k);
  return e * e;
}

// the angle of a direction in degrees, for people
std::string decimal_deg(const Vector2& u) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", std::atan2(geom::to_double(u.y()), geom::to_double(u.x())) * 180.0 / kPi);
  return buf;
}

Vector2 rotate(const Vector2& R, const Vector2& v) {
  return Vector2(R.x() * v.x() - R.y() * v.y(), R.y() * v.x() + R.x() * v.y());
}

// a root of f in [a, b] (double, bisection on the first sign change of 2048 intervals), or nullopt
template <class F>
std::optional<double> first_root(F f, double a, double b) {
  const int n = 2048;
  double x0 = a, f0 = f(a);
  for (int i = 1; i <= n; ++i) {
    double x1 = a + (b - a) * i / n, f1 = f(x1);
    if (f0 == 0) {
      return x0;
    }
    if ((f0 < 0) != (f1 < 0)) {
      for (int k = 0; k < 200 && x1 - x0 > 1e-15 * std::max(1.0, std::fabs(x0)); ++k) {
        double m = 0.5 * (x0 + x1), fm = f(m);
        if ((fm < 0) == (f0 < 0)) {
          x0 = m;
          f0 = fm;
        } else {
          x1 = m;
        }
      }
      return 0.5 * (x0 + x1);
    }
    x0 = x1;
    f0 = f1;
  }
  return f0 == 0 ? std::optional<double>(x0) : std::nullopt;
}

}  // namespace


bool is_curve_piece_type(const std::string& t) {
  return t == "polynomial" || t == "spline" || t == "conic" || t == "ellipse" || t == "polyline";
}

bool is_curve_sole_type(const std::string& t) { return t == "ellipse" || t == "polynomial" || t == "spline"; }


std::shared_ptr<const CurveTerrain> read_curve_piece(JsonChecker& j, const JsonValue& v, const std::string& path,
                                                     TerrainPiece& draw) {
  auto t = std::make_shared<CurveTerrain>();
  const std::string& type = draw.type;
  draw.kind = TerrainPiece::Kind::Polyline;
  if (type == "polynomial") {
    j.warn_unknown(v, path, {"id", "type", "coefficients", "from", "to"});
    t->kind = CurveTerrain::Kind::Polynomial;
    t->polynomial = read_polynomial(j, v, path);
    draw.points = exact_points(gc::sample(t->polynomial, kSamples));
  } else if (type == "spline") {
    j.warn_unknown(v, path, {"id", "type", "points", "csv", "ends", "slopes"});
    t->kind = CurveTerrain::Kind::Spline;
    t->spline = read_spline(j, v, path);
    draw.points = exact_points(gc::sample(t->spline, std::max<int>(kSamples, 8 * static_cast<int>(t->spline.x.size()))));
  } else if (type == "conic") {
    j.warn_unknown(v, path, {"id", "type", "control", "weight"});
    t->kind = CurveTerrain::Kind::Conic;
    const JsonValue& cv = j.require(v, path, "control", "[[x0, y0], [x1, y1], [x2, y2]]: 3 control points");
    std::string cp = join(path, "control");
    if (cv.kind != Kind::Array || cv.items.size() != 3) {
      j.fail(cp, "3 control points [[x0, y0], [x1, y1], [x2, y2]]", describe_json(cv));
    }
    Point2 p0 = j.point(cv.items[0], index(cp, 0)), p1 = j.point(cv.items[1], index(cp, 1)),
           p2 = j.point(cv.items[2], index(cp, 2));
    FT w = j.positive(j.require(v, path, "weight", "a number > 0 (< 1 ellipse, 1 parabola, > 1 hyperbola)"),
                      join(path, "weight"));
    t->conic = checked(j, cp, "non-collinear control points", [&] { return gc::make_conic_bezier(p0, p1, p2, w); });
    draw.points = exact_points(gc::sample(t->conic, kSamples));
  } else if (type == "polyline") {
    j.warn_unknown(v, path, {"id", "type", "points", "fillets"});
    t->kind = CurveTerrain::Kind::Polyline;
    std::string pp = join(path, "points");
    const JsonValue& pv = j.require(v, path, "points", "[[x, y], ...]: 2 or more vertices, x increasing");
    if (pv.kind != Kind::Array || pv.items.size() < 2 || pv.items.size() > limits::max_spline_points) {
      j.fail(pp, "an array of 2 to " + std::to_string(limits::max_spline_points) + " points [x, y]",
             pv.kind == Kind::Array ? std::to_string(pv.items.size()) + " points" : describe_json(pv));
    }
    std::vector<Point2> pts;
    for (std::size_t i = 0; i < pv.items.size(); ++i) {
      pts.push_back(j.point(pv.items[i], index(pp, i)));
    }
    std::vector<FT> radii(pts.size() - 2, FT(0));
    std::string fp = join(path, "fillets");
    if (const JsonValue* fv = v.find("fillets")) {
      if (fv->kind != Kind::Array || fv->items.size() != radii.size()) {
        j.fail(fp, "one fillet radius >= 0 per interior vertex (" + std::to_string(radii.size()) + " numbers)",
               fv->kind == Kind::Array ? std::to_string(fv->items.size()) + " items" : describe_json(*fv));
      }
      for (std::size_t i = 0; i < radii.size(); ++i) {
        radii[i] = j.number(fv->items[i], index(fp, i));
        if (CGAL::is_negative(radii[i])) {
          j.fail(index(fp, i), "a radius >= 0 (0: a sharp vertex)", describe_json(fv->items[i]));
        }
      }
    }
    t->polyline = checked(j, v.find("fillets") ? fp : pp,
                          "vertices with x strictly increasing and fillets that fit on their legs",
                          [&] { return gc::make_fillet_polyline(pts, radii); });
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const gc::Fillet& f = t->polyline.fillets[i];
      if (CGAL::is_positive(f.radius) && !f.exact) {
        j.note(index(fp, i - 1),
               "piece " + draw.id + ", fillet at vertex " + std::to_string(i) + ": a leg has irrational length, so "
               "the legs' directions are rounded to rational unit vectors within 2e-15 rad and the fillet (radius " +
               geom::to_rational_string(f.radius) + ", centre (" + geom::to_decimal_string(f.centre.x()) + ", " +
               geom::to_decimal_string(f.centre.y()) + ")) is tangent to the legs so turned about the vertex; "
               "contacts on it are exact for that circle");
      }
    }
    draw.points = exact_points(gc::sample(t->polyline, 32));
  } else {
    POISE_ASSERT(type == "ellipse");
    j.warn_unknown(v, path, {"id", "type", "center", "semi_axes", "side"});
    t->kind = CurveTerrain::Kind::Ellipse;
    Point2 c = j.point(j.require(v, path, "center", "[x, y]"), join(path, "center"));
    auto ab = j.pair(j.require(v, path, "semi_axes", "[a, b] > 0"), join(path, "semi_axes"), "[a, b]");
    t->ellipse = checked(j, join(path, "semi_axes"), "semi-axes a, b > 0",
                         [&] { return gc::make_ellipse(c, ab.first, ab.second); });
    const JsonValue& side = j.require(v, path, "side", "\"hill\" or \"valley\"");
    if (side.kind != Kind::String || (side.text != "hill" && side.text != "valley")) {
      j.fail(join(path, "side"), "\"hill\" or \"valley\"", describe_json(side));
    }
    t->hill = draw.hill = side.text == "hill";
    draw.kind = TerrainPiece::Kind::Outline;
    draw.points = exact_points(gc::sample(t->ellipse, kSamples));
  }
  return t;
}


GroundPlacement place_on_curve(JsonChecker& j, const CurveTerrain& t, const JsonValue& v, const std::string& path) {
  gc::Jet jet;
  bool outward = false;  // the normal is −N (ellipse hill) instead of the left normal N
  auto forbid = [&](std::initializer_list<const char*> keys) {
    for (const char* key : keys) {
      if (v.find(key)) {
        j.fail(join(path, key), "no " + std::string(key) + " on this curve piece (see README.md, Generic curves)",
               describe_json(*v.find(key)));
      }
    }
  };
  if (t.kind == CurveTerrain::Kind::Polyline) {
    forbid({"at_deg", "step", "tilt_deg"});
    const JsonValue* xv = v.find("x");
    const JsonValue* kv = v.find("vertex");
    if ((xv != nullptr) == (kv != nullptr)) {
      j.fail(join(path, "x"), "exactly one of x (on a straight leg) and vertex with t (on that vertex's fillet)",
             xv ? "both" : "neither");
    }
    gc::GroundPoint q;
    if (xv) {
      if (v.find("t")) {
        j.fail(join(path, "t"), "t only with vertex (the fillet parameter)", describe_json(*v.find("t")));
      }
      FT x = j.number(*xv, join(path, "x"));
      q = checked(j, join(path, "x"), "an abscissa on a straight leg of the polyline", [&] { return gc::at_x(t.polyline, x); });
    } else {
      FT k = j.number(*kv, join(path, "vertex"));
      const std::size_t n = t.polyline.points.size();
      if (!geom::is_integer(k) || k < FT(1) || !(k < FT(static_cast<long>(n) - 1)) ||
          !CGAL::is_positive(t.polyline.fillets[static_cast<std::size_t>(geom::to_double(k))].radius)) {
        j.fail(join(path, "vertex"), "the index of an interior vertex with a fillet (1 to " + std::to_string(n - 2) + ")",
               describe_json(*kv));
      }
      FT s = j.number(j.require(v, path, "t", "a number in (0, 1) (the position along the fillet)"), join(path, "t"));
      q = checked(j, join(path, "t"), "a fillet parameter t in (0, 1) (its ends are the tangent points)",
                  [&] { return gc::on_fillet(t.polyline, static_cast<std::size_t>(geom::to_double(k)), s); });
    }
    GroundPlacement g;
    g.p_W = q.p;
    g.n_W = q.n;
    // on a fillet |n| = 1: concave (centre on the body side) ρ = +r, convex ρ = −r
    g.ground = !q.centre ? stability::Curve::line()
                         : stability::Curve::arc(CGAL::is_positive((*q.centre - q.p) * q.n) ? q.radius : -q.radius);
    return g;
  }
  if (t.kind == CurveTerrain::Kind::Polynomial || t.kind == CurveTerrain::Kind::Spline) {
    forbid({"t", "at_deg", "step", "tilt_deg"});
    std::string xp = join(path, "x");
    FT x = j.number(j.require(v, path, "x", "a number (the placement abscissa [m])"), xp);
    FT lo = t.kind == CurveTerrain::Kind::Polynomial ? t.polynomial.from : t.spline.x.front();
    FT hi = t.kind == CurveTerrain::Kind::Polynomial ? t.polynomial.to : t.spline.x.back();
    if (x < lo || hi < x) {
      j.fail(xp, "an abscissa in [" + geom::to_rational_string(lo) + ", " + geom::to_rational_string(hi) + "]",
             describe_json(*v.find("x")));
    }
    jet = t.kind == CurveTerrain::Kind::Polynomial ? gc::jet(t.polynomial, x) : gc::jet(t.spline, x);
  } else if (t.kind == CurveTerrain::Kind::Conic) {
    forbid({"x", "at_deg", "step", "tilt_deg"});
    std::string tp = join(path, "t");
    FT u = j.number(j.require(v, path, "t", "a number in [0, 1] (the Bezier parameter)"), tp);
    if (CGAL::is_negative(u) || FT(1) < u) {
      j.fail(tp, "a Bezier parameter in [0, 1]", describe_json(*v.find("t")));
    }
    jet = gc::jet(t.conic, u);
  } else {
    forbid({"x", "step", "tilt_deg"});
    const JsonValue* tv = v.find("t");
    const JsonValue* dv = v.find("at_deg");
    if ((tv != nullptr) == (dv != nullptr)) {
      j.fail(join(path, "at_deg"), "exactly one of at_deg (the ellipse angle θ) and t (= tan(θ/2))",
             tv ? "both" : "neither");
    }
    Vector2 u;
    if (tv) {
      u = gc::unit_from_half_tangent(j.number(*tv, join(path, "t")));
    } else {
      FT deg = j.number(*dv, join(path, "at_deg"));
      if (CGAL::abs(deg) > FT(720)) {
        j.fail(join(path, "at_deg"), "an angle within [-720, 720] degrees", describe_json(*dv));
      }
      u = geom::unit_vector_from_deg(deg);
      j.note(join(path, "at_deg"), "the ellipse point (cos, sin) is a rational unit vector within 1e-15 rad of " +
                                          describe_json(*dv) + " degrees");
    }
    jet = gc::jet_at(t.ellipse, u);
    outward = t.hill;
  }
  gc::Osculating o = checked(j, path, "a regular curve point", [&] { return gc::osculating(jet); });
  GroundPlacement g;
  g.p_W = o.p;
  g.n_W = outward ? -o.normal_left : o.normal_left;
  g.ground = side(o, g.n_W);
  return g;
}


stability::Curve place_sole(JsonChecker& j, const JsonValue& v, const std::string& path, const GroundPlacement& g,
                            FootShape& f) {
  const std::string type = j.require(v, path, "type", "a foot type").text;
  // the sole in F: ellipse (CCW, left normal inward) or a graph with the foot above it; both have the
  // outward normal −N
  gc::Ellipse e;
  gc::PolynomialGraph poly;
  gc::CubicSpline spline;
  if (type == "ellipse") {
    auto ab = j.pair(j.require(v, path, "semi_axes", "[a, b] > 0 (the sole's semi-axes [m])"), join(path, "semi_axes"),
                     "[a, b]");
    Point2 c = v.find("center") ? j.point(*v.find("center"), join(path, "center")) : Point2(0, 0);
    e = checked(j, join(path, "semi_axes"), "semi-axes a, b > 0", [&] { return gc::make_ellipse(c, ab.first, ab.second); });
  } else if (type == "polynomial") {
    const JsonValue* sole = v.find("sole");
    poly = read_polynomial(j, sole ? *sole : v, sole ? join(path, "sole") : path);
  } else {
    const JsonValue* sole = v.find("sole");
    spline = read_spline(j, sole ? *sole : v, sole ? join(path, "sole") : path);
  }
  auto graph_jet = [&](const FT& x) { return type == "polynomial" ? gc::jet(poly, x) : gc::jet(spline, x); };
  const FT glo = type == "polynomial" ? poly.from : (type == "spline" ? spline.x.front() : FT(0));
  const FT ghi = type == "polynomial" ? poly.to : (type == "spline" ? spline.x.back() : FT(0));

  // the sole point: given, or by tangency with the foot frame at angle_deg
  gc::Jet sj;
  const JsonValue* tang = v.find("tangency");
  const bool tangency = tang && tang->kind == Kind::Bool && tang->boolean;
  if (tang && tang->kind != Kind::Bool) {
    j.fail(join(path, "tangency"), "true or false", describe_json(*tang));
  }
  if (!tangency && v.find("angle_deg")) {
    j.fail(join(path, "angle_deg"), "angle_deg only with \"tangency\": true (else the sole point fixes the angle)",
           describe_json(*v.find("angle_deg")));
  }
  if (tangency) {
    for (const char* k : {"sole_deg", "sole_t", "sole_x"}) {
      if (v.find(k)) {
        j.fail(join(path, k), "no sole point with \"tangency\": true (the builder finds it)", describe_json(*v.find(k)));
      }
    }
    Vector2 R0(1, 0);
    if (const JsonValue* dv = v.find("angle_deg")) {
      FT deg = j.number(*dv, join(path, "angle_deg"));
      if (CGAL::abs(deg) > FT(720)) {
        j.fail(join(path, "angle_deg"), "an angle within [-720, 720] degrees", describe_json(*dv));
      }
      R0 = geom::unit_vector_from_deg(deg);
    }
    // required outward sole normal in F: R0ᵀ(−n)
    const Vector2 mn = -g.n_W;
    const Vector2 m(R0.x() * mn.x() + R0.y() * mn.y(), -R0.y() * mn.x() + R0.x() * mn.y());
    if (type == "ellipse") {
      // outward normal ∝ (b cos θ, a sin θ) ∥ m  ⇔  (cos θ, sin θ) ∥ (a m_x, b m_y)
      const Vector2 d(e.a * m.x(), e.b * m.y());
      FT L;
      Vector2 u;
      if (geom::exact_sqrt(d.squared_length(), L)) {
        u = d / L;
      } else {
        u = geom::unit_vector_from_deg(
            FT(std::atan2(geom::to_double(d.y()), geom::to_double(d.x())) * 180.0 / kPi));
        // certificate: the angle between u and the exact direction d is below 1e-14 rad (sin² < 1e-28, same side)
        if (!(CGAL::is_positive(u * d) && geom::cross(u, d) * geom::cross(u, d) < bound_sq(14) * d.squared_length())) {
          j.fail(join(path, "tangency"), "a tangent sole point within 1e-14 rad of the exact one (doubles suffice)",
                 "a sole or normal beyond double range (give sole_t instead)");
        }
        j.note(join(path, "tangency"),
               "foot " + f.id + ": the exact tangent sole point is irrational; the sole touches instead at the rational "
               "ellipse point (cos, sin) = (" + geom::to_rational_string(u.x()) + ", " + geom::to_rational_string(u.y()) +
               ") (ellipse angle " + decimal_deg(u) + " deg), certified within 1e-14 rad of the exact tangency");
      }
      sj = gc::jet_at(e, u);
    } else {
      if (!CGAL::is_negative(m.y())) {
        j.fail(join(path, "tangency"), "a terrain normal the sole can face (pointing up in the foot frame)",
               "a sole normal that would point up");
      }
      if (!std::isfinite(geom::to_double(glo)) || !std::isfinite(geom::to_double(ghi))) {
        j.fail(join(path, "tangency"), "a sole whose extent is within double range (the tangent point is searched "
                                       "in doubles)", "[" + geom::to_decimal_string(glo) + ", " +
                                       geom::to_decimal_string(ghi) + "] (give sole_x instead)");
      }
      const double s = geom::to_double(-m.x() / m.y());  // p'(x) = −m_x/m_y
      auto f1 = [&](double x) {
        return std::isfinite(x) ? geom::to_double(graph_jet(FT(x)).d1.y()) - s : std::nan("");
      };
      std::optional<double> x = first_root(f1, geom::to_double(glo), geom::to_double(ghi));
      if (!x || !std::isfinite(*x)) {
        j.fail(join(path, "tangency"), "a sole point whose normal matches the terrain's",
               "none on [" + geom::to_decimal_string(glo) + ", " + geom::to_decimal_string(ghi) + "]");
      }
      FT xr = CGAL::min(ghi, CGAL::max(glo, FT(*x)));
      // certificate: p'(x) − s (exact, s = −m_x/m_y) changes sign on [xr − e, xr + e] (clipped to the sole), so the
      // exact tangent point lies within e of xr; the smallest e of 1e-12, 1e-9, 1e-6 m that brackets it is stated
      const FT sx = -m.x() / m.y();
      auto f1x = [&](const FT& x0) { return graph_jet(x0).d1.y() - sx; };
      std::string within;
      if (CGAL::is_zero(f1x(xr))) {
        within = "exactly at the tangency";
      } else {
        for (int k : {12, 9, 6}) {
          const FT e = FT(1) / geom_pow10(k);
          const FT a = CGAL::max(glo, xr - e), b = CGAL::min(ghi, xr + e);
          if (CGAL::sign(f1x(a)) != CGAL::sign(f1x(b))) {
            within = "certified within 1e-" + std::to_string(k) + " m of the exact tangent point";
            break;
          }
        }
      }
      if (within.empty()) {
        j.fail(join(path, "tangency"), "a sole point whose normal matches the terrain's at a simple root",
               "no certified root near x = " + geom::to_decimal_string(xr) + " (give sole_x instead)");
      }
      j.note(join(path, "tangency"),
             within == "exactly at the tangency"
                 ? "foot " + f.id + ": the tangent sole point x = " + geom::to_rational_string(xr) +
                       " (foot frame) is exact (a rational root)"
                 : "foot " + f.id + ": the tangent sole point is a root of a higher-degree equation; the sole touches "
                   "instead at the rational x = " + geom::to_rational_string(xr) + " (foot frame, " +
                   geom::to_decimal_string(xr) + " m), " + within);
      sj = graph_jet(xr);
    }
  } else if (type == "ellipse") {
    const JsonValue* dv = v.find("sole_deg");
    const JsonValue* tv = v.find("sole_t");
    if (dv && tv) {
      j.fail(join(path, "sole_t"), "at most one of sole_deg and sole_t", "both");
    }
    Vector2 u(0, -1);  // default: the bottom vertex
    if (tv) {
      u = gc::unit_from_half_tangent(j.number(*tv, join(path, "sole_t")));
    } else if (dv) {
      FT deg = j.number(*dv, join(path, "sole_deg"));
      if (CGAL::abs(deg) > FT(720)) {
        j.fail(join(path, "sole_deg"), "an angle within [-720, 720] degrees", describe_json(*dv));
      }
      u = geom::unit_vector_from_deg(deg);
      j.note(join(path, "sole_deg"), "foot " + f.id + ": the sole point is a rational unit vector within 1e-15 rad "
                                     "of " + describe_json(*dv) + " degrees");
    }
    sj = gc::jet_at(e, u);
  } else {
    std::string xp = join(path, "sole_x");
    FT x = v.find("sole_x") ? j.number(*v.find("sole_x"), xp) : FT(0);
    if (x < glo || ghi < x) {
      j.fail(xp, "a sole abscissa in [" + geom::to_rational_string(glo) + ", " + geom::to_rational_string(ghi) + "]",
             v.find("sole_x") ? describe_json(*v.find("sole_x")) : "missing (default 0)");
    }
    sj = graph_jet(x);
  }
  gc::Osculating so = checked(j, path, "a regular sole point", [&] { return gc::osculating(sj); });

  // the pose: R aligns the sole's inward normal N_F with the terrain normal n; S_F lands on the contact point
  bool exact = false;
  const Vector2 R = aligning_rotation(so.normal_left, g.n_W, exact);
  const Vector2 p_WF = (g.p_W - CGAL::ORIGIN) - rotate(R, so.p - CGAL::ORIGIN);
  if (!exact) {
    // certificate: R N_F is within 1e-14 rad of n (sin² < 1e-28, same side)
    const Vector2 a = rotate(R, so.normal_left);
    if (!(CGAL::is_positive(a * g.n_W) &&
          geom::cross(a, g.n_W) * geom::cross(a, g.n_W) < bound_sq(14) * a.squared_length() * g.n_W.squared_length())) {
      j.fail(path, "a foot rotation within 1e-14 rad of the one aligning the sole with the terrain (doubles suffice)",
             "a sole or normal beyond double range");
    }
    j.note(path, "foot " + f.id + ": the rotation aligning the sole normal with the terrain normal is irrational; the "
                 "foot frame is placed instead at (" + geom::to_decimal_string(p_WF.x()) + ", " +
                 geom::to_decimal_string(p_WF.y()) + ") m rotated by the rational rotation (cos, sin) = (" +
                 geom::to_rational_string(R.x()) + ", " + geom::to_rational_string(R.y()) + ") (" + decimal_deg(R) +
                 " deg), certified within 1e-14 rad of it; the contact keeps the terrain's point and normal and the "
                 "sole's centre of curvature projected on that normal (the analysis is exact for that osculating "
                 "circle)");
  }
  f.centre_W = CGAL::ORIGIN + p_WF;
  stability::Curve body = stability::Curve::line();
  if (so.centre) {
    const Point2 c_W = CGAL::ORIGIN + p_WF + rotate(R, *so.centre - CGAL::ORIGIN);
    FT sigma = ((c_W - g.p_W) * g.n_W) / g.n_W.squared_length();
    body = stability::Curve::centred(sigma);
    FT len;
    if (geom::exact_sqrt(g.n_W.squared_length(), len)) {
      body.rho = sigma * len;
    }
  }
  // drawing: the sole in W (closed by its chord for graph soles)
  std::vector<gc::Sample> s = type == "ellipse" ? gc::sample(e, kSamples)
                              : type == "polynomial" ? gc::sample(poly, kSamples)
                                                     : gc::sample(spline, kSamples);
  const double c = geom::to_double(R.x()), sn = geom::to_double(R.y());
  const double tx = geom::to_double(p_WF.x()), ty = geom::to_double(p_WF.y());
  f.outline_W.clear();
  for (const auto& q : s) {
    f.outline_W.push_back({tx + c * q[0] - sn * q[1], ty + sn * q[0] + c * q[1]});
  }
  f.outline_closed = true;
  return body;
}

}  // namespace poise::io
