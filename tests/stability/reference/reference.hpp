#pragma once
// Test-only reference implementations that the engine replaced (independent routes for comparison tests).
#include "poise/stability/stability_at.hpp"

namespace poise::stability::reference {

/// Strip ends by generator-pair enumeration and recession-cone triples, O(k³) (the former engine).
EquilibriumRegion equilibrium_region(const Scene& scene);

/// Verdict by enumerating all 2^k persisting sets (the former engine), k ≤ 16.
StabilityVerdict stability_at(const Scene& scene, const EquilibriumRegion& region, const Point2& p_WG);

}  // namespace poise::stability::reference
