#pragma once
// Certification of a design's CG uncertainty: decides exactly whether every CG in a closed box is `stable`
// (scene-format.md), from the exact stability region of the scene.
// Frame W, SI units, exact rationals; no sampling.
//
// Method: the stability region (stability_region.hpp) is a union of open bands s_lo < s(G) < s_hi and of
// pieces of lines s(G) = s, where s(G) = L × G. Over the box, s ranges over [s_min, s_max] (attained at
// corners). The part of [s_min, s_max] not covered by the open bands is a finite union of closed intervals;
// an interval of positive length holds a non-stable CG of the box (any s in it that no line piece has);
// an isolated value s leaves the box's chord on the line s(G) = s, which must then lie in that line's
// pieces (open/closed ends respected). A counterexample is therefore a box corner, a point where the box
// leaves the region, or a point in a gap; each is verified with stability_at and returned with its verdict.
// An isolated value s that is irrational (a band line decided in the translated scene, stability_region.hpp)
// holds no rational CG: the chord is covered by that line's pieces exactly, and a point it leaves uncovered is
// an algebraic CG, whose exact verdict (stability_at_root) the explanation gives without a counterexample.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "poise/stability/stability_at.hpp"
#include "poise/stability/classifiers.hpp"
#include "poise/stability/stability_region.hpp"

namespace poise::stability {

/// Closed axis-aligned box of CG positions [x_min, x_max] × [y_min, y_max] in W [m] (exact). Degenerate
/// boxes (a segment, a point) are allowed.
struct CgBox {
  FT x_min, y_min, x_max, y_max;
  /// True when the point lies in the closed box.
  bool contains(const Point2& p_WG) const {
    return x_min <= p_WG.x() && p_WG.x() <= x_max && y_min <= p_WG.y() && p_WG.y() <= y_max;
  }
};

/// The answer of certify().
struct Certificate {
  /// Every CG of the box is `stable` (in every scene of the list).
  bool certified = false;
  /// List form: index of the first scene that fails (0 for a single scene or when certified).
  std::size_t scene_index = 0;
  /// When not certified: the verdict (stability_at) at an exact counterexample CG inside the box; its p_WG
  /// is the counterexample, its reason names the lowering motion or why there is no equilibrium. Absent only
  /// when the stability region could not be resolved exactly (see explanation).
  std::optional<StabilityVerdict> counterexample;
  /// How the answer was reached (the region pieces covering the box, or where the box leaves the region).
  std::string explanation;
};

/// Decides exactly whether every CG in the closed box is stable.
/// \param[in] scene  contacts and loads in W.
/// \param[in] box    the CG uncertainty [m, W]; \pre x_min ≤ x_max and y_min ≤ y_max.
/// \return  certified, or not with an exact counterexample CG in the box and its verdict.
/// \throws  poise::InvalidArgument for an ill-formed box or scene (as stability_at);
///          poise::InternalError if the region and stability_at disagree at the counterexample.
Certificate certify(const Scene& scene, const CgBox& box);

/// Same under the chosen criterion. Dynamic: the box is the window of the dynamic region's quadtree
/// (dynamic_region.hpp, depth dynamic_certify_depth): certified iff every leaf is a certified stable box;
/// a counterexample is a corner, the centre or the centre of a certified not-stable box; undecided leaves
/// leave it uncertified without one.
Certificate certify(const Scene& scene, const CgBox& box, Criterion criterion);

/// Quadtree depth of the dynamic certification.
inline constexpr int dynamic_certify_depth = 5;

/// Same, with the stability region already computed (stability_region(scene) of the same scene).
Certificate certify(const Scene& scene, const StabilityRegion& region, const CgBox& box);

/// Over a list of scenes (terrain variants): certified iff certified in every scene; otherwise the first
/// failing scene's index and counterexample.
/// \pre scenes is nonempty.
Certificate certify(const std::vector<Scene>& scenes, const CgBox& box,
                    Criterion criterion = Criterion::Kinematic);

/// Same, with the stability region of scene i given by region_of(i) (called at most once per scene, in
/// order, until a scene fails; e.g. from a cache of analyses).
Certificate certify(const std::vector<Scene>& scenes, const CgBox& box,
                    const std::function<StabilityRegion(std::size_t)>& region_of);

}  // namespace poise::stability
