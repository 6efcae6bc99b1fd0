// The dynamic region's certified boxes against the exact point verdict (stability_at, Criterion::Dynamic)
// sampled at exact rational CGs inside them, and the ladder's region against its closed form.
#include "poise/stability/dynamic_region.hpp"

#include "poise/stability/certify.hpp"

#include <catch2/catch.hpp>

#include <random>

#include "poise/core/check.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
namespace st = poise::stability;

namespace {

Scene ladder() {
  return two(point_contact(1, 0, 0, 1, q("1/4")), point_contact(0, 2, 1, 0, 0, Curve::arc(FT(1) / FT(10)), Curve::line()));
}

// exact points of a box: corners, centre and random rationals
std::vector<Point2> samples(const st::CgRect& b, std::mt19937_64& rng, int n) {
  std::vector<Point2> out{Point2(b.x_lo, b.y_lo), Point2(b.x_hi, b.y_hi), Point2(b.x_lo, b.y_hi), Point2(b.x_hi, b.y_lo),
                          Point2((b.x_lo + b.x_hi) / 2, (b.y_lo + b.y_hi) / 2)};
  std::uniform_int_distribution<long> u(0, 97);
  for (int k = 0; k < n; ++k) {
    out.emplace_back(b.x_lo + (b.x_hi - b.x_lo) * FT(u(rng)) / FT(97), b.y_lo + (b.y_hi - b.y_lo) * FT(u(rng)) / FT(97));
  }
  return out;
}

// every sampled CG of a stable box is stable, of a not-stable box is not
void check_boxes(const Scene& s, const st::DynamicRegion& r, int per_box) {
  std::mt19937_64 rng(7);
  const auto R = st::equilibrium_region(s);
  for (const auto& b : r.stable) {
    for (const Point2& G : samples(b.box, rng, per_box)) {
      INFO("stable box, CG (" << G << ")");
      CHECK(st::stability_at(s, R, G, st::Criterion::Dynamic).stability == st::Stability::Stable);
    }
  }
  for (const auto& b : r.not_stable) {
    for (const Point2& G : samples(b.box, rng, per_box)) {
      INFO("not-stable box (" << b.reason << "), CG (" << G << ")");
      CHECK(st::stability_at(s, R, G, st::Criterion::Dynamic).stability != st::Stability::Stable);
    }
  }
}

}  // namespace

TEST_CASE("dynamic region: the ladder's region is its closed form [d - mu h, d] up to the band", "[stability][dynamic]") {
  // closed form (tests/stability/dynamic_realizability.cpp): the strip 1/2 ≤ x_G ≤ 1 is the equilibrium region
  // and no start is realizable inside it, for every inertia; outside there is no equilibrium
  const Scene s = ladder();
  const auto region = st::stability_region(s, st::Criterion::Dynamic);
  const st::CgRect window{FT(-1), FT(-1), FT(2), FT(3)};
  const auto r = st::dynamic_region(s, region, window, 4);
  REQUIRE_FALSE(r.stable.empty());
  CHECK(r.band_width == FT(4) / FT(16));  // the window's longer side over 2^depth
  // stable boxes lie in the closed strip; every CG of the window farther than the band width from its
  // boundary lines x = 1/2, x = 1 is certified, on its side
  for (const auto& b : r.stable) {
    CHECK(FT(1) / FT(2) <= b.box.x_lo);
    CHECK(b.box.x_hi <= FT(1));
  }
  for (const auto& u : r.undecided) {
    const bool near = (u.x_lo <= FT(1) / FT(2) && FT(1) / FT(2) <= u.x_hi) || (u.x_lo <= FT(1) && FT(1) <= u.x_hi);
    CHECK(near);
  }
  for (int i = 0; i <= 30; ++i) {
    for (int j = 0; j <= 40; ++j) {
      const Point2 G(FT(-1) + FT(i) / FT(10), FT(-1) + FT(j) / FT(10));
      const FT gap = std::min(CGAL::abs(G.x() - FT(1) / FT(2)), CGAL::abs(G.x() - FT(1)));
      if (gap <= r.band_width) {
        continue;
      }
      const bool inside = FT(1) / FT(2) < G.x() && G.x() < FT(1);
      CHECK(st::contains(r, G) == inside);
    }
  }
  check_boxes(s, r, 1);
}

