#include "poise/geom/curves/jet.hpp"

#include <cmath>

#include "poise/core/check.hpp"
#include "poise/geom/exact_input.hpp"

namespace poise::geom::curves {

Osculating osculating(const Jet& j) {
  POISE_CHECK_ARG(!(CGAL::is_zero(j.d1.x()) && CGAL::is_zero(j.d1.y())),
                  "singular curve point (zero derivative): no tangent there");
  Osculating o;
  o.p = j.r;
  o.tangent = j.d1;
  o.normal_left = Vector2(-j.d1.y(), j.d1.x());
  const FT k = cross(j.d1, j.d2);  // |r'|³ times the signed curvature
  if (!CGAL::is_zero(k)) {
    o.lambda = j.d1.squared_length() / k;
    o.centre = o.p + *o.lambda * o.normal_left;
  }
  return o;
}

FT rational_within(const Root& x, const FT& e) {
  if (std::optional<FT> r = rational_value(x)) {
    return *r;
  }
  const std::pair<double, double> b = to_interval(x);  // rational_between starts from double bounds
  POISE_CHECK_ARG(std::isfinite(b.first) && std::isfinite(b.second) && std::fabs(b.first) < 1e300 &&
                      std::fabs(b.second) < 1e300,
                  "an irrational coordinate within double range (|x| < 1e300), found about " + to_decimal_string(x));
  // a rational bracket [lo, hi] of x inside (x − e, x + e), then its simplest rational (short text)
  return simplest_rational(rational_between(x - e, x), rational_between(x, x + e));
}

Point2 rational_near(const RootPoint& p) {
  const FT e = FT(1) / FT(2e15);  // 5e-16 per coordinate: the distance stays below 1e-15 (√2·5e-16)
  return Point2(rational_within(p.x, e), rational_within(p.y, e));
}

Vector2 rational_direction_near(const RootPoint& n) {
  POISE_CHECK_ARG(!(CGAL::is_zero(n.x) && CGAL::is_zero(n.y)), "a nonzero normal");
  const std::optional<FT> rx = rational_value(n.x), ry = rational_value(n.y);
  if (rx && ry) {
    return Vector2(*rx, *ry);
  }
  const std::optional<FT> q = rational_value(n.x * n.x + n.y * n.y);
  POISE_CHECK_ARG(q.has_value(), "a normal whose squared length is rational");
  // the half-angle tangent τ = w_y/(|w| + w_x) of w = ±n (w_x ≥ 0, so that τ ∈ [−1, 1]); the angle of the
  // unit vector ((1 − τ²), 2τ)/(1 + τ²) moves by 2|Δatan τ| ≤ 2|Δτ| ≤ 5e-16 rad
  const bool flip = n.x.sign() == CGAL::NEGATIVE;
  const RootPoint w = flip ? RootPoint{-n.x, -n.y} : n;
  const Root tau = w.y / (sqrt_root(*q) + w.x);
  const FT t = rational_within(tau, FT(1) / FT(4e15));
  const FT d = FT(1) + t * t;
  Vector2 m((FT(1) - t * t) / d, FT(2) * t / d);
  FT len;
  if (exact_sqrt(*q, len)) {
    m = len * m;
  }
  return flip ? -m : m;
}

std::optional<FT> sigma_along(const Osculating& o, const Vector2& n) {
  POISE_CHECK_ARG(CGAL::is_zero(cross(n, o.normal_left)) && !(CGAL::is_zero(n.x()) && CGAL::is_zero(n.y())),
                  "sigma_along: the normal must be a nonzero multiple of the curve's normal");
  if (!o.centre) {
    return std::nullopt;
  }
  return ((*o.centre - o.p) * n) / n.squared_length();
}

}  // namespace poise::geom::curves
