#include "poise/geom/curves/fillet_polyline.hpp"

#include <cmath>
#include <string>

#include "poise/core/check.hpp"
#include "poise/geom/exact_input.hpp"

namespace poise::geom::curves {

namespace {

// exact vector arithmetic on RootPoint (a point or a vector of the legs' field)
RootPoint add(const RootPoint& a, const RootPoint& b) { return {a.x + b.x, a.y + b.y}; }
RootPoint sub(const RootPoint& a, const RootPoint& b) { return {a.x - b.x, a.y - b.y}; }
RootPoint scale(const Root& k, const RootPoint& v) { return {k * v.x, k * v.y}; }
RootPoint left(const RootPoint& v) { return {-v.y, v.x}; }
RootPoint root_point(const Point2& p) { return {Root(p.x()), Root(p.y())}; }
bool equal(const RootPoint& a, const RootPoint& b) { return a.x == b.x && a.y == b.y; }

// rotation by θ with tan(θ/2) = τ (sign: the sense), as (cos θ, sin θ)
RootPoint half_tangent_rotation(const Root& tau) {
  const Root d = Root(1) + tau * tau;
  return {(Root(1) - tau * tau) / d, Root(2) * tau / d};
}

RootPoint rotate(const RootPoint& r, const RootPoint& v) {
  return {r.x * v.x - r.y * v.y, r.y * v.x + r.x * v.y};
}

bool is_rational(const RootPoint& p) { return p.x.is_rational() && p.y.is_rational(); }
Point2 rational_point(const RootPoint& p) { return Point2(p.x.rational_part(), p.y.rational_part()); }
Vector2 rational_vector(const RootPoint& p) { return Vector2(p.x.rational_part(), p.y.rational_part()); }

}  // namespace

FilletPolyline make_fillet_polyline(std::vector<Point2> points, const std::vector<FT>& radii) {
  POISE_CHECK_ARG(points.size() >= 2, "a polyline needs at least 2 points");
  POISE_CHECK_ARG(radii.size() == points.size() - 2, "one fillet radius per interior vertex (" +
                                                          std::to_string(points.size() - 2) + "), got " +
                                                          std::to_string(radii.size()));
  const std::size_t n = points.size();
  for (std::size_t i = 1; i < n; ++i) {
    POISE_CHECK_ARG(points[i - 1].x() < points[i].x(),
                    "polyline x strictly increasing (point " + std::to_string(i) + " is not right of point " +
                        std::to_string(i - 1) + ")");
  }
  FilletPolyline out;
  out.points = std::move(points);
  out.fillets.resize(n);
  // the legs d_i, their exact lengths (√(d·d), rational or in Q(√(d·d))) and unit directions
  std::vector<Vector2> leg(n - 1);
  std::vector<Root> len(n - 1);
  std::vector<RootPoint> dir(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    leg[i] = out.points[i + 1] - out.points[i];
    len[i] = sqrt_root(leg[i].squared_length());
    dir[i] = {Root(leg[i].x()) / len[i], Root(leg[i].y()) / len[i]};
  }
  for (std::size_t i = 0; i < n; ++i) {
    Fillet& f = out.fillets[i];
    const RootPoint v = root_point(out.points[i]);
    f.t_in = f.t_out = f.centre = v;
    f.u_in = left(dir[i == 0 ? 0 : i - 1]);
    f.u_out = left(dir[i + 1 == n ? n - 2 : i]);
    if (i == 0 || i + 1 == n) {
      continue;
    }
    f.radius = radii[i - 1];
    POISE_CHECK_ARG(!CGAL::is_negative(f.radius), "fillet radius >= 0 at vertex " + std::to_string(i));
    f.rational = len[i - 1].is_rational() && len[i].is_rational();
    const FT c = geom::cross(leg[i - 1], leg[i]), e = leg[i - 1] * leg[i];
    f.straight = CGAL::is_zero(c);
    f.convex = CGAL::is_negative(c);
    if (f.straight) {
      POISE_CHECK_ARG(CGAL::is_zero(f.radius), "no fillet at vertex " + std::to_string(i) + ": its legs are collinear");
      continue;
    }
    // tan(φ/2) = sin φ/(1 + cos φ) = |c|/(|d_in||d_out| + e) = (|d_in||d_out| − e)/|c| (|d_in|²|d_out|² − e² = c²)
    f.tan_half = (len[i - 1] * len[i] - e) / CGAL::abs(c);
    if (CGAL::is_zero(f.radius)) {
      continue;
    }
    const Root a = f.tan_half * f.radius;
    f.t_in = sub(v, scale(a, dir[i - 1]));
    f.t_out = add(v, scale(a, dir[i]));
    // the centre: r from both legs, on the inside of the turn (body side for a left turn)
    const Root r(f.convex ? -f.radius : f.radius);
    f.centre = add(f.t_in, scale(r, f.u_in));
    POISE_ASSERT(equal(f.centre, add(f.t_out, scale(r, f.u_out))));
  }
  // the fillets fit on each leg: the two tangent distances within the leg's length (exactly)
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Root used = out.fillets[i].tan_half * out.fillets[i].radius +
                      out.fillets[i + 1].tan_half * out.fillets[i + 1].radius;
    POISE_CHECK_ARG(!(len[i] < used), "fillets that fit on leg " + std::to_string(i) +
                                          " (their tangent distances r tan(phi/2) add up to more than its length)");
  }
  return out;
}

