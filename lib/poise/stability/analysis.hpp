#pragma once
// One analysis per scene, then queries: the equilibrium region, the stability region (with the verdict
// everywhere and the motion modes that bound it) and their filtered classifiers, computed once. `sweep`,
// `plot`, `certify` and the Catch2 matchers classify CGs against it instead of re-running stability_at.
// Frame W, SI units, exact.

#include "poise/stability/classifiers.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/stability_region.hpp"

namespace poise::stability {

/// The analysis of one scene.
struct SceneAnalysis {
  Scene scene;
  StabilityRegion region;              ///< region.equilibrium is the equilibrium region
  EquilibriumClassifier equilibrium;   ///< filtered equilibrium verdicts
  StabilityClassifier stability;       ///< filtered stability membership and verdict classes

  /// The verdict class at a CG [m, W] (exact): the verdict map, or stability_at where it is unresolved.
  Stability classify(const Point2& p_WG) const;
  /// The full verdict (modes, margins, reasons) at a CG: stability_at with the region computed once.
  StabilityVerdict verdict(const Point2& p_WG) const;
};

/// Analyses the scene: equilibrium region, stability region, classifiers.
/// \throws poise::InvalidArgument as stability_at (checked before any heavy work).
SceneAnalysis analyse(const Scene& scene);

}  // namespace poise::stability