TEST_CASE("dynamic region: the rod between parallel walls is unstable everywhere (a start certified on boxes)",
          "[stability][dynamic]") {
  // corners (0, 0) and (1, 1) on the walls x = 0 and x = 1, μ = 2: every CG is in equilibrium and the free
  // slide down with zero force starts at every CG (dynamic_realizability.cpp derives it)
  const Scene s = two(point_contact(0, 0, 1, 0, 2), point_contact(1, 1, -1, 0, 2));
  const auto region = st::stability_region(s, st::Criterion::Dynamic);
  const auto r = st::dynamic_region(s, region, st::CgRect{FT(-1), FT(-1), FT(2), FT(2)}, 2);
  CHECK(r.stable.empty());
  CHECK_FALSE(r.not_stable.empty());
  check_boxes(s, r, 2);
}

TEST_CASE("dynamic region: certified boxes agree with the point verdict on random scenes", "[stability][dynamic][random]") {
  std::mt19937_64 rng(99);
  auto uni = [&](long a, long b) { return std::uniform_int_distribution<long>(a, b)(rng); };
  static const int dirs[][2] = {{0, 1}, {3, 4}, {-3, 4}, {4, 3}, {-4, 3}, {1, 0}, {-1, 0}};
  static const char* mus[] = {"0", "1/4", "1/2", "1"};
  int used = 0, stable_boxes = 0;
  for (int sc = 0; sc < 10; ++sc) {
    Scene s = unit_weight_scene();
    if (sc % 2 == 1) {
      s.inertia = FT(1) / FT(4);
    }
    const long n = uni(2, 3);
    for (long i = 0; i < n; ++i) {
      const auto& d = dirs[uni(0, 6)];
      // one draw per statement: the order of evaluation of function arguments is unspecified (GCC and clang
      // differ), and the scenes must not depend on the compiler
      const long mu = uni(0, 3), y = uni(-2, 2), x = uni(-4, 4);
      add(s, point_contact(FT(x) / FT(2), FT(y) / FT(2), FT(d[0]), FT(d[1]), q(mus[mu])));
    }
    const auto region = st::stability_region(s, st::Criterion::Dynamic);
    if (region.equilibrium.kind == st::EquilibriumRegion::Kind::Empty) {
      continue;
    }
    ++used;
    const auto r = st::dynamic_region(s, region, st::default_dynamic_window(s), 2);
    stable_boxes += static_cast<int>(r.stable.size());
    check_boxes(s, r, 0);
  }
  CHECK(used >= 4);
  CHECK(stable_boxes > 0);  // not vacuous
}

TEST_CASE("dynamic region: limits are checked before the work", "[stability][dynamic]") {
  const Scene s = ladder();
  const auto region = st::stability_region(s, st::Criterion::Dynamic);
  CHECK_THROWS_AS(st::dynamic_region(s, region, st::CgRect{FT(0), FT(0), FT(1), FT(1)}, st::max_dynamic_region_depth + 1),
                  poise::InvalidArgument);
  CHECK_THROWS_AS(st::dynamic_region(s, region, st::CgRect{FT(1), FT(0), FT(0), FT(1)}, 2), poise::InvalidArgument);
}

TEST_CASE("dynamic region: certify --criterion dynamic certifies a box iff the certificates prove it",
          "[stability][dynamic]") {
  const Scene s = ladder();
  // inside the closed-form strip 1/2 < x < 1 (no start for any inertia): certified
  const auto in = st::certify(s, st::CgBox{q("3/5"), FT(0), q("9/10"), FT(2)}, st::Criterion::Dynamic);
  CHECK(in.certified);
  // reaching out of the strip: a counterexample with no equilibrium (x < 1/2)
  const auto out = st::certify(s, st::CgBox{q("2/5"), FT(0), q("3/5"), FT(1)}, st::Criterion::Dynamic);
  CHECK_FALSE(out.certified);
  REQUIRE(out.counterexample);
  CHECK(out.counterexample->stability != st::Stability::Stable);
  // the rod between walls: the free slide everywhere
  const Scene rod = two(point_contact(0, 0, 1, 0, 2), point_contact(1, 1, -1, 0, 2));
  const auto r = st::certify(rod, st::CgBox{q("1/4"), q("1/4"), q("3/4"), q("3/4")}, st::Criterion::Dynamic);
  CHECK_FALSE(r.certified);
  REQUIRE(r.counterexample);
  CHECK(r.counterexample->stability == st::Stability::Unstable);
}
