// Second-order stability verdicts for the theory cases §5 T1–T6, T8–T13, T16, T17. Every expected number is
// the theory's (labels there: R = explicit rolling parametrisation, L = exact gap functions with the
// Lagrangian Hessian, E = generator enumeration) or, where marked, recomputed by hand in a comment from the
// closed forms (§4.2 d cosβ − h, §4.3 Den(λ) matrix, §4.4 Euler–Savary intercepts). Eigenvalues are
// compared through the exact characteristic polynomial of the form; irrational ones within 1e-12.
#include "poise/stability/stability_at.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "poise/core/check.hpp"
#include "poise/stability/inflection_circle.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::stability::second_order_form;
using poise::stability::Stability;
using poise::stability::stability_at;
using poise::stability::StabilityVerdict;
using poise::geom::to_rational_string;

namespace {

// V̈/W of the unique 1-D second-order sample (a rolling or four-bar mode)
FT second_order_value(const StabilityVerdict& v) {
  const StabilityVerdict::SecondOrderSample* found = nullptr;
  for (const auto& s : v.second_order) {
    if (s.dim == 1) {
      found = &s;
    }
  }
  REQUIRE(found != nullptr);
  return found->value;
}

// characteristic polynomial λ² − tr λ + det of a 2×2 form
void require_char_poly(const poise::stability::SecondOrderForm& f, const FT& trace, const FT& det) {
  REQUIRE(f.first_order_vanishes);
  REQUIRE(f.matrix.size() == 2);
  CHECK(f.matrix[0][0] + f.matrix[1][1] == trace);
  CHECK(f.matrix[0][0] * f.matrix[1][1] - f.matrix[0][1] * f.matrix[1][0] == det);
}

double min_eig(const poise::stability::SecondOrderForm& f) {
  double a = poise::geom::to_double(f.matrix[0][0]), b = poise::geom::to_double(f.matrix[0][1]),
         c = poise::geom::to_double(f.matrix[1][1]);
  return (a + c) / 2 - std::sqrt((a - c) * (a - c) / 4 + b * b);
}
double max_eig(const poise::stability::SecondOrderForm& f) {
  double a = poise::geom::to_double(f.matrix[0][0]), b = poise::geom::to_double(f.matrix[0][1]),
         c = poise::geom::to_double(f.matrix[1][1]);
  return (a + c) / 2 + std::sqrt((a - c) * (a - c) / 4 + b * b);
}

Contact disc(const FT& rho_m, const FT& rho_f, const FT& mu, const FT& nx = 0, const FT& ny = 1) {
  return point_contact(0, 0, nx, ny, mu, Curve::arc(rho_m), rho_f == FT(0) ? Curve::line() : Curve::arc(rho_f));
}

}  // namespace

TEST_CASE("stability_at: T1 hemisphere on a floor", "[stability]") {
  // friction: d = 1, J_g = (0, 1); d²y_G/dθ² = d − h = 3/8 (theory R)
  Scene s = one(disc(1, 0, q("1/2")));
  auto v = stability_at(s, Point2(0, q("5/8")));
  CHECK(v.stability == Stability::Stable);
  CHECK(second_order_value(v) == q("3/8"));
  REQUIRE(v.deciding_mode == std::nullopt);
  bool jg = false;
  for (const auto& m : v.modes) {
    if (m.J_g_W) {
      CHECK(*m.J_g_W == Point2(0, 1));
      jg = true;
    }
  }
  CHECK(jg);
  REQUIRE(v.s_lim_minus_s);
  CHECK(*v.s_lim_minus_s == q("3/8"));
  CHECK(stability_at(s, Point2(0, 1)).stability == Stability::Critical);  // boundary h = 1
  CHECK(stability_at(s, Point2(0, q("1.01"))).stability == Stability::Unstable);
  // frictionless: reduced Hessian eigenvalues {0, 3/8} (theory L): stable modulo the neutral slide
  Scene f = one(disc(1, 0, 0));
  auto form = second_order_form(f, Point2(0, q("5/8")), {0});
  require_char_poly(form, q("3/8"), 0);
  auto vf = stability_at(f, Point2(0, q("5/8")));
  CHECK(vf.stability == Stability::Stable);
  REQUIRE(vf.neutral.size() == 1);
  CHECK(vf.neutral[0].find("slide") != std::string::npos);
  CHECK(stability_at(f, Point2(0, 1)).stability == Stability::Critical);
  CHECK(stability_at(f, Point2(0, 2)).stability == Stability::Unstable);
}

