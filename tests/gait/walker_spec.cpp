// The walker spec reader: every bundled example parses; bad input names file, JSON path, expected, found.
#include "poise/gait/walker_spec.hpp"

#include "poise/core/constants.hpp"

#include <cmath>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

using namespace poise::gait;
using poise::InputError;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {
using poise::kPi;

InputError error_of(const std::string& text) {
  try {
    read_walker_spec_string(text, "t.json");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for: " << text);
  return InputError("", "", "", "");
}
}  // namespace


TEST_CASE("read_walker_spec_file: every bundled example parses without warnings", "[gait]") {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(POISE_SOURCE_DIR) + "/examples/walkers")) {
    if (e.path().extension() != ".json") {
      continue;
    }
    INFO(e.path());
    const WalkerSpec s = read_walker_spec_file(e.path().string());
    CHECK(s.warnings.empty());
    CHECK(s.steps > 0);
    ++n;
  }
  CHECK(n >= 8);
}


TEST_CASE("read_walker_spec_string: fields, units and presets", "[gait]") {
  const WalkerSpec s = read_walker_spec_string(
      R"({"format": "poise-walker/1", "model": "kneed", "params": "table-4.1-curved",
          "ground": {"type": "incline", "slope_deg": 2, "descending": false},
          "gains": {"kp": 5, "kd": 0.28}, "initial": {"theta_deg": [170, 10, 10], "theta_dot": [1, 0, 0]},
          "steps": 4})",
      "dir/name.json");
  CHECK(s.name == "name");
  CHECK(s.params_preset == "table-4.1-curved");
  CHECK(s.walker.kneed.params.m1 == 2.2);
  CHECK(s.walker.ground.type == GroundType::Incline);
  CHECK_THAT(s.walker.ground.slope, WithinAbs(2 * kPi / 180, 1e-15));
  CHECK_FALSE(s.walker.ground.descending);
  CHECK(s.walker.gains.kd == 0.28);
  REQUIRE(s.initial);
  CHECK_THAT(s.initial->theta(0), WithinAbs(170 * kPi / 180, 1e-15));
  CHECK(s.steps == 4);

  CHECK_THROWS_AS(read_walker_spec_string(R"({"format": "poise-walker/1", "model": "hexapod"})", "x"), InputError);
}


TEST_CASE("read_walker_spec_string: errors name the path, the expectation and the finding", "[gait]") {
  InputError e = error_of(R"({"model": "kneed"})");
  CHECK(e.file() == "t.json");
  CHECK(e.json_path() == "format");

  e = error_of(R"({"format": "poise-walker/1", "model": "kneed", "gains": {"kp": "six", "kd": 0}})");
  CHECK(e.json_path() == "gains.kp");
  CHECK(e.expected() == "a number");
  CHECK_THAT(e.found(), Contains("six"));
  CHECK_THAT(std::string(e.what()), Contains("t.json: gains.kp: expected a number, found string \"six\""));

  e = error_of(R"({"format": "poise-walker/1", "model": "kneed", "gains": {"kp": 1, "kd": 0},
                   "ground": {"type": "circle", "radius": 8, "side": "saddle"}})");
  CHECK(e.json_path() == "ground.side");

  e = error_of(R"({"format": "poise-walker/1", "model": "kneed", "gains": {"kp": 1, "kd": 0},
                   "initial": {"theta": [1, 2], "theta_dot": [0, 0, 0]}})");
  CHECK(e.json_path() == "initial.theta");
  CHECK(e.expected() == "an array of 3 numbers");

  e = error_of(R"({"format": "poise-walker/1", "model": "kneed", "params": {"m1": -4}, "gains": {"kp": 1, "kd": 0}})");
  CHECK(e.json_path() == "params.m1");

  e = error_of(R"({"format": "poise-walker/1", "model": "kneed"})");
  CHECK(e.json_path() == "gains");

  e = error_of(R"({"format": "poise-walker/1", "model": "kneed", "gains": {"kp": 1, "kd": 0}, "steps": 2.5})");
  CHECK(e.json_path() == "steps");

  e = error_of("{ not json");
  CHECK(e.json_path().empty());
  CHECK(e.expected() == "valid JSON");

  CHECK_THROWS_AS(read_walker_spec_file("/nonexistent/walker.json"), InputError);
}


