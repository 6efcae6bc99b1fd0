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
auto checked(const Diagnostics& j, const std::string& path, const std::string& expected, F&& f) -> decltype(f()) {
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

Vector2 rotate(const Vector2& R, const Vector2& v) {
  return Vector2(R.x() * v.x() - R.y() * v.y(), R.y() * v.x() + R.x() * v.y());
}

// the placed foot frame F (rotation R, origin such that the sole point S_F, in doubles, lands on p_W), for
// drawing: its origin as the exact value of a double; false beyond double range
bool place_frame_double(const Vector2& R, const Point2& p_W, double sx, double sy, FootShape& f) {
  const double c = geom::to_double(R.x()), sn = geom::to_double(R.y());
  const double x = geom::to_double(p_W.x()) - (c * sx - sn * sy), y = geom::to_double(p_W.y()) - (sn * sx + c * sy);
  if (!std::isfinite(x) || !std::isfinite(y)) {
    return false;
  }
  f.centre_W = Point2(FT(x), FT(y));
  return true;
}

// certificate of a rounded rotation: R N_F is within 1e-14 rad of n (sin² < 1e-28, same side)
void certify_rotation(const Diagnostics& j, const std::string& path, const Vector2& R, const Vector2& N_F,
                      const Vector2& n) {
  const Vector2 a = rotate(R, N_F);
  if (!(CGAL::is_positive(a * n) && geom::cross(a, n) * geom::cross(a, n) < bound_sq(14) * a.squared_length() * n.squared_length())) {
    j.fail(path, "a foot rotation within 1e-14 rad of the one aligning the sole with the terrain (doubles suffice)",
           "a sole or normal beyond double range");
  }
}

// the sole in W with the frame's rotation R and origin f.centre_W (closed by its chord for graph soles)
void draw_sole(const CurveSole& sole, const Vector2& R, FootShape& f) {
  std::vector<gc::Sample> s = sole.kind == CurveSole::Kind::Ellipse      ? gc::sample(sole.ellipse, kSamples)
                              : sole.kind == CurveSole::Kind::Polynomial ? gc::sample(sole.polynomial, kSamples)
                                                                         : gc::sample(sole.spline, kSamples);
  const double c = geom::to_double(R.x()), sn = geom::to_double(R.y());
  const double tx = geom::to_double(f.centre_W->x()), ty = geom::to_double(f.centre_W->y());
  f.outline_W.clear();
  for (const auto& q : s) {
    f.outline_W.push_back({tx + c * q[0] - sn * q[1], ty + sn * q[0] + c * q[1]});
  }
  f.outline_closed = true;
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


stability::Curve centred_on_normal(const stability::Contact& c, const stability::Curve& k) {
  if (!k.is_arc() || k.is_centred()) {
    return k;
  }
  const FT q = c.normal_squared_length();
  FT len;
  if (geom::exact_sqrt(q, len)) {
    stability::Curve out = stability::Curve::centred(k.rho / len);
    out.rho = k.rho;
    return out;
  }
  // ρ/√q = (ρ/q)·√q, √q expressed in the normal's field: a radicand like 6K² (n = (0, K√6)) is then K√6,
  // the same number the reader gets back from the written centre
  const geom::RootPoint n = c.normal_root();
  return stability::Curve::centred(geom::sqrt_root(q, geom::join(n.x.field(), n.y.field())) * (k.rho / q));
}


bool is_curve_piece_type(const std::string& t) {
  return t == "polynomial" || t == "spline" || t == "conic" || t == "ellipse" || t == "polyline";
}

bool is_curve_sole_type(const std::string& t) { return t == "ellipse" || t == "polynomial" || t == "spline"; }


CurveTerrain read_curve_piece(JsonChecker& j, const JsonValue& v, const std::string& path, const std::string& type,
                              const std::string& /*piece_id: no notes since the fillets are exact*/) {
  CurveTerrain t;
  if (type == "polynomial") {
    j.warn_unknown(v, path, {"id", "type", "coefficients", "from", "to"});
    t.kind = CurveTerrain::Kind::Polynomial;
    t.polynomial = read_polynomial(j, v, path);
  } else if (type == "spline") {
    j.warn_unknown(v, path, {"id", "type", "points", "csv", "ends", "slopes"});
    t.kind = CurveTerrain::Kind::Spline;
    t.spline = read_spline(j, v, path);
  } else if (type == "conic") {
    j.warn_unknown(v, path, {"id", "type", "control", "weight"});
    t.kind = CurveTerrain::Kind::Conic;
    const JsonValue& cv = j.require(v, path, "control", "[[x0, y0], [x1, y1], [x2, y2]]: 3 control points");
    std::string cp = join(path, "control");
    if (cv.kind != Kind::Array || cv.items.size() != 3) {
      j.fail(cp, "3 control points [[x0, y0], [x1, y1], [x2, y2]]", describe_json(cv));
    }
    Point2 p0 = j.point(cv.items[0], index(cp, 0)), p1 = j.point(cv.items[1], index(cp, 1)),
           p2 = j.point(cv.items[2], index(cp, 2));
    FT w = j.positive(j.require(v, path, "weight", "a number > 0 (< 1 ellipse, 1 parabola, > 1 hyperbola)"),
                      join(path, "weight"));
    t.conic = checked(j, cp, "non-collinear control points", [&] { return gc::make_conic_bezier(p0, p1, p2, w); });
  } else if (type == "polyline") {
    j.warn_unknown(v, path, {"id", "type", "points", "fillets"});
    t.kind = CurveTerrain::Kind::Polyline;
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
    t.polyline = checked(j, v.find("fillets") ? fp : pp,
                         "vertices with x strictly increasing and fillets that fit on their legs",
                         [&] { return gc::make_fillet_polyline(pts, radii); });
  } else {
    POISE_ASSERT(type == "ellipse");
    j.warn_unknown(v, path, {"id", "type", "center", "semi_axes", "side"});
    t.kind = CurveTerrain::Kind::Ellipse;
    Point2 c = j.point(j.require(v, path, "center", "[x, y]"), join(path, "center"));
    auto ab = j.pair(j.require(v, path, "semi_axes", "[a, b] > 0"), join(path, "semi_axes"), "[a, b]");
    t.ellipse = checked(j, join(path, "semi_axes"), "semi-axes a, b > 0",
                        [&] { return gc::make_ellipse(c, ab.first, ab.second); });
    const JsonValue& side = j.require(v, path, "side", "\"hill\" or \"valley\"");
    if (side.kind != Kind::String || (side.text != "hill" && side.text != "valley")) {
      j.fail(join(path, "side"), "\"hill\" or \"valley\"", describe_json(side));
    }
    t.hill = side.text == "hill";
  }
  return t;
}


std::string curve_piece_type(const CurveTerrain& t) {
  switch (t.kind) {
    case CurveTerrain::Kind::Polynomial: return "polynomial";
    case CurveTerrain::Kind::Spline: return "spline";
    case CurveTerrain::Kind::Conic: return "conic";
    case CurveTerrain::Kind::Ellipse: return "ellipse";
    case CurveTerrain::Kind::Polyline: return "polyline";
  }
  return "";
}


std::string curve_sole_type(const CurveSole& s) {
  switch (s.kind) {
    case CurveSole::Kind::Ellipse: return "ellipse";
    case CurveSole::Kind::Polynomial: return "polynomial";
    case CurveSole::Kind::Spline: return "spline";
  }
  return "";
}


void draw_curve_piece(const CurveTerrain& t, TerrainPiece& draw) {
  draw.kind = TerrainPiece::Kind::Polyline;
  switch (t.kind) {
    case CurveTerrain::Kind::Polynomial:
      draw.points = exact_points(gc::sample(t.polynomial, kSamples));
      break;
    case CurveTerrain::Kind::Spline:
      draw.points = exact_points(gc::sample(t.spline, std::max<int>(kSamples, 8 * static_cast<int>(t.spline.x.size()))));
      break;
    case CurveTerrain::Kind::Conic:
      draw.points = exact_points(gc::sample(t.conic, kSamples));
      break;
    case CurveTerrain::Kind::Polyline:
      draw.points = exact_points(gc::sample(t.polyline, 32));
      break;
    case CurveTerrain::Kind::Ellipse:
      draw.hill = t.hill;
      draw.kind = TerrainPiece::Kind::Outline;
      draw.points = exact_points(gc::sample(t.ellipse, kSamples));
      break;
  }
}


GroundPlacement place_on_curve(const Diagnostics& j, const CurveTerrain& t, const FootSpec& v,
                               const std::string& path) {
  gc::Jet jet;
  bool outward = false;  // the normal is −N (ellipse hill) instead of the left normal N
  auto forbid = [&](std::initializer_list<const char*> keys) {
    for (const char* key : keys) {
      if (std::optional<std::string> shown = placement_field(v, key)) {
        j.fail(join(path, key), "no " + std::string(key) + " on this curve piece (see README.md, Generic curves)",
               *shown);
      }
    }
  };
  if (t.kind == CurveTerrain::Kind::Polyline) {
    forbid({"at_deg", "step", "tilt_deg"});
    if (v.x.has_value() == v.vertex.has_value()) {
      j.fail(join(path, "x"), "exactly one of x (on a straight leg) and vertex with t (on that vertex's fillet)",
             v.x ? "both" : "neither");
    }
    gc::GroundPoint q;
    if (v.x) {
      if (v.t) {
        j.fail(join(path, "t"), "t only with vertex (the fillet parameter)", exact_text(*v.t));
      }
      q = checked(j, join(path, "x"), "an abscissa on a straight leg of the polyline",
                  [&] { return gc::at_x(t.polyline, *v.x); });
    } else {
      const long k = *v.vertex;
      const std::size_t n = t.polyline.points.size();
      if (k < 1 || k >= static_cast<long>(n) - 1 ||
          !CGAL::is_positive(t.polyline.fillets[static_cast<std::size_t>(k)].radius)) {
        j.fail(join(path, "vertex"), "the index of an interior vertex with a fillet (1 to " + std::to_string(n - 2) + ")",
               std::to_string(k));
      }
      if (!v.t) {
        j.fail(join(path, "t"), "a number in (0, 1) (the position along the fillet)", "missing");
      }
      q = checked(j, join(path, "t"), "a fillet parameter t in (0, 1) (its ends are the tangent points)",
                  [&] { return gc::on_fillet(t.polyline, static_cast<std::size_t>(k), *v.t); });
    }
    GroundPlacement g;
    g.p_W = q.p;
    g.p_root = q.p_root;
    g.n_W = q.n;
    g.n_root = q.n_root;
    // on a fillet |n| = 1 (exactly, and n_W too): concave (centre on the body side) σ = ρ = +r, convex −r
    if (q.centre) {
      g.ground = stability::Curve::centred(q.convex ? -q.radius : q.radius);
      g.ground.rho = *g.ground.sigma;
    }
    return g;
  }
  if (t.kind == CurveTerrain::Kind::Polynomial || t.kind == CurveTerrain::Kind::Spline) {
    forbid({"t", "at_deg", "step", "tilt_deg"});
    std::string xp = join(path, "x");
    if (!v.x) {
      j.fail(xp, "a number (the placement abscissa [m])", "missing");
    }
    const FT x = *v.x;
    FT lo = t.kind == CurveTerrain::Kind::Polynomial ? t.polynomial.from : t.spline.x.front();
    FT hi = t.kind == CurveTerrain::Kind::Polynomial ? t.polynomial.to : t.spline.x.back();
    if (x < lo || hi < x) {
      j.fail(xp, "an abscissa in [" + geom::to_rational_string(lo) + ", " + geom::to_rational_string(hi) + "]",
             exact_text(x));
    }
    jet = t.kind == CurveTerrain::Kind::Polynomial ? gc::jet(t.polynomial, x) : gc::jet(t.spline, x);
  } else if (t.kind == CurveTerrain::Kind::Conic) {
    forbid({"x", "at_deg", "step", "tilt_deg"});
    std::string tp = join(path, "t");
    if (!v.t) {
      j.fail(tp, "a number in [0, 1] (the Bezier parameter)", "missing");
    }
    const FT u = *v.t;
    if (CGAL::is_negative(u) || FT(1) < u) {
      j.fail(tp, "a Bezier parameter in [0, 1]", exact_text(u));
    }
    jet = gc::jet(t.conic, u);
  } else {
    forbid({"x", "step", "tilt_deg"});
    if (v.t.has_value() == v.angle.has_value()) {
      j.fail(join(path, "at_deg"), "exactly one of at_deg (the ellipse angle θ) and t (= tan(θ/2))",
             v.t ? "both" : "neither");
    }
    const Vector2 u = v.t ? gc::unit_from_half_tangent(*v.t) : *v.angle;
    jet = checked(j, join(path, "at_deg"), "a rational unit vector (cos θ, sin θ)", [&] { return gc::jet_at(t.ellipse, u); });
    outward = t.hill;
  }
  gc::Osculating o = checked(j, path, "a regular curve point", [&] { return gc::osculating(jet); });
  GroundPlacement g;
  g.p_W = o.p;
  g.n_W = outward ? -o.normal_left : o.normal_left;
  g.ground = side(o, g.n_W);
  return g;
}


// the sole point as a unit vector from degrees within [-720, 720]
std::optional<Vector2> unit_from_deg_field(JsonChecker& j, const JsonValue& foot, const std::string& path,
                                           const char* key) {
  const JsonValue* dv = foot.find(key);
  if (!dv) {
    return std::nullopt;
  }
  FT deg = j.number(*dv, join(path, key));
  if (CGAL::abs(deg) > FT(720)) {
    j.fail(join(path, key), "an angle within [-720, 720] degrees", describe_json(*dv));
  }
  return geom::unit_vector_from_deg(deg);
}


CurveSole read_curve_sole(JsonChecker& j, const JsonValue& v, const std::string& path, const std::string& type,
                          const std::string& foot_id) {
  CurveSole s;
  if (type == "ellipse") {
    s.kind = CurveSole::Kind::Ellipse;
    auto ab = j.pair(j.require(v, path, "semi_axes", "[a, b] > 0 (the sole's semi-axes [m])"), join(path, "semi_axes"),
                     "[a, b]");
    Point2 c = v.find("center") ? j.point(*v.find("center"), join(path, "center")) : Point2(0, 0);
    s.ellipse = checked(j, join(path, "semi_axes"), "semi-axes a, b > 0",
                        [&] { return gc::make_ellipse(c, ab.first, ab.second); });
  } else if (type == "polynomial") {
    s.kind = CurveSole::Kind::Polynomial;
    const JsonValue* sole = v.find("sole");
    s.polynomial = read_polynomial(j, sole ? *sole : v, sole ? join(path, "sole") : path);
  } else {
    s.kind = CurveSole::Kind::Spline;
    const JsonValue* sole = v.find("sole");
    s.spline = read_spline(j, sole ? *sole : v, sole ? join(path, "sole") : path);
  }
  if (const JsonValue* tang = v.find("tangency")) {
    if (tang->kind != Kind::Bool) {
      j.fail(join(path, "tangency"), "true or false", describe_json(*tang));
    }
    s.tangency = tang->boolean;
  }
  s.frame_rotation = unit_from_deg_field(j, v, path, "angle_deg");
  if (const JsonValue* tv = v.find("sole_t")) {
    s.point_t = j.number(*tv, join(path, "sole_t"));
  }
  if (type == "ellipse") {
    if ((s.point_angle = unit_from_deg_field(j, v, path, "sole_deg"))) {
      j.note(join(path, "sole_deg"), "foot " + foot_id + ": the sole point is a rational unit vector within 1e-15 rad "
                                     "of " + describe_json(*v.find("sole_deg")) + " degrees");
    }
  } else if (v.find("sole_deg")) {
    s.point_angle = unit_from_deg_field(j, v, path, "sole_deg");
  }
  if (const JsonValue* xv = v.find("sole_x")) {
    s.point_x = j.number(*xv, join(path, "sole_x"));
  }
  return s;
}


stability::Curve place_sole(Diagnostics& j, const FootSpec& v, const std::string& foot_id, const std::string& path,
                            const GroundPlacement& g, FootShape& f) {
  const CurveSole& sole = v.sole;
  const std::string type = curve_sole_type(sole);
  // the sole in F: ellipse (CCW, left normal inward) or a graph with the foot above it; both have the
  // outward normal −N
  const gc::Ellipse& e = sole.ellipse;
  const gc::PolynomialGraph& poly = sole.polynomial;
  const gc::CubicSpline& spline = sole.spline;
  auto graph_jet = [&](const FT& x) { return type == "polynomial" ? gc::jet(poly, x) : gc::jet(spline, x); };
  const FT glo = type == "polynomial" ? poly.from : (type == "spline" ? spline.x.front() : FT(0));
  const FT ghi = type == "polynomial" ? poly.to : (type == "spline" ? spline.x.back() : FT(0));
  auto vec = [](const Vector2& d) {
    return "(" + geom::to_rational_string(d.x()) + ", " + geom::to_rational_string(d.y()) + ")";
  };

  // the exact normal's squared length: σ = ρ/|n| depends on the direction through nothing else
  FT q_n = g.n_W.squared_length();
  if (g.n_root) {
    const std::optional<FT> q = geom::rational_value(g.n_root->x * g.n_root->x + g.n_root->y * g.n_root->y);
    POISE_CHECK_ARG(q && *q == q_n, "place_sole: an irrational normal needs a rational stand-in of its length");
  }
  // the sole point: given, or by tangency with the foot frame at angle_deg
  gc::Jet sj;
  if (!sole.tangency && sole.frame_rotation) {
    j.fail(join(path, "angle_deg"), "angle_deg only with \"tangency\": true (else the sole point fixes the angle)",
           "the angle (cos, sin) = " + vec(*sole.frame_rotation));
  }
  if (sole.tangency) {
    if (sole.point_angle) {
      j.fail(join(path, "sole_deg"), "no sole point with \"tangency\": true (the builder finds it)",
             "the angle (cos, sin) = " + vec(*sole.point_angle));
    }
    if (sole.point_t) {
      j.fail(join(path, "sole_t"), "no sole point with \"tangency\": true (the builder finds it)",
             exact_text(*sole.point_t));
    }
    if (sole.point_x) {
      j.fail(join(path, "sole_x"), "no sole point with \"tangency\": true (the builder finds it)",
             exact_text(*sole.point_x));
    }
    const Vector2 R0 = sole.frame_rotation.value_or(Vector2(1, 0));
    if (R0.squared_length() != FT(1)) {
      j.fail(join(path, "angle_deg"), "a rational unit vector (cos, sin)", vec(R0));
    }
    if (g.n_root) {
      j.note(join(path, "tangency"),
             "foot " + foot_id + ": the terrain normal here is irrational; the sole touches at its tangent point "
             "for the rational unit normal within 1e-15 rad of it, turned by less than 1e-15 rad from its frame "
             "angle (angle_deg, default 0) to touch along the exact normal (the analysis is exact for that pose)");
    }
    // required outward sole normal in F: R0ᵀ(−n) (the stand-in n_W on an irrational normal: of the same length)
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
        // the tangent point S = c + (a u_x, b u_y), u = d/√D (D = a²m_x² + b²m_y²), is irrational, but the
        // contact is the terrain's point and normal, and the sole's curvature there is exact: the radius of
        // curvature of the ellipse where its outward unit normal is m̂ is a²b²/(a²m̂_x² + b²m̂_y²)^{3/2} =
        // a²b²|m|³/D^{3/2}, along n (|m| = |n|), so σ = ρ/|n| = a²b²q/D^{3/2} = (a²b²q/D²)·√D, q = n·n
        const FT D = d.squared_length(), q = q_n;
        const geom::Root sigma = geom::sqrt_root(D) * (e.a * e.a * e.b * e.b * q / (D * D));
        // the foot frame (drawing only): F rotated by R0 with S on the contact point, S in doubles
        const double sq = std::sqrt(geom::to_double(D));
        const double sx = geom::to_double(e.centre.x()) + geom::to_double(e.a) * geom::to_double(d.x()) / sq;
        const double sy = geom::to_double(e.centre.y()) + geom::to_double(e.b) * geom::to_double(d.y()) / sq;
        if (!place_frame_double(R0, g.p_W, sx, sy, f)) {
          j.fail(join(path, "tangency"), "a sole and terrain within double range (the foot is drawn in doubles)",
                 "a sole or normal beyond double range (give sole_t instead)");
        }
        draw_sole(sole, R0, f);
        return stability::Curve::centred(sigma);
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
                 ? "foot " + foot_id + ": the tangent sole point x = " + geom::to_rational_string(xr) +
                       " (foot frame) is exact (a rational root)"
                 : "foot " + foot_id + ": the tangent sole point is a root of a higher-degree equation; the sole "
                   "touches instead at the rational x = " + geom::to_rational_string(xr) + " (foot frame, " +
                   geom::to_decimal_string(xr) + " m), " + within);
      sj = graph_jet(xr);
    }
  } else if (type == "ellipse") {
    if (sole.point_angle && sole.point_t) {
      j.fail(join(path, "sole_t"), "at most one of sole_deg and sole_t", "both");
    }
    Vector2 u(0, -1);  // default: the bottom vertex
    if (sole.point_t) {
      u = gc::unit_from_half_tangent(*sole.point_t);
    } else if (sole.point_angle) {
      u = *sole.point_angle;
    }
    sj = checked(j, join(path, "sole_deg"), "a rational unit vector (cos θ, sin θ)", [&] { return gc::jet_at(e, u); });
  } else {
    std::string xp = join(path, "sole_x");
    const FT x = sole.point_x.value_or(FT(0));
    if (x < glo || ghi < x) {
      j.fail(xp, "a sole abscissa in [" + geom::to_rational_string(glo) + ", " + geom::to_rational_string(ghi) + "]",
             sole.point_x ? exact_text(x) : "missing (default 0)");
    }
    sj = graph_jet(x);
  }
  gc::Osculating so = checked(j, path, "a regular sole point", [&] { return gc::osculating(sj); });

  // the pose: R aligns the sole's inward normal N_F with the terrain normal n; S_F lands on the contact point
  bool exact = false;
  const Vector2 R = aligning_rotation(so.normal_left, g.n_W, exact);
  const Vector2 p_WF = (g.p_W - CGAL::ORIGIN) - rotate(R, so.p - CGAL::ORIGIN);
  // the sole's centre S + λN_F lands at P + λ|N_F|/|n|·n (R N_F = (|N_F|/|n|) n): σ = λ|N_F|/|n| =
  // (λ/q)·√(N_F²·q), q = n·n, exact whatever the rotation; the placed frame is for drawing only
  const FT Q = so.normal_left.squared_length() * q_n;
  if (!exact || g.n_root) {
    // an irrational normal: R (onto the stand-in n_W) only draws; σ from |n| as above
    if (!exact) certify_rotation(j, path, R, so.normal_left, g.n_W);
    // the rational rotation R within 1e-14 rad of the exact one places the drawn sole
    f.centre_W = CGAL::ORIGIN + p_WF;
    draw_sole(sole, R, f);
    if (!so.lambda) {
      return stability::Curve::line();
    }
    return stability::Curve::centred(geom::sqrt_root(Q) * (*so.lambda / q_n));
  }
  f.centre_W = CGAL::ORIGIN + p_WF;
  stability::Curve body = stability::Curve::line();
  if (so.centre) {
    // c_W − p_W = R(centre − S) exactly, whatever p_W is: exact also where g.p_W is the rational stand-in of an
    // algebraic placement point (g.p_root)
    const Point2 c_W = CGAL::ORIGIN + p_WF + rotate(R, *so.centre - CGAL::ORIGIN);
    FT sigma = ((c_W - g.p_W) * g.n_W) / g.n_W.squared_length();
    body = stability::Curve::centred(sigma);
    FT len;
    if (geom::exact_sqrt(g.n_W.squared_length(), len)) {
      body.rho = sigma * len;
    }
  }
  draw_sole(sole, R, f);
  return body;
}

}  // namespace poise::io
