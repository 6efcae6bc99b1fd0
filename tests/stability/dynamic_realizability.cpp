// Dynamic realizability of motion starts from rest, against closed forms derived in the comments (Newton–Euler
// of the body with the contact forces each status allows). Every witness is also re-checked here by an
// independent route: the Newton–Euler residual, the force directions and the contact accelerations recomputed
// from the witness alone.
#include "poise/stability/dynamic_realizability.hpp"

#include <catch2/catch.hpp>

#include "poise/core/check.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::stability::ContactStart;
using poise::stability::DynamicStart;
using poise::stability::InertiaModel;
using poise::stability::MotionStart;
using poise::stability::realizable_starts;
using poise::stability::realize_direction;
using poise::stability::realize_start;
using poise::stability::Twist;

namespace {

using CS = ContactStart;
const InertiaModel kAnyInertia{};

FT crs(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

// the witness satisfies m a_G = F, I α = τ_G, every force fits its status, every contact acceleration its status
void require_valid_witness(const Scene& s, const Point2& G, const DynamicStart& d) {
  Vector2 F(0, -s.weight());
  FT tau(0);
  for (const auto& a : s.applied) {
    F = F + a.f_W;
    if (!a.at_cg) {
      tau += crs(a.p_WP - G, a.f_W);
    }
  }
  const Vector2 aG(d.zeta_G[0], d.zeta_G[1]);
  const FT alpha = d.zeta_G[2];
  REQUIRE(CGAL::is_positive(d.I_G));
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const Contact& c = s.contacts[i];
    const Vector2& f = d.f_W[i];
    F = F + f;
    tau += crs(c.p_WC - G, f);
    Vector2 r = c.p_WC - G;
    Vector2 aC = aG + alpha * Vector2(-r.y(), r.x());
    FT an = aC * c.n_W, at = aC * c.t_W();
    FT fn = f * c.n_W, ft = f * c.t_W();  // both scaled by |n|²
    switch (d.start.contacts[i]) {
      case CS::Separates:
        CHECK(CGAL::is_positive(an));
        CHECK(f == Vector2(0, 0));
        break;
      case CS::Slides:
        CHECK(CGAL::is_zero(an));
        CHECK(CGAL::is_zero(ft));
        CHECK(!CGAL::is_negative(fn));
        break;
      case CS::Sticks:
        CHECK(CGAL::is_zero(an));
        CHECK(CGAL::is_zero(at));
        CHECK(CGAL::abs(ft) <= c.mu * fn);
        break;
      case CS::SlipsPositive:
      case CS::SlipsNegative: {
        FT sg = d.start.contacts[i] == CS::SlipsPositive ? FT(1) : FT(-1);
        CHECK(CGAL::is_zero(an));
        CHECK(CGAL::is_positive(sg * at));
        CHECK(ft == -sg * c.mu * fn);  // on the cone edge opposing the slip
        CHECK(!CGAL::is_negative(fn));
        break;
      }
    }
  }
  CHECK(s.mass * aG == F);
  CHECK(d.I_G * alpha == tau);
}

// the ladder of the issue: foot (d, 0) on the floor with μ, top (0, h) on a smooth wall with normal (1, 0)
Scene ladder(const FT& d, const FT& h, const FT& mu) {
  return two(point_contact(d, 0, 0, 1, mu), point_contact(0, h, 1, 0, 0, Curve::arc(FT(1) / FT(10)), Curve::line()));
}

}  // namespace

