#pragma once
// The interpolating cubic spline y = s(x) through points (x_0, y_0), ..., (x_n, y_n), x strictly increasing,
// with natural (s'' = 0) or clamped (given s') ends, in its frame (W for terrain, F for a sole). The knot
// second derivatives M_i solve a tridiagonal system exactly (rationals), so at a rational x the jet and the
// centre of curvature are rational. Parameter: the abscissa x [m], within [x_0, x_n].

#include <optional>
#include <vector>

#include "poise/geom/curves/jet.hpp"

namespace poise::geom::curves {

struct CubicSpline {
  std::vector<FT> x, y;  ///< knots [m]
  std::vector<FT> m;     ///< s''(x_i) [1/m]
};

/// Solves for the spline. Clamped ends when slope_from/slope_to are given (each independently), else natural.
/// \throws poise::InvalidArgument for fewer than 2 or more than limits::max_spline_points points, sizes that
///         differ, or x not strictly increasing.
CubicSpline make_cubic_spline(std::vector<FT> x, std::vector<FT> y, const std::optional<FT>& slope_from = std::nullopt,
                              const std::optional<FT>& slope_to = std::nullopt);

/// The jet (x, s), (1, s'), (0, s'') at abscissa x. \throws poise::InvalidArgument outside [x_0, x_n].
Jet jet(const CubicSpline& s, const FT& x);

/// n + 1 points evenly spaced in x (plus the knots), for drawing.
std::vector<Sample> sample(const CubicSpline& s, int n);

}  // namespace poise::geom::curves
