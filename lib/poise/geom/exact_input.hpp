#pragma once
// Text → exact rational, without ever passing through a binary double: "0.1" is 1/10.

#include <optional>
#include <string>

#include "poise/geom/kernel.hpp"

namespace poise::geom {

/// Parses a JSON number's text ("-12", "0.25", "1e-3", "2.5E+2") or a rational "a/b" ("-2/7", "3/-4"
/// is rejected: the sign goes on the numerator) into the exact rational it spells.
/// \return nullopt when the text is not such a number (or the denominator is zero).
std::optional<FT> parse_exact(const std::string& text);

/// The rational with the smallest denominator in [lo, hi] (lo ≤ hi), by continued fractions.
FT simplest_rational(const FT& lo, const FT& hi);

/// Rational unit vector (c, s) with c² + s² = 1 exactly, within 1e-15 rad of the angle `deg` [°]: the
/// rational parametrisation of the circle at q ≈ tan(θ/2), q the rational with the smallest denominator
/// within 0.4e-15 rad (so the components have the smallest denominators the bound allows).
/// \param[in] deg  angle in degrees, exact (read from text), CCW from +x.
/// \return  (cos, sin) as exact rationals; the error |atan2(s,c) − θ| < 1e-15 rad.
Vector2 unit_vector_from_deg(const FT& deg);

}  // namespace poise::geom
