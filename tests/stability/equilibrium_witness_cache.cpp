// equilibrium_at with a WitnessCache (the CG-independent strip ends and support points kept between calls)
// against the call without one (the uncached route: everything solved again for the CG) on random algebraic
// scenes: the same witness term by term, on a copy of the region as on the original, the witness checked
// independently (balance and cones recomputed in Root, equilibrium_checks.hpp), and a cache refused on
// another region.
#include <random>

#include <catch2/catch.hpp>

#include "poise/core/check.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/stability/equilibrium_witness.hpp"
#include "equilibrium_checks.hpp"
#include "scene_builders.hpp"

using namespace poise::test;  // with the names of equilibrium_checks.hpp
using poise::stability::WitnessCache;

namespace {

// a contact at an exact point P with the exact normal n (n·n rational); the rational stand-ins rounded
Contact exact_contact(const RootPoint& P, const RootPoint& n, const FT& mu) {
  auto near = [](const Root& x) { return FT(poise::geom::to_double(x)); };
  Contact c = point_contact(near(P.x), near(P.y), near(n.x), near(n.y), mu);
  if (!P.x.is_rational() || !P.y.is_rational()) c.p_root = P;
  if (!n.x.is_rational() || !n.y.is_rational()) c.n_root = n;
  return c;
}

// the same witness: every exact output of the verdict
void same_witness(const EquilibriumVerdict& a, const EquilibriumVerdict& b) {
  same_verdict(a, b);
  REQUIRE(a.f_root.size() == b.f_root.size());
  for (std::size_t i = 0; i < a.f_root.size(); ++i) {
    CHECK(a.f_root[i].x == b.f_root[i].x);
    CHECK(a.f_root[i].y == b.f_root[i].y);
    CHECK(a.normal_part_root[i] == b.normal_part_root[i]);
    CHECK(a.tangent_part_root[i] == b.tangent_part_root[i]);
    CHECK(a.nu_squared_root[i] == b.nu_squared_root[i]);
  }
  CHECK(a.reason == b.reason);
}

}  // namespace

TEST_CASE("equilibrium_at: a witness cache gives the uncached witness, on region copies too", "[stability]") {
  std::mt19937 rng(20261222);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const Root r2 = sqrt_root(2), r3 = sqrt_root(3);
  // rational normals (irrational points only: the rational force rows) and irrational ones (the field path)
  const std::vector<RootPoint> normals{{Root(0), Root(1)},  {Root(-1), Root(2)}, {Root(1), Root(1)},
                                       {Root(1), Root(3)},  {r2 / 2, r2 / 2},    {-r2 / 2, r2 / 2},
                                       {r3 / 2, Root(1) / 2}, {Root(-1), r2},    {Root(2), Root(-1)}};
  const std::vector<const char*> mus{"0", "1/4", "1/2", "1", "2"};
  int scenes = 0, field = 0, verdicts = 0, in_eq = 0, saturated = 0;
  while (scenes < 120) {
    Scene s = unit_weight_scene();
    const bool root_normals = pick(0, 1) == 1;
    const int k = pick(2, 7);
    for (int i = 0; i < k; ++i) {
      const int last = root_normals ? static_cast<int>(normals.size()) - 1 : 3;
      const RootPoint& n = normals[pick(0, pick(0, 2) ? std::min(last, 6) : last)];
      auto coord = [&] {
        return Root(FT(pick(-6, 6)) / FT(4)) + (pick(0, 2) ? Root(FT(pick(-4, 4)) / FT(4)) * r2 : Root(0));
      };
      add(s, exact_contact({coord(), coord()}, n, q(mus[pick(0, 4)])));
    }
    if (pick(0, 4) == 0) add_force_at_cg(s, FT(pick(-2, 2)) / FT(4), 0);
    if (pick(0, 4) == 0) add_force(s, FT(pick(-2, 2)) / FT(4), FT(pick(-2, 2)) / FT(4), FT(pick(-2, 2)), 0);
    if (!s.has_root_points() && !s.has_root_normals()) continue;
    const EquilibriumRegion r = equilibrium_region(s);
    if (r.kind == EquilibriumRegion::Kind::Empty || r.L_W == Vector2(0, 0)) continue;
    ++scenes;
    field += s.has_root_normals() ? 1 : 0;
    const EquilibriumRegion copy = r;
    WitnessCache cache;
    // CGs inside, on the bounds (rational ones) and outside, in random order: the cache is filled by some
    // allowed sets first and read by others
    std::vector<Point2> G;
    for (int i = 0; i < 12; ++i) G.emplace_back(FT(pick(-12, 12)) / FT(4), FT(pick(-4, 4)));
    if (r.is_vertical()) {
      for (const auto& bound : {r.x_lo_root(), r.x_hi_root()}) {
        if (bound) {
          for (const FT& x : around(*bound)) G.emplace_back(x, FT(pick(-4, 4)));
        }
      }
    }
    std::shuffle(G.begin(), G.end(), rng);
    bool filled = false;  // some CG in equilibrium: the cache holds this region
    for (const Point2& g : G) {
      const EquilibriumVerdict fresh = equilibrium_at(s, r, g, SupportMethod::Simplex);
      const EquilibriumVerdict cached = equilibrium_at(s, pick(0, 1) ? r : copy, g, SupportMethod::Simplex, cache);
      same_witness(fresh, cached);
      // the cache is not the only route being checked: an independent balance and cone check
      if (cached.equilibrium) check_witness(s, g, cached);
      ++verdicts;
      in_eq += cached.equilibrium ? 1 : 0;
      filled = filled || cached.equilibrium;
      saturated += cached.friction_saturated ? 1 : 0;
    }
    // a cache belongs to one region: another region's edges are refused
    if (!filled) continue;
    Scene other = s;
    add(other, exact_contact({Root(9), Root(0)}, {Root(0), Root(1)}, FT(1)));
    CHECK_THROWS_AS(equilibrium_at(other, equilibrium_region(other), G.front(), SupportMethod::Simplex, cache),
                    poise::InvalidArgument);
  }
  std::printf("witness cache: %d scenes (%d with irrational normals), %d verdicts, %d in equilibrium, %d "
              "saturated\n", scenes, field, verdicts, in_eq, saturated);
  CHECK(field > 20);
  CHECK(scenes - field > 20);
  CHECK(in_eq > 200);
  CHECK(saturated >= 5);
}
