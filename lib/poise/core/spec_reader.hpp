#pragma once
// The checks shared by the readers of floating-point specs (walker specs in gait, push specs in sim): typed
// access to an nlohmann-json document that throws InputError(file, path, expected, found) on bad input and
// collects warnings "FILE: PATH: ...". Scenes are exact and use io/json_exact instead (numbers from their
// text); these specs drive dynamics and simulation, where doubles are the model.

#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "poise/core/input_error.hpp"

namespace poise {

/// JSON path of member `key` of the value at `path`: "" + "push" → "push", "push" + "force" → "push.force".
std::string spec_member(const std::string& path, const std::string& key);

/// JSON path of element i of the array at `path`: "push.force" + 1 → "push.force[1]".
std::string spec_index(const std::string& path, std::size_t i);

/// What a value is, for "found ...": `string "abc"` (cut after 60 characters), `number 3.5`, `boolean true`,
/// or the type name ("array", "object", "null").
std::string describe_spec_value(const nlohmann::json& v);

/// A double as the messages print it (shortest of the default stream format: 0.002, 1e+06).
std::string spec_number_text(double x);

/// The file name without its directory and extension ("specs/walk.json" → "walk"): a spec's default name.
std::string spec_file_stem(const std::string& path);

/// Typed, checked access to one spec document; `warnings` (owned by the caller) receives the warnings.
class SpecReader {
 public:
  SpecReader(std::string file, std::vector<std::string>* warnings) : file_(std::move(file)), warnings_(warnings) {}

  const std::string& file() const { return file_; }

  /// Parses the whole text, which must be one JSON object; arrays/objects nest at most limits::max_json_depth
  /// deep (checked while parsing, so deeper input never reaches the recursion of the document's destructor).
  /// \throws InputError (path "") on a syntax error, too deep nesting or a document that is not an object.
  nlohmann::json parse(const std::string& text) const;

  /// The member "format" of `doc` must be the string `tag` (e.g. "poise-walker/1").
  void require_format(const nlohmann::json& doc, const std::string& tag) const;

  [[noreturn]] void fail(const std::string& path, const std::string& expected, const std::string& found) const;
  /// adds "FILE: PATH: what" to the warnings
  void warn(const std::string& path, const std::string& what) const;
  /// every member of `obj` not in `known` becomes the warning "FILE: PATH.key: unknown field (ignored)"
  void warn_unknown(const nlohmann::json& obj, const std::string& path, std::initializer_list<const char*> known) const;

  /// Member `key` of `parent` (at `path`), which must be an object; a missing member fails when `required`,
  /// else it is an empty object.
  const nlohmann::json& object(const nlohmann::json& parent, const std::string& key, const std::string& path,
                               bool required) const;

  /// A finite number; expected "a number" (+ `what`, e.g. " in [0, 1]") in messages.
  double number(const nlohmann::json& v, const std::string& path, const std::string& what = "") const;
  /// A finite number in [lo, hi] (in (lo, hi] when `open_lo`).
  double number_in(const nlohmann::json& v, const std::string& path, double lo, double hi, bool open_lo = false) const;
  /// Member `key` as number_in, or `def` when absent.
  double number_in(const nlohmann::json& obj, const std::string& key, const std::string& path, double def, double lo,
                   double hi, bool open_lo = false) const;

  /// A string; with max_chars > 0 of 1..max_chars characters.
  std::string string(const nlohmann::json& v, const std::string& path, std::size_t max_chars = 0) const;
  /// Member `key` as a string, required.
  std::string string(const nlohmann::json& obj, const std::string& key, const std::string& path,
                     std::size_t max_chars = 0) const;

  /// Member `key` as true/false, or `def` when absent.
  bool boolean(const nlohmann::json& obj, const std::string& key, const std::string& path, bool def) const;

 private:
  std::string file_;
  std::vector<std::string>* warnings_;
};

}  // namespace poise
