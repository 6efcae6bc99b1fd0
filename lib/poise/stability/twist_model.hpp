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

// Number type RT of the rows: FT (rational contact points and normals, the fast path with its interval
// filters), or geom::Root on a scene with irrational contact points (Contact::p_root) or irrational normal
// directions (Contact::n_root): then r = (n, C×n) and t = (n_y, −n_x, C×t) are built from point_root() and
// normal_root() (never p_WC, n_W) in the scene's field (scene_field), and the whole first order (rows,
// twist spaces, poles) runs there.
template <class RT>
using Vec3T = std::array<RT, 3>;
template <class RT>
using Vec2T = std::array<RT, 2>;
using Vec3 = Vec3T<FT>;
using Vec2 = Vec2T<FT>;

template <class RT>
RT dot3(const Vec3T<RT>& a, const Vec3T<RT>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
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
/// the same in the field (geom::Root signs are filtered themselves)
inline CGAL::Sign sign_dot3(const Vec3T<geom::Root>& a, const Vec3T<geom::Root>& b) { return CGAL::sign(dot3(a, b)); }
template <class RT>
Vec3T<RT> add3(const Vec3T<RT>& a, const Vec3T<RT>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class S, class RT>
Vec3T<RT> scale3(const S& s, const Vec3T<RT>& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
template <class RT>
RT dot2(const Vec2T<RT>& a, const Vec2T<RT>& b) {
  return a[0] * b[0] + a[1] * b[1];
}
template <class RT>
RT cross2(const Vec2T<RT>& a, const Vec2T<RT>& b) {
  return a[0] * b[1] - a[1] * b[0];
}
template <class RT>
Vec2T<RT> perp2(const Vec2T<RT>& a) {
  return {-a[1], a[0]};
}
template <class RT>
Vec2T<RT> neg2(const Vec2T<RT>& a) {
  return {-a[0], -a[1]};
}
template <class S, class T, class RT>
Vec2T<RT> comb2(const S& s, const Vec2T<RT>& a, const T& t, const Vec2T<RT>& b) {
  return {s * a[0] + t * b[0], s * a[1] + t * b[1]};
}
template <class RT>
bool is_zero2(const Vec2T<RT>& a) {
  return detail::is_zero(a[0]) && detail::is_zero(a[1]);
}
template <class RT>
bool same_direction2(const Vec2T<RT>& a, const Vec2T<RT>& b) {
  return detail::is_zero(cross2(a, b)) && CGAL::is_positive(dot2(a, b));
}
/// (d_x, d_y, C × d): the row of a force direction d at C (or of the velocity component v_C·d).
Vec3 row_of(const Vector2& d, const Point2& C);
/// The same at an algebraic point.
Vec3T<geom::Root> row_of(const Vector2& d, const geom::RootPoint& C);
/// The same for an algebraic direction (an irrational contact normal or tangent, Contact::n_root).
Vec3T<geom::Root> row_of(const geom::RootPoint& d, const geom::RootPoint& C);

// exact dense linear algebra on 3 columns (RT = FT or geom::Root; instantiated in twist_model.cpp)
template <class RT>
std::size_t rank_of(const std::vector<Vec3T<RT>>& rows);
/// Basis of {x : rows·x = 0} (reduced row echelon nullspace: free variable 1, the others solved).
template <class RT>
std::vector<Vec3T<RT>> nullspace(const std::vector<Vec3T<RT>>& rows);
/// A particular solution of rows·x = rhs (free variables 0), if consistent.
template <class RT>
std::optional<Vec3T<RT>> solve_particular(const std::vector<Vec3T<RT>>& rows, const std::vector<RT>& rhs);

/// The scene at one CG in twist coordinates; RT = geom::Root on a scene with irrational contact points or
/// normals.
template <class RT>
struct TwistModelT {
  const Scene& scene;
  Point2 G;
  std::size_t n = 0;
  std::vector<Vec3T<RT>> rn, rt;        ///< normal and tangent rows
  std::vector<ContactCurvature> curv;
  std::vector<RequiredAcceleration> req;  ///< curvature terms of the admissible contacts (zero otherwise)
  /// The scene's field of square roots when some curvature term or contact point is irrational
  /// (scene_field): then the second order runs in it on req_root (req is zero for the contacts with
  /// irrational σ). RT = geom::Root fills req_root always (field may be null when every value is rational).
  geom::FieldPtr field;
  std::vector<RequiredAccelerationT<geom::Root>> req_root;
  std::vector<RT> C_n, C_t;             ///< C·n and C·t
  Vector2 L = Vector2(0, 0), T = Vector2(0, 0);  ///< the CG load and the total load [N]
  RT m_F = RT(0), w_F = RT(0);          ///< moment and Σ F·P of the fixed forces [N m] (exact, LoadResultants)
  Vec3T<RT> g{};                        ///< V̇ = g·ξ (rational unless a force point is: m_F)
  RT c0 = RT(0);                        ///< V̈ = g·ζ + ω² c0
  FT W = FT(1);
  std::optional<Vec3T<RT>> quotient;    ///< row removing the exact symmetry (neutral slide), if any
  std::string neutral_text;
  bool dynamic = false;                 ///< Criterion::Dynamic

  TwistModelT(const Scene& s, const Point2& p) : scene(s), G(p) {}
};
using TwistModel = TwistModelT<FT>;
using TwistModelRoot = TwistModelT<geom::Root>;

/// The twist model of the scene at the CG G [m, W], with the exact neutral symmetry when there is one:
/// RT = FT needs rational contact points and normals (Scene::has_root_points and has_root_normals false),
/// RT = geom::Root takes any scene (the rows on scene_field, from the exact points and normals).
/// \throws poise::InvalidArgument for too many contacts, a nonpositive weight, a zero normal or
///         interpenetrating curves, or irrational contact points or normals for RT = FT.
template <class RT = FT>
TwistModelT<RT> twist_model(const Scene& scene, const Point2& G);

/// Moves the model to the CG G [m, W]: only g and c0 depend on it (O(1)).
template <class RT>
void set_cg(TwistModelT<RT>& c, const Point2& G);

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
template <class RT>
std::vector<Vec3T<RT>> first_order_rows(const TwistModelT<RT>& c, const Mask& S, bool with_quotient);

/// Pole of a twist with ω ≠ 0: v + ω k×O = 0, as coordinates.
template <class RT>
Vec2T<RT> pole_xy(const Vec3T<RT>& xi) {
  return {-xi[1] / xi[2], xi[0] / xi[2]};
}
inline Point2 pole_of(const Vec3& xi) { return Point2(-xi[1] / xi[2], xi[0] / xi[2]); }

}  // namespace poise::stability::detail
