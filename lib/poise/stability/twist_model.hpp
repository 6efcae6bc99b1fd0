#pragma once
// The twist model of the stability core: the scene at one CG in twist coordinates, and the first-order
// motions (rigid-body twists) admissible for a persisting set of contacts (statics.md §3, §4.5).
//
// Twist ξ = (v_x, v_y, ω) of the body point at the W origin; twist rate ζ = (a_x, a_y, α). The body point X
// has v_X = v + ω k×X and a_X = a + α k×X − ω² X. Per contact i with (non-unit) normal n and tangent t:
//   normal row  r_i·ξ = v_C·n,   tangent row  t_i·ξ = v_C·t,     r = (n_x, n_y, C×n), t = (t_x, t_y, C×t)
// Potential V = −L·G − Σ F·P (gravity −W ŷ and CG forces in L, fixed-point forces F at P):
//   V̇ = g·ξ with g = −(L + ΣF, L·(k×G) + ΣF·(k×P)),    V̈ = g·ζ + ω² (L·G + ΣF·P).
// For a persisting set S (a motion mode) the first-order motions are T_S = null(rows of S) (frictional
// contacts roll: normal and tangent row; frictionless ones slide: normal row only).
// Internal to the stability module (namespace detail); exact throughout.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "poise/stability/kinematic_disturbance.hpp"
#include "poise/stability/scene.hpp"
#include "poise/stability/lazy_number.hpp"

namespace poise::stability::detail {

using Vec3 = std::array<FT, 3>;
using Vec2 = std::array<FT, 2>;

inline FT dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
/// sign(a·b) without building lazy nodes: on the enclosures, and on the rationals when they cannot decide
inline CGAL::Sign sign_dot3(const Vec3& a, const Vec3& b) {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const CGAL::Interval_nt<false> d = CGAL::approx(a[0]) * CGAL::approx(b[0]) +
                                       CGAL::approx(a[1]) * CGAL::approx(b[1]) +
                                       CGAL::approx(a[2]) * CGAL::approx(b[2]);
    if (d.inf() > 0) return CGAL::POSITIVE;
    if (d.sup() < 0) return CGAL::NEGATIVE;
    if (d.inf() == 0 && d.sup() == 0) return CGAL::ZERO;
  }
  return CGAL::sign(FT::ET(CGAL::exact(a[0]) * CGAL::exact(b[0]) + CGAL::exact(a[1]) * CGAL::exact(b[1]) +
                           CGAL::exact(a[2]) * CGAL::exact(b[2])));
}
inline Vec3 add3(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 scale3(const FT& s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline FT dot2(const Vec2& a, const Vec2& b) { return a[0] * b[0] + a[1] * b[1]; }
inline FT cross2(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }
inline Vec2 perp2(const Vec2& a) { return {-a[1], a[0]}; }
inline Vec2 neg2(const Vec2& a) { return {-a[0], -a[1]}; }
inline Vec2 comb2(const FT& s, const Vec2& a, const FT& t, const Vec2& b) {
  return {s * a[0] + t * b[0], s * a[1] + t * b[1]};
}
inline bool is_zero2(const Vec2& a) { return detail::is_zero(a[0]) && detail::is_zero(a[1]); }
inline bool same_direction2(const Vec2& a, const Vec2& b) {
  return detail::is_zero(cross2(a, b)) && CGAL::is_positive(dot2(a, b));
}
/// (d_x, d_y, C × d): the row of a force direction d at C (or of the velocity component v_C·d).
Vec3 row_of(const Vector2& d, const Point2& C);

// exact dense linear algebra on 3 columns
std::size_t rank_of(const std::vector<Vec3>& rows);
/// Basis of {x : rows·x = 0} (reduced row echelon nullspace: free variable 1, the others solved).
std::vector<Vec3> nullspace(const std::vector<Vec3>& rows);
/// A particular solution of rows·x = rhs (free variables 0), if consistent.
std::optional<Vec3> solve_particular(const std::vector<Vec3>& rows, const std::vector<FT>& rhs);

/// The scene at one CG in twist coordinates.
struct TwistModel {
  const Scene& scene;
  Point2 G;
  std::size_t n = 0;
  std::vector<Vec3> rn, rt;             ///< normal and tangent rows
  std::vector<ContactCurvature> curv;
  std::vector<RequiredAcceleration> req;  ///< curvature terms of the admissible contacts (zero otherwise)
  /// The scene's field of square roots when some curvature term is irrational (scene_field): then the
  /// second order runs in it on req_root (req is zero for the contacts with irrational σ).
  geom::FieldPtr field;
  std::vector<RequiredAccelerationT<geom::Root>> req_root;
  std::vector<FT> C_n, C_t;             ///< C·n and C·t
  Vector2 L = Vector2(0, 0), T = Vector2(0, 0);  ///< the CG load and the total load [N]
  FT m_F = FT(0), w_F = FT(0);          ///< moment and Σ F·P of the fixed forces [N m]
  Vec3 g{};                             ///< V̇ = g·ξ
  FT c0 = FT(0);                        ///< V̈ = g·ζ + ω² c0
  FT W = FT(1);
  std::optional<Vec3> quotient;         ///< row removing the exact symmetry (neutral slide), if any
  std::string neutral_text;
  bool dynamic = false;                 ///< Criterion::Dynamic

  TwistModel(const Scene& s, const Point2& p) : scene(s), G(p) {}
};

/// The twist model of the scene at the CG G [m, W], with the exact neutral symmetry when there is one.
/// \throws poise::InvalidArgument for too many contacts, a nonpositive weight, a zero normal or
///         interpenetrating curves.
TwistModel twist_model(const Scene& scene, const Point2& G);

/// Moves the model to the CG G [m, W]: only g and c0 depend on it (O(1)).
void set_cg(TwistModel& c, const Point2& G);

/// A persisting set: its contacts ascending, and membership by index.
struct Mask {
  std::vector<std::size_t> ids;
  std::vector<char> member;
  Mask(std::size_t n, std::vector<std::size_t> sorted_ids);
  void insert(std::size_t i);
};
inline bool in(const Mask& S, std::size_t i) { return S.member[i] != 0; }

/// The first-order rows of S (normal rows, plus tangent rows of the frictional contacts, which roll), and
/// the symmetry quotient row when asked and present.
std::vector<Vec3> first_order_rows(const TwistModel& c, const Mask& S, bool with_quotient);

/// Pole of a twist with ω ≠ 0: v + ω k×O = 0.
inline Point2 pole_of(const Vec3& xi) { return Point2(-xi[1] / xi[2], xi[0] / xi[2]); }

}  // namespace poise::stability::detail
