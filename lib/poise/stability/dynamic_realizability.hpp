#pragma once
// Dynamic realizability of a motion start from rest: the acceleration-level rigid-contact problem (Pang &
// Trinkle 2000, "strong stability"; Trinkle, Pang, Sudarsky & Lo 1997). Frame W, SI units, exact.
//
// At rest every velocity vanishes, so the body's twist rate ζ_G = (a_G, α) (acceleration of the CG and
// angular acceleration) is the first-order direction of the motion that starts, and the contacts see
// a_C = a_G + α k×(C − G). A start is a status per contact:
//   separates      a_C·n > 0, no force;
//   slides         frictionless, a_C·n = 0, force ν n (ν ≥ 0);
//   sticks         frictional, a_C = 0 (it rolls, or a corner pivots), force inside the friction cone;
//   slips ±t       frictional, a_C·n = 0, ±a_C·t > 0, force ν (n ∓ μ t) on the cone edge opposing the slip;
// and it is realizable when such forces and the loads satisfy Newton–Euler, m a_G = F, I_G α = τ_G.
// For given m and I_G this is an exact LP feasibility problem in the force multipliers (strict sign
// conditions become one extra variable t ≤ 1 to be maximised: strictly feasible iff max t > 0).
//
// Unknown inertia (every m > 0, I_G > 0): the status cone K of ζ_G is a cone, so ζ_G = (F/m, τ_G/I_G) ∈ K
// iff (F, κ τ_G) ∈ K with κ = m/I_G > 0: the inertia enters only as a positive scaling κ of the moment. The
// union over κ > 0 of these conditions is exactly three convex ones (K splits by the sign of its ω
// component, and scaling ω by κ > 0 sweeps each open half ω ≷ 0 of K onto its projection times ℝ_{≷0}):
//   τ_G > 0 and (F, ω) ∈ K for some ω > 0;   τ_G < 0 and (F, ω) ∈ K for some ω < 0;   τ_G = 0 and (F, 0) ∈ K.
// Each is one exact LP (ω an extra variable), so "some inertia realizes it" is a finite exact test.
//
// Every realizable start lowers the potential at first order: ζᵀ M ζ = (loads)·ζ + Σ f·a_C and f·a_C ≤ 0
// (normal forces do no work, friction opposes the slip), so the loads' power (loads)·ζ is positive.

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "poise/stability/kinematic_disturbance.hpp"
#include "poise/stability/scene.hpp"

