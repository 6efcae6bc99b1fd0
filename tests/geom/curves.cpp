// Osculating data of the curve types against closed forms (evolutes), exactly where the closed form is
// rational, and a spline against the circle it samples.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"
#include "poise/geom/curves/conic_bezier.hpp"
#include "poise/geom/curves/cubic_spline.hpp"
#include "poise/geom/curves/ellipse.hpp"
#include "poise/geom/curves/polynomial.hpp"

using namespace poise::geom;
using namespace poise::geom::curves;

namespace {
FT q(long n, long d = 1) { return FT(n) / FT(d); }
}  // namespace

TEST_CASE("polynomial graph: parabola y = x^2 has the evolute C = (-4x^3, 3x^2 + 1/2)", "[curves]") {
  PolynomialGraph g = make_polynomial_graph({0, 0, 1}, -3, 3);
  for (FT x : {q(0), q(1, 3), q(-2), q(7, 5)}) {
    Osculating o = osculating(jet(g, x));
    CHECK(o.p == Point2(x, x * x));
    CHECK(CGAL::is_zero(cross(o.normal_left, Vector2(-2 * x, 1))));  // normal ∥ (−p', 1)
    REQUIRE(o.centre);
    // closed form of the parabola's evolute (independent of the jet formula)
    CHECK(*o.centre == Point2(FT(-4) * x * x * x, FT(3) * x * x + q(1, 2)));
  }
}

TEST_CASE("polynomial graph: cubic, the issue's C = P + (1 + p'^2)/p'' (-p', 1), inflection has no centre", "[curves]") {
  // p = 1 − x + 2x³/3: p' = −1 + 2x², p'' = 4x
  PolynomialGraph g = make_polynomial_graph({1, -1, 0, q(2, 3)}, -1, 1);
  FT x = q(1, 2);
  FT p = 1 - x + q(2, 3) * x * x * x, p1 = -1 + 2 * x * x, p2 = 4 * x;
  Osculating o = osculating(jet(g, x));
  CHECK(o.p == Point2(x, p));
  REQUIRE(o.centre);
  CHECK(*o.centre == Point2(x, p) + ((1 + p1 * p1) / p2) * Vector2(-p1, 1));
  CHECK_FALSE(osculating(jet(g, FT(0))).centre);  // p''(0) = 0
  CHECK_THROWS_AS(make_polynomial_graph({1}, 1, 1), poise::InvalidArgument);
}

TEST_CASE("ellipse: vertices and a generic point against the evolute", "[curves]") {
  const FT a = 3, b = 2;
  Ellipse e = make_ellipse(Point2(1, -1), a, b);
  // vertex (a, 0): radius b²/a, centre at distance b²/a inside
  Osculating v0 = osculating(jet_at(e, Vector2(1, 0)));
  CHECK(v0.p == Point2(4, -1));
  CHECK(*v0.centre == Point2(1 + a - b * b / a, -1));
  // vertex (0, b): radius a²/b
  Osculating v1 = osculating(jet_at(e, Vector2(0, 1)));
  CHECK(*v1.centre == Point2(1, -1 + b - a * a / b));
  // generic (cos, sin) = (3/5, 4/5): evolute ((a²−b²)/a cos³, (b²−a²)/b sin³) about the centre
  const FT c = q(3, 5), s = q(4, 5);
  Osculating g = osculating(jet_at(e, Vector2(c, s)));
  CHECK(g.p == Point2(1 + a * c, -1 + b * s));
  CHECK(*g.centre == Point2(1 + (a * a - b * b) / a * c * c * c, -1 + (b * b - a * a) / b * s * s * s));
  // the outward normal (b cos, a sin) is minus the left normal (CCW parametrisation)
  CHECK(CGAL::is_zero(cross(g.normal_left, Vector2(b * c, a * s))));
  CHECK(CGAL::is_negative(g.normal_left * Vector2(b * c, a * s)));
  // half-angle parametrisation: t = 1/2 → (3/5, 4/5)
  CHECK(unit_from_half_tangent(q(1, 2)) == Vector2(c, s));
  CHECK_THROWS_AS(jet_at(e, Vector2(1, 1)), poise::InvalidArgument);
}

