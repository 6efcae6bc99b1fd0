#pragma once
// Documented limits on every input dimension, checked before any heavy work (README "Limits").
// One place, so that readers, builders, engines and the CLI agree and the README can list them.

#include <cstddef>

namespace poise::limits {

/// Contacts of one scene (given plus derived from terrain + feet).
inline constexpr std::size_t max_contacts = 4096;

/// Coefficients of a polynomial curve (terrain piece or sole) minus one.
inline constexpr std::size_t max_polynomial_degree = 32;

/// Points of a cubic spline (terrain piece or sole), inline or from a CSV file.
inline constexpr std::size_t max_spline_points = 2000;

/// Size of a CSV profile file (x,y rows) read by the spline builder [bytes].
inline constexpr std::size_t max_csv_bytes = 1 << 20;

}  // namespace poise::limits