TEST_CASE("stability_at: T2 rocking stone", "[stability]") {
  // k_m = 1, k_f = −1/2 (ρ_f = −2): d = 2/3, J_g = (0, 2/3)
  Scene s = one(disc(1, -2, q("1/2")));
  auto a = stability_at(s, Point2(0, q("1/2")));
  CHECK(a.stability == Stability::Stable);
  CHECK(second_order_value(a) == q("1/6"));
  auto b = stability_at(s, Point2(0, q("3/4")));
  CHECK(b.stability == Stability::Unstable);
  CHECK(second_order_value(b) == q("-1/12"));
  CHECK(b.reason.find("roll on c1") != std::string::npos);
  // frictionless: unstable for every h; h = 1/2 gives eigenvalues {−1/2, 1/3}: tr = −1/6, det = −1/6
  Scene f = one(disc(1, -2, 0));
  require_char_poly(second_order_form(f, Point2(0, q("1/2")), {0}), q("-1/6"), q("-1/6"));
  for (const char* h : {"-5", "-1/2", "0", "1/2", "3"}) {
    CHECK(stability_at(f, Point2(0, q(h))).stability == Stability::Unstable);
  }
}

TEST_CASE("stability_at: T3 tilted contact", "[stability]") {
  // n = (−3, 4) (|n| = 5): cosβ = 4/5, J_g at height d cosβ = 8/15; h = 1/2 gives 1/30 (theory R)
  Scene s = one(disc(1, -2, 1, -3, 4));
  auto v = stability_at(s, Point2(0, q("1/2")));
  CHECK(v.stability == Stability::Stable);
  CHECK(second_order_value(v) == q("1/30"));
  CHECK(stability_at(s, Point2(0, q("8/15"))).stability == Stability::Critical);
  CHECK(stability_at(one(disc(1, -2, q("1/2"), -3, 4)), Point2(0, q("1/2"))).stability == Stability::None);
  CHECK(stability_at(one(disc(1, -2, 0, -3, 4)), Point2(0, q("1/2"))).stability == Stability::None);
  // μ = 3/4 = tan β exactly: the force sits on a cone edge, so at most critical (scene-format.md)
  auto edge = stability_at(one(disc(1, -2, q("3/4"), -3, 4)), Point2(0, q("1/2")));
  CHECK(edge.stability == Stability::Critical);
}

TEST_CASE("stability_at: T4 disc in a bowl", "[stability]") {
  // r = 1 in a bowl R = 3 (ρ_f = +3): d = 3/2; h = 6/5 gives 3/10, CG path radius ρ_G = h²/(d − h) = 24/5
  Scene s = one(disc(1, 3, q("1/2")));
  auto v = stability_at(s, Point2(0, q("6/5")));
  CHECK(v.stability == Stability::Stable);
  CHECK(second_order_value(v) == q("3/10"));
  const FT h = q("6/5");
  CHECK(h * h / second_order_value(v) == q("24/5"));
  // frictionless: stable iff h < 1; form [[1/2, −1/2], [−1/2, 3/2 − h]] (Den(λ) of §4.3 in (P, N))
  Scene f = one(disc(1, 3, 0));
  auto f9 = second_order_form(f, Point2(0, q("9/10")), {0});
  require_char_poly(f9, q("11/10"), q("1/20"));
  CHECK_THAT(min_eig(f9), Catch::Matchers::WithinAbs(0.0475, 5e-5));  // theory: (0.0475, 1.0525)
  CHECK_THAT(max_eig(f9), Catch::Matchers::WithinAbs(1.0525, 5e-5));
  auto f11 = second_order_form(f, Point2(0, q("11/10")), {0});
  require_char_poly(f11, q("9/10"), q("-1/20"));
  CHECK_THAT(min_eig(f11), Catch::Matchers::WithinAbs(-0.0525, 5e-5));  // theory: (−0.0525, 0.9525)
  CHECK(stability_at(f, Point2(0, q("9/10"))).stability == Stability::Stable);
  CHECK(stability_at(f, Point2(0, 1)).stability == Stability::Critical);
  CHECK(stability_at(f, Point2(0, q("11/10"))).stability == Stability::Unstable);
  auto vmin = stability_at(f, Point2(0, q("9/10")));
  REQUIRE(vmin.min_eigenvalue);
  CHECK_THAT(*vmin.min_eigenvalue, Catch::Matchers::WithinAbs(0.5 * (1.1 - std::sqrt(1.01)), 1e-12));
  // Den(λ) at h = 6/5: λ²/2 − λ + 3/10, roots 1 ∓ √10/5; at h = 1/2: (λ² − 2λ + 2)/2
  auto den = poise::stability::den_family(s.contacts[0], q("6/5"));
  CHECK(den.a == q("1/2"));
  CHECK(den.b == -1);
  CHECK(den.c == q("3/10"));
  double disc_d = poise::geom::to_double(den.discriminant());
  CHECK_THAT((1 - std::sqrt(disc_d)) / 1.0, Catch::Matchers::WithinAbs(1 - std::sqrt(10.0) / 5, 1e-12));
  auto den2 = poise::stability::den_family(s.contacts[0], q("1/2"));
  CHECK(den2.a == q("1/2"));
  CHECK(den2.b == -1);
  CHECK(den2.c == 1);
}

