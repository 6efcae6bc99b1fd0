// Gait figures (viz draws what gait computes): the SVG files are complete and byte-for-byte reproducible.
#include "poise/viz/walk_figures.hpp"

#include "poise/core/constants.hpp"
#include "poise/viz/chart.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

using namespace poise::gait;
using poise::kPi;
using poise::viz::write_walk_figures;

namespace {

WalkState thesis_start() {
  WalkState s;
  s.theta = VecN(3);
  s.theta << kPi - 0.14, 0.14, 0.14;
  s.theta_dot = VecN(3);
  s.theta_dot << 1.0542, 0, 0;
  return s;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
}  // namespace


TEST_CASE("write_walk_figures: SVG output is deterministic", "[viz]") {
  Walker w;
  w.model = ModelType::Kneed;
  w.gains = {6, 0};
  StepOptions opt;
  opt.record = true;
  const WalkResult r = walk(w, thesis_start(), 3, opt);
  const std::string base = std::string(POISE_BINARY_DIR) + "/test_gait_figures";
  std::filesystem::create_directories(base + "/a");
  std::filesystem::create_directories(base + "/b");
  const auto fa = write_walk_figures(base + "/a", "level", w, r, 1, "level");
  const auto fb = write_walk_figures(base + "/b", "level", w, r, 1, "level");
  // a plot without data is refused
  CHECK_THROWS(poise::viz::write_chart(base + "/empty.svg", poise::viz::Chart{}));
  REQUIRE(fa.size() == 6);
  REQUIRE(fb.size() == 6);
  for (std::size_t i = 0; i < fa.size(); ++i) {
    const std::string a = slurp(fa[i]), b = slurp(fb[i]);
    INFO(fa[i]);
    CHECK(a.rfind("<?xml", 0) == 0);
    CHECK(a.find("<svg") != std::string::npos);
    CHECK(a == b);
  }
}
