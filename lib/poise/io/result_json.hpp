#pragma once
// JSON of the stability results (the schema `poise check|region|certify --json` prints): exact rationals as
// strings ("-1/50") with their decimals beside them as numbers under "<key>_decimal" (for people; never
// re-read as exact). A library user gets the CLI's JSON from the same results:
//
//   auto region = stability::equilibrium_region(read.scene);
//   auto verdict = stability::stability_at(read.scene, region, p_WG);
//   std::cout << io::check_json(read, "scene.json", p_WG, region, verdict).dump(2);

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "poise/io/scene_reader.hpp"
#include "poise/stability/certify.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/stability_region.hpp"

namespace poise::io {

/// Exact rational as a JSON string ("-1/50"); its decimal as a JSON number.
nlohmann::json exact_json(const geom::FT& x);
nlohmann::json decimal_json(const geom::FT& x);
/// ["x", "y"] exact and [x, y] decimal.
nlohmann::json exact_json(const geom::Point2& p);
nlohmann::json decimal_json(const geom::Point2& p);
nlohmann::json exact_json(const geom::Vector2& v);
nlohmann::json decimal_json(const geom::Vector2& v);

/// Equilibrium region: kind, load direction, bounds s_lo/s_hi, x bounds when vertical, bounding lines.
nlohmann::json equilibrium_region_json(const stability::EquilibriumRegion& region);

/// The equilibrium witness per contact: id, active, force (exact and decimal), nu.
nlohmann::json witness_json(const stability::Scene& scene, const stability::EquilibriumVerdict& v);

/// One motion mode: name, persisting contact ids, pole, inflection pole, inflection circle, J_g.
nlohmann::json motion_mode_json(const stability::Scene& scene, const stability::MotionMode& m);

/// The stability part of a verdict: stability, reason, neutral, modes, deciding_mode, margins.
nlohmann::json stability_verdict_json(const stability::Scene& scene, const stability::StabilityVerdict& v);

/// The stability region: pieces (kind, exact parameters, open/closed ends), empty, complete, notes, modes.
nlohmann::json stability_region_json(const stability::Scene& scene, const stability::StabilityRegion& r);

/// What `poise check --json` prints for the scene read from `file` at the CG p_WG.
nlohmann::json check_json(const SceneReadResult& read, const std::string& file, const geom::Point2& p_WG,
                          const stability::EquilibriumRegion& region, const stability::StabilityVerdict& v);

/// What `poise region --json` prints.
nlohmann::json region_json(const SceneReadResult& read, const std::string& file,
                           const stability::EquilibriumRegion& region, const stability::StabilityRegion& sr);

/// What `poise certify --json` prints for the scenes read from `files` (same order) and the box, certified
/// under `criterion`.
nlohmann::json certificate_json(const std::vector<SceneReadResult>& reads, const std::vector<std::string>& files,
                                const stability::CgBox& box, const stability::Certificate& c,
                                stability::Criterion criterion = stability::Criterion::Kinematic);

}  // namespace poise::io