TEST_CASE("dynamic_realizability: ladder strip [d - mu h, d] and its dynamic stability inside", "[stability]") {
  // d = 1, h = 2, μ = 1/4. Statics: moments about the foot give the wall push N = W (d − x)/h and the foot
  // friction must carry it, N ≤ μ W: the strip d − μh ≤ x_G ≤ d = [1/2, 1].
  const FT d(1), h(2), mu = q("1/4");
  Scene s = ladder(d, h, mu);
  auto region = poise::stability::equilibrium_region(s);
  REQUIRE(region.x_lo() == FT(1) / FT(2));
  REQUIRE(region.x_hi() == FT(1));

  // rock on the top lifting the foot (c1 separates, c2 slides): the wall force (N, 0) is the only force, its
  // moment about G is −(h − y) N, and the wall condition a_Bx = N/m + (h − y)² N / I = 0 forces N = 0; then
  // a_Ay = −g < 0: the foot would penetrate. Unrealizable for every CG and inertia.
  // slip with the foot sliding out (c1 slips +t, c2 slides): rotation α about the normals' intersection
  // O = (d, h); Newton–Euler gives α (I + m (h − y)²) = ν_A (d − x − μ h) with ν_A ≥ 0, so α > 0 needs
  // x < d − μh: outside the strip. The reverse slip (−t) needs the wall to pull. Unrealizable inside.
  for (const char* x : {"51/100", "3/5", "3/4", "99/100"}) {
    for (const char* y : {"-1", "1/2", "1", "19/10", "3"}) {
      const Point2 G(q(x), q(y));
      CHECK_FALSE(realize_start(s, G, kAnyInertia, MotionStart{{CS::Separates, CS::Slides}}));
      CHECK_FALSE(realize_start(s, G, kAnyInertia, MotionStart{{CS::SlipsPositive, CS::Slides}}));
      CHECK_FALSE(realize_start(s, G, kAnyInertia, MotionStart{{CS::SlipsNegative, CS::Slides}}));
      // every other start (pivot about the foot, foot slips lifting the top, free fall) was derived
      // unrealizable inside the strip too: the enumeration finds none, for unknown and for given inertia
      CHECK(realizable_starts(s, G, kAnyInertia).empty());
      CHECK(realizable_starts(s, G, InertiaModel{q("1/10")}).empty());
      CHECK(realizable_starts(s, G, InertiaModel{FT(10)}).empty());
    }
  }

  // the kinematic verdict inside the strip: unstable by the (unrealizable) rock on the top
  auto v = poise::stability::stability_at(s, Point2(q("3/4"), 1));
  CHECK(v.stability == poise::stability::Stability::Unstable);
  CHECK(v.reason.find("rock on c2") != std::string::npos);

  // outside the strip the slip starts: with m = g = I = 1 at G = (2/5, 1),
  // α = W (d − x − μh) / (I + m (h − y)² + m (d − x)(d − x − μh)) = (1/10) / (2 + 3/50) = 5/103,
  // a_G = α k×(G − O) = α (h − y, x − d) = (5/103, −3/103)
  const Point2 G(q("2/5"), 1);
  auto slip = realize_start(s, G, InertiaModel{FT(1)}, MotionStart{{CS::SlipsPositive, CS::Slides}});
  REQUIRE(slip);
  CHECK(slip->zeta_G[2] == q("5/103"));
  CHECK(slip->zeta_G[0] == q("5/103"));
  CHECK(slip->zeta_G[1] == q("-3/103"));
  require_valid_witness(s, G, *slip);
  auto any = realizable_starts(s, G, kAnyInertia);
  REQUIRE_FALSE(any.empty());
  for (const auto& w : any) {
    require_valid_witness(s, G, w);
  }
}

TEST_CASE("dynamic_realizability: rod between parallel walls slides down freely", "[stability]") {
  // corners at (0, 0) on the wall x = 0 and (1, 1) on the wall x = 1, μ = 2: the segment between them lies
  // inside both cones (force closure), so every CG is in equilibrium; yet with both ends slipping down
  // (a_C·n = 0 at both ends forces α = 0 and a_Gx = 0) the forces ν(1, μ), ν(−1, μ) give
  // a_Gy = (2 μ ν − W)/m < 0 for small ν, and ν = 0 is the free fall a_G = (0, −g).
  Scene s = two(point_contact(0, 0, 1, 0, 2), point_contact(1, 1, -1, 0, 2));
  CHECK(poise::stability::equilibrium_region(s).kind == poise::stability::EquilibriumRegion::Kind::Plane);
  for (const Point2& G : {Point2(q("1/2"), q("1/2")), Point2(3, -2), Point2(q("-1/3"), 5)}) {
    // c1: t = (0, −1), down is +t; c2: t = (0, 1), down is −t
    auto d = realize_start(s, G, kAnyInertia, MotionStart{{CS::SlipsPositive, CS::SlipsNegative}});
    REQUIRE(d);
    CHECK(d->zeta_G[0] == FT(0));
    CHECK(d->zeta_G[2] == FT(0));
    CHECK(CGAL::is_negative(d->zeta_G[1]));
    require_valid_witness(s, G, *d);
    // the free fall direction itself, for the given inertia too
    auto f = realize_direction(s, G, InertiaModel{FT(1)}, Twist{Vector2(0, -1), FT(0)});
    REQUIRE(f);
    require_valid_witness(s, G, *f);
    CHECK_FALSE(realizable_starts(s, G, kAnyInertia, true).empty());
    auto region = poise::stability::equilibrium_region(s);
    CHECK(poise::stability::stability_at(s, region, G, poise::stability::Criterion::Dynamic).stability ==
          poise::stability::Stability::Unstable);
  }
  // kinematically: pivoting about c2 = (1, 1) lifts c1 for ω > 0 and moves the CG by v_Gy = ω (x_G − 1), so a
  // CG on the rod (x_G < 1) is unstable under both criteria; a CG at x_G > 1 (an arm reaching past the
  // wall) has no lowering pivot, and only the frictional slip the kinematic criterion excludes lowers it
  CHECK(poise::stability::stability_at(s, Point2(q("1/2"), q("1/2"))).stability ==
        poise::stability::Stability::Unstable);
  CHECK(poise::stability::stability_at(s, Point2(3, -2)).stability == poise::stability::Stability::Stable);
}