TEST_CASE("conic Bezier: a parabola (w = 1) and a circular arc (w = cos of the half angle)", "[curves]") {
  // (−1,1), (0,−1), (1,1), w = 1 is y = x², x = 2t − 1: same evolute as the parabola
  ConicBezier p = make_conic_bezier(Point2(-1, 1), Point2(0, -1), Point2(1, 1), 1);
  for (FT t : {q(0), q(1, 4), q(1, 2), q(5, 7)}) {
    Osculating o = osculating(jet(p, t));
    FT x = 2 * t - 1;
    CHECK(o.p == Point2(x, x * x));
    CHECK(*o.centre == Point2(FT(-4) * x * x * x, FT(3) * x * x + q(1, 2)));
  }
  // unit circle arc of half angle θ, cos θ = 3/5: every point on the circle, every centre the origin
  ConicBezier c = make_conic_bezier(Point2(q(3, 5), q(-4, 5)), Point2(q(5, 3), 0), Point2(q(3, 5), q(4, 5)), q(3, 5));
  for (FT t : {q(0), q(1, 3), q(1, 2), q(9, 10), q(1)}) {
    Osculating o = osculating(jet(c, t));
    CHECK((o.p - CGAL::ORIGIN).squared_length() == FT(1));
    CHECK(*o.centre == Point2(0, 0));
  }
  // hyperbola branch (w > 1): the osculating circle is tangent (its centre on the normal line)
  ConicBezier h = make_conic_bezier(Point2(0, 0), Point2(1, 2), Point2(2, 0), 3);
  Osculating o = osculating(jet(h, q(1, 3)));
  CHECK(CGAL::is_zero(cross(*o.centre - o.p, o.normal_left)));
  CHECK_THROWS_AS(make_conic_bezier(Point2(0, 0), Point2(1, 1), Point2(2, 2), 1), poise::InvalidArgument);
}

TEST_CASE("cubic spline: reproduces a cubic exactly with clamped ends; natural ends have s'' = 0", "[curves]") {
  // s through 5 points of p = x³ − x with p' at both ends: the spline is p itself (uniqueness)
  auto p = [](const FT& x) { return x * x * x - x; };
  std::vector<FT> xs{-2, q(-1, 2), 0, q(1, 3), 2}, ys;
  for (const FT& x : xs) ys.push_back(p(x));
  CubicSpline s = make_cubic_spline(xs, ys, FT(11), FT(11));  // p'(±2) = 3·4 − 1
  for (FT x : {q(-3, 2), q(1, 7), q(3, 2)}) {
    Jet j = jet(s, x);
    CHECK(j.r == Point2(x, p(x)));
    CHECK(j.d1 == Vector2(1, 3 * x * x - 1));
    CHECK(j.d2 == Vector2(0, 6 * x));
  }
  CubicSpline n = make_cubic_spline(xs, ys);
  CHECK(CGAL::is_zero(jet(n, FT(-2)).d2.y()));
  CHECK(CGAL::is_zero(jet(n, FT(2)).d2.y()));
  CHECK(jet(n, q(1, 3)).r == Point2(q(1, 3), p(q(1, 3))));  // interpolates
  CHECK_THROWS_AS(jet(n, FT(3)), poise::InvalidArgument);
  CHECK_THROWS_AS(make_cubic_spline({0, 0}, {1, 2}), poise::InvalidArgument);
}

