#include "poise/geom/curves/conic_bezier.hpp"

#include "poise/core/check.hpp"

namespace poise::geom::curves {

ConicBezier make_conic_bezier(const Point2& p0, const Point2& p1, const Point2& p2, const FT& w) {
  POISE_CHECK_ARG(CGAL::is_positive(w), "a conic Bezier arc needs a weight w > 0");
  POISE_CHECK_ARG(!CGAL::collinear(p0, p1, p2), "a conic Bezier arc needs non-collinear control points");
  return {p0, p1, p2, w};
}

Jet jet(const ConicBezier& c, const FT& t) {
  const Vector2 P0 = c.p0 - CGAL::ORIGIN, P1 = c.w * (c.p1 - CGAL::ORIGIN), P2 = c.p2 - CGAL::ORIGIN;
  const FT s = FT(1) - t;
  // numerator A(t) = s² P0 + 2ts P1 + t² P2 (P1 weighted), denominator ω(t) = s² + 2ts w + t²
  const Vector2 A = (s * s) * P0 + (FT(2) * t * s) * P1 + (t * t) * P2;
  const Vector2 A1 = (FT(-2) * s) * P0 + (FT(2) - FT(4) * t) * P1 + (FT(2) * t) * P2;
  const Vector2 A2 = FT(2) * P0 - FT(4) * P1 + FT(2) * P2;
  const FT W = s * s + FT(2) * t * s * c.w + t * t;
  const FT W1 = FT(-2) * s + (FT(2) - FT(4) * t) * c.w + FT(2) * t;
  const FT W2 = FT(4) - FT(4) * c.w;
  POISE_CHECK_ARG(!CGAL::is_zero(W), "conic Bezier arc: parameter at a pole of the rational curve");
  // r = A/ω, r' = (A' − ω' r)/ω, r'' = (A'' − 2ω' r' − ω'' r)/ω
  const Vector2 r = A / W;
  const Vector2 r1 = (A1 - W1 * r) / W;
  const Vector2 r2 = (A2 - (FT(2) * W1) * r1 - W2 * r) / W;
  return {CGAL::ORIGIN + r, r1, r2};
}

std::vector<Sample> sample(const ConicBezier& c, int n) {
  std::vector<Sample> out;
  const double x[3] = {to_double(c.p0.x()), to_double(c.p1.x()), to_double(c.p2.x())};
  const double y[3] = {to_double(c.p0.y()), to_double(c.p1.y()), to_double(c.p2.y())};
  const double w = to_double(c.w);
  for (int i = 0; i <= n; ++i) {
    double t = static_cast<double>(i) / n, s = 1 - t;
    double b0 = s * s, b1 = 2 * t * s * w, b2 = t * t, d = b0 + b1 + b2;
    out.push_back({(b0 * x[0] + b1 * x[1] + b2 * x[2]) / d, (b0 * y[0] + b1 * y[1] + b2 * y[2]) / d});
  }
  return out;
}

}  // namespace poise::geom::curves
