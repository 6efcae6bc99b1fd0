#pragma once
// Shared output helpers of the CLI: exact values as strings with decimals beside them for people.

#include <string>

#include <nlohmann/json.hpp>

#include "poise/io/scene_reader.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/stability_region.hpp"

namespace poise::cli {

using geom::FT;

/// Exact rational as a JSON string ("-1/50").
nlohmann::json exact(const FT& x);
/// Its decimal as a JSON number (for people; never re-read as exact).
nlohmann::json decimal(const FT& x);
/// ["x", "y"] exact, and the decimals.
nlohmann::json exact_point(const geom::Point2& p);
nlohmann::json decimal_point(const geom::Point2& p);
nlohmann::json exact_vector(const geom::Vector2& v);
nlohmann::json decimal_vector(const geom::Vector2& v);

/// Reads a scene, turning InputError into BadInput (exit 2) and printing warnings to stderr.
io::SceneReadResult load_scene(const std::string& path);

/// Parses "x,y" (exact text per component) or throws BadInput naming the option.
geom::Point2 parse_point_option(const std::string& text, const std::string& option);

/// The CG to examine: --cg if given, else the scene's `cg`, else BadInput.
geom::Point2 query_cg(const io::SceneReadResult& scene, const std::string& cg_option, const std::string& file);

/// JSON of an equilibrium region (kind, load direction, bounds as exact lines, x bounds when vertical).
nlohmann::json region_json(const stability::EquilibriumRegion& region);
/// One-paragraph human description of the region.
std::string region_text(const stability::EquilibriumRegion& region);

/// JSON of an equilibrium verdict's witness, per contact.
nlohmann::json witness_json(const stability::Scene& scene, const stability::EquilibriumVerdict& v);

/// JSON of one motion mode: name, persisting contact ids, pole, inflection pole, inflection circle (exact
/// centre and squared radius, decimals beside), J_g.
nlohmann::json mode_json(const stability::Scene& scene, const stability::MotionMode& m);
/// Text lines for one motion mode (indented by two spaces).
std::string mode_text(const stability::Scene& scene, const stability::MotionMode& m);

/// The stability part of `check`: stability, reason, neutral, modes, margins (exact and decimal).
void add_verdict_json(nlohmann::json& j, const stability::Scene& scene, const stability::StabilityVerdict& v);
/// Text form of the same.
std::string verdict_text(const stability::Scene& scene, const stability::StabilityVerdict& v);

/// JSON of the stability region: pieces (kind, exact parameters, open/closed ends), modes, notes.
nlohmann::json stability_region_json(const stability::Scene& scene, const stability::StabilityRegion& r);
/// Text form of the same.
std::string stability_region_text(const stability::Scene& scene, const stability::StabilityRegion& r);

}  // namespace poise::cli
