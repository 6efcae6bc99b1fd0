// The closed forms of statics.md §4.2–4.4 (and the §4.6 pivot-and-lift criterion) against the general
// second-order routine of stability_at on the same random scenes: random rational geometry (seeded
// std::mt19937), 1–2 contacts, corners/lines/arcs, with and without friction. The closed forms in
// inflection_circle.cpp share no code with the general routine (Euler–Savary intercepts and d cosβ versus
// the LP over the twist rate); they must agree everywhere, including on the boundaries (critical).
#include "poise/stability/inflection_circle.hpp"

#include <random>

#include <catch2/catch.hpp>

#include "poise/stability/kinematic_disturbance.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::stability::closed_form_stability;
using poise::stability::ContactCurvature;
using poise::stability::Stability;
using poise::stability::stability_at;

namespace {

struct Rng {
  std::mt19937 gen{20261212u};
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); }
  FT rational(int lo, int hi, int den = 4) { return FT(integer(lo * den, hi * den)) / FT(den); }
  bool coin() { return integer(0, 1) == 1; }
};

// a normal of rational length (Pythagorean), pointing up-ish, leaning to `side` (−1 left, +1 right, 0 any)
Vector2 pythagorean_normal(Rng& r, int side) {
  static const int P[][2] = {{3, 4}, {4, 3}, {5, 12}, {12, 5}, {8, 15}, {7, 24}, {20, 21}};
  const auto& p = P[r.integer(0, 6)];
  int s = side == 0 ? (r.coin() ? 1 : -1) : side;
  int k = r.integer(1, 3);
  return Vector2(FT(s * p[0] * k), FT(p[1] * k));
}

Curve random_curve(Rng& r, bool body) {
  int kind = r.integer(0, 3);
  if (kind == 0) return Curve::corner();
  if (kind == 1) return Curve::line();
  FT rad = r.rational(1, 6, 4);
  bool convex = kind == 2;
  // body convex: +r; ground convex: −r
  return Curve::arc(((convex == body) ? FT(1) : FT(-1)) * rad);
}

Contact random_contact(Rng& r, const Point2& C, const Vector2& n, const FT& mu) {
  for (;;) {
    Contact c = point_contact(C.x(), C.y(), n.x(), n.y(), mu, random_curve(r, true), random_curve(r, false));
    if (poise::stability::contact_curvature(c) == ContactCurvature::Admissible) {
      return c;
    }
  }
}

struct Counter {
  int scenes = 0, compared = 0, by_kind[4] = {0, 0, 0, 0};
};

void compare(const Scene& s, const Point2& G, Counter& k, bool& scene_counted) {
  std::optional<Stability> closed = closed_form_stability(s, G);
  if (!closed) {
    return;
  }
  Stability general = stability_at(s, G).stability;
  INFO("scene " << k.scenes << " CG (" << poise::geom::to_rational_string(G.x()) << ", "
                << poise::geom::to_rational_string(G.y()) << ")");
  REQUIRE(to_string(general) == to_string(*closed));
  ++k.compared;
  ++k.by_kind[static_cast<int>(general)];
  if (!scene_counted) {
    ++k.scenes;
    scene_counted = true;
  }
}

}  // namespace

