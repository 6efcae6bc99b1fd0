#include "poise/geom/curves/jet.hpp"

#include "poise/core/check.hpp"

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

std::optional<FT> sigma_along(const Osculating& o, const Vector2& n) {
  POISE_CHECK_ARG(CGAL::is_zero(cross(n, o.normal_left)) && !(CGAL::is_zero(n.x()) && CGAL::is_zero(n.y())),
                  "sigma_along: the normal must be a nonzero multiple of the curve's normal");
  if (!o.centre) {
    return std::nullopt;
  }
  return ((*o.centre - o.p) * n) / n.squared_length();
}

}  // namespace poise::geom::curves
