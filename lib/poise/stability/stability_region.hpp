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

#include <optional>
#include <string>
#include <vector>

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
};

/// "band", "line", "half-line", "segment", "point"; with the band's own name "strip"/"half-plane"/"plane".
std::string to_string(StabilityPiece::Kind k);
/// The name of a piece for people: "strip interior", "half-plane interior", "plane", "half-line", ...
std::string describe_kind(const StabilityPiece& p);

/// The verdict everywhere in the plane as the region computation found it: open bands between consecutive
/// lines s(G) = s, and on each line the elements between its roots (along up = −L).
struct VerdictMap {
  struct Line {
    FT s;                            ///< the line s(G) = s [N m]
    std::vector<FT> roots;           ///< ascending τ of the points G = point_on_bound(s) + τ up splitting it
    std::vector<Stability> elements;  ///< 2 roots.size() + 1 verdicts: (−∞, r_0), r_0, (r_0, r_1), ..., (r_last, ∞)
  };
  bool resolved = false;                       ///< false: no map (no equilibrium, or L = 0)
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
  /// True unless a note says a part could not be resolved exactly.
  bool complete = true;
};

/// The exact stability region of the scene.
/// \param[in] scene  contacts and loads in W.
/// \return  pieces with exact parameters, the modes with their inflection circles, and notes.
/// \throws  poise::InvalidArgument as stability_at.
/// \note    exact; verdicts are those of stability_at at exact rational CGs.
StabilityRegion stability_region(const Scene& scene);

/// Whether the CG lies in one of the pieces (exact).
bool contains(const StabilityRegion& region, const Point2& p_WG);

}  // namespace poise::stability
