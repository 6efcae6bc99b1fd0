// Stability regions and certificates of scenes whose curvature terms are irrational (arcs of rational radius
// on normals of irrational length: σ in Q(√5)). Independent routes: closed forms derived by hand in the
// comments (an algebraic number is checked by its minimal polynomial and sign), and the exact per-CG verdict
// stability_at sampled at rational CGs on both sides of every algebraic bound (within 1/1000 of it, by
// rational_between) and inside every piece.
#include <catch2/catch.hpp>

#include "poise/core/check.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/stability/certify.hpp"
#include "poise/stability/classifiers.hpp"
#include "poise/stability/inflection_circle.hpp"
#include "poise/stability/stability_region.hpp"
#include "poise/testing.hpp"

#include "scene_builders.hpp"

using namespace poise::test;
using poise::geom::Root;
using poise::geom::rational_between;
namespace st = poise::stability;
using st::Stability;
using Kind = st::StabilityPiece::Kind;

namespace {

// a disc of radius 1 (body arc) resting at the origin on a slope of normal (1, 2) (|n| = √5), μ = 1
Scene disc_on_slope() { return one(point_contact(0, 0, 1, 2, 1, Curve::arc(1), Curve::line())); }

// the disc on the slope and a second disc of radius 1/2 on flat ground at x = 2
Scene two_discs() {
  return two(point_contact(0, 0, 1, 2, 1, Curve::arc(1), Curve::line()),
             point_contact(2, 0, 0, 1, 1, Curve::arc(q("1/2")), Curve::line()));
}

// a symmetric V of two frictionless round feet (radius 1) at (∓1, 0) on slopes of normals (±1, 2)
Scene v_groove_sqrt5() {
  return two(point_contact(-1, 0, 1, 2, 0, Curve::arc(1), Curve::line()),
             point_contact(1, 0, -1, 2, 0, Curve::arc(1), Curve::line()));
}

const Root eps = Root(FT(1) / FT(1000));

// rationals within 1/1000 below and above an algebraic number (never equal to it unless rational)
std::vector<FT> around(const Root& x) {
  std::vector<FT> v{rational_between(x - eps, x), rational_between(x, x + eps)};
  if (std::optional<FT> r = poise::geom::rational_value(x)) {
    v.push_back(*r);
  }
  return v;
}

// the region, its map and its classifier against stability_at at every CG given
std::size_t check_cgs(const Scene& s, const st::StabilityRegion& region, const std::vector<Point2>& G) {
  const st::StabilityClassifier cls(region);
  const st::EquilibriumRegion& R = region.equilibrium;
  std::size_t n = 0;
  for (const Point2& g : G) {
    INFO("G = (" << poise::geom::to_rational_string(g.x()) << ", " << poise::geom::to_rational_string(g.y())
                 << ")");
    const Stability v = st::stability_at(s, R, g).stability;
    CHECK(st::contains(region, g) == (v == Stability::Stable));
    CHECK(cls.contains(g) == (v == Stability::Stable));
    const std::optional<Stability> m = st::map_verdict(region, g);
    REQUIRE(m);
    CHECK(to_string(*m) == to_string(v));
    REQUIRE(cls.classify(g));
    CHECK(to_string(*cls.classify(g)) == to_string(v));
    ++n;
  }
  return n;
}

// CGs on both sides of every bound of the region and its map, on the map's lines near every root, and on a
// grid
std::vector<Point2> probes(const st::StabilityRegion& region, int grid) {
  const st::EquilibriumRegion& R = region.equilibrium;
  const Vector2 up = -R.L_W;
  std::vector<FT> across;
  for (const auto& l : region.verdicts.lines) {
    for (const FT& s : around(l.s_root ? *l.s_root : Root(l.s))) across.push_back(s);
  }
  for (const auto& p : region.pieces) {
    for (const auto& b : {st::band_lo(p), st::band_hi(p)}) {
      if (b) for (const FT& s : around(*b)) across.push_back(s);
    }
  }
  std::vector<Point2> G;
  for (const FT& s : across) {
    for (int t = -2; t <= 3; ++t) G.push_back(R.point_on_bound(s) + FT(t) / FT(2) * up);
  }
  for (const auto& l : region.verdicts.lines) {
    if (l.s_root && !poise::geom::rational_value(*l.s_root)) continue;  // an irrational line: no rational CG
    const Point2 P = R.point_on_bound(l.s);
    std::vector<FT> taus{FT(0), FT(-3), FT(3)};
    for (const Root& r : l.roots_root) {
      for (const FT& t : around(r)) taus.push_back(t);
    }
    for (const FT& r : l.roots) {
      for (const FT& t : around(Root(r))) taus.push_back(t);
    }
    for (const FT& t : taus) G.push_back(P + t * up);
  }
  for (int i = -grid; i <= grid; ++i) {
    for (int j = -grid; j <= grid; ++j) G.emplace_back(FT(i) / FT(4), FT(j) / FT(4));
  }
  return G;
}

}  // namespace

