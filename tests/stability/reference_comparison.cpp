// The engine against the test-only references it replaced (stability/reference/): the O(k³) generator-pair
// enumeration of the strip ends and the 2^k enumeration of persisting sets. Compared on every scene file of
// the repository (examples/, theory cases T1–T17 among them) and on random scenes with the degenerate
// arrangements of two flat soles (collinear corners, parallel normals, contacts sharing a normal line,
// mixed friction), k ≤ 8. Verdicts, reasons and region bounds must be identical.
#include <filesystem>
#include <random>
#include <sstream>

#include <catch2/catch.hpp>

#include "poise/core/check.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/stability/kinematic_disturbance.hpp"
#include "poise/stability/stability_at.hpp"
#include "scene_builders.hpp"
#include "stability/reference/reference.hpp"

namespace {

using namespace poise::test;
namespace st = poise::stability;

struct Tally {
  std::size_t scenes = 0, cgs = 0, stable = 0, unstable = 0, critical = 0, none = 0;
};

// every CG of a 7 × 7 grid over the contacts' bounding box (widened), plus the strip ends' points
std::vector<Point2> probe_cgs(const Scene& s, const st::EquilibriumRegion& r) {
  FT x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  for (const auto& c : s.contacts) {
    x0 = CGAL::min(x0, c.p_WC.x() - 1);
    x1 = CGAL::max(x1, c.p_WC.x() + 1);
    y0 = CGAL::min(y0, c.p_WC.y() - 1);
    y1 = CGAL::max(y1, c.p_WC.y() + 2);
  }
  std::vector<Point2> out;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      out.emplace_back(x0 + (x1 - x0) * FT(i) / FT(6), y0 + (y1 - y0) * FT(j) / FT(6));
    }
  }
  if (!CGAL::is_zero(r.L_W.squared_length())) {
    for (const auto& b : {r.s_lo, r.s_hi}) {
      if (b) {
        out.push_back(r.point_on_bound(*b));
        out.push_back(r.point_on_bound(*b) + (-r.L_W) / FT(3));
      }
    }
    if (r.s_lo && r.s_hi) {
      out.push_back(r.point_on_bound((*r.s_lo + *r.s_hi) / 2) + (-r.L_W) / FT(2));
    }
  }
  if (s.p_WG) {
    out.push_back(*s.p_WG);
  }
  return out;
}

void compare_scene(const Scene& s, const std::string& what, Tally& t) {
  const st::EquilibriumRegion r = st::equilibrium_region(s), ref = st::reference::equilibrium_region(s);
  INFO(what);
  REQUIRE(r.kind == ref.kind);
  REQUIRE(r.s_lo.has_value() == ref.s_lo.has_value());
  REQUIRE(r.s_hi.has_value() == ref.s_hi.has_value());
  if (r.s_lo) {
    REQUIRE(*r.s_lo == *ref.s_lo);
  }
  if (r.s_hi) {
    REQUIRE(*r.s_hi == *ref.s_hi);
  }
  // the primal certificates of the strip ends, checked exactly from the contacts: Σ α e = R with α > 0 on
  // generators that attain the bound Σ α m + m_F
  for (const auto& [bound, comb] : {std::make_pair(r.s_lo, &r.at_lo), std::make_pair(r.s_hi, &r.at_hi)}) {
    if (!bound || CGAL::is_zero(r.L_W.squared_length())) {
      continue;
    }
    Vector2 sum(0, 0);
    FT moment = r.m_F;
    for (const auto& [j, alpha] : *comb) {
      REQUIRE(CGAL::is_positive(alpha));
      const st::ConeEdge& e = r.edges.at(j);
      const st::Contact& c = s.contacts.at(e.contact);
      const Vector2 g = e.side == 0 ? c.n_W : c.n_W + (e.side * c.mu) * c.t_W();  // n ± μ t
      sum = sum + alpha * g;
      moment += alpha * poise::geom::cross(c.p_WC - CGAL::ORIGIN, g);
    }
    REQUIRE(sum == r.R_W);
    REQUIRE(moment == *bound);
  }
  ++t.scenes;
  for (const Point2& G : probe_cgs(s, r)) {
    const st::StabilityVerdict v = st::stability_at(s, r, G), w = st::reference::stability_at(s, ref, G);
    INFO("G = (" << poise::geom::to_rational_string(G.x()) << ", " << poise::geom::to_rational_string(G.y())
                 << ")");
    REQUIRE(to_string(v.stability) == to_string(w.stability));
    REQUIRE(v.reason == w.reason);
    REQUIRE(v.equilibrium.friction_saturated == w.equilibrium.friction_saturated);
    REQUIRE(v.second_order.size() == w.second_order.size());
    REQUIRE(v.modes.size() == w.modes.size());
    ++t.cgs;
    switch (v.stability) {
      case st::Stability::Stable: ++t.stable; break;
      case st::Stability::Unstable: ++t.unstable; break;
      case st::Stability::Critical: ++t.critical; break;
      case st::Stability::None: ++t.none; break;
    }
  }
}