TEST_CASE("stability_at: T5 ring on a peg", "[stability]") {
  // ring inner radius 2 (ρ_m = −2), peg 1/2 (ρ_f = −1/2): d = 2/3; frictionless stable iff h < −2
  Scene s = one(disc(-2, q("-1/2"), q("1/2")));
  CHECK(second_order_value(stability_at(s, Point2(0, q("1/2")))) == q("1/6"));
  CHECK(second_order_value(stability_at(s, Point2(0, q("-5/2")))) == q("19/6"));
  Scene f = one(disc(-2, q("-1/2"), 0));
  // form [[2/3, 4/3], [4/3, 2/3 − h]]: h = 1/2 → tr 5/6, det −5/3 (eigenvalues −0.940, 1.773)
  auto a = second_order_form(f, Point2(0, q("1/2")), {0});
  require_char_poly(a, q("5/6"), q("-5/3"));
  CHECK_THAT(min_eig(a), Catch::Matchers::WithinAbs(-0.940, 5e-4));
  CHECK_THAT(max_eig(a), Catch::Matchers::WithinAbs(1.773, 5e-4));
  // h = −5/2 → tr 23/6, det 1/3 (eigenvalues 0.089, 3.744)
  auto b = second_order_form(f, Point2(0, q("-5/2")), {0});
  require_char_poly(b, q("23/6"), q("1/3"));
  CHECK_THAT(min_eig(b), Catch::Matchers::WithinAbs(0.089, 5e-4));
  CHECK(stability_at(f, Point2(0, q("1/2"))).stability == Stability::Unstable);
  CHECK(stability_at(f, Point2(0, q("-5/2"))).stability == Stability::Stable);
  CHECK(stability_at(f, Point2(0, -2)).stability == Stability::Critical);
}

TEST_CASE("stability_at: T6 eccentric wheel on an incline", "[stability]") {
  // r = 1 on flat ground, n = (−7, 24) (|n| = 25), μ = 1/2: J_g at height 24/25 (the wheel centre)
  Scene s = one(disc(1, 0, q("1/2"), -7, 24));
  auto a = stability_at(s, Point2(0, q("9/10")));
  CHECK(a.stability == Stability::Stable);
  CHECK(second_order_value(a) == q("3/50"));
  auto b = stability_at(s, Point2(0, 1));
  CHECK(b.stability == Stability::Unstable);
  CHECK(second_order_value(b) == q("-1/25"));
}

namespace {
// CG height on the equilibrium line x = x0 where the 1-D second-order value vanishes (it is affine in y)
FT root_on_line(const Scene& s, const FT& x0) {
  FT v0 = second_order_value(stability_at(s, Point2(x0, 0)));
  FT v1 = second_order_value(stability_at(s, Point2(x0, 1)));
  return v0 / (v0 - v1);
}

Scene t8() {
  return two(point_contact(0, 0, 3, 4, 0, Curve::arc(5), Curve::line()),
             point_contact(3, 0, -3, 4, 0, Curve::arc(4), Curve::line()));
}
}  // namespace

