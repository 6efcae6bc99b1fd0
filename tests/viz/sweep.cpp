// CG sweep: the map's classes against closed forms of statics.md and against the single-CG verdict.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include "poise/io/stance_builder.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/viz/sweep.hpp"
#include "poise/stability/stability_at.hpp"

namespace {

using poise::geom::FT;
using poise::geom::Point2;
using CgClass = poise::stability::Stability;

poise::stability::Scene example(const std::string& name) {
  return poise::io::read_scene_with_builders_file(std::string(POISE_SOURCE_DIR) + "/examples/" + name + ".json")
      .read.scene;
}

}  // namespace


TEST_CASE("parse_grid_axis: exact samples and bad input", "[viz]") {
  poise::viz::GridAxis g = poise::viz::parse_grid_axis("-1/2:3/2:5", "--x");
  CHECK(g.n == 5);
  CHECK(g.at(0) == FT(-1) / 2);
  CHECK(g.at(1) == FT(0));
  CHECK(g.at(4) == FT(3) / 2);
  CHECK(poise::viz::parse_grid_axis("0.1:0.1:1", "--y").at(0) == FT(1) / 10);
  CHECK_THROWS(poise::viz::parse_grid_axis("0:1", "--x"));
  CHECK_THROWS(poise::viz::parse_grid_axis("1:0:3", "--x"));
  CHECK_THROWS(poise::viz::parse_grid_axis("0:1:0", "--x"));
  CHECK_THROWS(poise::viz::parse_grid_axis("0:1:2.5", "--x"));
}


TEST_CASE("sweep_cg: V-groove map matches T8's closed form", "[viz]") {
  // statics.md T8 (Lagrangian root 9/2): equilibrium only on x = 3/2; stable below J_g = (3/2, 9/2), critical at
  // it, unstable above; the grid x = 0, 1/2, ..., 3 and y = 0, 1/2, ..., 9 contains both x = 3/2 and y = 9/2
  poise::stability::Scene s = example("v_groove");
  poise::viz::GridAxis gx = poise::viz::parse_grid_axis("0:3:7", "--x");
  poise::viz::GridAxis gy = poise::viz::parse_grid_axis("0:9:19", "--y");
  std::size_t calls = 0;
  poise::viz::SweepResult r = poise::viz::sweep_cg(s, gx, gy, 2, [&](std::size_t, std::size_t) { ++calls; });
  CHECK(calls >= 1);
  for (std::size_t j = 0; j < gy.n; ++j) {
    for (std::size_t i = 0; i < gx.n; ++i) {
      INFO("x = " << poise::geom::to_double(gx.at(i)) << ", y = " << poise::geom::to_double(gy.at(j)));
      CgClass expected = CgClass::None;
      if (gx.at(i) == FT(3) / 2) {
        FT y = gy.at(j);
        expected = y < FT(9) / 2 ? CgClass::Stable : y == FT(9) / 2 ? CgClass::Critical : CgClass::Unstable;
      }
      CHECK(r.at(i, j) == expected);
    }
  }
}


TEST_CASE("sweep_cg: steep stairs, equilibrium exactly on the T15f strip", "[viz]") {
  // closed form [(L − μH)/2, (L + μH)/2] = [−1/2, 3/2] for L = H = 1, μ = 2: no equilibrium outside
  poise::stability::Scene s = example("stairs_steep");
  poise::viz::GridAxis gx = poise::viz::parse_grid_axis("-1:2:13", "--x");  // step 1/4: hits −1/2 and 3/2
  poise::viz::GridAxis gy = poise::viz::parse_grid_axis("0.5:1.5:3", "--y");
  poise::viz::SweepResult r = poise::viz::sweep_cg(s, gx, gy, 3);
  for (std::size_t j = 0; j < gy.n; ++j) {
    for (std::size_t i = 0; i < gx.n; ++i) {
      FT x = gx.at(i);
      bool inside = x >= FT(-1) / 2 && x <= FT(3) / 2;
      INFO("x = " << poise::geom::to_double(x));
      CHECK((r.at(i, j) != CgClass::None) == inside);
    }
  }
}


