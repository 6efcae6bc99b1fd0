#include "poise/geom/curves/fillet_polyline.hpp"

#include <cmath>
#include <string>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"
#include "poise/geom/exact_input.hpp"

namespace poise::geom::curves {

namespace {

Vector2 left(const Vector2& v) { return Vector2(-v.y(), v.x()); }

// the unit direction of d (d_x > 0): exact when |d| is rational, else a rational unit vector within 2e-15 rad
// (the angle from the exact slope d_y/d_x, finite as a double or ±∞; the bound is checked exactly)
Vector2 unit_direction(const Vector2& d, bool& exact) {
  FT len;
  if (exact_sqrt(d.squared_length(), len)) {
    return d / len;
  }
  exact = false;
  const Vector2 u = unit_vector_from_deg(FT(std::atan(to_double(d.y() / d.x())) * 180.0 / kPi));
  const FT bound = FT(2) / FT(1e15);  // 1e15 is an exact double
  POISE_CHECK_ARG(CGAL::is_positive(u * d) && cross(u, d) * cross(u, d) < bound * bound * d.squared_length(),
                  "a leg direction that a rational unit vector within 2e-15 rad can stand for");
  return u;
}

// rotation by θ with tan(θ/2) = τ (sign: the sense), as (cos θ, sin θ), rational
Vector2 half_tangent_rotation(const FT& tau) {
  const FT d = FT(1) + tau * tau;
  return Vector2((FT(1) - tau * tau) / d, FT(2) * tau / d);
}

Vector2 rotate(const Vector2& r, const Vector2& v) {
  return Vector2(r.x() * v.x() - r.y() * v.y(), r.y() * v.x() + r.x() * v.y());
}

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
  std::vector<Vector2> dir(n - 1);  // unit leg directions
  std::vector<bool> dir_exact(n - 1, true);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    bool exact = true;
    dir[i] = unit_direction(out.points[i + 1] - out.points[i], exact);
    dir_exact[i] = exact;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Fillet& f = out.fillets[i];
    const Point2& v = out.points[i];
    f.t_in = f.t_out = v;
    f.u_in = left(dir[i == 0 ? 0 : i - 1]);
    f.u_out = left(dir[i + 1 == n ? n - 2 : i]);
    if (i == 0 || i + 1 == n) {
      continue;
    }
    f.radius = radii[i - 1];
    POISE_CHECK_ARG(!CGAL::is_negative(f.radius), "fillet radius >= 0 at vertex " + std::to_string(i));
    f.exact = dir_exact[i - 1] && dir_exact[i];
    const FT c = cross(dir[i - 1], dir[i]), e = dir[i - 1] * dir[i];
    f.straight = CGAL::is_zero(c);
    f.convex = CGAL::is_negative(c);
    if (f.straight) {
      POISE_CHECK_ARG(CGAL::is_zero(f.radius), "no fillet at vertex " + std::to_string(i) + ": its legs are collinear");
      continue;
    }
    f.tan_half = CGAL::abs(c) / (FT(1) + e);  // e > −1: x increases along both legs
    if (CGAL::is_zero(f.radius)) {
      continue;
    }
    const FT a = f.radius * f.tan_half;
    f.t_in = v - a * dir[i - 1];
    f.t_out = v + a * dir[i];
    // the centre: r from both legs, on the inside of the turn (body side for a left turn)
    f.centre = f.convex ? f.t_in - f.radius * f.u_in : f.t_in + f.radius * f.u_in;
    POISE_ASSERT(f.centre == (f.convex ? f.t_out - f.radius * f.u_out : f.t_out + f.radius * f.u_out));
  }
  // the fillets fit on each leg: the two tangent distances within the leg's length (squared, exactly)
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const FT used = out.fillets[i].radius * out.fillets[i].tan_half +
                    out.fillets[i + 1].radius * out.fillets[i + 1].tan_half;
    POISE_CHECK_ARG(!((out.points[i + 1] - out.points[i]).squared_length() < used * used),
                    "fillets that fit on leg " + std::to_string(i) + " (their tangent distances r tan(phi/2) add up "
                    "to more than its length)");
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
        POISE_CHECK_ARG(x != f.t_in.x() && x != f.t_out.x(),
                        "a point off the tangent points of the fillet at vertex " + std::to_string(i) +
                            " (the curvature jumps there)");
        POISE_CHECK_ARG(!(f.t_in.x() < x && x < f.t_out.x()),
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
  g.n = left(d);
  return g;
}

GroundPoint on_fillet(const FilletPolyline& p, std::size_t i, const FT& s) {
  POISE_CHECK_ARG(i > 0 && i + 1 < p.points.size() && CGAL::is_positive(p.fillets[i].radius),
                  "a vertex with a fillet");
  POISE_CHECK_ARG(CGAL::is_positive(s) && s < FT(1),
                  "a fillet parameter t in (0, 1) (its ends are the tangent points, where the curvature jumps)");
  const Fillet& f = p.fillets[i];
  // the normal turns with the legs: counter-clockwise on a left turn, clockwise on a right turn
  const FT tau = s * f.tan_half;
  const Vector2 u = rotate(half_tangent_rotation(f.convex ? -tau : tau), f.u_in);
  GroundPoint g;
  g.p = f.convex ? f.centre + f.radius * u : f.centre - f.radius * u;
  g.n = u;
  g.centre = f.centre;
  g.radius = f.radius;
  return g;
}

std::vector<Sample> sample(const FilletPolyline& p, int n) {
  std::vector<Sample> out;
  auto put = [&](const Point2& q) { out.push_back({to_double(q.x()), to_double(q.y())}); };
  put(p.points.front());
  for (std::size_t i = 1; i + 1 < p.points.size(); ++i) {
    const Fillet& f = p.fillets[i];
    if (!CGAL::is_positive(f.radius)) {
      put(p.points[i]);
      continue;
    }
    put(f.t_in);
    const double cx = to_double(f.centre.x()), cy = to_double(f.centre.y()), r = to_double(f.radius);
    const double sign = f.convex ? 1.0 : -1.0;
    const double a0 = std::atan2(sign * to_double(f.u_in.y()), sign * to_double(f.u_in.x()));
    const double phi = 2 * std::atan(to_double(f.tan_half)) * (f.convex ? -1.0 : 1.0);
    for (int k = 1; k < n; ++k) {
      const double a = a0 + phi * k / n;
      out.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    put(f.t_out);
  }
  put(p.points.back());
  return out;
}

}  // namespace poise::geom::curves
