#pragma once
// Test-only reference implementations that the engine replaced (independent routes for comparison tests).
#include "poise/stability/dynamic_realizability.hpp"
#include "poise/stability/stability_at.hpp"

namespace poise::stability::reference {

/// Strip ends by generator-pair enumeration and recession-cone triples, O(k³) (the former engine).
EquilibriumRegion equilibrium_region(const Scene& scene);

/// Verdict by enumerating all 2^k persisting sets (the former engine), k ≤ 16.
StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG);

/// Every realizable start from rest by enumerating contact statuses (the former enumeration: kept sets of
/// rank ≤ 2, then 3 statuses per kept frictional contact, exponential), each decided by realize_start.
std::vector<DynamicStart> realizable_starts_by_status(const Scene& scene, const Point2& p_WG,
                                                      const InertiaModel& inertia);

}  // namespace poise::stability::reference
