// Exact stability regions. Expected pieces are the theory's (§4.2 half-line below J_g, §4.4 below J_g,
// §4.6/T16 first-order strip (0, 1) with the §4.2 corner-pivot half-lines y < y_i on x = x_i, T13 x < 1);
// the assembly is also checked pointwise against stability_at on grids of exact CGs (membership must equal
// "stable" everywhere, boundaries included).
#include "poise/stability/stability_region.hpp"

#include <random>

#include <catch2/catch.hpp>

#include "scene_builders.hpp"

using namespace poise::test;
using poise::stability::contains;
using poise::stability::Stability;
using poise::stability::stability_at;
using poise::stability::stability_region;
using poise::stability::StabilityPiece;
using Kind = StabilityPiece::Kind;

namespace {

// a half-line of x = x0 from −∞ up to (x0, y1), end excluded
void require_half_line_below(const StabilityPiece& p, const FT& x0, const FT& y1) {
  CHECK(p.kind == Kind::HalfLine);
  REQUIRE(p.x);
  CHECK(*p.x == x0);
  CHECK_FALSE(p.from_W);
  REQUIRE(p.to_W);
  CHECK(*p.to_W == Point2(x0, y1));
  CHECK_FALSE(p.to_closed);
}

void require_pointwise(const Scene& s, const FT& x0, const FT& x1, const FT& y0, const FT& y1, int n) {
  auto region = stability_region(s);
  CHECK(region.complete);
  auto eq = poise::stability::equilibrium_region(s);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      Point2 G(x0 + (x1 - x0) * FT(i) / FT(n), y0 + (y1 - y0) * FT(j) / FT(n));
      INFO("CG (" << poise::geom::to_rational_string(G.x()) << ", " << poise::geom::to_rational_string(G.y())
                  << ")");
      CHECK(contains(region, G) == (stability_at(s, eq, G).stability == Stability::Stable));
    }
  }
}

}  // namespace

TEST_CASE("stability_region: T1 and T8 half-lines below J_g", "[stability]") {
  auto r1 = stability_region(one(point_contact(0, 0, 0, 1, q("1/2"), Curve::arc(1), Curve::line())));
  REQUIRE(r1.pieces.size() == 1);
  require_half_line_below(r1.pieces[0], 0, 1);
  bool circle = false;
  for (const auto& m : r1.modes) {
    circle = circle || (m.inflection_circle_W && m.inflection_circle_W->center() == Point2(0, q("1/2")) &&
                        m.inflection_circle_W->squared_radius() == q("1/4"));
  }
  CHECK(circle);  // rolling: circle on the diameter C J_g = (0,0)-(0,1)
  auto r8 = stability_region(two(point_contact(0, 0, 3, 4, 0, Curve::arc(5), Curve::line()),
                                 point_contact(3, 0, -3, 4, 0, Curve::arc(4), Curve::line())));
  REQUIRE(r8.pieces.size() == 1);
  require_half_line_below(r8.pieces[0], q("3/2"), q("9/2"));
  auto r11 = stability_region(two(point_contact(-1, 0, 1, 1, 0, Curve::line(), Curve::corner()),
                                  point_contact(1, 0, -1, 1, 0, Curve::line(), Curve::corner())));
  REQUIRE(r11.pieces.size() == 1);
  require_half_line_below(r11.pieces[0], 0, 3);
}

TEST_CASE("stability_region: T4, T5 frictionless half-lines and T2 empty", "[stability]") {
  // §4.3: below the m-centre when k_m k_f > 0; rocking stone (k_m k_f < 0): empty
  auto r4 = stability_region(one(point_contact(0, 0, 0, 1, 0, Curve::arc(1), Curve::arc(3))));
  REQUIRE(r4.pieces.size() == 1);
  require_half_line_below(r4.pieces[0], 0, 1);
  auto r5 = stability_region(one(point_contact(0, 0, 0, 1, 0, Curve::arc(-2), Curve::arc(q("-1/2")))));
  REQUIRE(r5.pieces.size() == 1);
  require_half_line_below(r5.pieces[0], 0, -2);
  auto r2 = stability_region(one(point_contact(0, 0, 0, 1, 0, Curve::arc(1), Curve::arc(-2))));
  CHECK(r2.pieces.empty());
  CHECK(r2.complete);
}

TEST_CASE("stability_region: T16 frictional stairs", "[stability]") {
  Scene s = two(point_contact(0, 0, 0, 1, 2), point_contact(1, 1, 0, 1, 2));
  auto r = stability_region(s);
  REQUIRE(r.pieces.size() == 3);
  require_half_line_below(r.pieces[0], 0, 0);
  CHECK(r.pieces[1].kind == Kind::Band);
  REQUIRE(r.pieces[1].x_lo);
  REQUIRE(r.pieces[1].x_hi);
  CHECK(*r.pieces[1].x_lo == 0);
  CHECK(*r.pieces[1].x_hi == 1);
  require_half_line_below(r.pieces[2], 1, 1);
  require_pointwise(s, q("-0.5"), q("1.5"), -1, 2, 8);
}

TEST_CASE("stability_region: T13 parallel normals", "[stability]") {
  Scene s = two(point_contact(0, 0, 0, 1, 0, Curve::arc(1), Curve::arc(4)),
                point_contact(2, 0, 0, 1, 0, Curve::arc(1), Curve::arc(-2)));
  auto r = stability_region(s);
  bool band = false;
  for (const auto& p : r.pieces) {
    if (p.kind == Kind::Band) {
      band = true;
      REQUIRE(p.x_lo);
      REQUIRE(p.x_hi);
      CHECK(*p.x_lo == 0);
      CHECK(*p.x_hi == 1);  // stable iff x_G < 1 (theory L)
    }
  }
  CHECK(band);
  require_pointwise(s, 0, 2, -2, 2, 8);
}