TEST_CASE("cubic spline through points on the unit circle approaches the circle", "[curves]") {
  // 41 rational points (x, y) = ((1−t²)/(1+t²), 2t/(1+t²)) of the upper half circle, x within about ±0.8
  std::vector<FT> xs, ys;
  for (int k = 0; k <= 40; ++k) {
    // θ ∈ [0.2π, 0.8π]: t = tan(θ/2) over [tan 0.1π, tan 0.4π], rounded to rationals (points stay on the circle)
    double th = poise::kPi * (0.8 - 0.6 * k / 40.0);
    Vector2 u = unit_from_half_tangent(FT(std::tan(th / 2)));
    xs.push_back(u.x());
    ys.push_back(u.y());
  }
  CubicSpline s = make_cubic_spline(xs, ys);
  for (double x : {-0.5, -0.1, 0.3, 0.55}) {
    Osculating o = osculating(jet(s, FT(x)));
    REQUIRE(o.centre);
    // closed form: the circle y = sqrt(1 − x²), normal (x, y), centre (0, 0)
    CHECK(to_double(o.p.y()) == Approx(std::sqrt(1 - x * x)).margin(1e-5));
    double nx = to_double(o.normal_left.x()), ny = to_double(o.normal_left.y()), l = std::hypot(nx, ny);
    // the left normal (−s', 1) of a left-to-right graph points up, as the circle's outward normal does
    CHECK(nx / l == Approx(x).margin(1e-3));
    CHECK(ny / l == Approx(std::sqrt(1 - x * x)).margin(1e-3));
    CHECK(std::hypot(to_double(o.centre->x()), to_double(o.centre->y())) == Approx(0).margin(2e-2));
  }
}

TEST_CASE("sigma_along: centre = p + sigma n for either orientation of n", "[curves]") {
  PolynomialGraph g = make_polynomial_graph({0, 0, 1}, -1, 1);
  Osculating o = osculating(jet(g, q(1, 2)));
  Vector2 n(-1, 1);  // (−p', 1) at x = 1/2
  FT s = *sigma_along(o, n), s2 = *sigma_along(o, -3 * n);
  CHECK(o.p + s * n == *o.centre);
  CHECK(o.p + s2 * (-3 * n) == *o.centre);
  CHECK_THROWS_AS(sigma_along(o, Vector2(1, 0)), poise::InvalidArgument);
}

// ---- polyline with fillets ---------------------------------------------------------------------------------
#include "poise/geom/curves/fillet_polyline.hpp"

namespace {
// a rational point of the exact fillet data (rational legs)
Point2 rp(const RootPoint& p) {
  REQUIRE(rational_value(p.x));
  REQUIRE(rational_value(p.y));
  return Point2(*rational_value(p.x), *rational_value(p.y));
}
Root rcross(const Vector2& d, const RootPoint& a, const Point2& o) { return (a.x - o.x()) * d.y() - (a.y - o.y()) * d.x(); }
Root rdot(const Vector2& d, const RootPoint& a, const Point2& o) { return (a.x - o.x()) * d.x() + (a.y - o.y()) * d.y(); }
Root dist2(const RootPoint& a, const RootPoint& b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }
}  // namespace

TEST_CASE("fillet polyline: a right-angle corner's fillet centre is at (r, r) from its legs", "[curves]") {
  // legs along (3, 4) and (4, −3) (rational lengths 5): a convex right angle at V = (3, 4); and a concave one
  // at V = (3, 0) between (3, −4) and (4, 3). Closed form: the square on the legs, C = V + r(d̂_out − d̂_in),
  // tangent points V − r d̂_in and V + r d̂_out (tan 45° = 1).
  for (bool convex : {true, false}) {
    const Point2 a = convex ? Point2(0, 0) : Point2(0, 4), v = convex ? Point2(3, 4) : Point2(3, 0),
                 b = convex ? Point2(7, 1) : Point2(7, 3);
    const FT r = q(1, 2);
    FilletPolyline p = make_fillet_polyline({a, v, b}, {r});
    const Fillet& f = p.fillets[1];
    const Vector2 din = (v - a) / FT(5), dout = (b - v) / FT(5);
    CHECK(f.rational);
    CHECK(f.convex == convex);
    CHECK(f.tan_half == FT(1));
    CHECK(rp(f.t_in) == v - r * din);
    CHECK(rp(f.t_out) == v + r * dout);
    const Point2 c = rp(f.centre);
    CHECK(c == v + r * (dout - din));
    // (r, r) in the legs' frame: distance r from each leg's line, on the inside of the turn
    CHECK(cross(din, c - a) * cross(din, c - a) == r * r);
    CHECK(cross(dout, c - v) * cross(dout, c - v) == r * r);
    CHECK(CGAL::is_negative(cross(din, c - a)) == convex);
  }
}