TEST_CASE("stability_at: T8 frictionless V-groove with rocker feet", "[stability]") {
  Scene s = t8();
  // O = (3/2, 2), J = (5/6, 5/2), J_g = (3/2, 9/2) (theory L: root 9/2)
  CHECK(root_on_line(s, q("3/2")) == q("9/2"));
  auto v = stability_at(s, Point2(q("3/2"), 4));
  CHECK(v.stability == Stability::Stable);
  bool seen = false;
  for (const auto& m : v.modes) {
    if (m.name.rfind("four-bar", 0) == 0) {
      seen = true;
      REQUIRE(m.pole_W);
      CHECK(*m.pole_W == Point2(q("3/2"), 2));
      REQUIRE(m.inflection_pole_W);
      CHECK(*m.inflection_pole_W == Point2(q("3/2") + q("5/6"), 2 + q("5/2")));
      REQUIRE(m.inflection_circle_W);
      // centre (23/12, 13/4), radius 5√10/12 → squared 125/72
      CHECK(m.inflection_circle_W->center() == Point2(q("23/12"), q("13/4")));
      CHECK(m.inflection_circle_W->squared_radius() == q("125/72"));
      REQUIRE(m.J_g_W);
      CHECK(*m.J_g_W == Point2(q("3/2"), q("9/2")));
      // the circle passes through the foot centres A1 = (3, 4), A2 = (3/5, 16/5) (theory geometric check)
      const auto& circ = *m.inflection_circle_W;
      CHECK(CGAL::squared_distance(circ.center(), Point2(3, 4)) == circ.squared_radius());
      CHECK(CGAL::squared_distance(circ.center(), Point2(q("3/5"), q("16/5"))) == circ.squared_radius());
    }
  }
  CHECK(seen);
  CHECK(stability_at(s, Point2(q("3/2"), q("9/2"))).stability == Stability::Critical);
  CHECK(stability_at(s, Point2(q("3/2"), 5)).stability == Stability::Unstable);
  // the closed form (Euler–Savary linear solve) gives the same circle
  auto ic = poise::stability::four_bar_inflection_circle(s.contacts[0], s.contacts[1]);
  CHECK(ic.J_W == Vector2(q("5/6"), q("5/2")));
  CHECK(ic.J_g() == Point2(q("3/2"), q("9/2")));
}

TEST_CASE("stability_at: T9 frictionless generic curved data", "[stability]") {
  Scene s = two(point_contact(0, 0, 3, 4, 0, Curve::arc(q("1/2")), Curve::arc(5)),
                point_contact(3, 0, -3, 4, 0, Curve::arc(1), Curve::arc(-2)));
  // J = (205/216, −605/288), J_g = (3/2, −29/288)
  CHECK(root_on_line(s, q("3/2")) == q("-29/288"));
  auto ic = poise::stability::four_bar_inflection_circle(s.contacts[0], s.contacts[1]);
  CHECK(ic.J_W == Vector2(q("205/216"), q("-605/288")));
  CHECK(stability_at(s, Point2(q("3/2"), q("1/10"))).stability == Stability::Unstable);
}

TEST_CASE("stability_at: T10 rod in a frictionless 90 degree V", "[stability]") {
  // corners on the walls y = −x, y = x; n = (1,1), (−1,1) (|n| = √2 is fine: no arcs). J_g = vertex (0, 0)
  Scene s = two(point_contact(-1, 1, 1, 1, 0, Curve::corner(), Curve::line()),
                point_contact(1, 1, -1, 1, 0, Curve::corner(), Curve::line()));
  CHECK(root_on_line(s, 0) == 0);
  CHECK(stability_at(s, Point2(0, q("1/2"))).stability == Stability::Unstable);
  CHECK(stability_at(s, Point2(0, 0)).stability == Stability::Critical);
  auto ic = poise::stability::four_bar_inflection_circle(s.contacts[0], s.contacts[1]);
  CHECK(ic.pole_W == Point2(0, 2));
  CHECK(ic.J_W == Vector2(0, -2));
}

TEST_CASE("stability_at: T11 wedge on two pegs", "[stability]") {
  Scene s = two(point_contact(-1, 0, 1, 1, 0, Curve::line(), Curve::corner()),
                point_contact(1, 0, -1, 1, 0, Curve::line(), Curve::corner()));
  // O = (0, 1), J = (0, 2), J_g = (0, 3): stable iff y_G < 3
  CHECK(root_on_line(s, 0) == 3);
  CHECK(stability_at(s, Point2(0, q("2.9"))).stability == Stability::Stable);
  CHECK(stability_at(s, Point2(0, 3)).stability == Stability::Critical);
  CHECK(stability_at(s, Point2(0, q("3.1"))).stability == Stability::Unstable);
}

