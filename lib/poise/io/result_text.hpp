#pragma once
// Text of the stability results (what `poise check|region|certify` print without --json): decimals first,
// 12 significant digits; the exact rationals beside them only when asked (TextOptions::exact, the CLI's
// --exact), because a 10° slope gives 70-digit fractions that nobody reads.

#include <string>
#include <vector>

#include "poise/io/scene_reader.hpp"
#include "poise/stability/certify.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/stability_region.hpp"

namespace poise::io {

struct TextOptions {
  bool exact = false;  ///< print the exact rational after each decimal that it does not equal
};

/// "0.333333333333", or with exact "0.333333333333 (= 1/3)" (just "0.5" when the decimal is exact).
std::string number_text(const geom::FT& x, const TextOptions& o);
/// "(x, y)", or with exact "(x, y) = (p/q, r/s)" when some coordinate is not a short decimal.
std::string point_text(const geom::Point2& p, const TextOptions& o);
std::string vector_text(const geom::Vector2& v, const TextOptions& o);

/// The equilibrium region in words, bounds in x_G [m] (vertical load) or in L × G [N m].
std::string equilibrium_region_text(const stability::EquilibriumRegion& region, const TextOptions& o);

/// One motion mode (lines indented by two spaces): pole, inflection circle, J_g.
std::string motion_mode_text(const stability::Scene& scene, const stability::MotionMode& m, const TextOptions& o);

/// The stability part of a verdict: class, reason, neutral symmetries, margins, modes.
std::string stability_verdict_text(const stability::Scene& scene, const stability::StabilityVerdict& v,
                                   const TextOptions& o);

/// The stability region: its pieces with their ends, notes, the modes on its boundary lines.
std::string stability_region_text(const stability::Scene& scene, const stability::StabilityRegion& r,
                                  const TextOptions& o);

/// What `poise check` prints (ends with a newline).
std::string check_text(const SceneReadResult& read, const geom::Point2& p_WG,
                       const stability::EquilibriumRegion& region, const stability::StabilityVerdict& v,
                       const TextOptions& o);

/// What `poise region` prints for the scene read from `file`.
std::string region_text(const SceneReadResult& read, const std::string& file,
                        const stability::EquilibriumRegion& region, const stability::StabilityRegion& sr,
                        const TextOptions& o);

/// What `poise certify` prints.
std::string certificate_text(const std::vector<SceneReadResult>& reads, const std::vector<std::string>& files,
                             const stability::CgBox& box, const stability::Certificate& c, const TextOptions& o);

}  // namespace poise::io
