// The `poise walk` and `poise gains` commands end to end (tools/poise/cmd_walk.cpp, cmd_gains.cpp): output,
// exit status 0 / 1 / 2. Runs the poise binary of this build tree; when it has not been built (only
// test_gait requested) the cases say so and check nothing.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace {

const std::string kPoise = std::string(POISE_BINARY_DIR) + "/tools/poise/poise";
const std::string kExamples = std::string(POISE_SOURCE_DIR) + "/examples/walkers/";

struct Run {
  int status;
  std::string out;
};

Run run(const std::string& args) {
  Run r{-1, ""};
  FILE* p = popen((kPoise + " " + args + " 2>/dev/null").c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) {
    r.out.append(buf, n);
  }
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

bool have_poise() {
  if (!std::filesystem::exists(kPoise)) {
    WARN("poise binary not built (" << kPoise << "): CLI checks not run");
    return false;
  }
  return true;
}

}  // namespace


TEST_CASE("poise walk: JSON of the level walker and its limit cycle", "[gait]") {
  if (!have_poise()) {
    return;
  }
  const Run r = run("walk " + kExamples + "level.json --steps 3 --limit-cycle --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["steps"].size() == 3);
  // theory §5.2: step 1 time 0.452757 s, knee 0.330262 s, length 0.276725 m; cycle 0.65312 s, 0.15426 m
  CHECK(std::abs(j["steps"][0]["time"].get<double>() - 0.452757) < 1e-5);
  CHECK(std::abs(j["steps"][0]["knee_strike"].get<double>() - 0.330262) < 1e-5);
  CHECK(std::abs(j["steps"][0]["length"].get<double>() - 0.276725) < 1e-5);
  CHECK(j["fell"] == false);
  CHECK(std::abs(j["limit_cycle"]["period"].get<double>() - 0.65312) < 1e-4);
  CHECK(std::abs(j["limit_cycle"]["step_length"].get<double>() - 0.15426) < 1e-4);
  CHECK(j["limit_cycle"]["stable"] == true);
  CHECK(j["limit_cycle"]["floquet"].size() == 5);
}


TEST_CASE("poise walk: exit status 1 for a fall, 2 for bad input", "[gait]") {
  if (!have_poise()) {
    return;
  }
  // the valley with the circle gains falls in step 3 (figures/README.md)
  CHECK(run("walk " + kExamples + "circle_valley.json").status == 1);
  const std::string bad = std::string(POISE_BINARY_DIR) + "/test_gait_bad_walker.json";
  std::ofstream(bad) << R"({"format": "poise-walker/1", "model": "kneed", "gains": {"kp": "six", "kd": 0}})";
  CHECK(run("walk " + bad).status == 2);
  CHECK(run("walk " + kExamples + "level.json --steps -1").status == 2);
  CHECK(run("gains " + kExamples + "level.json --kp 1:2 --kd 0:1:2").status == 2);
  CHECK(run("gains " + kExamples + "compass.json --kp 1:2:2 --kd 0:1:2").status == 2);
}


TEST_CASE("poise gains: a small grid on two threads", "[gait]") {
  if (!have_poise()) {
    return;
  }
  const Run r = run("gains " + kExamples + "level.json --kp 5:6:2 --kd 0:0.5:2 --steps 4 --threads 2 -q --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["cells"].size() == 4);
  // kp = 6, kd = 0 is the thesis' level gait (theory §5.2): it walks
  bool found = false;
  for (const auto& c : j["cells"]) {
    if (c["kp"] == 6.0 && c["kd"] == 0.0) {
      found = true;
      CHECK(c["walked"] == true);
      CHECK(c["steps_walked"] == 4);
    }
  }
  CHECK(found);
}
