#pragma once
// Inflection circles and the closed-form stability tests of statics.md §4.1–4.4 and §4.6, independent of
// the general second-order routine of stability_at (which they are tested against). Frame W, SI units,
// exact rationals; gravity is the only load (no applied forces) in the closed forms.
//
// Curvature theory (§4.1): a planar motion with pole O and angular velocity ω ≠ 0 has the inflection pole
// O + J with J = a_O/ω² (a_O: acceleration of the body point at O). The inflection circle is the circle on
// the diameter O(O+J): centre O + J/2, squared radius |J|²/4. A CG on the vertical through O rises iff
// s = y_G − y_O < B_y = J·ŷ, and J_g = O + B_y ŷ.

#include <optional>
#include <string>

#include "poise/stability/scene.hpp"
#include "poise/stability/stability_at.hpp"

namespace poise::stability {

/// The inflection circle of a motion with pole O and inflection pole O + J.
struct InflectionCircle {
  Point2 pole_W;   ///< velocity pole O in W [m]
  Vector2 J_W;     ///< inflection pole relative to O, J = a_O/ω², in W [m]

  /// O + J in W [m].
  Point2 inflection_pole() const { return pole_W + J_W; }
  /// Circle on the diameter O(O+J): exact centre, exact squared radius [m, m²].
  geom::Circle2 circle() const;
  /// Second intersection of the vertical through O with the circle: O + (J·ŷ) ŷ [m].
  Point2 J_g() const;
};

/// §4.2: pure rolling on one contact: pole C, J = d n̂ = σ_m σ_f/(σ_f − σ_m) n (rational form; corner
/// d = 0; f flat d = ρ_m; m flat d = −ρ_f).
/// \throws poise::InvalidArgument for conforming/invalid curvatures, an arc with an irrational |n| or an
///         irrational contact point or normal (rolling_inflection_circle_root).
InflectionCircle rolling_inflection_circle(const Contact& c);

/// §4.4: the four-bar of two frictionless contacts with non-parallel normals: pole O = intersection of the
/// normal lines, J from J·N_i = (σ_m,i − τ_i)(σ_f,i − τ_i)|N_i|²/(σ_f,i − σ_m,i) (O = C_i + τ_i N_i),
/// with the straight-edge and corner limits.
/// \throws poise::InvalidArgument for parallel normals, conforming curves, irrational |n| on arcs or
///         irrational contact points or normals (four_bar_inflection_circle_root).
InflectionCircle four_bar_inflection_circle(const Contact& c1, const Contact& c2);

/// The same circles exactly for any admissible contact, including arcs given by a rational radius on a
/// normal of irrational length (σ = ρ/|n| irrational), irrational contact points (Contact::p_root) and
/// irrational normal directions (Contact::n_root, J along the exact normal, solve_J on the exact normals):
/// pole and J with coordinates in the field of square roots of the contacts' σ, points and normals
/// (geom::Root; rational coordinates are Roots with no irrational part).
struct InflectionCircleRoot {
  geom::RootPoint pole_W;  ///< velocity pole O in W [m] (rational unless a contact point is irrational)
  geom::RootPoint J_W;     ///< inflection pole relative to O, J = a_O/ω², in W [m]

  /// O + J in W [m].
  geom::RootPoint inflection_pole() const;
  /// Centre O + J/2 of the circle on the diameter O(O+J) [m].
  geom::RootPoint centre() const;
  /// Its squared radius |J|²/4 [m²].
  geom::Root squared_radius() const;
  /// O + (J·ŷ) ŷ [m].
  geom::RootPoint J_g() const;
};

/// rolling_inflection_circle exactly for any contact (no throw on an irrational |n|).
/// \throws poise::InvalidArgument for conforming/invalid curvatures.
InflectionCircleRoot rolling_inflection_circle_root(const Contact& c);

/// four_bar_inflection_circle exactly for any two contacts (no throw on irrational |n|).
/// \throws poise::InvalidArgument for parallel normals or conforming curves.
InflectionCircleRoot four_bar_inflection_circle_root(const Contact& c1, const Contact& c2);

/// §4.3: the frictionless single-contact family. With n̂ = ŷ and h = y_G − y_C,
/// ÿ_G / ω² = Den(λ) = a λ² + b λ + c for the pole O = C + λ n̂; at λ = ∞ (pure sliding) the sign is that
/// of a. Den(λ) = (k_m k_f λ² − 2 k_f λ + 1)/(k_m − k_f) − h.
struct DenFamily {
  FT a, b, c;                 ///< coefficients [1/m, -, m]
  /// discriminant b² − 4ac [-]; the real roots λ_{a,b} = (−b ± √disc)/(2a) are where ρ_G is infinite
  FT discriminant() const { return b * b - FT(4) * a * c; }
};

/// Den(λ) of §4.3 for contact c (normal must be vertical, n = (0, n_y), n_y > 0) and CG height h [m].
/// \throws poise::InvalidArgument if the normal is not vertical up, or for invalid curvatures.
DenFamily den_family(const Contact& c, const FT& h);

/// Closed-form verdicts (§4.2, §4.3, §4.4, §4.6 first order with second order on the pivot lines), for
/// scenes with gravity only. Return nullopt when the scene is outside the closed form's scope (other
/// contact counts, applied forces, conforming contacts, degenerate pivots on a normal line, irrational
/// contact points or normals: the general routine stability_at decides those exactly).
/// The CG must be in equilibrium for a stability answer; otherwise Stability::None.
std::optional<Stability> closed_form_stability(const Scene& scene, const Point2& p_WG);

}  // namespace poise::stability
