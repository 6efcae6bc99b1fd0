#pragma once
// The one place that picks the exact number type and kernel (CGAL's LGPL Epeck: a lazy rational kernel
// filtered by intervals). Every certified quantity in geom/ and stability/ is of these types.

#include <string>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

namespace poise::geom {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
/// Exact rational field number (lazy, interval-filtered).
using FT = Kernel::FT;
using Point2 = Kernel::Point_2;
using Vector2 = Kernel::Vector_2;
using Line2 = Kernel::Line_2;
/// Circle with exact centre and exact *squared* radius (no square roots needed).
using Circle2 = Kernel::Circle_2;

/// 2-D cross product a × b = a_x b_y − a_y b_x (exact).
inline FT cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The exact rational as text: "n" or "n/d" in lowest terms, sign on the numerator.
std::string to_rational_string(const FT& x);

/// The one exact → double door (drawing, printing decimals, handing over to double modules).
double to_double(const FT& x);

/// A decimal for people: the nearest double printed with up to 12 significant digits.
std::string to_decimal_string(const FT& x);

/// True iff x is an integer (exact).
bool is_integer(const FT& x);

/// Exact square root when x ≥ 0 is the square of a rational, else false (r untouched).
bool exact_sqrt(const FT& x, FT& r);

}  // namespace poise::geom