TEST_CASE("stability region in Q(sqrt 5): the disc on a slope, a half-line below an algebraic end", "[stability]") {
  // By hand (second_order_algebraic.cpp): the CG G = (0, h) on the load line through the contact is held
  // (tan 1/2 ≤ μ); rolling gives V̈/W = 2/√5 − h, so the region is the half-line x = 0, h < 2√5/5, the end
  // (0, 2√5/5) open (the value vanishes there: not stable). 2√5/5 is the positive root of y² = 4/5.
  const Scene s = disc_on_slope();
  const st::StabilityRegion r = st::stability_region(s);
  CHECK(r.complete);
  CHECK(r.notes.empty());
  REQUIRE(r.pieces.size() == 1);
  const st::StabilityPiece& p = r.pieces[0];
  CHECK(p.kind == Kind::HalfLine);
  REQUIRE(p.x);
  CHECK(*p.x == 0);
  CHECK_FALSE(p.from_W);
  CHECK_FALSE(p.from_root);
  CHECK_FALSE(p.to_W);  // irrational end: only its exact algebraic form
  REQUIRE(p.to_root);
  CHECK(p.to_root->x == Root(0));
  CHECK(p.to_root->y * p.to_root->y == Root(FT(4) / FT(5)));
  CHECK(CGAL::is_positive(p.to_root->y));
  CHECK_FALSE(p.to_closed);
  CHECK(poise::geom::to_exact_string(p.to_root->y) == "2/5*sqrt(5)");
  CHECK(check_cgs(s, r, probes(r, 4)) > 80);
}

TEST_CASE("stability region in Q(sqrt 5): two discs, pointwise against stability_at", "[stability]") {
  const Scene s = two_discs();
  const st::StabilityRegion r = st::stability_region(s);
  CHECK(r.complete);
  for (const auto& p : r.pieces) {
    INFO(st::describe_kind(p));
  }
  CHECK(check_cgs(s, r, probes(r, 8)) > 300);
}


TEST_CASE("stability region in Q(sqrt 5): the frictionless V, against the four-bar's closed form", "[stability]") {
  // By hand (statics.md §4.4): the normal lines meet at O = (0, 2) = C_i + 1·N_i (τ = 1); for a body arc on
  // a line J·N = (σ_m − τ)|N|² with σ_m = 1/√5, so J·N_1 = 2 J_y = √5 − 5 (J_x = 0 by symmetry) and
  // J_g = O + J_y ŷ = (0, (√5 − 1)/2) ≈ 0.618, the positive root of y² + y − 1 = 0. The equilibrium
  // region is the line x = 0 through O; stable iff y_G < (√5 − 1)/2 (the end open: critical there).
  const Scene s = v_groove_sqrt5();
  const st::StabilityRegion r = st::stability_region(s);
  CHECK(r.complete);
  REQUIRE(r.pieces.size() == 1);
  const st::StabilityPiece& p = r.pieces[0];
  CHECK(p.kind == Kind::HalfLine);
  CHECK_FALSE(st::piece_from(p));
  REQUIRE(p.to_root);
  const Root y = p.to_root->y;
  CHECK(p.to_root->x == Root(0));
  CHECK(y * y + y - Root(1) == Root(0));
  CHECK(CGAL::is_positive(y));
  CHECK_FALSE(p.to_closed);
  // the second route, sharing no code with stability_region/stability_at: closed_form_stability (Euler–
  // Savary intercepts in the field) at rational CGs on both sides of the end and along the line
  const st::InflectionCircleRoot ic = st::four_bar_inflection_circle_root(s.contacts[0], s.contacts[1]);
  CHECK(ic.J_g().y == y);
  for (const FT& h : {FT(-3), FT(0), FT(1) / FT(2), rational_between(y - eps, y), rational_between(y, y + eps),
                      FT(1), FT(5)}) {
    const Point2 G(0, h);
    const std::optional<Stability> cf = st::closed_form_stability(s, G);
    REQUIRE(cf);
    CHECK(st::contains(r, G) == (*cf == Stability::Stable));
    CHECK((st::stability_at(s, G).stability == Stability::Stable) == (*cf == Stability::Stable));
  }
  CHECK(check_cgs(s, r, probes(r, 4)) > 60);
}


