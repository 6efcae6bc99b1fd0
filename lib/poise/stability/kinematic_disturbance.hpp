#pragma once
// Kinematic disturbance of one contact (statics.md §3): the gap Δ(t) = C_Δ t + D_Δ t² + O(t³) between the
// body curve and the fixed curve along a small body motion, and its classification into persistence,
// separation and penetration. Frame W, SI units, exact.
//
// A small body motion M(t), M(0) = id, is given to second order by a twist ξ = (v_O, ω) and its rate
// ζ = (a_O, α): the body point at X ∈ W moves as X(t) = X + v_X t + ½ a_X t² + O(t³) with
//     v_X = v_O + ω k×X,        a_X = a_O + α k×X − ω² X,
// where v_O, a_O are the velocity and acceleration of the body point at the W origin O.

#include <optional>
#include <string>

#include "poise/geom/algebraic.hpp"
#include "poise/stability/scene.hpp"

namespace poise::stability {

/// First-order body motion: velocity of the body point at the W origin [m/s] and angular velocity ω
/// (CCW) [rad/s].
struct Twist {
  Vector2 v_W = Vector2(0, 0);
  FT omega = FT(0);
};

/// Second-order term of a body motion: acceleration of the body point at the W origin [m/s²] and angular
/// acceleration α [rad/s²].
struct TwistRate {
  Vector2 a_W = Vector2(0, 0);
  FT alpha = FT(0);
};

/// Outcome of a disturbance at one contact.
enum class GapClass {
  Separation,   ///< C_Δ > 0, or C_Δ = 0 and D_Δ > 0
  Persistence,  ///< C_Δ = D_Δ = 0 (contact kept to second order)
  Penetration,  ///< C_Δ < 0, or C_Δ = 0 and D_Δ < 0 (inadmissible)
};

/// "separation", "persistence", "penetration".
std::string to_string(GapClass g);

/// Gap series of one contact along a disturbance.
struct GapSeries {
  /// |n|·C_Δ = v_C·n and |n|·D_Δ (n the scene's normal, not necessarily unit) [m/s, m/s²]: always exact.
  FT C_scaled, D_scaled;
  /// C_Δ = v_C·n̂ [m/s] and D_Δ = ½(a_C·n̂ − a_req) [m/s²] along the unit normal, when |n| is rational.
  std::optional<FT> C, D;
  /// |n|·D_Δ exactly in Q(√q) (q = n·n) when a side is an arc of rational radius on an irrational |n|
  /// (D_scaled then holds 0), on the field of √q.
  std::optional<geom::Root> D_scaled_root;
  GapClass kind = GapClass::Persistence;
};

/// Gap series Δ(t) = C_Δ t + D_Δ t² of contact c along the body motion (ξ, ζ) (statics.md §3).
/// \param[in] c     the contact (point, normal from ground into body, body and ground curves) in W.
/// \param[in] xi    twist of the body (v of the body point at the W origin [m/s], ω [rad/s]).
/// \param[in] zeta  its rate (a of the body point at the W origin [m/s²], α [rad/s²]).
/// \return  the exact coefficients and the classification. D_Δ is the second-order coefficient of the gap
///          when C_Δ = 0 (the only case in which it decides).
/// \throws  poise::InvalidArgument if the curves interpenetrate locally (k_m − k_f ≤ 0 is conforming or
///          invalid), for corner on corner or line on line, or for an irrational contact point or normal
///          (Contact::p_root, Contact::n_root: the stability analysis decides those in scene_field).
/// \note    exact (rationals, or Q(√q) for an arc of rational radius on a normal of irrational length).
/// \see     statics.md §3 (a_req, with its flat and corner limits).
GapSeries kinematic_disturbance(const Contact& c, const Twist& xi, const TwistRate& zeta);

/// |n| · a_req(P, N) of statics.md §3: the normal acceleration of the body point at C (times |n|) that keeps
/// the contact to second order, for p = v_C · t (t the scene's tangent, |t| = |n|) and N = ω.
/// In the rational form σ = ρ/|n| (centres C + σ n):
///   |n| a_req = (p²/|n|² − 2 σ_m p N + σ_m σ_f |n|² N²)/(σ_f − σ_m), with the flat/corner limits.
/// \throws  poise::InvalidArgument as kinematic_disturbance; conforming arcs (σ_m = σ_f) too; an irrational
///          σ (see required_acceleration_root).
/// \note    exact.
FT scaled_required_normal_acceleration(const Contact& c, const FT& p, const FT& omega);

/// The curvature terms of one contact as a quadratic form: |n| a_req(p, N) = pp p² + pN p N + NN N²
/// (p = v_C·t, N = ω), from the contact's point, normal and the centres of curvature C + σ n of its two
/// sides (statics.md §3, with the flat and corner limits). The second-order form of the stability core
/// takes the curves only through these coefficients (once per contact).
/// NT = FT for a contact whose σ are rational, geom::Root (the scene's field of square roots) otherwise.
template <class NT>
struct RequiredAccelerationT {
  NT pp = NT(0), pN = NT(0), NN = NT(0);
};
using RequiredAcceleration = RequiredAccelerationT<FT>;

/// The coefficients of contact c.
/// \throws poise::InvalidArgument as scaled_required_normal_acceleration.
RequiredAcceleration required_acceleration(const Contact& c);

/// The coefficients of contact c exactly, expressed on `field` (the scene's, scene_field) so that the values
/// of one scene share one field descriptor; any field (or null) is correct, only slower.
/// \throws poise::InvalidArgument as required_acceleration, except for irrational σ.
RequiredAccelerationT<geom::Root> required_acceleration_root(const Contact& c, const geom::FieldPtr& field);

/// Whether the σ of both sides of c are rational (always, unless an arc is given by a rational radius on a
/// normal of irrational length, σ = ρ/|n| = (ρ/q)·√q with q = n·n, or by an algebraic σ, Curve::sigma_root).
bool sigma_rational(const Contact& c);

/// The field of the irrational σ of the scene: Q(√q_1, …, √q_k) for the arcs given by radius on normals of
/// irrational length (q_i = n_i·n_i), joined with the fields of the algebraic σ (Curve::sigma_root), any
/// number of square classes; null when every σ is rational (then the second-order analysis runs on rationals
/// alone, its fast path).
/// It also contains the coordinates of the irrational contact points, normals and force points (Contact::p_root,
/// n_root, AppliedForce::p_root). On an irrational normal, |n|² is its rational normal_squared_length(), σ along it.
geom::FieldPtr scene_field(const Scene& scene);

/// Curvature class of a contact pair (validated): admissible, conforming (equal curvatures: second order
/// inconclusive), or invalid (the curves interpenetrate, or corner on corner / line on line).
enum class ContactCurvature { Admissible, Conforming, Invalid };

/// Classifies k_m − k_f (> 0 admissible, = 0 conforming, < 0 invalid) exactly (in Q(√q) when σ is
/// irrational); corner/corner and line/line are Invalid.
ContactCurvature contact_curvature(const Contact& c);

/// σ = ρ/|n| for an arc (centre of curvature C + σ n, n the scene's normal): the curve's own σ when it is
/// given in centre form (always rational), else ρ/|n|.
/// \pre curve.is_arc(); \throws poise::InvalidArgument if only ρ is given and |n| is irrational (use
///      arc_sigma_root).
FT arc_sigma(const Contact& c, const Curve& curve);

/// σ exactly: ρ/|n| = (ρ/q)·√q for a radius on an irrational |n| (geom::sqrt_root, on the field of √q),
/// else the rational σ. \pre curve.is_arc()
geom::Root arc_sigma_root(const Contact& c, const Curve& curve);

/// ρ = σ|n| for an arc: the curve's ρ, or σ|n| for the centre form.
/// \pre curve.is_arc(); \throws poise::InvalidArgument for the centre form with an irrational |n|.
FT arc_rho(const Contact& c, const Curve& curve);

}  // namespace poise::stability