TEST_CASE("fillet polyline: a generic angle, tangent distance r tan(phi/2), centre r/cos(phi/2) from V", "[curves]") {
  // legs (1, 0) then (7, 24)/25: cos φ = 7/25, tan(φ/2) = sin φ/(1 + cos φ) = (24/25)/(32/25) = 3/4
  const FT r = 1;
  FilletPolyline p = make_fillet_polyline({Point2(-2, 0), Point2(0, 0), Point2(7, 24)}, {r});
  const Fillet& f = p.fillets[1];
  CHECK(f.tan_half == q(3, 4));
  CHECK(rp(f.t_in) == Point2(q(-3, 4), 0));
  const Point2 c = rp(f.centre);
  CHECK(c == Point2(q(-3, 4), 1));
  // |VC|² = r²/cos²(φ/2) = r²(1 + tan²(φ/2)) = 25/16
  CHECK((c - CGAL::ORIGIN).squared_length() == q(25, 16));
  CHECK((rp(f.t_out) - c).squared_length() == r * r);
  // the bisector point: tan(φ/4) = 1/3 (2·(1/3)/(1 − 1/9) = 3/4), so s = (1/3)/(3/4) = 4/9 turns the normal by
  // φ/2: the point lies on the line VC at distance r from C, P = C − r (C − V)/|C − V| = (−3/20, 1/5)
  GroundPoint g = on_fillet(p, 1, q(4, 9));
  CHECK(g.p == Point2(q(-3, 20), q(1, 5)));
  CHECK_FALSE(g.p_root);
  CHECK_FALSE(g.n_root);
  CHECK(CGAL::is_zero(cross(g.n, c - g.p)));
  CHECK(CGAL::is_positive(g.n * (c - g.p)));  // concave: the centre on the body side
  CHECK_FALSE(g.convex);
  REQUIRE(g.centre);
  CHECK(g.radius == r);
  for (FT s : {q(1, 100), q(1, 3), q(99, 100)}) {
    GroundPoint h = on_fillet(p, 1, s);
    CHECK((h.p - c).squared_length() == r * r);
    CHECK(h.n.squared_length() == FT(1));
    CHECK(f.t_in.x < h.p.x());
    CHECK(h.p.x() < f.t_out.x);
  }
  // the legs: exact points and left normals
  GroundPoint l = at_x(p, q(-3, 2));
  CHECK(l.p == Point2(q(-3, 2), 0));
  CHECK(!l.centre);
  CHECK(CGAL::is_zero(cross(l.n, Vector2(0, 1))));
  GroundPoint m = at_x(p, FT(5));
  CHECK(m.p == Point2(5, FT(24) * 5 / 7));
  CHECK(CGAL::is_zero(m.n * Vector2(7, 24)));
}

