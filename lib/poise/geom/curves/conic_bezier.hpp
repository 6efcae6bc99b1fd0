#pragma once
// A conic arc as a rational quadratic Bézier curve r(t) = (B0 P0 + w B1 P1 + B2 P2)/(B0 + w B1 + B2),
// t ∈ [0, 1], B0 = (1−t)², B1 = 2t(1−t), B2 = t², in its frame: an ellipse arc for 0 < w < 1, a parabola
// for w = 1, a hyperbola for w > 1. With rational control points, weight and parameter the jet (quotient
// rule on the polynomial numerator A and denominator ω) is rational, so is the centre of curvature.

#include <vector>

#include "poise/geom/curves/jet.hpp"

namespace poise::geom::curves {

struct ConicBezier {
  Point2 p0, p1, p2;  ///< control points [m]: the arc runs from p0 (t = 0) to p2 (t = 1)
  FT w;               ///< weight of p1, > 0 [-]
};

/// \throws poise::InvalidArgument unless w > 0 and the control points are not collinear.
ConicBezier make_conic_bezier(const Point2& p0, const Point2& p1, const Point2& p2, const FT& w);

/// The jet at t (any rational t with a nonzero denominator; the builders keep t in [0, 1]).
Jet jet(const ConicBezier& c, const FT& t);

/// n + 1 points at t = i/n, for drawing.
std::vector<Sample> sample(const ConicBezier& c, int n);

}  // namespace poise::geom::curves