namespace poise::stability {

/// How one contact takes part in a motion start from rest.
enum class ContactStart {
  Separates,      ///< a_C·n > 0: carries nothing
  Slides,         ///< frictionless contact kept (a_C·n = 0): pushes along n
  Sticks,         ///< frictional contact kept without slip (a_C = 0): force inside its cone
  SlipsPositive,  ///< frictional, a_C·n = 0, a_C·t > 0: force on the cone edge n − μ t
  SlipsNegative,  ///< frictional, a_C·n = 0, a_C·t < 0: force on the cone edge n + μ t
};

/// "separates", "slides", "sticks", "slips +t", "slips -t".
std::string to_string(ContactStart s);

/// A candidate motion start: one status per scene contact (same order).
struct MotionStart {
  std::vector<ContactStart> contacts;
};

/// A realizable motion start with an exact witness.
struct DynamicStart {
  MotionStart start;
  std::array<FT, 3> zeta_G{};  ///< (a_Gx, a_Gy) [m/s²] of the CG and α [rad/s²], in W
  std::vector<Vector2> f_W;    ///< contact forces in W [N], one per contact (zero when separating)
  FT I_G = FT(0);              ///< rotational inertia about the CG [kg m²] of the witness: the given one, or
                               ///< one that realizes the start when the inertia is unknown
  std::string name;            ///< the start for people ("slip on c1 (+t), lifting c2")
  /// On a scene with irrational contact points or normals (Scene::has_root_points, has_root_normals) the
  /// witness's moments (and, on irrational normals, its force directions) lie in the
  /// scene's field and so do its unknowns: the witness is exact here instead (zeta_G and I_G are then zero,
  /// f_W holds zero vectors); use inertia() for I_G in either case.
  std::optional<std::array<geom::Root, 3>> zeta_G_root;
  std::vector<geom::RootPoint> f_W_root;
  std::optional<geom::Root> I_G_root;
  /// I_G of the witness exactly (rational or algebraic) [kg m²].
  geom::Root inertia() const;
};

/// Which inertia the dynamic criterion decides for.
struct InertiaModel {
  std::optional<FT> I_G;  ///< rotational inertia about the CG [kg m²] (> 0); nullopt: every positive value
  bool known() const { return I_G.has_value(); }
};

/// Decides whether the given start is realizable from rest at CG p_WG.
/// \param[in] scene    contacts, loads, mass (m = weight/g) in W.
/// \param[in] p_WG     the CG in W [m].
/// \param[in] inertia  I_G [kg m²], or every positive inertia (then: realizable for some inertia).
/// \param[in] start    one status per contact; Slides only for frictionless contacts, Sticks/Slips only for
///                     frictional ones.
/// \return  a witness, or nullopt when no admissible forces realize it.
/// \throws  poise::InvalidArgument for a status that does not fit its contact, a wrong count, I_G ≤ 0.
/// \note    exact (rational simplex, Bland's rule; on irrational contact points or normals, Contact::p_root,
///          Contact::n_root, the same LPs over the scene's field: field_simplex.hpp, the contact points and
///          normals exactly, never p_WC / n_W).
std::optional<DynamicStart> realize_start(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                          const MotionStart& start);

/// Decides whether the body can start from rest with acceleration along the given twist direction: the
/// statuses follow from ξ (v_C·n > 0 separates, < 0 is inadmissible, = 0 keeps the contact and v_C·t picks
/// stick or slip) and ζ must be a positive multiple of ξ.
/// \param[in] xi  the direction: v of the body point at the W origin [m/s] and ω [rad/s]; nonzero.
/// \return  a witness, or nullopt (penetrating or not realizable).
std::optional<DynamicStart> realize_direction(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                              const Twist& xi);

/// The candidate starts from rest: every status pattern that some twist rate z = (a_O, α) ≠ 0 of the body
/// produces without penetrating (a_C·n ≥ 0 at every contact). The pattern of z is that of its pole (the body
/// point with zero acceleration, where α ≠ 0): a contact is kept iff the pole lies on its normal line, sticks
/// iff the pole is its point, and slips one way or the other on either side of it; the patterns do not
/// depend on the CG. They are the faces of the arrangement, on the sphere of directions z, of the n normal
/// planes and the f tangent planes of frictional contacts (N = n + f ≤ 2n planes): the open cell clear of
/// every contact, and on the great circle of each normal plane at most N − 1 cut lines, i.e. at most 2(N − 1)
/// rays (poles at intersections of normal lines, or at contact points) and 2(N − 1) arcs (poles moving along
/// one normal line), or the whole circle when nothing cuts it. Hence at most 1 + n max(1, 4(N − 1)) ≤
/// 8n² − 4n + 1 candidates (n ≥ 2) (max_candidate_starts), found in
/// O(n² log n) exact operations plus O(n) per candidate, each one fixed status per contact.
/// Order: kept sets lexicographically (a prefix first), then stick < slip +t < slip −t.
/// \throws  poise::InvalidArgument for more than max_dynamic_contacts contacts or a zero normal.
std::vector<MotionStart> candidate_starts(const Scene& scene);

/// The bound 1 + n max(1, 4(N − 1)) on candidate_starts for n contacts of which f are frictional (N = n + f).
inline std::size_t max_candidate_starts(std::size_t n, std::size_t f) {
  return 1 + n * std::max<std::size_t>(1, 4 * (n + f - 1));
}

/// Every realizable start from rest at p_WG (the candidate_starts, each one exact LP — three when the inertia
/// is unknown), or only the first one found, in the order of candidate_starts.
/// \throws  poise::InvalidArgument for more than max_dynamic_contacts contacts or I_G ≤ 0.
std::vector<DynamicStart> realizable_starts(const Scene& scene, const Point2& p_WG, const InertiaModel& inertia,
                                            bool first_only = false);

/// Largest number of contacts the dynamic criterion accepts. The candidates grow as 8n², and the verdict's
/// exact LPs (one strict row per separating contact) make it grow as about k^3.7: 5.5 s at k = 64 on a 2-core
/// Xeon (bench/stability/RESULTS.md), hours at 1024, so the limit keeps one verdict within seconds.
inline constexpr std::size_t max_dynamic_contacts = 64;

/// Largest scene for which the default (kinematic) `check` also runs the dynamic verdict for its one-line hint:
/// the dynamic verdict costs exact LPs per candidate (bench/stability/RESULTS.md), the hint must stay cheap.
inline constexpr std::size_t max_dynamic_hint_contacts = 12;

/// A closed box of CG positions [x_lo, x_hi] × [y_lo, y_hi] in W [m] (degenerate sides allowed).
struct CgRect {
  FT x_lo, y_lo, x_hi, y_hi;
};

/// What an exact certificate proves about one start over a whole box of CGs.
enum class BoxStarts {
  Nowhere,               ///< realizable at no CG of the box
  RealizableEverywhere,  ///< realizable at every CG of the box
  Undecided,             ///< neither certificate was found
};

/// Certifies one candidate start over a box of CGs at once. The start's LPs (each case of realize_start)
/// have coefficients polynomial in the CG (degree ≤ 2: moments and contact rows are affine in G, and the
/// given inertia multiplies them); a certificate independent of the CG is sought by one exact LP whose
/// conditions are Bernstein coefficients of bidegree (3, 3) on the box (sufficient for a sign on the box):
///   Nowhere: dual multipliers, the same at every CG, bounding max t ≤ 0 by weak duality (every case);
///   RealizableEverywhere (only when try_realizable): a primal witness bilinear in the CG of the homogenised
///   LP with its scale and strictness at least τ > 0 on the box (one case suffices).
/// \note exact (rationals, or the scene's field on irrational contact points); sound, not complete: near a
///       boundary of the realizable set it says Undecided.
BoxStarts start_on_box(const Scene& scene, const CgRect& box, const InertiaModel& inertia, const MotionStart& start,
                       bool try_realizable);

/// The inertia the scene gives (`inertia` field), as a model.
inline InertiaModel inertia_of(const Scene& scene) { return InertiaModel{scene.inertia}; }

}  // namespace poise::stability
