#pragma once
// A small JSON document model whose numbers are exact rationals read from their text (never through a
// double), built from nlohmann-json's SAX events, with duplicate-key detection and JSON paths for messages.
// Internal to io/ (the scene reader and its tests); not a general JSON library.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "poise/geom/kernel.hpp"

namespace poise::io {

/// One JSON value. Numbers keep their literal text and, when it is representable, its exact value.
struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  bool boolean = false;                 ///< Bool: the value
  std::optional<geom::FT> number;       ///< Number: the exact value of `text`; nullopt when out of range
  std::string text;                     ///< Number: its literal text; String: the (UTF-8) string
  std::vector<JsonValue> items;         ///< Array: the elements in order
  std::vector<std::pair<std::string, JsonValue>> members;  ///< Object: members in document order, unique keys

  /// Object member by key, or nullptr.
  const JsonValue* find(const std::string& key) const;
};

/// Largest nesting depth of arrays/objects accepted (deeper input is rejected, never a stack overflow).
constexpr std::size_t kMaxJsonDepth = 64;

/// Parses JSON text into an exact document.
/// \param[in] text  the whole document (strict: one value, nothing after it but whitespace)
/// \param[in] file  the file name used in error messages
/// \throws SceneError (path "" for a syntax error, with line/column/byte; the member's path for a duplicate
///         key or too deep nesting).
JsonValue parse_json_exact(const std::string& text, const std::string& file);

/// What a value is, for "found ..." in messages: the number's text, the quoted string, "true", "null",
/// "an array", "an object".
std::string describe_json(const JsonValue& v);

/// JSON path of member `key` of the value at `path`: "contacts[0]" + "point" → "contacts[0].point"; a key that
/// is not an identifier is written quoted, e.g. contacts[0]["my key"].
std::string json_path_member(const std::string& path, const std::string& key);

/// A string quoted as a JSON string literal (escapes applied), cut to about 80 characters.
std::string quote_json(const std::string& s);

}  // namespace poise::io
