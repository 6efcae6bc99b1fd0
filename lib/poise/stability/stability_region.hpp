#pragma once
// The exact stability region of a scene (statics.md §4): the CG positions, inside the equilibrium region,
// whose verdict is `stable`, as a union of exact pieces: open bands of the equilibrium strip (strip,
// half-plane or plane interiors) and pieces of lines parallel to the load (lines, half-lines, segments,
// points), with every end exact and stated open or closed. Frame W, SI units.
//
// Method: the first-order part of every motion mode depends on the CG only through s(G) = L × G, so the
// candidate band boundaries are the roots of the first-order coefficients (first_order_breakpoints) and
// of the second-order values of the translation modes (affine in s). Between them the verdict is decided
// at one CG and checked at others; on each boundary line the second-order values are affine in the CG's
// position along the line, so the line splits at their exact roots (J_g of each mode).
//
// On a scene whose curvature terms are irrational (an arc of rational radius on a normal of irrational
// length, scene_field) the first-order breakpoints stay rational but the second-order roots lie in the
// scene's algebraic field (geom::Root): bands and line pieces then carry algebraic bounds exactly (the
// `_root` fields), each band and segment is decided at rational CGs strictly between consecutive roots,
// and an end at an algebraic root is open: a second-order value of an admissible direction vanishes
// there, so the CG is not stable. A line s(G) = s of irrational s holds no rational CG; where it is a root of a
// translation mode's value, that value vanishes along all of it: no piece lies on it. Both vanishings are
// checked, not assumed: a 1-D value is an LP minimum, concave in the CG, and equal to its secant at rational
// CGs on both sides of the root it vanishes there exactly (else a note and `complete` false). The dynamic
// criterion runs the same bands and lines with its extra samples (realizability of starts needs only the
// contact points, normals and μ: rational there); an irrational root of a sector form's edge is then kept
// as not stable although the dynamic criterion may drop that edge's direction (conservative: a point left
// out, never a false `stable`).
//
// Every other irrational line (a first-order breakpoint or an equilibrium bound at irrational contact points,
// or a root whose vanishing the secant test cannot confirm) is decided in the scene translated by −P, P =
// point_on_bound_root(s) (translated_scene.hpp): the contacts become exact p_root points, the line runs
// through the new origin, its CGs τ·up are rational, and the line analysis above runs there unchanged; its
// pieces, roots and modes are moved back to W.

#include <optional>
#include <string>
#include <vector>

#include "poise/geom/algebraic.hpp"
#include "poise/stability/stability_at.hpp"