TEST_CASE("read_walker_spec_string: unknown fields are warnings", "[gait]") {
  const WalkerSpec s = read_walker_spec_string(
      R"({"format": "poise-walker/1", "model": "compass", "params": {"m": 5, "colour": "red"}, "speed": 1})",
      "t.json");
  REQUIRE(s.warnings.size() == 2);
  CHECK_THAT(s.warnings[0] + s.warnings[1], Contains("params.colour: unknown field"));
  CHECK_THAT(s.warnings[0] + s.warnings[1], Contains("speed: unknown field"));
}

TEST_CASE("read_walker_spec: integrator options and work within the documented limits", "[gait]") {
  const std::string head = R"({"format": "poise-walker/1", "model": "kneed", "gains": {"kp": 6, "kd": 0}, )";
  auto opts = [&](const std::string& o) { return head + R"("options": )" + o + "}"; };
  InputError e = error_of(opts(R"({"max_dt": 1e-12})"));
  CHECK(e.json_path() == "options.max_dt");
  CHECK(std::string(e.what()) == "t.json: options.max_dt: expected a number >= 1e-06 s (limit), found 1e-12");
  for (const char* key : {"abs_tol", "rel_tol", "event_tol"}) {
    INFO(key);
    e = error_of(opts(std::string(R"({")") + key + R"(": 1e-300})"));
    CHECK(e.json_path() == std::string("options.") + key);
    CHECK_THAT(e.expected(), Contains("1e-14"));
  }
  CHECK(error_of(opts(R"({"t_max": 1e6})")).json_path() == "options.t_max");
  // t_max / max_dt beyond the integrator-step limit
  CHECK(error_of(opts(R"({"t_max": 100, "max_dt": 1e-6})")).json_path() == "options.max_dt");
  CHECK(error_of(head + R"("steps": 100001})").json_path() == "steps");
  CHECK(error_of(head + R"("steps": 18446744073709551615})").json_path() == "steps");
  // the limits themselves are accepted
  CHECK_NOTHROW(read_walker_spec_string(opts(R"({"abs_tol": 1e-14, "rel_tol": 1e-14, "max_dt": 1e-6})"), "t.json"));
  CHECK_THAT(error_of(std::string(100000, '[')).expected(), Contains("nested at most 64 deep"));
}

TEST_CASE("check_walk_budget: recorded samples bounded before the walk runs", "[gait]") {
  const std::string text = R"({"format": "poise-walker/1", "model": "kneed", "gains": {"kp": 6, "kd": 0},
                               "options": {"sample_dt": 1e-12}})";
  const WalkerSpec spec = read_walker_spec_string(text, "t.json");
  CHECK_NOTHROW(check_walk_budget(spec, 10, false));  // nothing recorded: no sample bound
  try {
    check_walk_budget(spec, 10, true);
    FAIL("no InputError");
  } catch (const InputError& err) {
    CHECK(err.file() == "t.json");
    CHECK(err.json_path() == "options.sample_dt");
    // 10 steps x 2 phases x t_max 3 s / 1e6 samples = 6e-5 s
    CHECK_THAT(err.expected(), Contains("sample_dt >= 6e-05 s for 10 steps"));
  }
  const WalkerSpec ok = read_walker_spec_string(R"({"format": "poise-walker/1", "model": "compass"})", "t.json");
  CHECK_NOTHROW(check_walk_budget(ok, 100, true));  // 100 x 2 x 3 s / 0.005 s = 1.2e5 samples
  CHECK_THROWS_AS(check_walk_budget(ok, 1000, true), InputError);  // 1.2e6 > 1e6
  CHECK_THROWS_AS(check_walk_budget(ok, 100001, false), InputError);
}
