#pragma once
// Exact numbers of a real quadratic field Q(√m): the curvature terms of a contact whose normal n has an
// irrational length. A circular side of rational radius ρ on such a contact has σ = ρ/|n| = (ρ/q)·√q
// (q = n·n), and the second-order analysis is linear in σ and its products: its values lie in Q(√m) for
// the one square class m of the scene. CGAL's Sqrt_extension (LGPL Number_types) is the field arithmetic:
// a0 + a1·√m with exact rational a0, a1, signs decided through an interval filter, exactly where it fails.

#include <optional>
#include <string>

#include <CGAL/Sqrt_extension.h>

#include "poise/geom/kernel.hpp"

namespace poise::geom {

/// a0 + a1·√m, a0, a1, m exact rationals (m > 0, no rational square root when a1 ≠ 0). Two numbers with
/// different m ≠ 0 never meet in one operation (a precondition of Sqrt_extension): every value of one
/// scene is built on its one root (scene_root in kinematic_disturbance.hpp).
using Root = CGAL::Sqrt_extension<FT, FT, CGAL::Tag_true, CGAL::Tag_true>;

/// A point with coordinates in Q(√m) [m] (an irrational centre of curvature, inflection pole, ...).
struct RootPoint {
  Root x, y;
};

/// √q = s·√m with m a positive integer free of square factors below 1000 (a canonical root for q's class),
/// s rational; m = 1 when q is a rational square. \pre q > 0
struct RootForm {
  FT s;
  FT m;
};
RootForm root_form(const FT& q);

/// √q as a number of Q(√m), m = root_form(q).m (rational when q is a square). \pre q > 0
Root sqrt_root(const FT& q);

/// x expressed on the root m: x itself when it is rational or already on m; else x = a0 + a1·s·√m when
/// its root is s²·m. nullopt when the two roots are of different square classes.
std::optional<Root> on_root(const Root& x, const FT& m);

/// The rational value of x, when it is rational (a1 = 0).
std::optional<FT> rational_value(const Root& x);

/// Exact text: "3/5", "3/5*sqrt(5)", "1/2 - sqrt(5)", ... (rationals as to_rational_string).
std::string to_exact_string(const Root& x);

/// A double within a few ulps of the exact value, with its exact sign (no cancellation: a difference
/// a0 − |a1|√m is evaluated as (a0² − a1² m)/(a0 + |a1|√m) with the numerator exact).
double to_double(const Root& x);

/// A decimal for people: up to 12 significant digits.
std::string to_decimal_string(const Root& x);

/// A rational t with 0 < t ≤ x, \pre x > 0 (x itself when rational): where any positive number up to a
/// bound will do, e.g. a step into a cone.
FT rational_in_bound(const Root& x);
inline FT rational_in_bound(const FT& x) { return x; }

/// A rational t with lo < t < hi (exact), \pre lo < hi.
FT rational_between(const Root& lo, const Root& hi);

}  // namespace poise::geom
