// The shared checks of the spec readers: every message is "FILE: PATH: expected E, found F" with the paths
// and wordings the walker and push readers document (gait/README.md, sim/README.md).
#include <functional>
#include <limits>

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "poise/core/limits.hpp"
#include "poise/core/spec_reader.hpp"

using poise::InputError;
using poise::SpecReader;

namespace {
InputError failure(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError thrown");
  return InputError("", "", "", "");
}
}  // namespace

TEST_CASE("spec_reader: paths, descriptions, stems", "[core]") {
  CHECK(poise::spec_member("", "push") == "push");
  CHECK(poise::spec_member("push", "force") == "push.force");
  CHECK(poise::spec_index("push.force", 2) == "push.force[2]");
  CHECK(poise::describe_spec_value(nlohmann::json("ab")) == "string \"ab\"");
  CHECK(poise::describe_spec_value(nlohmann::json(std::string(70, 'x'))) == "string \"" + std::string(60, 'x') + "...\"");
  CHECK(poise::describe_spec_value(nlohmann::json(2.5)) == "number 2.5");
  CHECK(poise::describe_spec_value(nlohmann::json(true)) == "boolean true");
  CHECK(poise::describe_spec_value(nlohmann::json::array()) == "array");
  CHECK(poise::spec_number_text(1e6) == "1e+06");
  CHECK(poise::spec_file_stem("specs/walk.v2.json") == "walk.v2");
  CHECK(poise::spec_file_stem("walk") == "walk");
}

TEST_CASE("spec_reader: parse, format, unknown fields", "[core]") {
  std::vector<std::string> warnings;
  const SpecReader r("s.json", &warnings);
  const InputError syntax = failure([&] { r.parse("{\"a\": }"); });
  CHECK(syntax.file() == "s.json");
  CHECK(syntax.json_path().empty());
  CHECK(syntax.expected() == "valid JSON");
  CHECK(syntax.found().rfind("a syntax error (parse error", 0) == 0);  // the library's tag is cut
  CHECK(failure([&] { r.parse("[1]"); }).expected() == "a JSON object");
  const std::string deep = "{\"a\": " + std::string(poise::limits::max_json_depth + 1, '[') +
                           std::string(poise::limits::max_json_depth + 1, ']') + "}";
  CHECK(failure([&] { r.parse(deep); }).found() == "deeper nesting");

  const nlohmann::json doc = r.parse(R"({"format": "x/1", "colour": 1, "push": {"force": [1, 2], "at": 3}})");
  r.require_format(doc, "x/1");
  const InputError wrong = failure([&] { r.require_format(doc, "x/2"); });
  CHECK(wrong.json_path() == "format");
  CHECK(wrong.expected() == "\"x/2\"");
  CHECK(wrong.found() == "string \"x/1\"");
  CHECK(failure([&] { r.require_format(nlohmann::json::object(), "x/1"); }).found() == "nothing (missing field)");

  r.warn_unknown(doc, "", {"format", "push"});
  r.warn_unknown(doc.at("push"), "push", {"force"});
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0] == "s.json: colour: unknown field (ignored)");
  CHECK(warnings[1] == "s.json: push.at: unknown field (ignored)");
}

TEST_CASE("spec_reader: objects, numbers, strings, booleans", "[core]") {
  std::vector<std::string> warnings;
  const SpecReader r("s.json", &warnings);
  const nlohmann::json doc = nlohmann::json::parse(
      R"({"o": {"x": 0.5, "s": "", "b": 1, "t": true}, "n": 3})");
  CHECK(r.object(doc, "missing", "", false).empty());
  CHECK(failure([&] { r.object(doc, "missing", "", true); }).found() == "nothing (missing field)");
  CHECK(failure([&] { r.object(doc, "n", "", true); }).found() == "number 3");
  const nlohmann::json& o = r.object(doc, "o", "", true);

  CHECK(r.number(o.at("x"), "o.x") == 0.5);
  CHECK(r.number_in(o, "x", "o", 7.0, 0.0, 1.0) == 0.5);
  CHECK(r.number_in(o, "absent", "o", 7.0, 0.0, 1.0) == 7.0);  // the default is not range-checked
  const InputError range = failure([&] { r.number_in(o, "x", "o", 0.0, 0.0, 0.25, true); });
  CHECK(range.json_path() == "o.x");
  CHECK(range.expected() == "a number in (0, 0.25]");
  CHECK(range.found() == "0.5");
  CHECK(failure([&] { r.number_in(o.at("x"), "o.x", 0.5, 1.0, true); }).expected() == "a number in (0.5, 1]");
  CHECK(failure([&] { r.number(o.at("s"), "o.s"); }).found() == "string \"\"");
  // parsed text never holds an infinity (1e400 is a parse error); a document built in code may
  const nlohmann::json inf = std::numeric_limits<double>::infinity();
  CHECK(failure([&] { r.number_in(inf, "o.big", 0.0, 1.0); }).expected() == "a finite number in [0, 1]");
  CHECK(failure([&] { r.parse("{\"a\": 1e400}"); }).expected() == "valid JSON");

  CHECK(r.string(o, "s", "o").empty());
  const InputError empty = failure([&] { r.string(o, "s", "o", 10); });
  CHECK(empty.expected() == "a string of 1..10 characters");
  CHECK(empty.found() == "0 characters");
  CHECK(failure([&] { r.string(o, "x", "o"); }).found() == "number 0.5");
  CHECK(failure([&] { r.string(o, "absent", "o"); }).json_path() == "o.absent");

  CHECK(r.boolean(o, "t", "o", false));
  CHECK(!r.boolean(o, "absent", "o", false));
  CHECK(failure([&] { r.boolean(o, "b", "o", false); }).expected() == "true or false");
  CHECK(warnings.empty());
}
