// The second order on scenes whose curvature terms are irrational: arcs of rational radius on normals of
// irrational length (σ = ρ/|n| in Q(√(n·n))), decided exactly in the scene's field of square roots (one or
// several square classes). Expected values by hand (closed
// forms in the comments) or by a second description of the same contact.
#include <catch2/catch.hpp>

#include <cstdint>

#include "poise/core/check.hpp"
#include "poise/stability/second_order.hpp"
#include "poise/stability/stability_at.hpp"

#include "same_verdicts.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::geom::Root;
using poise::stability::Stability;
using poise::stability::stability_at;
using poise::stability::StabilityVerdict;

namespace {

// a disc of radius 1 (body arc) resting at the origin on a slope whose normal is (1, 2) (|n| = √5), μ = 1
Scene disc_on_slope() { return one(point_contact(0, 0, 1, 2, 1, Curve::arc(1), Curve::line())); }

// 2/5·√5 + a
Root two_fifths_sqrt5_plus(const FT& a) { return Root(a, FT(2) / FT(5), FT(5)); }

const StabilityVerdict::SecondOrderSample& rolling_sample(const StabilityVerdict& v) {
  REQUIRE(!v.second_order.empty());
  return v.second_order.front();
}

}  // namespace

TEST_CASE("second order in Q(sqrt m): a disc on a slope of direction (1, 2), by hand", "[stability]") {
  // Rolling without slip by θ moves the disc's centre A = C + ρ n̂ = (1, 2)/√5 along the slope (linear in θ)
  // and turns G about it: y_G(θ) = A_y + R(θ)(G − A)·ŷ, so y_G'' = −(G − A)·ŷ = A_y − h = 2/√5 − h for the CG
  // G = (0, h) above the contact (where the friction cone, tan = 1/2 ≤ μ, holds it). V̈/W along the rolling
  // twist ξ = (0, 0, ±1) is that; stable iff h < 2√5/5 ≈ 0.894; s_lim − s = 2√5/5 − h and J_g = (0, 2√5/5).
  const Scene s = disc_on_slope();
  auto v = stability_at(s, Point2(0, q("1/2")));
  CHECK(v.stability == Stability::Stable);
  const auto& smp = rolling_sample(v);
  REQUIRE(smp.value_root);
  CHECK(*smp.value_root == two_fifths_sqrt5_plus(q("-1/2")));
  CHECK(poise::geom::to_exact_string(*smp.value_root) == "-1/2 + 2/5*sqrt(5)");
  REQUIRE(v.s_lim_minus_s_root);
  CHECK(*v.s_lim_minus_s_root == two_fifths_sqrt5_plus(q("-1/2")));
  CHECK_FALSE(v.s_lim_minus_s.has_value());  // irrational: only the Q(√5) value
  bool jg = false;
  for (const auto& m : v.modes) {
    if (m.J_g_root) {
      jg = true;
      CHECK(m.J_g_root->x == Root(0));
      CHECK(m.J_g_root->y == two_fifths_sqrt5_plus(0));
      REQUIRE(m.pole_W);
      CHECK(*m.pole_W == Point2(0, 0));  // rolling: the pole is the contact point
    }
  }
  CHECK(jg);

  auto u = stability_at(s, Point2(0, 1));  // h = 1 > 2√5/5
  CHECK(u.stability == Stability::Unstable);
  CHECK(*rolling_sample(u).value_root == two_fifths_sqrt5_plus(-1));

  // the §4.5 form on the persisting set {c1}: the 1×1 matrix [2√5/5 − h] on the basis (0, 0, 1)
  auto f = poise::stability::second_order_form_root(s, Point2(0, q("1/2")), {0});
  REQUIRE(f.first_order_vanishes);
  REQUIRE(f.matrix.size() == 1);
  CHECK(f.matrix[0][0] == two_fifths_sqrt5_plus(q("-1/2")));
  CHECK_THROWS_AS(poise::stability::second_order_form(s, Point2(0, q("1/2")), {0}), poise::InvalidArgument);
}

TEST_CASE("second order in Q(sqrt m): a contact by radius and by centre gives the same verdict", "[stability]") {
  // c1 on a normal of irrational length puts the scene in Q(√5); c2 (normal (0, 1), |n| = 1) has a body arc
  // of radius 1/2 given by its radius or by its centre (2, 1/2), i.e. σ = 1/2: both describe one contact, so
  // the verdicts, modes and J_g must be identical
  for (const char* h : {"1/5", "3/5", "1"}) {
    for (const char* x : {"1/2", "1", "3/2"}) {
      const Point2 G(q(x), q(h));
      Scene a = two(point_contact(0, 0, 1, 2, 1, Curve::arc(1), Curve::line()),
                    point_contact(2, 0, 0, 1, 1, Curve::arc(q("1/2")), Curve::line()));
      Scene b = two(point_contact(0, 0, 1, 2, 1, Curve::arc(1), Curve::line()),
                    point_contact(2, 0, 0, 1, 1, Curve::centred(q("1/2")), Curve::line()));
      check_same_verdict(a, b, G);
    }
  }
}