TEST_CASE("stability_region: pointwise agreement on mixed scenes", "[stability]") {
  // two point feet (T15a), floor plus ceiling (T15h), the authors' stairs with F (T15c), and a frictionless
  // rocker next to a frictional corner
  require_pointwise(two(point_contact(0, 0, 0, 1, q("1/2")), point_contact(1, 0, 0, 1, q("1/2"))), -1, 2, -1, 1, 6);
  require_pointwise(two(point_contact(0, 0, 0, 1, 0), point_contact(2, 1, 0, -1, 0)), -2, 1, -1, 1, 6);
  Scene st = two(point_contact(0, 0, 0, 1, q("0.4")), point_contact(1, 1, 0, 1, q("0.41")));
  add_force(st, q("0.2"), 0, 0, q("0.1"));
  require_pointwise(st, q("-0.1"), q("1.3"), -1, 1, 7);
  require_pointwise(two(point_contact(0, 0, 3, 4, 0, Curve::arc(5), Curve::line()),
                        point_contact(3, 0, 0, 1, q("1/2"))),
                    -1, 4, -1, 5, 6);
}

TEST_CASE("stability_region: no equilibrium gives no pieces", "[stability]") {
  auto r = stability_region(two(point_contact(0, 0, 3, 4, 0), point_contact(1, 0, 4, 3, 0)));
  CHECK(r.pieces.empty());
  CHECK(r.equilibrium.kind == poise::stability::EquilibriumRegion::Kind::Empty);
}

TEST_CASE("stability_region: tilted load lines (force attached at the CG)", "[stability]") {
  // the load L = (1/5, −1) is not vertical: the equilibrium set is a tilted line (one contact) or a tilted
  // strip (two feet); membership must still equal "stable" pointwise
  Scene a = one(point_contact(0, 0, 0, 1, q("1/2"), Curve::arc(1), Curve::line()));
  add_force_at_cg(a, q("1/5"), 0);
  auto ra = stability_region(a);
  REQUIRE(ra.pieces.size() == 1);
  CHECK(ra.pieces[0].kind == Kind::HalfLine);
  REQUIRE(ra.pieces[0].to_W);
  CHECK(*ra.pieces[0].to_W == Point2(q("-5/26"), q("25/26")));  // J_g on the tilted load line (by hand)
  for (const char* t : {"-1", "0", "1/2", "25/26", "1", "2"}) {
    Point2 G(q("-1/5") * q(t), q(t));
    CHECK(contains(ra, G) == (stability_at(a, G).stability == Stability::Stable));
  }
  Scene b = two(point_contact(0, 0, 0, 1, q("1/2")), point_contact(1, 0, 0, 1, q("1/2")));
  add_force_at_cg(b, q("1/5"), 0);
  require_pointwise(b, -1, 2, -1, 2, 6);
}

TEST_CASE("stability_region: pointwise agreement on random scenes", "[stability]") {
  // random rational scenes with 2–3 contacts (corners/lines/arcs, some frictionless); the region's pieces
  // must contain exactly the grid CGs (including the region's own boundary abscissae) that stability_at
  // calls stable
  std::mt19937 gen(7u);
  auto ri = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); };
  static const int P[][2] = {{0, 1}, {3, 4}, {-3, 4}, {4, 3}, {-4, 3}, {5, 12}, {-5, 12}};
  int checked = 0;
  for (int iter = 0; iter < 40; ++iter) {
    Scene s = unit_weight_scene();
    const int n = 2 + iter % 2;
    for (int k = 0; k < n; ++k) {
      const auto& d = P[ri(0, 6)];
      FT mu = ri(0, 2) == 0 ? FT(0) : FT(ri(1, 8)) / FT(4);
      int shape = ri(0, 2);
      Curve body = shape == 0 ? Curve::corner() : (shape == 1 ? Curve::arc(FT(ri(1, 8)) / FT(4)) : Curve::line());
      Curve ground = shape == 2 ? Curve::corner() : (ri(0, 1) ? Curve::line() : Curve::arc(-FT(ri(1, 8)) / FT(4)));
      add(s, point_contact(FT(ri(-4, 4)) / FT(2), FT(ri(-2, 2)) / FT(2), d[0], d[1], mu, body, ground));
    }
    auto region = stability_region(s);
    if (!region.complete) {
      continue;
    }
    std::vector<FT> xs{FT(-3), FT(0), FT(3)};
    for (const auto& p : region.pieces) {
      for (const auto& x : {p.x_lo, p.x_hi, p.x}) {
        if (x) xs.push_back(*x);
      }
    }
    auto eq = poise::stability::equilibrium_region(s);
    if (eq.x_lo()) xs.push_back(*eq.x_lo());
    if (eq.x_hi()) xs.push_back(*eq.x_hi());
    if (eq.x_lo() && eq.x_hi()) xs.push_back((*eq.x_lo() + *eq.x_hi()) / 2);
    for (const FT& x : xs) {
      for (int j = -2; j <= 3; ++j) {
        Point2 G(x, FT(j) / FT(2));
        INFO("scene " << iter << " CG (" << poise::geom::to_rational_string(G.x()) << ", "
                      << poise::geom::to_rational_string(G.y()) << ")");
        CHECK(contains(region, G) == (stability_at(s, eq, G).stability == Stability::Stable));
        ++checked;
      }
    }
  }
  CHECK(checked > 500);
}
