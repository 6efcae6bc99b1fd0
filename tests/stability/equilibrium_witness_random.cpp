// The two exact witness routes of equilibrium_at (dense exact simplex vs. enumeration of every basic solution
// and extreme ray) must agree on the saturation verdict and the set of contacts that can carry load, and both
// witnesses must balance the body inside the cones (re-checked here from the forces alone).
#include <random>

#include <catch2/catch.hpp>

#include "poise/stability/equilibrium_region.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::stability::SupportMethod;

namespace {
bool balanced(const Scene& s, const Point2& G, const poise::stability::EquilibriumVerdict& v) {
  Vector2 total(0, -s.weight());
  FT moment = poise::geom::cross(G - CGAL::ORIGIN, total);
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const auto& c = s.contacts[i];
    const Vector2& f = v.f_W[i];
    FT fn = f * c.n_W, ft = f * c.t_W();
    if (fn < 0 || ft * ft > c.mu * c.mu * fn * fn) {
      return false;
    }
    total = total + f;
    moment += poise::geom::cross(c.p_WC - CGAL::ORIGIN, f);
  }
  for (const auto& a : s.applied) {
    Point2 p = a.at_cg ? G : a.p_WP;
    total = total + a.f_W;
    moment += poise::geom::cross(p - CGAL::ORIGIN, a.f_W);
  }
  return total == Vector2(0, 0) && moment == FT(0);
}
}  // namespace

TEST_CASE("equilibrium_at: simplex, enumeration and interior witnesses agree on random scenes", "[stability]") {
  std::mt19937 rng(20261212);
  auto small = [&](int lo, int hi) { return FT(lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1))); };
  int compared = 0, interior = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Scene s = unit_weight_scene();
    int n = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < n; ++i) {
      // small integer data gives many degenerate (parallel, saturated, squeezing) configurations
      FT mu = (rng() % 3 == 0) ? FT(0) : small(1, 6) / FT(4);
      add(s, point_contact(small(-3, 3), small(-2, 2), small(-3, 3), small(-1, 3), mu));
      if (s.contacts.back().n_W == Vector2(0, 0)) {
        s.contacts.back().n_W = Vector2(0, 1);
      }
    }
    if (rng() % 4 == 0) {
      add_force(s, small(-2, 2) / FT(5), small(-2, 2) / FT(5), small(-2, 2), small(-2, 2));
    }
    auto region = poise::stability::equilibrium_region(s);
    if (region.kind == poise::stability::EquilibriumRegion::Kind::Empty) {
      continue;
    }
    // CG at a bound (saturation likely), in the interior, and far out on unbounded sides
    std::vector<FT> svals;
    if (region.s_lo) svals.push_back(*region.s_lo);
    if (region.s_hi) svals.push_back(*region.s_hi);
    if (region.s_lo && region.s_hi) svals.push_back((*region.s_lo + *region.s_hi) / 2);
    if (!region.s_lo) svals.push_back((region.s_hi ? *region.s_hi : FT(0)) - 7);
    if (!region.s_hi) svals.push_back((region.s_lo ? *region.s_lo : FT(0)) + 7);
    for (const FT& sv : svals) {
      Point2 G = CGAL::is_zero(region.L_W.squared_length()) ? Point2(1, 1) : region.point_on_bound(sv);
      auto a = poise::stability::equilibrium_at(s, region, G, SupportMethod::Simplex);
      auto b = poise::stability::equilibrium_at(s, region, G, SupportMethod::Enumeration);
      REQUIRE(a.equilibrium);
      REQUIRE(b.equilibrium);
      CHECK(a.friction_saturated == b.friction_saturated);
      CHECK(a.active == b.active);
      CHECK(balanced(s, G, a));
      CHECK(balanced(s, G, b));
      // the interior (perturbed strip-end certificates) witness: the same verdict, its own exact balance
      auto c = poise::stability::equilibrium_at(s, region, G, SupportMethod::Interior);
      REQUIRE(c.equilibrium);
      CHECK(c.on_boundary == a.on_boundary);
      CHECK(c.friction_saturated == b.friction_saturated);
      CHECK(c.active == b.active);
      CHECK(balanced(s, G, c));
      ++compared;
    }
    // interior CGs at several moments, where the interior witness applies
    if (region.kind == poise::stability::EquilibriumRegion::Kind::Strip) {
      for (int i = 1; i < 8; ++i) {
        const FT sv = *region.s_lo + (*region.s_hi - *region.s_lo) * FT(i) / FT(8);
        const Point2 G = region.point_on_bound(sv);
        auto b = poise::stability::equilibrium_at(s, region, G, SupportMethod::Enumeration);
        auto c = poise::stability::equilibrium_at(s, region, G, SupportMethod::Interior);
        CHECK(c.friction_saturated == b.friction_saturated);
        CHECK(c.active == b.active);
        CHECK(balanced(s, G, c));
        ++interior;
      }
    }
  }
  CHECK(compared > 300);
  CHECK(interior > 300);
}
