#pragma once
// Named physical constants and the tolerances of the floating-point modules (dyn, gait, sim, viz).
// Never used by geom/stability: certified answers take no tolerance.

namespace poise {

/// π (double), for the floating-point modules.
constexpr double kPi = 3.14159265358979323846;

/// Standard gravity [m/s²], the default of scene and walker files (exactly 981/100 in exact code).
constexpr double kGravity = 9.81;

}  // namespace poise
