#include "poise/stability/analysis.hpp"

namespace poise::stability {

Stability SceneAnalysis::classify(const Point2& p_WG) const {
  if (std::optional<Stability> c = stability.classify(p_WG)) {
    return *c;
  }
  return verdict(p_WG).stability;
}


StabilityVerdict SceneAnalysis::verdict(const Point2& p_WG) const {
  return stability_at(scene, region.equilibrium, p_WG);
}


SceneAnalysis analyse(const Scene& scene) {
  StabilityRegion region = stability_region(scene);
  EquilibriumClassifier eq(region.equilibrium);
  StabilityClassifier st(region);
  return SceneAnalysis{scene, std::move(region), std::move(eq), std::move(st)};
}

}  // namespace poise::stability