TEST_CASE("dynamic_realizability: box on an incline held by friction", "[stability]") {
  // slope 3/4 (n ∝ (−3, 4), t = (4, 3) up the slope), corners (0, 0) and (1, 3/4); sin θ = 3/5, cos θ = 4/5.
  // Sliding down as a block (both corners slip −t, α = 0) needs tan θ > μ: a = g (sin θ − μ cos θ).
  auto box = [](const FT& mu) { return two(point_contact(0, 0, -3, 4, mu), point_contact(1, q("3/4"), -3, 4, mu)); };
  const Point2 G(q("1/2"), q("1/2"));
  const MotionStart slide{{CS::SlipsNegative, CS::SlipsNegative}};
  Scene held = box(q("4/5"));
  CHECK_FALSE(realize_start(held, G, kAnyInertia, slide));
  CHECK(realizable_starts(held, G, kAnyInertia).empty());
  CHECK(realizable_starts(held, G, InertiaModel{q("1/6")}).empty());
  CHECK(poise::stability::stability_at(held, G).stability == poise::stability::Stability::Stable);
  // μ = 7/10 < 3/4: a = g (3/5 − 14/25) = g/25 down the slope (−4/5, −3/5): a_G = (−4/125, −3/125) (g = 1)
  Scene slips = box(q("7/10"));
  auto d = realize_start(slips, G, InertiaModel{q("1/6")}, slide);
  REQUIRE(d);
  CHECK(d->zeta_G[0] == q("-4/125"));
  CHECK(d->zeta_G[1] == q("-3/125"));
  CHECK(d->zeta_G[2] == FT(0));
  require_valid_witness(slips, G, *d);
}

TEST_CASE("dynamic_realizability: block pinched between parallel and between converging fingers", "[stability]") {
  // parallel fingers: fingertips (convex arcs, r = 1/10) at (0, 0) and (1, 0) on the flat sides, normals ±x,
  // μ = 1/2. Force closure (every CG in equilibrium), but the block slides out: the free fall a_G = (0, −g)
  // keeps both contacts (a_C·n = 0) slipping down with zero forces.
  const Curve tip = Curve::arc(-FT(1) / FT(10));
  Scene par = two(point_contact(0, 0, 1, 0, q("1/2"), Curve::line(), tip),
                  point_contact(1, 0, -1, 0, q("1/2"), Curve::line(), tip));
  for (const Point2& G : {Point2(q("1/2"), q("1/5")), Point2(q("1/5"), q("-1/2"))}) {
    auto f = realize_direction(par, G, kAnyInertia, Twist{Vector2(0, -1), FT(0)});
    REQUIRE(f);
    require_valid_witness(par, G, *f);
    CHECK_FALSE(realizable_starts(par, G, InertiaModel{q("1/12")}, true).empty());
  }
  // converging fingers (normals (4, 3) and (−4, 3), leaning up into the block): sliding straight down
  // penetrates both fingertips (n·(0, −1) < 0), and so does the free fall: no such start
  Scene conv = two(point_contact(0, 0, 4, 3, q("1/4"), Curve::line(), tip),
                   point_contact(1, 0, -4, 3, q("1/4"), Curve::line(), tip));
  const Point2 G(q("1/2"), q("1/10"));
  CHECK_FALSE(realize_direction(conv, G, kAnyInertia, Twist{Vector2(0, -1), FT(0)}));
  // on the symmetry line below the pole O = (1/2, 3/8) the weight is carried symmetrically; the only starts
  // left keep both tips slipping about O (a_G horizontal, α ≠ 0) or lift one tip, and each would need a
  // tip force pulling or outside its cone: none is realizable
  CHECK(realizable_starts(conv, G, kAnyInertia).empty());
}

TEST_CASE("dynamic_realizability: bad statuses and inertia are rejected", "[stability]") {
  Scene s = ladder(1, 2, q("1/4"));
  const Point2 G(q("3/4"), 1);
  CHECK_THROWS_AS(realize_start(s, G, kAnyInertia, MotionStart{{CS::Slides, CS::Slides}}), poise::InvalidArgument);
  CHECK_THROWS_AS(realize_start(s, G, kAnyInertia, MotionStart{{CS::Sticks, CS::Sticks}}), poise::InvalidArgument);
  CHECK_THROWS_AS(realize_start(s, G, kAnyInertia, MotionStart{{CS::Sticks}}), poise::InvalidArgument);
  CHECK_THROWS_AS(realizable_starts(s, G, InertiaModel{FT(0)}), poise::InvalidArgument);
}