TEST_CASE("inflection circles of irrational-sigma contacts against their closed forms", "[stability]") {
  // Rolling a disc of radius ρ = 1 on a line: the inflection pole is the disc's centre C + ρ n̂ (the circle
  // on the diameter from C to the centre, §4.2 with d = ρ_m), n̂ = (1, 2)/√5: J = (√5/5, 2√5/5), centre J/2,
  // squared radius ρ²/4 = 1/4, J_g = (0, 2√5/5).
  const Scene s = disc_on_slope();
  CHECK_THROWS_AS(st::rolling_inflection_circle(s.contacts[0]), poise::InvalidArgument);
  const st::InflectionCircleRoot ic = st::rolling_inflection_circle_root(s.contacts[0]);
  const Root r5 = poise::geom::sqrt_root(FT(5));
  CHECK(ic.pole_W.x == Root(0));
  CHECK(ic.pole_W.y == Root(0));
  CHECK(ic.inflection_pole().x == r5 / FT(5));
  CHECK(ic.inflection_pole().y == r5 * FT(2) / FT(5));
  CHECK(ic.centre().x == r5 / FT(10));
  CHECK(ic.centre().y == r5 / FT(5));
  CHECK(ic.squared_radius() == Root(FT(1) / FT(4)));
  CHECK(ic.J_g().y == r5 * FT(2) / FT(5));
  // the general routine's mode carries the same circle (second route: stability_at's Euler–Savary data)
  const st::StabilityVerdict v = st::stability_at(s, Point2(0, FT(1) / FT(2)));
  bool seen = false;
  for (const st::MotionMode& m : v.modes) {
    if (m.inflection_centre_root && m.inflection_radius_squared_root) {
      seen = true;
      CHECK(m.inflection_centre_root->x == ic.centre().x);
      CHECK(m.inflection_centre_root->y == ic.centre().y);
      CHECK(*m.inflection_radius_squared_root == ic.squared_radius());
    }
  }
  CHECK(seen);
  // a rational contact gives the rational circle through the root entry point too
  const Contact flat = point_contact(0, 0, 0, 1, 1, Curve::arc(2), Curve::line());
  const st::InflectionCircle rc = st::rolling_inflection_circle(flat);
  const st::InflectionCircleRoot rr = st::rolling_inflection_circle_root(flat);
  CHECK(rr.J_g().y == Root(rc.J_g().y()));
  CHECK(rr.squared_radius() == Root(rc.circle().squared_radius()));
}


TEST_CASE("certify in Q(sqrt 5): boxes below, across and above the algebraic end", "[stability]") {
  // the disc on the slope: stable on x = 0 for y < 2√5/5 ≈ 0.8944 (first test case)
  const Scene s = disc_on_slope();
  const st::Certificate below = st::certify(s, poise::cg_box("0", "-1", "0", "0.894"));
  CHECK(below.certified);
  for (const char* top : {"0.895", "1", "3"}) {
    const st::CgBox b = poise::cg_box("0", "0", "0", top);
    const st::Certificate c = st::certify(s, b);
    CHECK_FALSE(c.certified);
    // a rational counterexample just past the irrational end, re-checked by stability_at
    REQUIRE(c.counterexample);
    const Point2& G = c.counterexample->p_WG;
    CHECK(b.contains(G));
    CHECK(Root(G.y()) > Root(FT(2) / FT(5)) * poise::geom::sqrt_root(FT(5)));
    CHECK(st::stability_at(s, G).stability != Stability::Stable);
  }
  // off the equilibrium line: a box of positive width is never certified
  CHECK_FALSE(st::certify(s, poise::cg_box("-0.1", "0", "0.1", "0.5")).certified);
}


