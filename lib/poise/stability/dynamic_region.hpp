#pragma once
// The stability region under the dynamic criterion, exactly, as certified boxes of CG positions.
// Frame W, SI units, exact rationals.
//
// The dynamic verdict at G is `unstable` when a start from rest is realizable there (dynamic_realizability),
// and otherwise the verdict D of the remaining tests (equilibrium, first-order motions that cannot start,
// the second order of first-order neutral ones), which depends on the CG only through s(G) = L × G and is
// uniform in the open bands between the lines of the kinematic region's map (stability_region.hpp: the same
// band argument as the kinematic region). Realizability depends on G through products of G with the unknowns
// (moments about G, a_C = a_G + α k×(C − G)), so its boundaries are algebraic curves. They are resolved by
// subdividing a window into boxes (a quadtree): the candidate starts do not depend on the CG
// (candidate_starts), and each is certified over a whole box by one exact LP (start_on_box: a dual
// certificate independent of G, or a bilinear primal witness, both checked by Bernstein coefficients on the
// box). A box is
//   stable      when it lies in one open band of the equilibrium strip, no start is realizable in it, and D
//               of that band is `stable`;
//   not stable  when it lies outside the equilibrium strip (verdict none), or in a band whose D is not
//               `stable` with no start realizable, or some start is realizable at every CG of it (unstable);
//   undecided   when neither holds at the depth limit: together these boxes form the undecided band, each
//               of side at most window / 2^depth (the region's boundaries, the band lines, the algebraic
//               boundaries of the realizable starts).
// Boxes and CGs are rational; on a scene with irrational curvature terms or contact points the band lines
// and strip ends are exact algebraic numbers (a box meeting one is split) and the certificates' LPs are
// over the scene's field (start_on_box). No rounding enters a certificate. The method is sound, not complete (a certificate may fail
// to exist on a box that straddles nothing).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "poise/stability/dynamic_realizability.hpp"
#include "poise/stability/stability_region.hpp"

namespace poise::stability {

/// Largest quadtree depth accepted (at most (4^(depth+1) − 1)/3 boxes).
inline constexpr int max_dynamic_region_depth = 10;

/// A certified box and its verdict (Stable, or the verdict that holds at every CG of it: Unstable, None,
/// Critical).
struct DynamicBox {
  CgRect box;
  Stability verdict = Stability::Stable;
  std::string reason;  ///< how it was certified
};

/// The dynamic stability region over a window.
struct DynamicRegion {
  CgRect window;                       ///< the window subdivided [m]
  int depth = 0;                       ///< the quadtree depth limit
  std::vector<DynamicBox> stable;      ///< certified stable boxes
  std::vector<DynamicBox> not_stable;  ///< certified boxes where no CG is stable
  std::vector<CgRect> undecided;       ///< the undecided band's boxes
  FT band_width = FT(0);               ///< the largest side of an undecided box [m] (0 when none)
  std::size_t boxes_examined = 0;
  std::string inertia_basis;           ///< "every positive mass and rotational inertia" or the scene's I_G
};

/// The default window: the contacts' bounding box enlarged by its size (at least 1 m) on every side.
CgRect default_dynamic_window(const Scene& scene);

/// The dynamic region over the window by a quadtree of at most `depth` levels.
/// \param[in] region  stability_region(scene, Criterion::Dynamic) of the same scene (its equilibrium strip and
///                    band lines).
/// \param[in] progress  called after each box with (boxes examined, bound on the boxes); may be empty.
/// \throws poise::InvalidArgument for depth outside 0 … max_dynamic_region_depth, lo > hi in the window, or more
///         than max_dynamic_contacts contacts (before any work).
DynamicRegion dynamic_region(const Scene& scene, const StabilityRegion& region, const CgRect& window, int depth,
                             const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Whether the certified boxes of the region contain the CG (stable boxes only; exact, closed boxes).
bool contains(const DynamicRegion& region, const Point2& p_WG);

}  // namespace poise::stability