TEST_CASE("stability_at: T12 two feet in one circular valley", "[stability]") {
  // feet ρ_m = 1/5 in a valley of radius 2 centred at (0, 2); contacts at ±36.87° (rational normals
  // (∓3, 4) instead of the theory's ±30°: J = 0 holds for any pair of angles, pivots coincide at O)
  Scene s = two(point_contact(q("6/5"), q("2/5"), -3, 4, 0, Curve::arc(q("1/5")), Curve::arc(2)),
                point_contact(q("-6/5"), q("2/5"), 3, 4, 0, Curve::arc(q("1/5")), Curve::arc(2)));
  CHECK(root_on_line(s, 0) == 2);  // J_g = O = (0, 2), the valley centre
  auto ic = poise::stability::four_bar_inflection_circle(s.contacts[0], s.contacts[1]);
  CHECK(ic.pole_W == Point2(0, 2));
  CHECK(ic.J_W == Vector2(0, 0));
  CHECK(stability_at(s, Point2(0, 1)).stability == Stability::Stable);
  CHECK(stability_at(s, Point2(0, 3)).stability == Stability::Unstable);
}

TEST_CASE("stability_at: T13 parallel vertical normals", "[stability]") {
  Scene s = two(point_contact(0, 0, 0, 1, 0, Curve::arc(1), Curve::arc(4)),
                point_contact(2, 0, 0, 1, 0, Curve::arc(1), Curve::arc(-2)));
  // reduced Hessian (1 − x_G)/3 of the sliding mode, for every y_G: stable iff x_G < 1
  for (const char* y : {"-3", "0", "5"}) {
    auto v = stability_at(s, Point2(q("1/2"), q(y)));
    CHECK(v.stability == Stability::Stable);
    CHECK(second_order_value(v) == q("1/6"));
    CHECK(stability_at(s, Point2(1, q(y))).stability == Stability::Critical);
    CHECK(stability_at(s, Point2(q("3/2"), q(y))).stability == Stability::Unstable);
  }
}

TEST_CASE("stability_at: T16 frictional stairs, pivot-and-lift", "[stability]") {
  Scene s = two(point_contact(0, 0, 0, 1, 2), point_contact(1, 1, 0, 1, 2));
  // strip [−1/2, 3/2]; first-order stable region (0, 1)
  for (const char* x : {"0.01", "0.5", "0.99"}) {
    for (const char* y : {"-2", "0.5", "7"}) {
      CHECK(stability_at(s, Point2(q(x), q(y))).stability == Stability::Stable);
    }
  }
  auto tip = stability_at(s, Point2(q("-0.4"), q("0.5")));
  CHECK(tip.equilibrium.equilibrium);
  CHECK(tip.stability == Stability::Unstable);
  CHECK(tip.reason == "pivot about c1 lifting c2 lowers the CG at first order");
  auto tip2 = stability_at(s, Point2(q("1.2"), q("0.5")));
  CHECK(tip2.stability == Stability::Unstable);
  CHECK(tip2.reason == "pivot about c2 lifting c1 lowers the CG at first order");
  // on x = 0 the first order vanishes; second order of a corner pivot: stable iff the CG is below C1
  CHECK(stability_at(s, Point2(0, q("-1"))).stability == Stability::Stable);
  CHECK(stability_at(s, Point2(0, 0)).stability == Stability::Critical);
  CHECK(stability_at(s, Point2(0, 1)).stability == Stability::Unstable);
  // the strip ends need forces on cone edges: at most critical; here tipping
  CHECK(stability_at(s, Point2(q("-1/2"), 0)).stability == Stability::Unstable);
  CHECK(stability_at(s, Point2(2, 0)).stability == Stability::None);
}

