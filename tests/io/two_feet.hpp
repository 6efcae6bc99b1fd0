#pragma once
// The two-feet scene of the result tests: corners on flat ground at x = 0 and x = 3, friction 1/2; its
// equilibrium strip is the support interval 0 <= x_G <= 3 (statics.md §2.3, vertical load alone), queried at
// the CG (1, 1/3).
#include "poise/io/scene_reader.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/stability_region.hpp"

namespace poise::test {

struct TwoFeet {
  io::SceneReadResult read = io::read_scene_string(
      R"({"format": "poise-scene/1", "name": "two feet", "contacts": [
  {"id": "a", "point": [0, 0], "normal": [0, 1], "mu": 0.5, "body": {"shape": "corner"}, "ground": {"shape": "line"}},
  {"id": "b", "point": [3, 0], "normal": [0, 1], "mu": 0.5, "body": {"shape": "corner"}, "ground": {"shape": "line"}}]})",
      "two.json");
  stability::EquilibriumRegion region = stability::equilibrium_region(read.scene);
  geom::Point2 G{geom::FT(1), geom::FT(1) / 3};
  stability::StabilityVerdict verdict = stability::stability_at(read.scene, region, G);
};

/// A disc of radius 1 on a slope of normal (1, 2) (|n| = √5): stable on the half-line x = 0 below J_g =
/// (0, 2√5/5) ≈ (0, 0.894427191), its end open (stability_region_algebraic.cpp, by hand, §4.2 with d = ρ_m).
struct DiscOnSlope {
  io::SceneReadResult read = io::read_scene_string(
      R"({"format": "poise-scene/1", "name": "disc on slope", "contacts": [
  {"id": "c1", "point": [0, 0], "normal": [1, 2], "friction": 1,
   "body": {"shape": "arc", "radius": 1, "side": "convex"}, "ground": {"shape": "line"}}]})",
      "slope.json");
  stability::StabilityRegion region = stability::stability_region(read.scene);
};

}  // namespace poise::test
