#pragma once
// Exact equilibrium region of the CG (statics.md §2): the set of CG positions G for which contact forces
// inside the friction cones balance gravity and the applied forces. Frame W throughout, SI units.
//
// Let L be the resultant of the forces that travel with the CG (gravity −W ŷ plus applied forces given
// "at": "cg"), R = −L − Σ F_fixed the total contact force required, and m_F the moment of the fixed applied
// forces about the origin. With edge generators e_j of the cones and their moments m_j = C(j) × e_j,
//     G is in equilibrium  ⇔  s(G) − m_F ∈ M = { Σ α_j m_j : α ≥ 0, Σ α_j e_j = R },   s(G) := L × G.
// M is an interval, so the region is a strip between two lines parallel to L (vertical with gravity alone).

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CGAL/enum.h>

#include "poise/stability/scene.hpp"

namespace poise::stability {

/// One edge of a contact's friction cone (a generator of the contact forces it can carry), by reference to
/// the scene: the region stores no per-edge numbers, they are computed from the contact when needed.
struct ConeEdge {
  std::size_t contact;  ///< index into Scene::contacts
  int side;             ///< +1: e = n + μ t, −1: e = n − μ t, 0: frictionless e = n

  /// Edge direction in W (exact, same scale as the contact normal) [-].
  /// \throws poise::InvalidArgument when the normal is irrational (Contact::n_root): use e_root.
  Vector2 e_W(const Scene& scene) const;
  /// Moment about the W origin of the unit-coefficient force e at C: C × e [m].
  /// \throws poise::InvalidArgument when C is irrational (Contact::p_root) or the normal is (Contact::n_root):
  /// use m_root.
  FT m(const Scene& scene) const;
  /// The edge direction exactly for any contact normal: n ± μ t from Contact::normal_root() [-].
  geom::RootPoint e_root(const Scene& scene) const;
  /// The moment C × e exactly for any contact point and normal, irrational or not [m].
  geom::Root m_root(const Scene& scene) const;
};

/// A sparse nonnegative combination Σ α_k e_k of cone edges (indices into EquilibriumRegion::edges).
using EdgeCombination = std::vector<std::pair<std::size_t, FT>>;
/// The same with algebraic coefficients (scenes with irrational contact normals).
using EdgeCombinationRoot = std::vector<std::pair<std::size_t, geom::Root>>;

/// The exact equilibrium region {G : s_lo ≤ L × G ≤ s_hi} (bounds absent = unbounded).
struct EquilibriumRegion {
  enum class Kind {
    Empty,      ///< no CG position is in equilibrium
    Line,       ///< a single line (s_lo = s_hi)
    Strip,      ///< a strip of positive width
    HalfPlane,  ///< one bound at infinity
    Plane,      ///< every CG (force closure, or L = 0 with a feasible balance)
  };
  Kind kind = Kind::Empty;
  Vector2 L_W;   ///< resultant of the forces that travel with the CG, in W [N]
  Vector2 R_W;   ///< total contact force required, in W [N]
  FT m_F;        ///< moment of the fixed applied forces about the W origin [N m]; 0 when m_F_root is set
  /// The same exactly when some fixed force acts at an irrational point (AppliedForce::p_root; then
  /// algebraic is true): use m_F_exact(), which gives either form.
  std::optional<geom::Root> m_F_root;
  std::vector<ConeEdge> edges;  ///< all cone edges of the scene, in contact order
  std::optional<FT> s_lo, s_hi;  ///< bounds of s(G) = L × G [N m]; nullopt = −∞ / +∞
  EdgeCombination at_lo, at_hi;  ///< contact forces (Σ α e = R) attaining the bounds, when finite
  /// On a scene with irrational contact points (Scene::has_root_points) a finite bound may be irrational:
  /// it is then here exactly and s_lo / s_hi is nullopt on that side (which alone would read "unbounded":
  /// use lo() / hi(), which give either form). The α of at_lo / at_hi stay rational (they solve the two
  /// rational force rows); only the moments Σ α m are irrational.
  std::optional<geom::Root> s_lo_root, s_hi_root;
  /// On a scene with irrational contact normals (Scene::has_root_normals) the edge directions, and so the α
  /// that balance R, are algebraic: the certificates of the finite bounds are here (Σ α e_root = R, Σ α m_root
  /// = bound − m_F) and at_lo / at_hi stay empty. Empty on every other scene.
  EdgeCombinationRoot at_lo_root, at_hi_root;
  /// The scene has irrational contact points or normals: the bounds, side_of and the verdicts are computed in
  /// the scene's field (scene_field).
  bool algebraic = false;

