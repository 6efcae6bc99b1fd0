#pragma once
// Second-order data of a planar parametrised curve r(t) at one parameter, and the osculating data derived
// from it exactly. For a polynomial or rational curve at a rational parameter r, r', r'' are rational, so
// the tangent, the (unnormalised) normal and the centre of curvature C = r + |r'|²/(r' × r'') · N are too:
// no square root is needed anywhere (statics.md §2.1: the verdict depends on a curve only through its
// contact point, normal and curvature there). Frame: the curve's own (W for terrain, F for a sole), metres.

#include <array>
#include <optional>
#include <vector>

#include "poise/geom/algebraic.hpp"
#include "poise/geom/kernel.hpp"

namespace poise::geom::curves {

/// r(t), r'(t), r''(t) at one parameter, exact.
struct Jet {
  Point2 r;
  Vector2 d1;  ///< r'(t), nonzero for a regular curve
  Vector2 d2;  ///< r''(t)
};

/// Osculating data at one point of a curve, exact and rational when the jet is.
struct Osculating {
  Point2 p;                       ///< the point r(t)
  Vector2 tangent;                ///< r'(t) (direction of increasing t), any length
  Vector2 normal_left;            ///< N = k × r' = (−r'_y, r'_x): the left normal, |N| = |r'|
  /// Centre of curvature C = p + lambda·N, lambda = |r'|²/(r' × r''); none where the curvature is zero.
  std::optional<Point2> centre;
  std::optional<FT> lambda;
};

/// The osculating data of a jet. \throws poise::InvalidArgument if r'(t) = 0 (singular point).
Osculating osculating(const Jet& j);

/// σ with centre = p + σ·n for a normal n parallel to the left normal (either orientation), n ≠ 0:
/// the form in which the stability analysis takes a side (centre of curvature C + σ n, rational).
/// \return nullopt where the curvature is zero (a straight side).
std::optional<FT> sigma_along(const Osculating& o, const Vector2& n);

/// The rational of smallest denominator within e (> 0) of x, x itself when rational.
/// \throws poise::InvalidArgument for an irrational x beyond double range (|x| ≥ 1e300).
FT rational_within(const Root& x, const FT& e);

/// A rational point within 1e-15 m of p (each coordinate within 5e-16 m; p itself when rational): the
/// Contact::p_WC of an irrational contact point, for drawing and double modules only.
/// \throws poise::InvalidArgument for an irrational coordinate beyond double range (|x| ≥ 1e300).
Point2 rational_near(const RootPoint& p);

/// The rational direction within 1e-15 rad of a nonzero vector n of rational squared length q = n·n: a
/// rational unit vector (its half-angle tangent rounded within 2.5e-16, the angle moving by at most twice
/// that), times √q when √q is rational (then of n's length). The Contact::n_W of an irrational normal
/// (Contact::n_root), for drawing and double modules only; n itself when it is rational.
/// \throws poise::InvalidArgument for n = 0, an irrational n·n, or a direction beyond double range.
Vector2 rational_direction_near(const RootPoint& n);

/// A point for drawing, metres (double: drawing only).
using Sample = std::array<double, 2>;

}  // namespace poise::geom::curves
