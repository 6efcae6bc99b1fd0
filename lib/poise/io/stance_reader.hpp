#pragma once
// Internal to io/: the scene fields `terrain` and `feet` of an exact JSON document read into the structs of the
// stance builder (stance_builder.hpp), which build_stance then places; the JSON route and the C++ API share that
// one builder.

#include <vector>

#include "poise/io/json_exact.hpp"
#include "poise/io/stance_builder.hpp"

namespace poise::io {

/// `terrain`: one piece or an array of pieces (paths "terrain" or "terrain[i]"). Degrees become rational unit
/// vectors, with a note. \throws InputError on a field of the wrong kind; the builder checks the geometry.
TerrainSpec read_terrain_spec(JsonChecker& j, const JsonValue& terrain);

/// `feet`: a nonempty array of feet (paths "feet[i]"). \throws InputError.
std::vector<FootSpec> read_feet_spec(JsonChecker& j, const JsonValue& feet);

}  // namespace poise::io