GroundPoint at_x(const FilletPolyline& p, const FT& x) {
  const std::size_t n = p.points.size();
  POISE_CHECK_ARG(!(x < p.points.front().x()) && !(p.points.back().x() < x),
                  "an abscissa within the polyline [" + to_rational_string(p.points.front().x()) + ", " +
                      to_rational_string(p.points.back().x()) + "]");
  for (std::size_t i = 0; i < n; ++i) {
    const Fillet& f = p.fillets[i];
    if (i > 0 && i + 1 < n && !f.straight) {
      if (CGAL::is_zero(f.radius)) {
        POISE_CHECK_ARG(x != p.points[i].x(), "a point off the sharp vertex " + std::to_string(i) +
                                                  " (a corner of the ground has no normal: give it a fillet radius)");
      } else {
        POISE_CHECK_ARG(f.t_in.x != x && f.t_out.x != x,
                        "a point off the tangent points of the fillet at vertex " + std::to_string(i) +
                            " (the curvature jumps there)");
        POISE_CHECK_ARG(!(f.t_in.x < x && x < f.t_out.x),
                        "a point on a straight leg (x is on the fillet at vertex " + std::to_string(i) +
                            ": place the foot there by vertex and t)");
      }
    }
  }
  std::size_t leg = 0;
  while (leg + 2 < n && p.points[leg + 1].x() < x) {
    ++leg;
  }
  const Point2 &a = p.points[leg], &b = p.points[leg + 1];
  const Vector2 d = b - a;
  GroundPoint g;
  g.p = Point2(x, a.y() + (x - a.x()) * d.y() / d.x());
  g.n = Vector2(-d.y(), d.x());
  return g;
}

GroundPoint on_fillet(const FilletPolyline& p, std::size_t i, const FT& s) {
  POISE_CHECK_ARG(i > 0 && i + 1 < p.points.size() && CGAL::is_positive(p.fillets[i].radius),
                  "a vertex with a fillet");
  POISE_CHECK_ARG(CGAL::is_positive(s) && s < FT(1),
                  "a fillet parameter t in (0, 1) (its ends are the tangent points, where the curvature jumps)");
  const Fillet& f = p.fillets[i];
  // the normal turns with the legs: counter-clockwise on a left turn, clockwise on a right turn
  const Root tau = f.tan_half * s;
  const RootPoint u = rotate(half_tangent_rotation(f.convex ? -tau : tau), f.u_in);
  const Root r(f.convex ? f.radius : -f.radius);
  GroundPoint g;
  g.centre = f.centre;
  g.radius = f.radius;
  g.convex = f.convex;
  // u·u = 1 exactly (a rotation of the unit u_in); irrational only where the legs are
  if (is_rational(u)) {
    g.n = rational_vector(u);
  } else {
    g.n_root = u;
    g.n = rational_direction_near(u);
  }
  const RootPoint q = add(f.centre, scale(r, u));
  if (is_rational(q)) {
    g.p = rational_point(q);
  } else {
    g.p_root = q;
    g.p = rational_near(q);
  }
  return g;
}

std::vector<Sample> sample(const FilletPolyline& p, int n) {
  std::vector<Sample> out;
  auto put = [&](const Point2& q) { out.push_back({to_double(q.x()), to_double(q.y())}); };
  auto put_root = [&](const RootPoint& q) { out.push_back({to_double(q.x), to_double(q.y)}); };
  put(p.points.front());
  for (std::size_t i = 1; i + 1 < p.points.size(); ++i) {
    const Fillet& f = p.fillets[i];
    if (!CGAL::is_positive(f.radius)) {
      put(p.points[i]);
      continue;
    }
    put_root(f.t_in);
    const double cx = to_double(f.centre.x), cy = to_double(f.centre.y), r = to_double(f.radius);
    const double sign = f.convex ? 1.0 : -1.0;
    const double a0 = std::atan2(sign * to_double(f.u_in.y), sign * to_double(f.u_in.x));
    const double phi = 2 * std::atan(to_double(f.tan_half)) * (f.convex ? -1.0 : 1.0);
    for (int k = 1; k < n; ++k) {
      const double a = a0 + phi * k / n;
      out.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    put_root(f.t_out);
  }
  put(p.points.back());
  return out;
}

}  // namespace poise::geom::curves