TEST_CASE("fillet polyline: legs of irrational length give the exact fillet in the field of their lengths", "[curves]") {
  // the symmetric valley |x| with r = 1: closed form C = (0, √2) (r/cos 45°), tangent points (∓1/√2, 1/√2),
  // tan(φ/2) = tan 45° = 1
  {
    FilletPolyline p = make_fillet_polyline({Point2(-1, 1), Point2(0, 0), Point2(1, 1)}, {FT(1)});
    const Fillet& f = p.fillets[1];
    const Root s2 = sqrt_root(FT(2));
    CHECK_FALSE(f.rational);
    CHECK(f.tan_half == FT(1));
    CHECK(f.centre.x == FT(0));
    CHECK(f.centre.y == s2);
    CHECK(f.t_in.x == -s2 / FT(2));
    CHECK(f.t_in.y == s2 / FT(2));
    CHECK(f.t_out.x == s2 / FT(2));
    CHECK(dist2(f.t_in, f.centre) == FT(1));
  }
  // legs d_in = (1, −2) (|d| = √5) and d_out = (3, 1) (|d| = √10) at V = (0, 0), r = 1/3: the fillet in
  // Q(√2, √5). Independent checks: the centre is r from both leg lines, ((C − V)·n)² = r²(n·n) for the legs'
  // normals n = (2, 1) and (−1, 3) (not the builder's unit normals); each tangent point lies on its leg
  // ((T − V) × d = 0) at the foot of the centre's perpendicular ((T − C)·d = 0); and the half-angle identity
  // tan²(φ/2)(1 + cos φ) = 1 − cos φ with cos φ = d_in·d_out/(|d_in||d_out|) = 1/√50
  const FT r = q(1, 3);
  const Point2 V(0, 0);
  const Vector2 din(1, -2), dout(3, 1);
  FilletPolyline p = make_fillet_polyline({V - din, V, V + dout}, {r});
  const Fillet& f = p.fillets[1];
  CHECK_FALSE(f.rational);
  CHECK_FALSE(f.convex);  // a left turn: a valley, the centre above
  for (const Vector2& n : {Vector2(2, 1), Vector2(-1, 3)}) {
    const Root d = rdot(n, f.centre, V);
    CHECK(d * d == r * r * n.squared_length());
    CHECK(CGAL::is_positive(d));  // on the body side of both legs
  }
  CHECK(CGAL::is_zero(rcross(din, f.t_in, V)));
  CHECK(CGAL::is_zero(rcross(dout, f.t_out, V)));
  CHECK(CGAL::is_zero((f.t_in.x - f.centre.x) * din.x() + (f.t_in.y - f.centre.y) * din.y()));
  CHECK(CGAL::is_zero((f.t_out.x - f.centre.x) * dout.x() + (f.t_out.y - f.centre.y) * dout.y()));
  CHECK(dist2(f.t_in, f.centre) == r * r);
  const Root cos_phi = Root(FT(1)) / sqrt_root(FT(50));
  CHECK(f.tan_half * f.tan_half * (Root(1) + cos_phi) == Root(1) - cos_phi);
  CHECK(to_string(join(f.centre.x.field(), f.centre.y.field())) == "Q(sqrt(2), sqrt(5))");
  // a point on it at t: the unit normal u there is irrational, exact in the legs' field (n_root), the point
  // exact on the circle (p_root). Independent route: tan(φ/2) = (1 − cos φ)/sin φ = (√50 − 1)/7 from
  // cos φ = 1/√50, sin φ = (d_in × d_out)/(|d_in||d_out|) = 7/√50, and u = the incoming leg's left normal
  // (2, 1)/√5 turned by θ with tan(θ/2) = s·tan(φ/2), (cos θ, sin θ) = (1 − τ², 2τ)/(1 + τ²)
  const Root tan_half_by_hand = (sqrt_root(FT(50)) - Root(1)) / FT(7);
  CHECK(f.tan_half == tan_half_by_hand);
  for (FT s : {q(1, 1000), q(1, 2), q(999, 1000)}) {
    GroundPoint g = on_fillet(p, 1, s);
    REQUIRE(g.n_root);
    REQUIRE(g.p_root);
    const Root tau = tan_half_by_hand * s, d = Root(1) + tau * tau;
    const Root c = (Root(1) - tau * tau) / d, sn = Root(2) * tau / d;
    const Root ux = Root(2) / sqrt_root(FT(5)), uy = Root(1) / sqrt_root(FT(5));
    CHECK(g.n_root->x == c * ux - sn * uy);
    CHECK(g.n_root->y == sn * ux + c * uy);
    CHECK(g.n_root->x * g.n_root->x + g.n_root->y * g.n_root->y == FT(1));
    CHECK(dist2(*g.p_root, f.centre) == r * r);
    CHECK(f.centre.x - g.p_root->x == r * g.n_root->x);  // C = P + r u (concave)
    CHECK(f.centre.y - g.p_root->y == r * g.n_root->y);
    CHECK(f.t_in.x < g.p_root->x);
    CHECK(g.p_root->x < f.t_out.x);
    // the rational stand-ins: n_W a unit vector within 1e-15 rad of u (|n_W × u| < 1e-15, same side, exactly),
    // p_WC within 1e-15 m
    CHECK(g.n.squared_length() == FT(1));
    const Root sin_err = Root(g.n.x()) * g.n_root->y - Root(g.n.y()) * g.n_root->x;
    CHECK(sin_err * sin_err < Root(FT(1) / FT(1e30)));
    CHECK(CGAL::is_positive(Root(g.n.x()) * g.n_root->x + Root(g.n.y()) * g.n_root->y));
    CHECK(std::hypot(to_double(g.p_root->x - g.p.x()), to_double(g.p_root->y - g.p.y())) < 1e-15);
    // and u in long double: turned from the incoming leg's by θ = 2 atan(s tan(φ/2)) (φ by acos)
    const long double phi = std::acos(1.0L / std::sqrt(50.0L));
    const long double a = std::atan2(1.0L, 2.0L) + 2 * std::atan(static_cast<long double>(to_double(s)) * std::tan(phi / 2));
    CHECK(std::fabs(std::atan2(static_cast<long double>(to_double(g.n_root->y)),
                               static_cast<long double>(to_double(g.n_root->x))) - a) < 1e-15L);
  }
  // a leg point is rational; a point within the fillet's span is refused exactly
  GroundPoint l = at_x(p, q(-1, 2));
  CHECK(l.p == Point2(q(-1, 2), 1));
  CHECK_THROWS_AS(at_x(p, q(-1, 100)), poise::InvalidArgument);
}

