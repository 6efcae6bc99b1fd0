// SceneAnalysis: the verdict classes from the verdict map (classify) equal stability_at at every CG probed:
// a grid, every line of the map at its roots and between them, and points just off the lines. Independent
// route: stability_at evaluates the motion modes at the CG itself.
#include "poise/stability/analysis.hpp"

#include <filesystem>

#include <catch2/catch.hpp>

#include "poise/io/scene_reader.hpp"
#include "scene_builders.hpp"

namespace {

using namespace poise::test;
namespace st = poise::stability;

std::size_t check_scene(const Scene& s, const std::string& what) {
  INFO(what);
  const st::SceneAnalysis a = st::analyse(s);
  std::vector<Point2> G;
  for (int i = -6; i <= 6; ++i) {
    for (int j = -2; j <= 6; ++j) {
      G.emplace_back(FT(i) / FT(3), FT(j) / FT(3));
    }
  }
  const auto& R = a.region.equilibrium;
  if (a.region.verdicts.resolved && !CGAL::is_zero(R.L_W.squared_length())) {
    const Vector2 up = -R.L_W;
    for (const auto& l : a.region.verdicts.lines) {
      const Point2 P = R.point_on_bound(l.s);
      const Vector2 off = Vector2(up.y(), -up.x()) / FT(1000);
      std::vector<FT> taus = {FT(0)};
      for (std::size_t k = 0; k < l.roots.size(); ++k) {
        taus.push_back(l.roots[k]);
        taus.push_back(l.roots[k] - FT(1) / FT(7));
        taus.push_back(l.roots[k] + FT(1) / FT(7));
      }
      for (const FT& t : taus) {
        G.push_back(P + t * up);
        G.push_back(P + t * up + off);
        G.push_back(P + t * up - off);
      }
    }
  }
  for (const Point2& g : G) {
    INFO("G = (" << poise::geom::to_rational_string(g.x()) << ", " << poise::geom::to_rational_string(g.y())
                 << ")");
    REQUIRE(to_string(a.classify(g)) == to_string(st::stability_at(s, g).stability));
    REQUIRE(a.stability.contains(g) == st::contains(a.region, g));
  }
  return G.size();
}

}  // namespace

TEST_CASE("analyse: classify equals stability_at on every scene file of the repository", "[stability]") {
  const std::filesystem::path root = std::filesystem::path(POISE_SOURCE_DIR) / "examples";
  std::size_t scenes = 0, cgs = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".json") {
      continue;
    }
    Scene s;
    try {
      s = poise::io::read_scene_file(entry.path().string()).scene;
    } catch (const std::exception&) {
      continue;  // not a scene file
    }
    cgs += check_scene(s, entry.path().string());
    ++scenes;
  }
  WARN("classify = stability_at at " << cgs << " CGs of " << scenes << " scenes");
  CHECK(scenes >= 20);
}
