#pragma once
// Writer for scene files, version 1 (shared spec scene-format.md): the inverse of read_scene_string.

#include <optional>
#include <string>

#include "poise/stability/scene.hpp"

namespace poise::io {

/// The scene as poise-scene/1 JSON text (2-space indented, trailing newline). Every number is written as
/// its exact rational in a string ("981/100", "-1/3", "0"), so reading the text back gives the same scene
/// field by field. A normal that came from `normal_deg` is written as its exact rational vector, so the
/// re-read contact has normal_from_deg = false (nothing is approximated any more). An algebraic contact point
/// (Contact::p_root) is written as its exact coordinates "a + b*sqrt(m)" (the reader gives back the same
/// p_root and the same rational p_WC near it), with its decimals under the contact's "derived" (ignored on
/// reading); centres of curvature are computed from the exact point.
/// \throws poise::InvalidArgument for a scene no reader could have produced (an arc with rho = 0).
std::string scene_to_json(const stability::Scene& scene);

/// Why the exact strings scene_to_json writes for contact c (point, normal, centres, radii, friction) would
/// not read back within the reader's limits (core/limits.hpp: coefficients of at most 1000 digits, 64 terms,
/// 4096 characters), naming the field ("point[0]: ..."); nullopt when they all do. The reader and the
/// builders refuse such a contact, so that every scene they make survives writer → reader.
std::optional<std::string> unwritable_contact(const stability::Contact& c);

}  // namespace poise::io