TEST_CASE("rational_direction_near: a rational direction within 1e-15 rad of an algebraic normal", "[curves]") {
  // u = (√(2/3), √(1/3)) (u·u = 1, slope 1/√2), 2u (n·n = 4: the stand-in of length 2), (1, √2) (n·n = 3, √3
  // irrational: a unit stand-in), −u (the left half plane); exact checks: |m × n|² < 1e-30 |m|²|n|², m·n > 0
  const Root a = sqrt_root(q(2, 3)), b = sqrt_root(q(1, 3));
  struct Case {
    RootPoint n;
    FT len2;  // the stand-in's squared length
  };
  for (const Case& k : {Case{{a, b}, FT(1)}, Case{{Root(2) * a, Root(2) * b}, FT(4)}, Case{{Root(1), sqrt_root(FT(2))}, FT(1)},
                        Case{{-a, -b}, FT(1)}, Case{{-b, a}, FT(1)}, Case{{Root(0), -sqrt_root(FT(2))}, FT(1)}}) {
    const Vector2 m = rational_direction_near(k.n);
    CHECK(m.squared_length() == k.len2);
    const Root cr = Root(m.x()) * k.n.y - Root(m.y()) * k.n.x;
    const Root nn = k.n.x * k.n.x + k.n.y * k.n.y;
    CHECK(cr * cr < Root(m.squared_length() / FT(1e30)) * nn);
    CHECK(CGAL::is_positive(Root(m.x()) * k.n.x + Root(m.y()) * k.n.y));
  }
  // a rational direction is itself; a zero or irrational-length normal is refused
  CHECK(rational_direction_near({Root(3), Root(-4)}) == Vector2(3, -4));
  CHECK_THROWS_AS(rational_direction_near({Root(0), Root(0)}), poise::InvalidArgument);
  CHECK_THROWS_AS(rational_direction_near({Root(1) + sqrt_root(FT(2)), Root(1)}), poise::InvalidArgument);
}

