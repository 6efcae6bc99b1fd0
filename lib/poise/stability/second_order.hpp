#pragma once
// The second-order form of the stability core (statics.md §3, §4.5; the Euler–Savary / inflection-circle
// curvature terms). Along a first-order motion ξ that keeps a contact, persistence needs the normal
// acceleration of the body point at C to equal |n| a_req(v_C·t, ω):
//   a_C·n = r·ζ − ω² C·n = |n| a_req,     and for a rolling (frictional) contact also a_C·t = 0.
// |n| a_req is a quadratic form in p = v_C·t and N = ω whose coefficients depend only on the contact's
// point, normal and the centre of curvature of each side (required_acceleration in kinematic_disturbance.hpp,
// computed once per contact in the twist model): that is the one place where the curves enter. V̈ = g·ζ + ω² c0 minimised over the admissible ζ is an exact LP in ζ.
// Frame W, SI units, exact.
//
// Number type NT: the rows (normals, tangents, ξ) are always rational; the right-hand sides are rational
// (NT = FT) unless arcs of rational radius sit on normals of irrational length, when they lie in the
// scene's field of square roots (NT = geom::Root, kinematic_disturbance.hpp scene_field). The rational path
// is the engine's fast one (Seidel's LP, lp2.hpp); the algebraic path solves the same LP exactly along each constraint
// line, O(m²) in its m constraints (the contacts tight along one motion, usually few).
// On a scene with irrational contact points (Contact::p_root) or normal directions (Contact::n_root) the rows
// themselves are algebraic (RT = geom::Root, twist_model.hpp): then NT = RT = geom::Root, with the same
// vertex LP on algebraic rows, and |n|² = normal_squared_length() (rational) in the curvature terms.

#include <array>
#include <optional>
#include <type_traits>
#include <vector>

#include "poise/core/check.hpp"
#include "poise/stability/scene.hpp"
#include "poise/stability/twist_model.hpp"

namespace poise::stability {

/// The general second-order form of statics.md §4.5 (the core routine's quadratic form), for tests and
/// people: V̈/W on the twist subspace T = {ξ : the contacts in `persisting` persist to first order}
/// (frictional ones rolling, frictionless ones sliding), ξ = (v_x, v_y, ω) of the body point at the W origin.
template <class NT>
struct SecondOrderFormT {
  std::vector<std::array<FT, 3>> basis;  ///< basis of T (reduced row echelon nullspace), [m/s, m/s, rad/s]
  /// the basis on a scene with irrational contact points or normals (then `basis` is empty): algebraic
  std::vector<std::array<geom::Root, 3>> basis_root;
  bool first_order_vanishes = false;     ///< V̇ = 0 on all of T (then `matrix` is set)
  std::vector<std::vector<NT>> matrix;   ///< symmetric, V̈/W = cᵀ M c for ξ = Σ c_k basis_k [m]
};
using SecondOrderForm = SecondOrderFormT<FT>;

/// The §4.5 form for the persisting set at CG p_WG (no symmetry quotient, no separating contacts).
/// \throws poise::InvalidArgument if the persisting constraints are dependent or a contact is invalid, or
///         if the scene's curvature terms, contact points or normals are irrational (second_order_form_root).
SecondOrderForm second_order_form(const Scene& scene, const Point2& p_WG, const std::vector<std::size_t>& persisting);

/// The same form exactly for any scene (in scene_field(scene), or rationals when there is none), including
/// irrational contact points and normals (then the basis is in basis_root).
/// \throws as second_order_form, except for irrational curvature terms.
SecondOrderFormT<geom::Root> second_order_form_root(const Scene& scene, const Point2& p_WG,
                                                    const std::vector<std::size_t>& persisting);

namespace detail {

/// The curvature terms of contact i in NT (req, or req_root on a scene with irrational σ or points).
template <class NT, class RT>
const RequiredAccelerationT<NT>& req_of(const TwistModelT<RT>& c, std::size_t i) {
  if constexpr (std::is_same_v<NT, FT>) {
    POISE_CHECK_ARG(!c.field, "irrational contact curvature terms (square roots): use the algebraic second order");
    return c.req[i];
  } else {
    POISE_ASSERT(i < c.req_root.size());
    return c.req_root[i];
  }
}

/// |n| a_req + ω² C·n at contact i along ξ: the value r_i·ζ must reach for the contact to persist.
template <class NT, class RT>
NT persist_rhs(const TwistModelT<RT>& c, std::size_t i, const Vec3T<RT>& xi);
/// ω² C·t: the value t_i·ζ must reach for a rolling contact (a_C·t = 0).
template <class RT>
RT rolling_tangent_rhs(const TwistModelT<RT>& c, std::size_t i, const Vec3T<RT>& xi) {
  return xi[2] * xi[2] * c.C_t[i];
}

/// A linear system in ζ ∈ ℝ³: equalities E ζ = e, inequalities I ζ ≥ h (rows RT, right-hand sides NT).
template <class NT, class RT = FT>
struct LinSysT {
  std::vector<Vec3T<RT>> E, I;
  std::vector<NT> e, h;
};
using LinSys = LinSysT<FT>;

enum class LpStatus { Infeasible, Unbounded, Optimal };
template <class NT>
struct LpResultT {
  LpStatus status = LpStatus::Infeasible;
  NT value = NT(0);
};
using LpResult = LpResultT<FT>;

/// min g·ζ over the system (E of rank ≥ 1, so at most two free coordinates: the 2-variable exact LP).
LpResult lp_min(const LinSys& s, const Vec3& g);
LpResultT<geom::Root> lp_min(const LinSysT<geom::Root>& s, const Vec3& g);
LpResultT<geom::Root> lp_min(const LinSysT<geom::Root, geom::Root>& s, const Vec3T<geom::Root>& g);
template <class NT, class RT>
bool feasible(const LinSysT<NT, RT>& s) {
  return lp_min(s, Vec3T<RT>{RT(0), RT(0), RT(0)}).status != LpStatus::Infeasible;
}

/// A particular solution of rows·x = rhs (free variables 0), if consistent; rows rational.
std::optional<std::array<geom::Root, 3>> solve_particular(const std::vector<Vec3>& rows,
                                                          const std::vector<geom::Root>& rhs);

/// The second-order conditions on ζ along ξ for mode S: persistence of S (rolling for its frictional
/// contacts), the symmetry quotient, and non-penetration of the `tight` contacts (r_j·ξ = 0).
template <class NT, class RT>
LinSysT<NT, RT> second_order_system(const TwistModelT<RT>& c, const Mask& S, const Vec3T<RT>& xi,
                                    const std::vector<std::size_t>& tight);

/// V̈ along ξ from the equality multipliers μ (g = Σ μ_k rows_k): Σ μ_k rhs_k(ξ) + ω² c0.
template <class RT>
struct MultiplierFormT {
  std::vector<RT> mu;
  std::vector<std::size_t> S;  ///< the persisting contacts, ascending
};
using MultiplierForm = MultiplierFormT<FT>;
template <class RT>
std::optional<MultiplierFormT<RT>> multipliers(const TwistModelT<RT>& c, const Mask& S, bool with_quotient);
template <class NT, class RT>
NT form_value(const TwistModelT<RT>& c, const MultiplierFormT<RT>& m, const Vec3T<RT>& xi);

}  // namespace detail

}  // namespace poise::stability
