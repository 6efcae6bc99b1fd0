// `poise push` end to end: exit statuses (0 recovered, 1 fell, 2 bad input naming the field), the impulse of
// every A8 scenario (|F| x 0.1 s, table A8), the same bytes of JSON on a second run, and what the
// controllers do with the A8 pushes (reported; see README "Push recovery").
#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <unistd.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ctrl/biped12.hpp"

namespace {

struct Run {
  int status = -1;
  std::string out, err;
};

Run run_poise(const std::string& args) {
  // one stderr file per test process: ctest runs the test cases of this file in parallel
  const std::string err_file =
      std::string(POISE_BINARY_DIR) + "/cmd_push_stderr_" + std::to_string(::getpid()) + ".txt";
  const std::string cmd = std::string(POISE_BINARY_DIR) + "/tools/poise/poise " + args + " 2>" + err_file;
  Run r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), std::istreambuf_iterator<char>());
  return r;
}

std::string example(const std::string& name) { return std::string(POISE_SOURCE_DIR) + "/examples/push/" + name + ".json"; }

// writes `text` as a spec next to the examples' model path convention (absolute model path)
std::string spec_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(POISE_BINARY_DIR) + "/" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

nlohmann::json base_spec() {
  nlohmann::json j = nlohmann::json::parse(std::ifstream(example("double_level_forward")));
  j["model"]["urdf"] = poise::testing::biped12_urdf();
  j["simulation"]["duration"] = 1.2;
  return j;
}

}  // namespace

TEST_CASE("poise push: the A8 scenarios give |F| x 0.1 s, an exit status that matches the verdict, same bytes twice", "[sim]") {
  const std::vector<std::pair<std::string, double>> a8{
      {"double_level_forward", 1.057}, {"double_level_backward", 0.822}, {"single_forward", 0.671},
      {"single_backward", 0.697},      {"two_planes_forward", 1.341},    {"two_planes_backward", 0.578}};
  for (const auto& [name, impulse] : a8) {
    for (const char* controller : {"momentum", "posture_hold"}) {
      INFO(name << " " << controller);
      const Run r = run_poise("push " + example(name) + " --json --controller " + controller);
      REQUIRE((r.status == 0 || r.status == 1));
      const nlohmann::json j = nlohmann::json::parse(r.out);
      CHECK(j["recovered"].get<bool>() == (r.status == 0));
      CHECK(j["controller"] == controller);
      if (j["recovered"].get<bool>() || j["fell"]["time_s"].get<double>() > 1.1) {
        // the push lasts 0.1 s = 24 control periods of 5 plant steps: I = |F| 0.1 s (table A8, 3 digits)
        CHECK_THAT(j["impulse_Ns"].get<double>(), Catch::Matchers::WithinAbs(impulse, 6e-4));
      }
      WARN(name << " / " << controller << ": " << (j["recovered"].get<bool>() ? "recovered" : "fell (" +
           j["fell"]["reason"].get<std::string>() + " at " + std::to_string(j["fell"]["time_s"].get<double>()) + " s)"));
    }
  }
  const Run a = run_poise("push " + example("two_planes_backward") + " --json");
  const Run b = run_poise("push " + example("two_planes_backward") + " --json");
  CHECK(!a.out.empty());
  CHECK(a.out == b.out);
}

TEST_CASE("poise push: bad input exits 2 naming the file and the field", "[sim]") {
  SECTION("a push that starts after the end") {
    nlohmann::json j = base_spec();
    j["push"]["start"] = 5.0;
    const Run r = run_poise("push " + spec_file("bad_start", j.dump()));
    CHECK(r.status == 2);
    CHECK(r.err.find("push.start") != std::string::npos);
    CHECK(r.err.find("bad_start.json") != std::string::npos);
  }
  SECTION("a model without those feet") {
    nlohmann::json j = base_spec();
    j["model"]["feet"][0] = "no_foot_here";
    const Run r = run_poise("push " + spec_file("bad_feet", j.dump()));
    CHECK(r.status == 2);
    CHECK(r.err.find("model.feet[0]") != std::string::npos);
  }
  SECTION("a non-finite or out-of-range number, a wrong type, a missing field, a bad tag") {
    const std::vector<std::pair<std::string, std::string>> cases{
        {R"("kp": -1)", "controller.kp"},
        {R"("rate": 1e9)", "controller.rate"},
        {R"("kappa": [[0, 1], [0, 2]])", "controller.kappa[1][0]"},
        {R"("kind": "pid")", "controller.kind"}};
    int k = 0;
    for (const auto& [field, path] : cases) {
      nlohmann::json j = base_spec();
      const nlohmann::json patch = nlohmann::json::parse("{" + field + "}");
      for (auto it = patch.begin(); it != patch.end(); ++it) j["controller"][it.key()] = it.value();
      const Run r = run_poise("push " + spec_file("bad_ctrl" + std::to_string(k++), j.dump()));
      INFO(field);
      CHECK(r.status == 2);
      CHECK(r.err.find(path) != std::string::npos);
    }
    nlohmann::json j = base_spec();
    j["push"]["force"] = {1.0, "x", 0.0};
    Run r = run_poise("push " + spec_file("bad_force", j.dump()));
    CHECK(r.status == 2);
    CHECK(r.err.find("push.force[1]") != std::string::npos);
    j = base_spec();
    j.erase("stance");
    r = run_poise("push " + spec_file("bad_stance", j.dump()));
    CHECK(r.status == 2);
    CHECK(r.err.find("stance") != std::string::npos);
    j = base_spec();
    j["format"] = "poise-push/2";
    r = run_poise("push " + spec_file("bad_format", j.dump()));
    CHECK(r.status == 2);
    CHECK(r.err.find("format") != std::string::npos);
    r = run_poise("push " + spec_file("bad_json", "{ not json"));
    CHECK(r.status == 2);
    r = run_poise("push " + example("double_level_forward") + " --controller pid");
    CHECK(r.status == 2);
    CHECK(r.err.find("--controller") != std::string::npos);
    r = run_poise("push /nonexistent/spec.json");
    CHECK(r.status == 2);
  }
}