std::string report(const Tally& t) {
  std::ostringstream o;
  o << t.scenes << " scenes, " << t.cgs << " CGs identical (stable " << t.stable << ", unstable " << t.unstable
    << ", critical " << t.critical << ", none " << t.none << ")";
  return o.str();
}

// random scenes in the shapes users reach: corners of flat soles on lines (often collinear, parallel
// normals), points sharing one normal line, mixed friction, some rounded soles (rational arcs)
Scene random_scene(std::mt19937& rng, std::size_t k) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  static const int dirs[][2] = {{0, 1}, {0, 1}, {3, 4}, {-3, 4}, {4, 3}, {-4, 3}, {5, 12}, {-5, 12}, {1, 0}, {-1, 0}};
  static const char* mus[] = {"0", "1/2", "1/2", "1", "1/3"};
  Scene s = unit_weight_scene();
  const int style = pick(0, 3);
  for (std::size_t i = 0; i < k; ++i) {
    FT x(pick(-6, 6)), y(style == 0 ? 0 : pick(-1, 2));
    const auto* d = dirs[style == 0 ? 0 : pick(0, 9)];
    FT nx(d[0]), ny(d[1]);
    if (style == 2 && i > 0) {
      // on the normal line of contact 1
      const auto& c0 = s.contacts[0];
      const FT t(pick(1, 3));
      x = c0.p_WC.x() + t * c0.n_W.x() / 5;
      y = c0.p_WC.y() + t * c0.n_W.y() / 5;
      nx = c0.n_W.x();
      ny = c0.n_W.y();
    }
    Curve body = Curve::corner();
    const int shape = pick(0, 5);
    if (shape == 0) {
      body = Curve::arc(FT(pick(1, 4)) * 5);  // convex rounded sole, normal of length 5 or 13: rational
    }
    add(s, point_contact(x, y, nx, ny, q(mus[style == 3 ? pick(0, 4) : pick(1, 2)]), body, Curve::line()));
  }
  return s;
}

}  // namespace

TEST_CASE("reference comparison: every scene file of the repository", "[stability][reference]") {
  Tally t;
  std::size_t algebraic = 0;
  const std::filesystem::path root = std::filesystem::path(POISE_SOURCE_DIR) / "examples";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".json") {
      continue;
    }
    Scene s;
    try {
      s = poise::io::read_scene_file(entry.path().string()).scene;
    } catch (const std::exception&) {
      continue;  // not a scene file (models, walkers)
    }
    if (s.contacts.size() > 10) {
      continue;
    }
    if (st::scene_field(s)) {
      // irrational curvature terms (an exactly rotated sole): the reference engine is rational-only; such
      // scenes are checked against the oracle (tests/tools/oracle_curves.cpp) and by hand
      ++algebraic;
      continue;
    }
    compare_scene(s, entry.path().string(), t);
  }
  WARN("scene files: " << report(t) << "; " << algebraic << " with irrational curvature terms not compared");
  CHECK(t.scenes >= 20);
}

TEST_CASE("reference comparison: random degenerate scenes, k = 1..8", "[stability][reference]") {
  const char* env = std::getenv("POISE_REFERENCE_SCENES");
  const std::size_t n = env ? static_cast<std::size_t>(std::stoul(env)) : 60;
  std::mt19937 rng(20261216u);
  Tally t;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = 1 + i % 8;
    Scene s = random_scene(rng, k);
    try {
      compare_scene(s, "random scene " + std::to_string(i) + " (k = " + std::to_string(k) + ")", t);
    } catch (const poise::InvalidArgument&) {
      // both engines reject the same scenes (checked by the reference throwing too)
      CHECK_THROWS_AS(st::reference::stability_at(s, st::reference::equilibrium_region(s), Point2(0, 1)),
                      poise::InvalidArgument);
    }
  }
  WARN("random scenes: " << report(t));
  CHECK(t.scenes >= n / 2);
}
