#pragma once
// A small JSON document model whose numbers are exact rationals read from their text (never through a
// double), built from nlohmann-json's SAX events, with duplicate-key detection and JSON paths for messages.
// Internal to io/ (the scene reader and its tests); not a general JSON library.

#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "poise/geom/kernel.hpp"
#include "poise/io/diagnostics.hpp"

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

/// The exact rational a number text spells (a JSON number or "a/b"), or nullopt when it is not one or is beyond
/// limits::max_number_digits significant digits (per side of "a/b") or limits::max_decimal_exponent.
std::optional<geom::FT> exact_number(const std::string& text);

/// "a number of at most N significant digits and a decimal exponent within +-E", for messages.
std::string number_limits();

/// Parses JSON text into an exact document. Numbers of any magnitude are their text (1e400 included: never
/// through a double); arrays/objects nest at most limits::max_json_depth deep (never a stack overflow).
/// \param[in] text  the whole document (strict: one value, nothing after it but whitespace)
/// \param[in] file  the file name used in error messages
/// \throws InputError (path "" for a syntax error, with line/column/byte; the member's path for a duplicate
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

/// JSON path of element i of the array at `path`: "contacts" + 1 → "contacts[1]".
std::string json_path_index(const std::string& path, std::size_t i);

/// The checks that the scene reader and the stance reader share: typed access to an exact document that throws
/// InputError(file, path, expected, found) on bad input, and collects warnings and notes prefixed "FILE: PATH: ".
class JsonChecker : public Diagnostics {
 public:
  using Diagnostics::Diagnostics;

  /// every member of `obj` not in `known` becomes a warning "unknown field 'x' (ignored)"
  void warn_unknown(const JsonValue& obj, const std::string& path, std::initializer_list<const char*> known);

  /// member `key` of `obj`, or fail with found "missing"
  const JsonValue& require(const JsonValue& obj, const std::string& path, const std::string& key,
                           const std::string& expected) const;
  void require_object(const JsonValue& v, const std::string& path, const std::string& expected) const;
  /// an exact number: a JSON number, or a string "a/b" (or a decimal) giving a rational
  geom::FT number(const JsonValue& v, const std::string& path) const;
  geom::FT positive(const JsonValue& v, const std::string& path) const;
  /// member `key` as a number, if present
  std::optional<geom::FT> opt_number(const JsonValue& obj, const std::string& path, const char* key) const;
  /// [a, b] of two exact numbers; `shape` names the pair in messages, e.g. "[x, y]"
  std::pair<geom::FT, geom::FT> pair(const JsonValue& v, const std::string& path, const std::string& shape) const;
  geom::Point2 point(const JsonValue& v, const std::string& path) const;
};

}  // namespace poise::io
