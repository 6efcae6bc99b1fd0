#pragma once
// equilibrium_at with the CG-independent part of its witness kept between calls. On an algebraic region
// (irrational contact points or normals) the witness at a CG solves, for each set of allowed cone edges that
// the friction-saturation search visits, the force rows' two strip ends and maximal-support points; only
// their mix to the CG's moment depends on the CG. A caller asking many CGs of one region (the stability
// region's samples) keeps these here instead of solving them again per CG. The witness is the same.

#include <memory>

#include "poise/stability/equilibrium_region.hpp"

namespace poise::stability {

/// The CG-independent parts of equilibrium_at's witness on one region: the cone edges as field columns,
/// and per set of allowed edges the strip ends and maximal-support points; filled by the calls that use it.
/// Not for concurrent use: it holds lazy exact numbers (keep one per thread, like the sweep's scene copies).
class WitnessCache {
 public:
  WitnessCache();
  ~WitnessCache();
  WitnessCache(const WitnessCache&) = delete;
  WitnessCache& operator=(const WitnessCache&) = delete;

  struct Impl;  ///< opaque (equilibrium_region.cpp)
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// equilibrium_at(scene, region, p_WG, method), reusing and filling `cache` (used on algebraic regions only;
/// a rational region's witness has no costly CG-independent part).
/// \pre every call with one cache passes the same scene and region (a copy of them is fine)
/// \throws poise::InvalidArgument when the region's edges or required force differ from the cache's
EquilibriumVerdict equilibrium_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG,
                                  SupportMethod method, WitnessCache& cache);

}  // namespace poise::stability