TEST_CASE("stability region in Q(sqrt 2, sqrt 5): a frictionless V of two square classes", "[stability]") {
  // The V-groove of second_order_algebraic.cpp (normals (1, 2) and (−1, 3), radii 1/2 and 1/3): by hand,
  // stable on the vertical x = 3/5 through the pole O = (3/5, 6/5) iff G_y < X_y = (√5/2 + √10/3 − 1)/5
  // ≈ 0.2344 (the elliptical trammel), the end open. A second closed form: the four-bar's J_g (§4.4).
  const Scene s = two(point_contact(0, 0, 1, 2, 0, Curve::arc(q("1/2")), Curve::line()),
                      point_contact(1, 0, -1, 3, 0, Curve::arc(q("1/3")), Curve::line()));
  const Root X_y = (poise::geom::sqrt_root(FT(5)) / FT(2) + poise::geom::sqrt_root(FT(10)) / FT(3) - FT(1)) / FT(5);
  CHECK(st::four_bar_inflection_circle_root(s.contacts[0], s.contacts[1]).J_g().y == X_y);
  const st::StabilityRegion r = st::stability_region(s);
  CHECK(r.complete);
  REQUIRE(r.pieces.size() == 1);
  const st::StabilityPiece& p = r.pieces[0];
  CHECK(p.kind == Kind::HalfLine);
  REQUIRE(p.x);
  CHECK(*p.x == q("3/5"));
  CHECK_FALSE(st::piece_from(p));
  REQUIRE(p.to_root);
  CHECK(p.to_root->x == Root(q("3/5")));
  CHECK(p.to_root->y == X_y);
  CHECK_FALSE(p.to_closed);
  CHECK(check_cgs(s, r, probes(r, 4)) > 60);
  // certify: just below and across the end
  CHECK(st::certify(s, poise::cg_box("3/5", "-1", "3/5", "0.234")).certified);
  const st::Certificate c = st::certify(s, poise::cg_box("3/5", "0", "3/5", "0.235"));
  CHECK_FALSE(c.certified);
  REQUIRE(c.counterexample);
  CHECK(Root(c.counterexample->p_WG.y()) > X_y);
}


TEST_CASE("stability region in Q(sqrt 2, sqrt 5): two rolling discs of two square classes", "[stability]") {
  // A disc of radius 1 on the (1, 2) slope at the origin and one of radius 1/2 on a (−1, 3) slope at (2, 0),
  // friction 1. By hand (§4.2, d = ρ_m): rolling on c_i lifting the other is neutral at first order only on
  // the vertical through C_i, where it is stable below J_g = C_i + ρ_i (n_y,i/|n_i|) ŷ: y < 2√5/5 at x = 0
  // and y < (1/2)(3/√10) = 3√10/20 at x = 2; the pointwise check covers the rest of the plane.
  const Scene s = two(point_contact(0, 0, 1, 2, 1, Curve::arc(1), Curve::line()),
                      point_contact(2, 0, -1, 3, 1, Curve::arc(q("1/2")), Curve::line()));
  const Root r5 = poise::geom::sqrt_root(FT(5)), r10 = poise::geom::sqrt_root(FT(10));
  const st::StabilityRegion r = st::stability_region(s);
  CHECK(r.complete);
  std::vector<Root> ends;
  for (const st::StabilityPiece& p : r.pieces) {
    INFO(st::describe_kind(p));
    if (p.kind == Kind::HalfLine && p.to_root) {
      ends.push_back(p.to_root->y);
    }
  }
  CHECK(std::find(ends.begin(), ends.end(), r5 * FT(2) / FT(5)) != ends.end());
  CHECK(std::find(ends.begin(), ends.end(), r10 * FT(3) / FT(20)) != ends.end());
  CHECK(check_cgs(s, r, probes(r, 8)) > 300);
}