TEST_CASE("fillet polyline: 2000 vertices on legs of irrational length, exact, in bounded time", "[curves]") {
  // a zigzag x = i/10, y = (i mod 2)/20 (legs (1/10, ±1/20), length √5/20) with r = 1/100 everywhere: every
  // fillet exact in Q(√5) (tan(φ/2) by the half-angle identity, as above: cos φ = 3/5, tan(φ/2) = 1/2)
  std::vector<Point2> pts;
  for (int i = 0; i < 2000; ++i) pts.emplace_back(q(i, 10), q(i % 2, 20));
  const auto t0 = std::chrono::steady_clock::now();
  FilletPolyline p = make_fillet_polyline(pts, std::vector<FT>(pts.size() - 2, q(1, 100)));
  GroundPoint g = on_fillet(p, 1000, q(1, 3));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("2000-vertex polyline with irrational legs and its fillets built in " << s << " s");
  CHECK(s < 30);
  for (std::size_t i = 1; i + 1 < pts.size(); i += 333) {
    CHECK(p.fillets[i].tan_half == q(1, 2));
    CHECK_FALSE(p.fillets[i].rational);
  }
  REQUIRE(g.p_root);
  REQUIRE(g.n_root);
  CHECK(dist2(*g.p_root, p.fillets[1000].centre) == q(1, 10000));
  CHECK(g.n_root->x * g.n_root->x + g.n_root->y * g.n_root->y == FT(1));
}

TEST_CASE("fillet polyline: bad input", "[curves]") {
  using poise::InvalidArgument;
  // on the middle leg (length 1) the fillets need r·tan(φ/2) = 2·1/2 + 2·1/3 = 5/3 > 1 (cos φ = 3/5, 4/5);
  // with r = 1 they need 5/6 and fit
  CHECK_THROWS_AS(make_fillet_polyline({Point2(0, 0), Point2(3, 4), Point2(4, 4), Point2(8, 1)}, {FT(2), FT(2)}),
                  InvalidArgument);
  CHECK_NOTHROW(make_fillet_polyline({Point2(0, 0), Point2(3, 4), Point2(4, 4), Point2(8, 1)}, {FT(1), FT(1)}));
  CHECK_THROWS_AS(make_fillet_polyline({Point2(0, 0), Point2(1, 1), Point2(2, 2)}, {FT(1)}), InvalidArgument);
  // legs of length √2 at a right angle (tan 45° = 1): r ≤ √2 fits exactly, r = 1.415 > √2 does not
  CHECK_NOTHROW(make_fillet_polyline({Point2(-1, 1), Point2(0, 0), Point2(1, 1)}, {q(1414, 1000)}));
  CHECK_THROWS_AS(make_fillet_polyline({Point2(-1, 1), Point2(0, 0), Point2(1, 1)}, {q(1415, 1000)}), InvalidArgument);
  CHECK_THROWS_AS(make_fillet_polyline({Point2(0, 0), Point2(0, 1)}, {}), InvalidArgument);
  CHECK_THROWS_AS(make_fillet_polyline({Point2(0, 0), Point2(1, 1), Point2(2, 0)}, {FT(-1)}), InvalidArgument);
  FilletPolyline sharp = make_fillet_polyline({Point2(-1, 0), Point2(0, 0), Point2(3, 4)}, {FT(0)});
  CHECK_THROWS_AS(at_x(sharp, FT(0)), InvalidArgument);  // a ground corner has no normal
  CHECK_THROWS_AS(on_fillet(sharp, 1, q(1, 2)), InvalidArgument);
  FilletPolyline p = make_fillet_polyline({Point2(-2, 0), Point2(0, 0), Point2(7, 24)}, {FT(1)});
  CHECK_THROWS_AS(at_x(p, q(-3, 4)), InvalidArgument);   // the tangent point: the curvature jumps
  CHECK_THROWS_AS(at_x(p, q(-1, 10)), InvalidArgument);  // on the fillet
  CHECK_THROWS_AS(on_fillet(p, 1, FT(1)), InvalidArgument);
  CHECK_THROWS_AS(at_x(p, FT(8)), InvalidArgument);
}