TEST_CASE("stability_at: T17 authors' eq. (15) equals the four-bar limit", "[stability]") {
  // the authors' h_lim (depth of the CG below O, their decoded eq. 15, evaluated here in double from
  // angles and curvatures) must equal −B_y, the root of the exact second-order value on x = x_O
  auto authors = [](double th1, double th2, double h1, double h2, double km1, double kf1, double km2,
                    double kf2) {
    return (std::sin(th1) * (1 - h2 * kf2) * (1 - h2 * km2) / (kf2 - km2) -
            std::sin(th2) * (1 - h1 * kf1) * (1 - h1 * km1) / (kf1 - km1)) /
           std::sin(th1 - th2);
  };
  // T9 (h_lim = 605/288) and three more admissible pairs with Pythagorean normals
  struct Case {
    const char *x2, *rm1, *rf1, *rm2, *rf2;
    int n1x, n1y, n2x, n2y;
  };
  const Case cases[] = {{"3", "1/2", "5", "1", "-2", 3, 4, -3, 4},
                        {"2", "1", "-3", "2", "7", 3, 4, -4, 3},
                        {"5/2", "3/4", "4", "1/3", "-1", 5, 12, -3, 4},
                        {"1", "2", "-1", "1/2", "3", 8, 15, -12, 5}};
  for (const Case& k : cases) {
    Contact c1 = point_contact(0, 0, k.n1x, k.n1y, 0, Curve::arc(q(k.rm1)), Curve::arc(q(k.rf1)));
    Contact c2 = point_contact(q(k.x2), 0, k.n2x, k.n2y, 0, Curve::arc(q(k.rm2)), Curve::arc(q(k.rf2)));
    Scene s = two(c1, c2);
    auto ic = poise::stability::four_bar_inflection_circle(c1, c2);
    const Point2 O = ic.pole_W;
    FT yJg = root_on_line(s, O.x());
    double l1 = std::sqrt(poise::geom::to_double((O - c1.p_WC).squared_length()));
    double l2 = std::sqrt(poise::geom::to_double((O - c2.p_WC).squared_length()));
    double th1 = std::atan2(-k.n1x, k.n1y), th2 = std::atan2(-k.n2x, k.n2y);
    double hl = authors(th1, th2, l1, l2, 1 / poise::geom::to_double(q(k.rm1)), 1 / poise::geom::to_double(q(k.rf1)),
                        1 / poise::geom::to_double(q(k.rm2)), 1 / poise::geom::to_double(q(k.rf2)));
    CHECK_THAT(-poise::geom::to_double(yJg - O.y()), Catch::Matchers::WithinAbs(hl, 1e-12));
  }
  CHECK_THAT(authors(std::atan2(-3.0, 4.0), std::atan2(3.0, 4.0), 2.5, 2.5, 2, 0.2, 1, -0.5),
             Catch::Matchers::WithinAbs(605.0 / 288.0, 1e-12));
}

TEST_CASE("stability_at: applied forces enter the potential (theory 6.3)", "[stability]") {
  // disc r = 1 rolling on a floor (J = d n̂, d = 1), horizontal F = (1/5, 0) W at the fixed body point
  // P = (1/2, 1/10). By hand: V̈/ω² = W(d − h) − F·(J − (P − C)) = (1 − h) + (1/5)(1/2), so the CG is
  // critical at h = 11/10 on its equilibrium line x = −1/50 (§2.3: x_C + (y_C − y_F) F/W).
  Scene s = one(disc(1, 0, q("1/2")));
  add_force(s, q("1/5"), 0, q("1/2"), q("1/10"));
  CHECK(stability_at(s, Point2(q("-1/50"), 1)).stability == Stability::Stable);
  CHECK(second_order_value(stability_at(s, Point2(q("-1/50"), 1))) == q("1/10"));
  CHECK(stability_at(s, Point2(q("-1/50"), q("11/10"))).stability == Stability::Critical);
  CHECK(stability_at(s, Point2(q("-1/50"), q("6/5"))).stability == Stability::Unstable);
  CHECK(stability_at(s, Point2(0, 1)).stability == Stability::None);
  // the same force attached at the CG tilts the load line to direction (−1/5, 1) through C; by hand
  // V̈/ω² = W d − τ (W² + f²) at G = τ(−1/5, 1): critical at τ = 25/26, which is also the second intersection
  // of the load line with the inflection circle (centre (0, 1/2), radius 1/2)
  Scene t = one(disc(1, 0, q("1/2")));
  add_force_at_cg(t, q("1/5"), 0);
  CHECK(stability_at(t, Point2(q("-5/26"), q("25/26"))).stability == Stability::Critical);
  CHECK(stability_at(t, Point2(q("-1/10"), q("1/2"))).stability == Stability::Stable);
  CHECK(stability_at(t, Point2(q("-1/5"), 1)).stability == Stability::Unstable);
  auto v = stability_at(t, Point2(q("-1/10"), q("1/2")));
  bool jg = false;
  for (const auto& m : v.modes) {
    if (m.J_g_W) {
      CHECK(*m.J_g_W == Point2(q("-5/26"), q("25/26")));
      jg = true;
    }
  }
  CHECK(jg);
}

