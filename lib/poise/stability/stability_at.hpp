#pragma once
// API CONTRACT (written by the lead; implemented by the stability-core engineer in stability_at.cpp and
// stability_region.{hpp,cpp}): the second-order stability verdict of scene-format.md for one CG.
// Other engineers (certification, plotter, CLI) code against these declarations; extend compatibly only.

#include <optional>
#include <string>
#include <vector>

#include "poise/stability/equilibrium_region.hpp"

namespace poise::stability {

/// The verdicts of scene-format.md ("What tools must answer").
enum class Stability { Stable, Unstable, Critical, None };

/// "stable", "unstable", "critical", "none".
std::string to_string(Stability s);

/// One admissible motion mode that the verdict examined (a rolling contact, a four-bar, a pivot-and-lift, ...).
struct MotionMode {
  std::string name;                      ///< e.g. "roll on c1", "four-bar c1-c2", "pivot about c2 lifting c1"
  std::vector<std::size_t> persisting;   ///< indices of the contacts that persist in this mode
  std::optional<Point2> pole_W;          ///< velocity pole O in W [m]; nullopt when at infinity (translation)
  std::optional<Point2> inflection_pole_W;  ///< O + J, the inflection pole, in W [m], when the circle exists
  std::optional<geom::Circle2> inflection_circle_W;  ///< circle on diameter O(O+J), exact centre, squared radius
  std::optional<Point2> J_g_W;           ///< second intersection of the CG's load line with the circle [m]
};

/// Full verdict for one CG (all exact).
struct StabilityVerdict {
  Point2 p_WG;                  ///< the CG examined, in W [m]
  EquilibriumVerdict equilibrium;
  Stability stability = Stability::None;
  std::string reason;           ///< which admissible motion lowers the CG, or why no equilibrium / why critical
  std::vector<std::string> neutral;  ///< exact symmetries (e.g. "slide along c1-c2 (horizontal flat ground)")
  std::vector<MotionMode> modes;     ///< the motion modes used, with their inflection circles
  /// margins (statics.md §6.1), when defined: distance to the strip ends [m] (exact squared distance stored),
  /// s_lim − s [m] along the load line, smallest eigenvalue of the second-order form (may be irrational:
  /// given as a double for people, never used for the verdict)
  std::optional<FT> strip_margin_squared;
  std::optional<FT> s_lim_minus_s;
  std::optional<double> min_eigenvalue;
};

/// Second-order stability verdict at the CG p_WG [m, W] (scene.p_WG is ignored).
StabilityVerdict stability_at(const Scene& scene, const Point2& p_WG);

}  // namespace poise::stability
