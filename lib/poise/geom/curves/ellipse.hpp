#pragma once
// An axis-aligned ellipse (x − c_x)²/a² + (y − c_y)²/b² = 1 in its frame (W for terrain, F for a sole),
// parametrised by a rational point (cos θ, sin θ) of the unit circle: r = c + (a cos θ, b sin θ). Such
// points are dense (the rational parametrisation t = tan(θ/2)), and at each the jet with respect to θ,
// r' = (−a sin θ, b cos θ), r'' = (−a cos θ, −b sin θ), is rational: so are the normal and the centre of
// curvature. Increasing θ runs counter-clockwise; the left normal points into the ellipse.

#include <vector>

#include "poise/geom/curves/jet.hpp"

namespace poise::geom::curves {

struct Ellipse {
  Point2 centre;  ///< [m]
  FT a, b;        ///< semi-axes along x and y [m], > 0
};

/// \throws poise::InvalidArgument unless a, b > 0.
Ellipse make_ellipse(const Point2& centre, const FT& a, const FT& b);

/// The jet at the angle whose (cos, sin) is the rational unit vector u.
/// \throws poise::InvalidArgument unless |u| = 1 exactly.
Jet jet_at(const Ellipse& e, const Vector2& u);

/// The rational unit vector ((1 − t²)/(1 + t²), 2t/(1 + t²)) of the half-angle tangent t = tan(θ/2).
Vector2 unit_from_half_tangent(const FT& t);

/// Closed outline of n points (θ = 2πi/n), for drawing.
std::vector<Sample> sample(const Ellipse& e, int n);

}  // namespace poise::geom::curves