TEST_CASE("closed_form_stability: agrees with the general routine on random scenes", "[stability]") {
  Rng r;
  Counter k;
  for (int iter = 0; iter < 1300; ++iter) {
    Scene s = unit_weight_scene();
    std::vector<Point2> cgs;
    const int type = iter % 5;
    if (type == 0) {
      // §4.2: one frictional contact; CG on the vertical through C, at random heights and at J_g
      Point2 C(r.rational(-2, 2), r.rational(-2, 2));
      Vector2 n = pythagorean_normal(r, 0);
      FT tb = CGAL::abs(n.x() / n.y());
      FT mu = r.integer(0, 3) == 0 ? tb : r.rational(0, 2, 8) + (FT(1) / FT(8));  // sometimes exactly on the edge
      add(s, random_contact(r, C, n, mu));
      FT yj = poise::stability::rolling_inflection_circle(s.contacts[0]).J_g().y();
      cgs = {Point2(C.x(), yj), Point2(C.x(), yj + (FT(1) / FT(7))), Point2(C.x(), yj - (FT(1) / FT(3))),
             Point2(C.x(), r.rational(-3, 3)), Point2(C.x() + (FT(1) / FT(5)), yj)};
    } else if (type == 1) {
      // §4.3: one frictionless contact with a vertical normal; heights around ρ_m
      Point2 C(r.rational(-2, 2), r.rational(-2, 2));
      add(s, random_contact(r, C, Vector2(0, r.integer(1, 3)), 0));
      FT rm = s.contacts[0].body.is_arc() ? s.contacts[0].body.rho : FT(0);
      cgs = {Point2(C.x(), C.y() + rm), Point2(C.x(), C.y() + rm - (FT(1) / FT(9))), Point2(C.x(), C.y() + rm + (FT(1) / FT(9))),
             Point2(C.x(), r.rational(-3, 3))};
    } else if (type == 2) {
      // §4.4: two frictionless contacts with normals leaning to opposite sides; CG on x = x_O
      Point2 C1(r.rational(-2, 0), r.rational(-1, 1)), C2(r.rational(1, 3), r.rational(-1, 1));
      add(s, random_contact(r, C1, pythagorean_normal(r, +1), 0));
      add(s, random_contact(r, C2, pythagorean_normal(r, -1), 0));
      auto ic = poise::stability::four_bar_inflection_circle(s.contacts[0], s.contacts[1]);
      FT yj = ic.J_g().y(), xo = ic.pole_W.x();
      cgs = {Point2(xo, yj), Point2(xo, yj - (FT(1) / FT(11))), Point2(xo, yj + (FT(1) / FT(11))), Point2(xo, r.rational(-4, 4)),
             Point2(xo + (FT(1) / FT(3)), yj)};
    } else if (type == 3) {
      // §4.4 degenerate case 1: parallel vertical normals; the stability boundary is a vertical line
      FT x1 = r.rational(-2, 0), x2 = x1 + r.rational(1, 3);
      add(s, random_contact(r, Point2(x1, r.rational(-1, 1)), Vector2(0, r.integer(1, 2)), 0));
      add(s, random_contact(r, Point2(x2, r.rational(-1, 1)), Vector2(0, r.integer(1, 2)), 0));
      for (int j = 0; j < 4; ++j) {
        cgs.push_back(Point2(x1 + (x2 - x1) * FT(r.integer(1, 15)) / FT(16), r.rational(-3, 3)));
      }
    } else {
      // §4.6: two frictional contacts; CGs across the strip, on the pivot verticals and at the strip ends
      Point2 C1(r.rational(-2, 0), r.rational(-1, 1)), C2(r.rational(1, 3), r.rational(-1, 2));
      add(s, random_contact(r, C1, pythagorean_normal(r, 0), r.rational(0, 2, 4) + (FT(1) / FT(4))));
      add(s, random_contact(r, C2, pythagorean_normal(r, 0), r.rational(0, 2, 4) + (FT(1) / FT(4))));
      auto region = poise::stability::equilibrium_region(s);
      std::vector<FT> xs{C1.x(), C2.x(), r.rational(-3, 4)};
      if (region.kind != poise::stability::EquilibriumRegion::Kind::Empty && region.x_lo() && region.x_hi()) {
        FT lo = *region.x_lo(), hi = *region.x_hi();
        xs.insert(xs.end(), {lo, hi, (lo + hi) / 2, lo + (hi - lo) / 7});
      }
      for (const FT& x : xs) {
        cgs.push_back(Point2(x, r.rational(-2, 3)));
      }
      cgs.push_back(Point2(C1.x(), C1.y()));
      cgs.push_back(Point2(C2.x(), C2.y() + poise::stability::rolling_inflection_circle(s.contacts[1]).J_W.y()));
    }
    bool counted = false;
    for (const Point2& G : cgs) {
      compare(s, G, k, counted);
    }
  }
  INFO("stable " << k.by_kind[0] << ", unstable " << k.by_kind[1] << ", critical " << k.by_kind[2] << ", none "
                 << k.by_kind[3]);
  CHECK(k.scenes >= 1000);
  CHECK(k.by_kind[0] > 100);
  CHECK(k.by_kind[1] > 100);
  CHECK(k.by_kind[2] > 100);
  CHECK(k.by_kind[3] > 50);
  WARN("closed forms vs general routine: " << k.compared << " CGs on " << k.scenes << " scenes agree (stable "
                                           << k.by_kind[0] << ", unstable " << k.by_kind[1] << ", critical "
                                           << k.by_kind[2] << ", none " << k.by_kind[3] << ")");
}

TEST_CASE("rolling_inflection_circle: limits of d", "[stability]") {
  // corner: d = 0; f flat: d = ρ_m; m flat on a convex bump ρ_f = −2: d = 2; non-unit normal (0, 5)
  CHECK(poise::stability::rolling_inflection_circle(point_contact(0, 0, 0, 1, 1, Curve::corner(), Curve::line()))
            .J_W == Vector2(0, 0));
  CHECK(poise::stability::rolling_inflection_circle(point_contact(0, 0, 0, 5, 1, Curve::arc(2), Curve::line()))
            .J_W == Vector2(0, 2));
  CHECK(poise::stability::rolling_inflection_circle(point_contact(0, 0, 0, 5, 1, Curve::line(), Curve::arc(-2)))
            .J_W == Vector2(0, 2));
}