TEST_CASE("stability_at: conforming and invalid contacts", "[stability]") {
  // a disc of radius 1 in a bowl of radius 1 conforms: the second order is inconclusive → critical
  auto c = stability_at(one(disc(1, 1, q("1/2"))), Point2(0, q("1/2")));
  CHECK(c.stability == Stability::Critical);
  CHECK(c.reason.find("conforming") != std::string::npos);
  // interpenetrating curves are bad input
  CHECK_THROWS_AS(stability_at(one(disc(q("3/10"), q("1/5"), q("1/2"))), Point2(0, 0)), poise::InvalidArgument);
  // an arc of radius 1 on the normal (1, 1) is decided exactly in Q(√2): rolling raises G = (0, 1/2) since
  // the centre A = (1, 1)/√2 is higher (y_G'' = A_y − h = √2/2 − 1/2 > 0, second_order_algebraic.cpp)
  CHECK(stability_at(one(disc(1, 0, 2, 1, 1)), Point2(0, q("1/2"))).stability == Stability::Stable);
}

TEST_CASE("stability_at: three frictionless contacts are first-order immobile inside the strip", "[stability]") {
  // §4.5 / Rimon et al.: with ≥ 3 active frictionless contacts the admissible subspace is {0} (generic
  // normals): every interior CG of the equilibrium strip is stable, at any height
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, 3, 4, 0));
  add(s, point_contact(3, 0, -3, 4, 0));
  add(s, point_contact(1, -1, 0, 1, 0));  // its normal line x = 1 misses the pole (3/2, 2) of the others
  auto eq = poise::stability::equilibrium_region(s);
  REQUIRE(eq.x_lo());
  REQUIRE(eq.x_hi());
  FT mid = (*eq.x_lo() + *eq.x_hi()) / 2;
  for (const char* y : {"-5", "1", "50"}) {
    CHECK(stability_at(s, Point2(mid, q(y))).stability == Stability::Stable);
  }
}

TEST_CASE("stability_at: the critical member of the frictionless family (theory 4.3)", "[stability]") {
  // disc in a bowl, frictionless: min_λ Den = ρ_m − h at λ* = ρ_m, the spin about the disc centre (0, 1)
  Scene f = one(disc(1, 3, 0));
  auto v = stability_at(f, Point2(0, q("9/10")));
  bool spin = false;
  for (const auto& m : v.modes) {
    if (m.name.find("critical member") != std::string::npos) {
      spin = true;
      REQUIRE(m.pole_W);
      CHECK(*m.pole_W == Point2(0, 1));
      REQUIRE(m.J_g_W);
      CHECK(*m.J_g_W == Point2(0, 1));
    }
  }
  CHECK(spin);
  REQUIRE(v.s_lim_minus_s);
  CHECK(*v.s_lim_minus_s == q("1/10"));  // ρ_m − h
}

TEST_CASE("den_family: T2 and T5 coefficients and the sliding limit (theory 4.3)", "[stability]") {
  // Den(λ) = (k_m k_f λ² − 2 k_f λ + 1)/(k_m − k_f) − h, by hand: rocking stone k_m = 1, k_f = −1/2:
  // a = −1/3 (< 0: pure sliding, λ = ∞, lowers the CG), b = 2/3, c = 2/3 − h
  auto d2 = poise::stability::den_family(disc(1, -2, 0), q("1/2"));
  CHECK(d2.a == q("-1/3"));
  CHECK(d2.b == q("2/3"));
  CHECK(d2.c == q("1/6"));
  // ring on peg k_m = −1/2, k_f = −2: a = 2/3 (> 0), b = 8/3, c = 2/3 − h; at h = −5/2 no real root
  // (discriminant 64/9 − 4·(2/3)(19/6) = −12/9 < 0): Den > 0 for every pole, stable
  auto d5 = poise::stability::den_family(disc(-2, q("-1/2"), 0), q("-5/2"));
  CHECK(d5.a == q("2/3"));
  CHECK(d5.b == q("8/3"));
  CHECK(d5.c == q("19/6"));
  CHECK(d5.discriminant() == q("-4/3"));
}
