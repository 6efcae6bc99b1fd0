#pragma once
// Reader for scene files, version 1 (shared spec scene-format.md). Numbers are read from their JSON text into
// exact rationals (never through a double). Bad input throws InputError naming the file, the JSON path, what
// was expected and what was found. Decisions beyond the spec's wording are listed in lib/poise/io/README.md
// (conforming contacts are errors, unknown fields are warnings, limits on number size and nesting).

#include <stdexcept>
#include <string>
#include <vector>

#include "poise/core/input_error.hpp"
#include "poise/stability/scene.hpp"

namespace poise::io {

/// A parsed scene plus what the reader has to say about it.
struct SceneReadResult {
  stability::Scene scene;
  /// Non-fatal remarks, e.g. "FILE: contacts[0].colour: unknown field 'colour' (ignored)".
  std::vector<std::string> warnings;
  /// Facts the output must state, e.g. that a `normal_deg` became a rational unit vector within 1e-15 rad.
  std::vector<std::string> notes;
};

/// Reads and validates a scene file.
/// \throws InputError on any bad input (unreadable file, not JSON, wrong format tag, missing/mistyped field,
///         duplicate key or contact id, zero normal, both or neither of normal/normal_deg, negative friction,
///         non-positive radius/mass/gravity, interpenetrating or conforming curvatures (k_m − k_f ≤ 0 with
///         k = 1/rho along n, line on line included), corner on corner, a curve given twice (body and
///         kappa_m)). Unknown fields are never errors: each becomes a warning.
SceneReadResult read_scene_file(const std::string& path);

/// Same, from text; `source_name` stands for the file name in messages and is the default scene name.
SceneReadResult read_scene_string(const std::string& text, const std::string& source_name);

}  // namespace poise::io