namespace poise::stability {

/// One piece of the stability region.
struct StabilityPiece {
  enum class Kind {
    Band,      ///< open band s_lo < s(G) < s_hi (bounds absent = unbounded): strip/half-plane/plane interior
    Line,      ///< the whole line s(G) = s
    HalfLine,  ///< part of the line s(G) = s on one side of an end point
    Segment,   ///< part of the line between two end points
    Point,     ///< a single CG
  };
  Kind kind = Kind::Band;
  std::optional<FT> s_lo, s_hi;     ///< Band: bounds of s(G) = L × G [N m] (open)
  std::optional<FT> x_lo, x_hi;     ///< Band, vertical load: the same bounds as abscissae [m]
  FT s = FT(0);                     ///< line pieces: s(G) on the line [N m]
  std::optional<FT> x;              ///< line pieces, vertical load: the line's abscissa [m]
  /// Line pieces: end points in W [m], ordered along `up_W`; absent = unbounded that way.
  std::optional<Point2> from_W, to_W;
  bool from_closed = false, to_closed = false;  ///< whether the end point itself is stable
  Vector2 up_W = Vector2(0, 1);     ///< direction along the line against the load, −L [N]
  /// On a scene with irrational curvature terms (scene_field): every finite bound and end exactly, in the
  /// scene's field; the rational fields above are then set only where the value is rational (a bound is
  /// finite iff either is set: use the accessors below). Ends at irrational points are open.
  std::optional<geom::Root> s_lo_root, s_hi_root;   ///< Band [N m]
  std::optional<geom::Root> x_lo_root, x_hi_root;   ///< Band, vertical load [m]
  std::optional<geom::RootPoint> from_root, to_root;  ///< line pieces, in W [m]
  /// Line pieces on a line s(G) = s of irrational s (a band boundary decided by translation): s exactly, and
  /// the abscissa for a vertical load; `s` is then 0 and `x` unset (use piece_s / piece_x). Such a line holds
  /// no rational CG, so its ends are in from_root / to_root.
  std::optional<geom::Root> s_root, x_root;
};

/// The finite lower/upper band bound s [N m] of a piece exactly (rational or algebraic), nullopt if unbounded.
std::optional<geom::Root> band_lo(const StabilityPiece& p);
std::optional<geom::Root> band_hi(const StabilityPiece& p);
/// The end points of a line piece exactly [m, W], nullopt where unbounded.
std::optional<geom::RootPoint> piece_from(const StabilityPiece& p);
std::optional<geom::RootPoint> piece_to(const StabilityPiece& p);
/// The s [N m] of a line piece exactly (rational or algebraic).
geom::Root piece_s(const StabilityPiece& p);
/// The abscissa [m] of a line piece under a vertical load exactly, nullopt for another load.
std::optional<geom::Root> piece_x(const StabilityPiece& p);

/// "band", "line", "half-line", "segment", "point"; with the band's own name "strip"/"half-plane"/"plane".
std::string to_string(StabilityPiece::Kind k);
/// The name of a piece for people: "strip interior", "half-plane interior", "plane", "half-line", ...
std::string describe_kind(const StabilityPiece& p);

/// The verdict everywhere in the plane as the region computation found it: open bands between consecutive
/// lines s(G) = s, and on each line the elements between its roots (along up = −L).
struct VerdictMap {
  struct Line {
    FT s;                            ///< the line s(G) = s [N m] (rational lines; 0 when s_root is irrational)
    std::vector<FT> roots;           ///< ascending τ of the points G = point_on_bound(s) + τ up splitting it
    /// 2 roots.size() + 1 verdicts: (−∞, r_0), r_0, (r_0, r_1), ..., (r_last, ∞); nullopt at an irrational
    /// point, or along an irrational line where a second-order value vanishes (not stable). Every other
    /// irrational line (forces at fixed points included) is decided in the translated scene
    /// (translated_scene.hpp), τ from point_on_bound_root(s).
    std::vector<std::optional<Stability>> elements;
    /// algebraic maps: s and every root exactly (then `roots` is empty and `s` holds s only when rational)
    std::optional<geom::Root> s_root;
    std::vector<geom::Root> roots_root;
  };
  bool resolved = false;                       ///< false: no map (no equilibrium, or L = 0)
  /// true on a scene with irrational curvature terms: lines and roots are in s_root / roots_root
  bool algebraic = false;
  std::vector<Line> lines;                     ///< ascending s (the strip ends included when finite)
  std::vector<std::optional<Stability>> bands;  ///< lines.size() + 1 bands; nullopt: not uniform (unresolved)
};

/// The stability region with the motion modes (and inflection circles) that bound it.
struct StabilityRegion {
  EquilibriumRegion equilibrium;
  VerdictMap verdicts;                 ///< every verdict, for the classifiers
  std::vector<StabilityPiece> pieces;  ///< disjoint, in order of s then along the lines
  std::vector<MotionMode> modes;       ///< modes examined on the region's boundary lines, with circles
  std::vector<std::string> notes;      ///< limits of the computation (e.g. an unresolved band)
  /// True unless a note says a part could not be resolved exactly. A band line at an irrational s (a
  /// first-order breakpoint or an equilibrium bound at irrational contact points, or a second-order root)
  /// holds no rational CG: it is decided at the rational points of the scene translated by −P, P a point of
  /// the line (translated_scene.hpp), where the line runs through the origin, and its pieces carry s_root.
  /// That translation is exact for every scene: a force applied at a fixed point moves to its exact
  /// irrational point (AppliedForce::p_root), its moment m_F and Σ F·P computed exactly (loads.hpp), so no
  /// such line is left out and certify decides a box that meets it.
  bool complete = true;
  /// The criterion of the verdicts.
  Criterion criterion = Criterion::Kinematic;
};

/// The exact stability region of the scene.
/// \param[in] scene  contacts and loads in W.
/// \return  pieces with exact parameters, the modes with their inflection circles, and notes.
/// \throws  poise::InvalidArgument as stability_at.
/// \param[in] criterion  Kinematic (default) or Dynamic. Under Dynamic the realizability of motion starts is
///          decided exactly at every sampled CG, but its boundaries inside a band are not computed in closed
///          form (they are algebraic in the CG): the bands are sampled at more CGs, `complete` is false and a
///          note says so.
/// \note    exact; verdicts are those of stability_at at exact rational CGs.
StabilityRegion stability_region(const Scene& scene, Criterion criterion = Criterion::Kinematic);

/// Whether the CG lies in one of the pieces (exact, against rational and algebraic bounds alike).
bool contains(const StabilityRegion& region, const Point2& p_WG);

/// The verdict the map holds at the CG (exact, rational or algebraic map), nullopt where unresolved; equal
/// to stability_at's verdict wherever the map is resolved.
std::optional<Stability> map_verdict(const StabilityRegion& region, const Point2& p_WG);

}  // namespace poise::stability