  /// m_F exactly in either form [N m].
  geom::Root m_F_exact() const { return m_F_root ? *m_F_root : geom::Root(m_F); }
  /// The finite bounds in either form (nullopt = −∞ / +∞) [N m].
  std::optional<geom::Root> lo() const;
  std::optional<geom::Root> hi() const;

  /// s(G) = L × G [N m] for a CG in W [m].
  FT s_of(const Point2& p_WG) const;
  /// True when L is vertical (gravity and vertical CG forces only): then the strip is x_lo ≤ x ≤ x_hi.
  bool is_vertical() const;
  /// Bounds as abscissae [m] when is_vertical() (x = s / (−L_y)); nullopt when unbounded on that side.
  std::optional<FT> x_lo() const;
  std::optional<FT> x_hi() const;
  /// The same in either form (irrational bounds exactly) [m].
  std::optional<geom::Root> x_lo_root() const;
  std::optional<geom::Root> x_hi_root() const;
  /// A point in W on the bounding line s(G) = s [m] (the foot of the perpendicular from the origin).
  /// \pre L ≠ 0
  Point2 point_on_bound(const FT& s) const;
  /// The same for an algebraic s [m]. \pre L ≠ 0
  geom::RootPoint point_on_bound_root(const geom::Root& s) const;
  /// ON_BOUNDED_SIDE strictly inside, ON_BOUNDARY on a bounding line (or on the line region), else
  /// ON_UNBOUNDED_SIDE; exact.
  CGAL::Bounded_side side_of(const Point2& p_WG) const;
};

/// Human-readable name of a region kind: "empty", "line", "strip", "half-plane", "plane".
std::string to_string(EquilibriumRegion::Kind kind);

/// Cone edges of every contact of the scene, in contact order (+ before −).
std::vector<ConeEdge> cone_edges(const Scene& scene);

/// The exact equilibrium region of the scene (statics.md §2.4). Each strip end is the dual of a 3-row force
/// LP, a 2-variable LP over the k cone edges solved by Seidel's algorithm on interval enclosures of the
/// contacts' data (exact rerun only when a sign is undecided): expected O(k). The bounds are exact (lazy
/// rationals over the ≤ 2 generators that attain them, a primal certificate by complementary slackness).
/// On a scene with irrational contact points (Scene::has_root_points) the edge directions and R stay rational
/// and only the moments are in the scene's field: each end is then the exact simplex over the two force rows
/// with an algebraic objective (ExactSimplex::maximize_root), the bound in s_lo_root / s_hi_root when it is
/// irrational, its certificate α rational; p_WC is never read.
/// On a scene with irrational contact normals (Scene::has_root_normals, with or without irrational points) the
/// edge directions e_root are algebraic too: each end is a 2-column basis of the two force rows proposed by
/// the simplex in floating point and certified exactly in scene_field(scene) (primal α ≥ 0 by Cramer's rule,
/// every reduced cost ≥ 0 by intervals, exactly where they cannot decide), else the exact field simplex
/// (field_simplex.hpp); the certificate in at_lo_root / at_hi_root; n_W, t_W() and p_WC are never read.
/// \note exact (Epeck rationals, geom::Root); no sampling, no tolerance.
EquilibriumRegion equilibrium_region(const Scene& scene);

/// Equilibrium verdict for one CG, with an exact witness.
struct EquilibriumVerdict {
  bool equilibrium = false;
  /// G lies on a bounding line of the region (or the region is a line): equilibrium only in the limit.
  bool on_boundary = false;
  /// Every equilibrium force distribution puts some loaded frictional contact on an edge of its cone (impending
  /// slip): then the stance is at most `critical` (scene-format.md).
  bool friction_saturated = false;
  /// Witness contact forces f_i in W [N], one per contact (zero for unloaded contacts). It has maximal support
  /// (every contact that can carry load in some equilibrium carries load here) unless friction_saturated is
  /// false because a witness without saturated contacts was found, which is then the one reported.
  std::vector<Vector2> f_W;
  /// Components of f_i = normal_part_i n_i + tangent_part_i t_i on the scene's (not necessarily unit) normal
  /// n_i and tangent t_i [N/|n|].
  std::vector<FT> normal_part, tangent_part;
  /// ν_i² = (f_i · n̂_i)² / W² (exact; ν_i itself is irrational when |n_i| is).
  std::vector<FT> nu_squared;
  /// On a scene with irrational contact points or normals the witness is irrational in general: then these
  /// hold it exactly (one per contact, same meaning, on the exact normal_root() and tangent_root(); ν² from
  /// normal_squared_length()) and f_W, normal_part, tangent_part, nu_squared are empty.
  std::vector<geom::RootPoint> f_root;
  std::vector<geom::Root> normal_part_root, tangent_part_root, nu_squared_root;
  /// f_i ≠ 0 in the witness.
  std::vector<bool> active;
  std::string reason;  ///< why not, when !equilibrium; otherwise a short description
};

/// How equilibrium_at finds the maximal-support witness (both exact; tests compare them).
enum class SupportMethod {
  Simplex,      ///< exact dense simplex, one LP per generator: O(k) LPs on 3 rows (default)
  Enumeration,  ///< every basic solution and extreme ray: O(k⁴) subsets, for small k and as a test oracle
  /// Strictly inside a strip: the strip ends' force certificates mixed to the CG's moment, plus a small
  /// exact null-space perturbation that makes every generator positive — a witness of full support, hence
  /// maximal and unsaturated, in O(k) rationals without a simplex. Where that does not apply (the CG on a
  /// bound, a half-plane, fewer than three independent generators in the certificates) it is Simplex. The
  /// verdict (equilibrium, on_boundary, friction_saturated, active) is the same as Simplex's; the reported
  /// forces may be another maximal-support witness. Used by the stability region, one verdict per load line.
  /// On an algebraic region (irrational contact points or normals) it is Simplex.
  Interior,
};

/// Decides whether the CG at p_WG [m, W] is in equilibrium, exactly, with a witness. On an algebraic region
/// of irrational contact points (rational normals) Simplex derives the witness from the force rows' moment
/// range: at a bound the rational maximal-support point of that end's optimal face, strictly inside the force
/// rows' maximal-support point moved to the CG's moment (irrational in general; the *_root fields);
/// Enumeration runs on the Root columns (its oracle). On irrational contact normals the same reduction runs
/// on algebraic force rows: the moment range by the field simplex, the force rows' maximal-support point by
/// the geometry of their 2-D cone (the generators in the smallest face of the cone containing R), O(k) per
/// round; Enumeration on the Root columns.
/// \param[in] region  equilibrium_region(scene) of the same scene.
EquilibriumVerdict equilibrium_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG,
                                  SupportMethod method = SupportMethod::Simplex);

/// ν_i as exact text: "p/q" when ν_i² is a rational square, else "sqrt(p/q)".
std::string nu_text(const FT& nu_squared);
/// The same from an algebraic ν_i² (irrational contact points): as above when it is rational, else
/// "sqrt(<ν_i² as geom::to_exact_string>)".
std::string nu_text(const geom::Root& nu_squared);

}  // namespace poise::stability