TEST_CASE("second order in two square classes: two arcs sliding in a V-groove, by hand", "[stability]") {
  // Body arcs of radii ρ1 = 1/2, ρ2 = 1/3 touching frictionless walls at P1 = (0, 0) (normal (1, 2),
  // |n| = √5) and P2 = (1, 0) (normal (−1, 3), |n| = √10): σ in Q(√5) and Q(√10), together Q(√2, √5).
  // Sliding keeps each arc's centre C_i on the wall's offset line ℓ_i (n_i·(Y − P_i) = ρ_i|n_i|): the body is
  // an elliptical trammel. Its pole O is the normals' intersection, (3/5, 6/5); the moving centrode is the
  // circle on the diameter XO (X = ℓ1 ∩ ℓ2), rolling inside the circle of radius |XO| about X (Cardan), so
  // G(φ) = X + e^{iψ}(b e^{iφ} + e^{−iφ} w) and with V̇ = 0 (G on the vertical through O)
  //   V̈/W = y_G''·ω² = −(G_y − X_y)·ω²,   X_y = (ρ1√5 + ρ2√10 − 1)/5 = (√5/2 + √10/3 − 1)/5 ≈ 0.2344
  // (adding the two offset-line equations x + 2y = ρ1√5 and −x + 3y = ρ2√10 − 1): stable iff G_y < X_y.
  const Scene s = two(point_contact(0, 0, 1, 2, 0, Curve::arc(q("1/2")), Curve::line()),
                      point_contact(1, 0, -1, 3, 0, Curve::arc(q("1/3")), Curve::line()));
  const Root X_y = (poise::geom::sqrt_root(FT(5)) / FT(2) + poise::geom::sqrt_root(FT(10)) / FT(3) - FT(1)) / FT(5);
  for (const char* h : {"1/5", "117/500", "47/200", "3/10"}) {  // 0.2, 0.234 (just below), 0.235, 0.3
    const Point2 G(q("3/5"), q(h));
    const auto f = poise::stability::second_order_form_root(s, G, {0, 1});
    REQUIRE(f.basis.size() == 1);
    REQUIRE(f.first_order_vanishes);
    const FT w = f.basis[0][2];
    CHECK(f.matrix[0][0] == -(Root(q(h)) - X_y) * (w * w));
    const bool below = Root(q(h)) < X_y;
    CHECK(stability_at(s, G).stability == (below ? Stability::Stable : Stability::Unstable));
  }
  // the same field however the contacts are ordered or scaled: (2, 4) is of √5's class
  const Scene t = two(point_contact(1, 0, -1, 3, 0, Curve::arc(q("1/3")), Curve::line()),
                      point_contact(0, 0, 2, 4, 0, Curve::arc(q("1/2")), Curve::line()));
  CHECK(stability_at(t, Point2(q("3/5"), q("1/5"))).stability == Stability::Stable);
  CHECK(poise::geom::to_string(poise::stability::scene_field(s)) == "Q(sqrt(2), sqrt(5))");
}

TEST_CASE("second order in Q(sqrt m): its exact LP agrees with the rational Seidel LP on rational data",
          "[stability]") {
  // two algorithms on the same rational systems (the Q(√m) one along constraint lines, the rational one
  // Seidel's with a symbolic box, lp2.hpp): status and optimum must be identical; then the system with
  // every inequality's right-hand side shifted by √2 against the rational LPs shifted by rationals just
  // below and above √2, which bracket its optimum
  namespace d = poise::stability::detail;
  std::uint64_t state = 12345;
  auto next = [&](int lo, int hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + static_cast<int>((state >> 33) % static_cast<std::uint64_t>(hi - lo + 1));
  };
  int optimal = 0, unbounded = 0, infeasible = 0, shifted = 0;
  for (int trial = 0; trial < 400; ++trial) {
    d::LinSys r;
    d::LinSysT<Root> a;
    const d::Vec3 e0{FT(next(-3, 3)), FT(next(-3, 3)), FT(next(1, 3))};  // one equality: two free coordinates
    r.E.push_back(e0);
    a.E.push_back(e0);
    const FT e = FT(next(-5, 5));
    r.e.push_back(e);
    a.e.push_back(Root(e));
    const int m = next(0, 6);
    for (int k = 0; k < m; ++k) {
      const d::Vec3 row{FT(next(-4, 4)), FT(next(-4, 4)), FT(next(-4, 4))};
      const FT h = FT(next(-6, 6)) / FT(next(1, 3));
      r.I.push_back(row);
      a.I.push_back(row);
      r.h.push_back(h);
      a.h.push_back(Root(h));
    }
    const d::Vec3 g{FT(next(-3, 3)), FT(next(-3, 3)), FT(next(-3, 3))};
    const d::LpResult lr = d::lp_min(r, g);
    const d::LpResultT<Root> la = d::lp_min(a, g);
    REQUIRE(lr.status == la.status);
    if (lr.status == d::LpStatus::Optimal) {
      CHECK(la.value == Root(lr.value));
      ++optimal;
      // h + √2: the feasible set shrinks as the right-hand sides grow, so the optimum is nondecreasing in
      // the shift and lies between the rational LPs at 1.4142 and 1.4143
      d::LinSysT<Root> s2 = a;
      d::LinSys lo = r, hi = r;
      for (std::size_t k = 0; k < s2.h.size(); ++k) {
        s2.h[k] = s2.h[k] + Root(FT(0), FT(1), FT(2));
        lo.h[k] += FT(14142) / FT(10000);
        hi.h[k] += FT(14143) / FT(10000);
      }
      const auto v2 = d::lp_min(s2, g);
      const auto vlo = d::lp_min(lo, g), vhi = d::lp_min(hi, g);
      if (vlo.status == d::LpStatus::Optimal && vhi.status == d::LpStatus::Optimal) {
        REQUIRE(v2.status == d::LpStatus::Optimal);
        CHECK(Root(vlo.value) <= v2.value);
        CHECK(v2.value <= Root(vhi.value));
        ++shifted;
      }
    } else {
      ++(lr.status == d::LpStatus::Unbounded ? unbounded : infeasible);
    }
  }
  CHECK(optimal > 50);
  CHECK(shifted > 20);
  CHECK(unbounded > 10);
  CHECK(infeasible > 10);
}
