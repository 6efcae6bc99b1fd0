#include "poise/geom/curves/ellipse.hpp"

#include <cmath>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"

namespace poise::geom::curves {

Ellipse make_ellipse(const Point2& centre, const FT& a, const FT& b) {
  POISE_CHECK_ARG(CGAL::is_positive(a) && CGAL::is_positive(b), "an ellipse needs semi-axes a, b > 0");
  return {centre, a, b};
}

Jet jet_at(const Ellipse& e, const Vector2& u) {
  POISE_CHECK_ARG(u.squared_length() == FT(1), "an ellipse point needs an exact unit vector (cos, sin)");
  const FT &c = u.x(), &s = u.y();
  return {e.centre + Vector2(e.a * c, e.b * s), Vector2(-e.a * s, e.b * c), Vector2(-e.a * c, -e.b * s)};
}

Vector2 unit_from_half_tangent(const FT& t) {
  const FT d = FT(1) + t * t;
  return Vector2((FT(1) - t * t) / d, FT(2) * t / d);
}

std::vector<Sample> sample(const Ellipse& e, int n) {
  std::vector<Sample> out;
  const double cx = to_double(e.centre.x()), cy = to_double(e.centre.y()), a = to_double(e.a), b = to_double(e.b);
  for (int i = 0; i < n; ++i) {
    double th = 2 * kPi * i / n;
    out.push_back({cx + a * std::cos(th), cy + b * std::sin(th)});
  }
  return out;
}

}  // namespace poise::geom::curves
