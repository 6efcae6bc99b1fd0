#pragma once
// The graph y = p(x) of a polynomial with rational coefficients over [from, to], in its frame (W for terrain,
// F for a sole). Parameter: the abscissa x [m]. At a rational x the jet (x, p), (1, p'), (0, p'') is
// rational, hence so is the centre of curvature C = P + (1 + p'²)/p'' · (−p', 1).

#include <vector>

#include "poise/geom/curves/jet.hpp"

namespace poise::geom::curves {

struct PolynomialGraph {
  std::vector<FT> coeffs;  ///< c_0, c_1, ...: p(x) = Σ c_k x^k [m^(1−k)]
  FT from, to;             ///< the graph's extent in x [m], from < to
};

/// Builds the graph. \throws poise::InvalidArgument for no coefficients, more than limits::max_polynomial_degree
/// + 1 of them, or from ≥ to.
PolynomialGraph make_polynomial_graph(std::vector<FT> coeffs, FT from, FT to);

/// p^(k)(x), k = 0, 1, 2 (Horner, exact).
FT polynomial_derivative(const std::vector<FT>& coeffs, const FT& x, int k);

/// The jet at abscissa x (need not lie in [from, to]; the builders check that).
Jet jet(const PolynomialGraph& g, const FT& x);

/// n + 1 points of the graph evenly spaced in x over [from, to], for drawing.
std::vector<Sample> sample(const PolynomialGraph& g, int n);

}  // namespace poise::geom::curves
