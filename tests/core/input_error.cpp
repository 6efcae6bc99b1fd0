#include "poise/core/input_error.hpp"

#include <catch2/catch.hpp>

using poise::InputError;

TEST_CASE("InputError: file first, then path, expected and found", "[core]") {
  const InputError e("scene.json", "contacts[1].friction", "a number >= 0", "-0.2");
  CHECK(std::string(e.what()) == "scene.json: contacts[1].friction: expected a number >= 0, found -0.2");
  CHECK(e.file() == "scene.json");
  CHECK(e.json_path() == "contacts[1].friction");
  CHECK(e.expected() == "a number >= 0");
  CHECK(e.found() == "-0.2");
  // the whole document: no path part
  CHECK(std::string(InputError("m.urdf", "", "a valid URDF", "x").what()) == "m.urdf: expected a valid URDF, found x");
}

TEST_CASE("without_library_tag drops a parser's internal exception tag", "[core]") {
  CHECK(poise::without_library_tag("[json.exception.parse_error.101] parse error at line 1") ==
        "parse error at line 1");
  CHECK(poise::without_library_tag("plain text") == "plain text");
}