TEST_CASE("sweep_cg: classes agree with stability_at at every grid point (threads vs one call)", "[viz]") {
  // independent route: a direct single-threaded stability_at on the original scene at each grid point
  for (const char* name : {"stairs", "curve_c", "rocking_stone", "disc_in_bowl"}) {
    INFO(name);
    poise::stability::Scene s = example(name);
    poise::viz::GridAxis gx = poise::viz::parse_grid_axis("-0.5:1.5:5", "--x");
    poise::viz::GridAxis gy = poise::viz::parse_grid_axis("-0.5:1.5:5", "--y");
    poise::viz::SweepResult r = poise::viz::sweep_cg(s, gx, gy, 2);
    for (std::size_t j = 0; j < gy.n; ++j) {
      for (std::size_t i = 0; i < gx.n; ++i) {
        auto v = poise::stability::stability_at(s, Point2(gx.at(i), gy.at(j)));
        CHECK(poise::stability::to_string(r.at(i, j)) == poise::stability::to_string(v.stability));
      }
    }
  }
}


TEST_CASE("sweep_cg: an algebraic region (two square classes) on two threads agrees with stability_at", "[viz]") {
  // the V-groove of tests/tools/data (normals (1, 2) and (−1, 3), σ in Q(√2, √5)): the classifier answers
  // from the region's exact algebraic bounds under its lock; each grid point against a direct stability_at
  const poise::stability::Scene s = poise::io::read_scene_with_builders_file(
      std::string(POISE_SOURCE_DIR) + "/tests/tools/data/v_groove_two_square_classes.json").read.scene;
  // x = 3/5 (the equilibrium line) is the grid's middle column; rows straddle X_y ≈ 0.2344
  poise::viz::GridAxis gx = poise::viz::parse_grid_axis("1/5:1:3", "--x");
  poise::viz::GridAxis gy = poise::viz::parse_grid_axis("0:0.46875:16", "--y");
  poise::viz::SweepResult r = poise::viz::sweep_cg(s, gx, gy, 2);
  std::size_t stable = 0;
  for (std::size_t j = 0; j < gy.n; ++j) {
    for (std::size_t i = 0; i < gx.n; ++i) {
      auto v = poise::stability::stability_at(s, Point2(gx.at(i), gy.at(j)));
      CHECK(poise::stability::to_string(r.at(i, j)) == poise::stability::to_string(v.stability));
      stable += v.stability == CgClass::Stable;
    }
  }
  CHECK(stable == 8);  // y = 0, 1/32, ..., 7/32 < X_y on x = 3/5 (8/32 = 0.25 > X_y)
}


#if defined(POISE_CLI)
TEST_CASE("poise sweep: CSV classes agree with poise check at sampled grid points", "[viz]") {
  std::string scene = std::string(POISE_SOURCE_DIR) + "/examples/rocking_stone.json";
  std::string base = std::string(POISE_BINARY_DIR) + "/tests/viz/out/rock_map";
  std::filesystem::create_directories(std::string(POISE_BINARY_DIR) + "/tests/viz/out");  // run alone (-R): no other case made it
  std::string cmd = std::string(POISE_CLI) + " sweep '" + scene + "' --x -0.5:0.5:3 --y 0:1.5:7 -o '" + base +
                    ".svg' --csv '" + base + ".csv' -q >/dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::FILE* f = std::fopen((base + ".csv").c_str(), "r");
  REQUIRE(f);
  char line[256];
  REQUIRE(std::fgets(line, sizeof line, f));
  CHECK(std::string(line) == "x,y,class\n");
  int rows = 0, checked = 0;
  while (std::fgets(line, sizeof line, f)) {
    ++rows;
    std::string l(line);
    l.erase(l.find_last_not_of("\n") + 1);
    std::size_t c1 = l.find(','), c2 = l.find(',', c1 + 1);
    std::string x = l.substr(0, c1), y = l.substr(c1 + 1, c2 - c1 - 1), cls = l.substr(c2 + 1);
    if (rows % 4 != 1) {
      continue;  // every fourth point: poise check is a process per point
    }
    std::string out = std::string(POISE_BINARY_DIR) + "/tests/viz/out/rock_check.json";
    std::string check = std::string(POISE_CLI) + " check '" + scene + "' --cg " + x + "," + y + " --json > '" + out + "' 2>/dev/null";
    std::system(check.c_str());
    std::FILE* j = std::fopen(out.c_str(), "r");
    REQUIRE(j);
    std::string text;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, j)) > 0) {
      text.append(buf, n);
    }
    std::fclose(j);
    INFO("cg " << x << "," << y);
    CHECK(text.find("\"stability\": \"" + cls + "\"") != std::string::npos);
    ++checked;
  }
  std::fclose(f);
  CHECK(rows == 21);
  CHECK(checked >= 5);
}
#endif
