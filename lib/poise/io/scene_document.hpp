#pragma once
// Internal to io/: the two halves of reading one scene, both working on the one parsed document (the text is
// parsed once; nothing is re-serialised). read_scene_string and read_scene_with_builders_string are the
// public entry points.

#include <string>

#include "poise/io/json_exact.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/io/stance_builder.hpp"

namespace poise::io {

/// The core fields of scene-format.md (format, name, mass, gravity, contacts, applied, cg) of `root`.
/// `terrain` and `feet` are known fields here (read by build_scene_document); with either present, `contacts`
/// may be missing (the builder derives them).
SceneReadResult read_scene_document(const JsonValue& root, const std::string& source_name);

/// The whole scene of `root`: the core fields, then the contacts derived from terrain + feet and the drawing
/// geometry (empty without builders).
BuiltScene build_scene_document(const JsonValue& root, const std::string& source_name);

}  // namespace poise::io
