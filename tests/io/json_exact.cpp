#include "poise/io/json_exact.hpp"

#include <string>

#include <catch2/catch.hpp>

#include "poise/core/input_error.hpp"
#include "poise/core/limits.hpp"

using poise::InputError;
using poise::geom::FT;
using poise::io::JsonChecker;
using poise::io::JsonValue;
using poise::io::parse_json_exact;
using Catch::Matchers::Contains;

namespace {
// 10^k by repeated multiplication: a route independent of the decimal parser
FT pow10(int k) {
  FT x(1);
  for (int i = 0; i < (k < 0 ? -k : k); ++i) {
    x = k < 0 ? x / FT(10) : x * FT(10);
  }
  return x;
}

std::string error_of(const std::string& text) {
  try {
    parse_json_exact(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError for " << text.substr(0, 80));
  return "";
}
}  // namespace

TEST_CASE("json_exact: numbers beyond the double range are the decimals they spell", "[io]") {
  const JsonValue v = parse_json_exact(R"([1e309, 0.5, -1E+400, 1e-400, 2, {"m": 12.5e399}, 1e308])", "t.json");
  REQUIRE(v.items.size() == 7);
  CHECK(v.items[0].text == "1e309");
  REQUIRE(v.items[0].number);
  CHECK(*v.items[0].number == pow10(309));
  CHECK(*v.items[1].number == FT(1) / FT(2));
  CHECK(v.items[2].text == "-1E+400");
  CHECK(*v.items[2].number == -pow10(400));
  CHECK(*v.items[3].number == pow10(-400));
  CHECK(*v.items[4].number == FT(2));
  CHECK(v.items[5].members[0].second.text == "12.5e399");
  CHECK(*v.items[5].members[0].second.number == FT(125) * pow10(398));
  CHECK(*v.items[6].number == pow10(308));
  // a 400-digit integer overflows a double too
  const std::string digits = "1" + std::string(400, '0');
  CHECK(*parse_json_exact("[" + digits + "]", "t.json").items[0].number == pow10(400));
}

TEST_CASE("json_exact: the overflow workaround leaves strings and error positions alone", "[io]") {
  const JsonValue v = parse_json_exact(R"(["1e400", "a\"1e400", 1e400])", "t.json");
  CHECK(v.items[0].kind == JsonValue::Kind::String);
  CHECK(v.items[0].text == "1e400");
  CHECK(v.items[1].text == "a\"1e400");
  CHECK(v.items[2].kind == JsonValue::Kind::Number);
  // the '}' is byte 8 whether or not the number before it overflows
  CHECK_THAT(error_of("[1e400, }"), Contains("line 1, column 9 (byte offset 8)"));
  CHECK_THAT(error_of("[1e3  , }"), Contains("line 1, column 9 (byte offset 8)"));
  // malformed literals stay syntax errors
  CHECK_THAT(error_of("[1e400e5]"), Contains("invalid JSON"));
  CHECK_THAT(error_of("[01e400]"), Contains("invalid JSON"));
}

TEST_CASE("json_exact: digit and exponent limits are errors at the number's path", "[io]") {
  using poise::limits::max_number_digits;
  const std::string ok = std::string(max_number_digits, '7'), too_many = std::string(max_number_digits + 1, '7');
  const JsonValue v = parse_json_exact("[" + ok + ", " + too_many + ", 1e400, 1e401, 1e-401, 0.5e401]", "t.json");
  CHECK(v.items[0].number.has_value());
  CHECK_FALSE(v.items[1].number.has_value());
  CHECK(v.items[2].number.has_value());
  CHECK_FALSE(v.items[3].number.has_value());
  CHECK_FALSE(v.items[4].number.has_value());
  CHECK(*v.items[5].number == FT(5) * pow10(400));  // the exponent counts after the point moves
  JsonChecker c("t.json");
  try {
    c.number(v.items[3], "cg[0]");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "t.json: cg[0]: expected a number of at most 1000 significant digits and a decimal exponent within +-400, "
          "found 1e401");
  }
  // rational strings: each side within the digit limit
  JsonValue s;
  s.kind = JsonValue::Kind::String;
  s.text = "1/" + too_many;
  CHECK_THROWS_WITH(c.number(s, "x"), Contains("at most 1000 significant digits"));
  s.text = ok + "/" + ok;
  CHECK(c.number(s, "x") == FT(1));
}

TEST_CASE("json_exact: nesting deeper than the limit is an error, never a stack overflow", "[io]") {
  const std::size_t d = poise::limits::max_json_depth;
  CHECK_NOTHROW(parse_json_exact(std::string(d, '[') + std::string(d, ']'), "t.json"));
  CHECK_THAT(error_of(std::string(d + 1, '[') + std::string(d + 1, ']')), Contains("nested at most 64 deep"));
  CHECK_THAT(error_of(std::string(100000, '[')), Contains("nested at most 64 deep"));
}
