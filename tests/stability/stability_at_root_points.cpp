// The stability verdict on scenes with irrational contact points (Contact::p_root, issue 11): the twist rows
// r = (n, C×n) in the scene's field and the whole first and second order there. Independent routes: closed
// forms derived by hand in the comments (a flat sole pivoting about its ends, a disc rolling under a load
// along its normal), and the rational engine itself on the same scene with its points given as rational
// p_root (the algebraic instantiation then runs on rationals and must agree with the filtered rational one
// in every field of the verdict).
#include <catch2/catch.hpp>

#include <chrono>
#include <random>

#include "poise/core/check.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/inflection_circle.hpp"
#include "poise/stability/certify.hpp"
#include "poise/stability/classifiers.hpp"
#include "poise/stability/second_order.hpp"
#include "poise/stability/stability_region.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/twist_model.hpp"

#include "scene_builders.hpp"
#include "stability_at_compare.hpp"

using namespace poise::test;
using poise::geom::Root;
using poise::geom::RootPoint;
using poise::geom::sqrt_root;
namespace st = poise::stability;
using st::Stability;
using st::StabilityVerdict;

namespace {

const Root sqrt5 = sqrt_root(FT(5));

// a corner of the body on the straight ground through it (normal n), at the exact point p
Contact corner_at(const RootPoint& p, const FT& nx, const FT& ny, const FT& mu) {
  Contact c = point_contact(FT(0), FT(0), nx, ny, mu);
  c.p_root = p;
  // p_WC: a rational point near p, for drawing only (never read by the engine on such scenes)
  c.p_WC = Point2(FT(poise::geom::to_double(p.x)), FT(poise::geom::to_double(p.y)));
  return c;
}

// a flat sole of length 1 on the incline of direction d = (2, 1) (|d| = √5, normal (−1, 2)): heel H = (0, 0),
// toe T = H + d/√5 = (2√5/5, √5/5), both corners on the line ground
Scene sole_on_sqrt5_incline(const FT& mu) {
  return two(corner_at({Root(0), Root(0)}, -1, 2, mu), corner_at({sqrt5 * FT(2) / FT(5), sqrt5 / FT(5)}, -1, 2, mu));
}

// the equilibrium region of the sole by hand (statics: one flat foot under gravity, μ ≥ tan 26.57° = 1/2,
// holds every CG whose vertical meets the sole: the strip H_x ≤ x ≤ T_x; s(G) = L × G = W x for L = (0, −W))
st::EquilibriumRegion sole_region(const Scene& s) {
  st::EquilibriumRegion R;
  R.kind = st::EquilibriumRegion::Kind::Strip;
  R.L_W = Vector2(0, -s.weight());
  R.R_W = Vector2(0, s.weight());
  R.m_F = FT(0);
  R.s_lo = FT(0);
  R.s_hi_root = sqrt5 * FT(2) / FT(5) * s.weight();
  R.algebraic = true;
  return R;
}

// its equilibrium verdict by hand: strictly inside the strip, not saturated for μ > 1/2
st::EquilibriumVerdict sole_equilibrium(const Point2& G, const FT& mu) {
  st::EquilibriumVerdict e;
  const Root x(G.x());
  e.equilibrium = CGAL::is_positive(x) && x < sqrt5 * FT(2) / FT(5) && mu >= FT(1) / FT(2);
  e.friction_saturated = mu == FT(1) / FT(2);
  e.reason = e.equilibrium ? "inside the strip (by hand)" : "outside the strip (by hand)";
  return e;
}

std::vector<std::string> mode_names(const StabilityVerdict& v) {
  std::vector<std::string> out;
  for (const st::MotionMode& m : v.modes) {
    out.push_back(m.name);
  }
  return out;
}

// the scene with every point also given as (rational) p_root: the algebraic engine on the same numbers
Scene with_rational_roots(Scene s) {
  for (Contact& c : s.contacts) {
    c.p_root = RootPoint{Root(c.p_WC.x()), Root(c.p_WC.y())};
  }
  return s;
}

}  // namespace

TEST_CASE("root points: the twist rows of the sole on the sqrt 5 incline, by hand", "[stability]") {
  // r = (n, C×n): at the toe T = (2√5/5, √5/5) with n = (−1, 2), C×n = T_x n_y − T_y n_x = 4√5/5 + √5/5 = √5;
  // the tangent t = (n_y, −n_x) = (2, 1): C×t = T_x − 2 T_y = 0 (T is on the line through H along t)
  const Scene s = sole_on_sqrt5_incline(1);
  const auto c = st::detail::twist_model<Root>(s, Point2(q("1/2"), 1));
  REQUIRE(c.rn.size() == 2);
  CHECK(c.rn[0][2] == Root(0));
  CHECK(c.rn[1][0] == Root(-1));
  CHECK(c.rn[1][1] == Root(2));
  CHECK(c.rn[1][2] == sqrt5);
  CHECK(c.rt[1][2] == Root(0));
  CHECK(c.C_t[1] == sqrt5 * FT(1));  // T·t = 4√5/5 + √5/5
  // the rational twist model refuses such a scene (it would read the rounded p_WC)
  CHECK_THROWS_AS(st::detail::twist_model(s, Point2(0, 1)), poise::InvalidArgument);
  // the pivot twist about the toe: null((n, T×n), (t, T×t)) = the rotation about T, pole T exactly
  const auto B = st::detail::nullspace(std::vector<st::detail::Vec3T<Root>>{c.rn[1], c.rt[1]});
  REQUIRE(B.size() == 1);
  const auto O = st::detail::pole_xy(B[0]);
  CHECK(O[0] == sqrt5 * FT(2) / FT(5));
  CHECK(O[1] == sqrt5 / FT(5));
}

TEST_CASE("root points: the flat sole on the sqrt 5 incline against the closed form of a flat foot", "[stability]") {
  // statics.md §4.6 (two frictional corners, first order): pivoting about one end lifts the other and raises
  // the CG iff the CG is on the other end's side of the pivot's vertical; strictly inside the strip both
  // pivots raise it: stable, with μ > 1/2 no force is on a cone edge; μ = 1/2 (the incline's tan) saturates
  // the cones: critical. The verdict does not depend on the CG's height.
  for (const char* mu_text : {"1", "1/2"}) {
    const FT mu = q(mu_text);
    const Scene s = sole_on_sqrt5_incline(mu);
    const st::EquilibriumRegion R = sole_region(s);
    for (const char* x : {"1/100", "1/3", "1/2", "89/100"}) {  // 2√5/5 ≈ 0.894
      for (const char* y : {"1/10", "1", "5"}) {
        const Point2 G(q(x), q(y));
        INFO("mu " << mu_text << " G (" << x << ", " << y << ")");
        const StabilityVerdict v = verdict_with(s, R, sole_equilibrium(G, mu), G);
        CHECK(v.stability == (mu == FT(1) ? Stability::Stable : Stability::Critical));
        // the two pivots, each lifting the other end (the pole of the toe pivot is irrational)
        std::size_t pivots = 0;
        for (const st::MotionMode& m : v.modes) {
          if (m.name == "pivot about c1 lifting c2") {
            ++pivots;
            REQUIRE(m.pole_W);
            CHECK(*m.pole_W == Point2(0, 0));
          }
          if (m.name == "pivot about c2 lifting c1") {
            ++pivots;
            CHECK_FALSE(m.pole_W);
            REQUIRE(m.pole_root);
            CHECK(m.pole_root->x == sqrt5 * FT(2) / FT(5));
            CHECK(m.pole_root->y == sqrt5 / FT(5));
          }
        }
        CHECK(pivots == 2);
        // the margin to the strip ends: min(x, 2√5/5 − x)² (|L| = 1)
        const Root xr(G.x()), d_hi = sqrt5 * FT(2) / FT(5) - xr;
        const Root m2 = xr < d_hi ? xr * xr : d_hi * d_hi;
        CHECK(either(v.strip_margin_squared, v.strip_margin_squared_root) == m2);
      }
    }
    // outside the strip: no equilibrium, no verdict (x = 9/10 > 2√5/5)
    const Point2 out(q("9/10"), 1);
    CHECK(verdict_with(s, R, sole_equilibrium(out, mu), out).stability == Stability::None);
  }
}

TEST_CASE("root points: the sole on the sqrt 5 incline and on the rational incline (3, 4)/5 agree", "[stability]") {
  // a second route: the same stance on an incline of rational direction (3, 4)/5 (normal (−4, 3), tan 4/3,
  // μ = 2 > 4/3), where the rational engine and the library's own equilibrium region decide; at the same
  // fractions of the strip both give the same verdict and the same motions
  const Scene r = two(point_contact(0, 0, -4, 3, 2), point_contact(q("3/5"), q("4/5"), -4, 3, 2));
  const st::EquilibriumRegion Rr = st::equilibrium_region(r);
  const Scene s = sole_on_sqrt5_incline(2);
  const st::EquilibriumRegion Rs = sole_region(s);
  for (const char* t : {"1/10", "1/2", "9/10"}) {
    const Point2 Gr(q(t) * q("3/5"), 1);
    const Point2 Gs(poise::geom::rational_between(Root(q(t)) * sqrt5 * FT(2) / FT(5) - Root(FT(1) / FT(1000)),
                                                 Root(q(t)) * sqrt5 * FT(2) / FT(5)),
                    1);
    INFO("t = " << t);
    const StabilityVerdict a = st::stability_at(r, Rr, Gr), b = verdict_with(s, Rs, sole_equilibrium(Gs, 2), Gs);
    CHECK(a.stability == Stability::Stable);
    CHECK(b.stability == a.stability);
    CHECK(mode_names(b).size() == mode_names(a).size());
    CHECK(b.reason == a.reason);
  }
}

TEST_CASE("root points: a disc rolling on the sqrt 5 incline under a load along its normal", "[stability]") {
  // a disc of radius 1 and centre A = (1, 2) on the incline of normal n = (−1, 2): C = A − n/√5 =
  // (1 + √5/5, 2 − 2√5/5), irrational; μ = 1. Gravity (0, −1) and a CG force (1, −1) give the load
  // L = (1, −2) = −n: the problem is the disc on flat ground turned by the incline's angle. Rolling with the
  // load along −n̂: V̈/W' = (A − G)·n̂ (statics.md §4.2 with ρ_m = 1, f flat: J_g = A): stable iff the CG is
  // below the centre along n (G = A + t n, t < 0), critical at A, unstable above. Equilibrium: the load line
  // through C is the normal line through A (a rational Line region, s = L × A = 2·1 + 1·2 = 4).
  Contact c = point_contact(0, 0, -1, 2, 1, Curve::arc(1), Curve::line());
  c.p_root = RootPoint{Root(1) + sqrt5 / FT(5), Root(2) - sqrt5 * FT(2) / FT(5)};
  c.p_WC = Point2(q("1.4472135954999579"), q("1.1055728090000843"));
  Scene s = one(c);
  add_force_at_cg(s, 1, -1);
  st::EquilibriumRegion R;
  R.kind = st::EquilibriumRegion::Kind::Line;
  R.L_W = Vector2(1, -2);
  R.R_W = Vector2(-1, 2);
  R.m_F = FT(0);
  R.s_lo = R.s_hi = FT(4);
  R.algebraic = true;
  for (const char* t : {"-1/5", "-1/10", "0", "1/10", "1"}) {
    const Point2 G = Point2(1, 2) + q(t) * Vector2(-1, 2);
    CHECK(R.s_of(G) == FT(4));
    st::EquilibriumVerdict e;
    e.equilibrium = true;  // on the load line through C, the force along n inside every cone
    e.on_boundary = true;
    const StabilityVerdict v = verdict_with(s, R, e, G);
    INFO("t = " << t);
    const int sign = CGAL::sign(q(t));
    CHECK(v.stability == (sign < 0 ? Stability::Stable : sign == 0 ? Stability::Critical : Stability::Unstable));
    // the rolling mode: pole C exactly, J_g = A
    bool rolling = false;
    for (const st::MotionMode& m : v.modes) {
      if (m.name == "roll on c1") {
        rolling = true;
        REQUIRE(m.pole_root);
        CHECK(m.pole_root->x == c.p_root->x);
        CHECK(m.pole_root->y == c.p_root->y);
        REQUIRE(m.J_g_W);
        CHECK(*m.J_g_W == Point2(1, 2));
      }
    }
    CHECK(rolling);
    // V̈/W along the rolling twist (ω = 1, the free variable of the nullspace): the centre A moves along the
    // incline (Ä = 0) and G̈ = −(G − A) = −t n, so V̈ = −L·G̈ = n·(−t n) = −5t (W = 1)
    std::size_t dim1 = 0;
    for (const StabilityVerdict::SecondOrderSample& smp : v.second_order) {
      if (smp.dim == 1) {
        ++dim1;
        CHECK(sample_value(smp) == Root(FT(-5) * q(t)));
      }
    }
    CHECK(dim1 == 2);  // ±ω
  }
  // the §4.5 form on {c1} (rolling): the 1×1 matrix [−5t] on the basis ξ = (C_y, −C_x, 1) (rotation about C)
  for (const char* t : {"-1/10", "1/3"}) {
    const Point2 G = Point2(1, 2) + q(t) * Vector2(-1, 2);
    const auto f = st::second_order_form_root(s, G, {0});
    CHECK(f.basis.empty());
    REQUIRE(f.basis_root.size() == 1);
    CHECK(f.basis_root[0][0] == c.p_root->y);
    CHECK(f.basis_root[0][1] == -c.p_root->x);
    CHECK(f.basis_root[0][2] == Root(1));
    REQUIRE(f.first_order_vanishes);
    REQUIRE(f.matrix.size() == 1);
    CHECK(f.matrix[0][0] == Root(FT(-5) * q(t)));
    CHECK_THROWS_AS(st::second_order_form(s, G, {0}), poise::InvalidArgument);
  }
  // the inflection circle by itself (closed form §4.2: f flat, J = ρ_m n̂, so O + J = A)
  const st::InflectionCircleRoot ic = st::rolling_inflection_circle_root(c);
  CHECK(ic.pole_W.x == c.p_root->x);
  CHECK(ic.pole_W.y == c.p_root->y);
  CHECK(ic.inflection_pole().x == Root(1));
  CHECK(ic.inflection_pole().y == Root(2));
  CHECK(ic.squared_radius() == Root(FT(1) / FT(4)));
  CHECK_THROWS_AS(st::rolling_inflection_circle(c), poise::InvalidArgument);
  CHECK_THROWS_AS(st::kinematic_disturbance(c, st::Twist{}, st::TwistRate{}), poise::InvalidArgument);
}

TEST_CASE("root points: the four-bar of two corners at irrational points, circle against the verdict", "[stability]") {
  // two frictionless corners on the inclines of normals (−1, 2) and (1, 2) at C1 = t1(2, 1)/√5 and
  // C2 = (3, 0) + t2(−2, 1)/√5: the four-bar's pole and inflection pole by the closed form of §4.4
  // (four_bar_inflection_circle_root) and by the second-order LP of stability_at (the four-bar mode)
  Scene s = two(corner_at({sqrt5 * FT(2) / FT(5), sqrt5 / FT(5)}, -1, 2, 0),
                corner_at({Root(3) - sqrt5 * FT(2) / FT(5), sqrt5 / FT(5)}, 1, 2, 0));
  // the pole by hand: O = C1 + τ(−1, 2) on the symmetry axis x = 3/2: τ = 2√5/5 − 3/2, O_y = √5 − 3 + √5/5
  const st::InflectionCircleRoot ic = st::four_bar_inflection_circle_root(s.contacts[0], s.contacts[1]);
  const Root tau = sqrt5 * FT(2) / FT(5) - Root(FT(3) / FT(2));
  CHECK(ic.pole_W.x == Root(FT(3) / FT(2)));
  CHECK(ic.pole_W.y == sqrt5 / FT(5) + tau * FT(2));
  CHECK_THROWS_AS(st::four_bar_inflection_circle(s.contacts[0], s.contacts[1]), poise::InvalidArgument);
  // equilibrium on the symmetry axis (both normals meet there; the weight splits equally)
  st::EquilibriumRegion R;
  R.kind = st::EquilibriumRegion::Kind::Line;
  R.L_W = Vector2(0, -1);
  R.R_W = Vector2(0, 1);
  R.m_F = FT(0);
  R.s_lo = R.s_hi = FT(3) / FT(2);
  R.algebraic = true;
  st::EquilibriumVerdict e;
  e.equilibrium = true;
  e.on_boundary = true;
  for (const char* y : {"-3", "0", "2"}) {
    const Point2 G(q("3/2"), q(y));
    const StabilityVerdict v = verdict_with(s, R, e, G);
    bool four_bar = false;
    for (const st::MotionMode& m : v.modes) {
      if (m.name.rfind("four-bar c1-c2", 0) == 0) {
        four_bar = true;
        CHECK(same_point(m.pole_W, m.pole_root, std::nullopt, ic.pole_W));
        CHECK(same_point(m.inflection_pole_W, m.inflection_pole_root, std::nullopt, ic.inflection_pole()));
      }
    }
    CHECK(four_bar);
    // §4.4: stable iff y_G < y(J_g) on the pole's vertical
    const Root yj = ic.J_g().y;
    const Root yg(q(y));
    CHECK(v.stability == (yg < yj ? Stability::Stable : yg == yj ? Stability::Critical : Stability::Unstable));
  }
}

TEST_CASE("root points: the algebraic engine on rational points agrees with the rational engine", "[stability]") {
  // random scenes of 2–5 contacts (corners and arcs on lines and round ground, frictional and
  // frictionless, some normals of irrational length): the same scene with its points also given as
  // rational p_root runs the algebraic instantiation (rows in geom::Root) and must give the same verdict,
  // modes, second-order values and margins as the filtered rational engine
  std::mt19937 rng(20261220);
  std::size_t compared = 0;
  for_random_verdicts(
      rng, 120,
      [&](const Scene& s, const st::EquilibriumRegion& R, const Point2& G, const st::EquilibriumVerdict& e,
          const StabilityVerdict& v1) {
        check_same(v1, st::stability_at(with_rational_roots(s), R, G, st::Criterion::Kinematic, e));
        ++compared;
      },
      [&](const Scene& s, const st::EquilibriumRegion& R, const Point2& G, const st::EquilibriumVerdict& e) {
        CHECK_THROWS_AS(st::stability_at(with_rational_roots(s), R, G, st::Criterion::Kinematic, e),
                        poise::InvalidArgument);
      });
  CHECK(compared >= 300);
  // the breakpoints of the first order, in both engines
  Scene s = two(point_contact(0, 0, 0, 1, 0, Curve::arc(1)), point_contact(2, 0, 1, 2, 0, Curve::arc(1)));
  const std::vector<FT> b1 = st::first_order_breakpoints(s);
  const std::vector<Root> b2 = st::first_order_breakpoints_root(with_rational_roots(s));
  REQUIRE(b1.size() == b2.size());
  for (std::size_t i = 0; i < b1.size(); ++i) {
    CHECK(Root(b1[i]) == b2[i]);
  }
  CHECK_THROWS_AS(st::first_order_breakpoints(with_rational_roots(s)), poise::InvalidArgument);
}

TEST_CASE("root points: the sole's first-order breakpoints are its irrational ends", "[stability]") {
  // the pivot about an end changes sign where the CG's vertical passes through it: s = W x_end, the toe's
  // 2√5/5 irrational (W = 1)
  const std::vector<Root> b = st::first_order_breakpoints_root(sole_on_sqrt5_incline(1));
  bool heel = false, toe = false;
  for (const Root& x : b) {
    heel = heel || x == Root(0);
    toe = toe || x == sqrt5 * FT(2) / FT(5);
  }
  CHECK(heel);
  CHECK(toe);
}

TEST_CASE("root points: a long sole of 256 irrational corners (timing logged)", "[stability]") {
  // 256 corners on the sqrt 5 incline at H + (i/255)·d/√5: pivots about the two ends decide, the interior
  // corners are tight along no motion but the pivots lift them; stable strictly inside (as the two-corner sole)
  Scene s = unit_weight_scene();
  const std::size_t k = 256;
  for (std::size_t i = 0; i < k; ++i) {
    const Root f = Root(FT(static_cast<int>(i)) / FT(static_cast<int>(k - 1))) / sqrt5;
    add(s, corner_at({f * FT(2), f}, -1, 2, 1));
  }
  const st::EquilibriumRegion R = sole_region(s);
  const Point2 G(q("1/2"), 1);
  const auto t0 = std::chrono::steady_clock::now();
  const StabilityVerdict v = verdict_with(s, R, sole_equilibrium(G, 1), G);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  WARN("stability_at on " << k << " irrational corners: " << ms << " ms");
  CHECK(v.stability == Stability::Stable);
}

// --- with the library's equilibrium region on algebraic points ---

TEST_CASE("root points: the sole's equilibrium region and verdicts, end to end", "[stability]") {
  // the strip 0 ≤ x ≤ 2√5/5 of the closed form above (μ = 1 > 1/2), now from equilibrium_region
  const Scene s = sole_on_sqrt5_incline(1);
  const st::EquilibriumRegion R = st::equilibrium_region(s);
  REQUIRE(R.kind == st::EquilibriumRegion::Kind::Strip);
  REQUIRE(R.lo());
  REQUIRE(R.hi());
  CHECK(*R.lo() == Root(0));
  CHECK(*R.hi() == sqrt5 * FT(2) / FT(5));
  for (const char* x : {"-1/100", "1/100", "1/2", "89/100", "9/10"}) {
    const Point2 G(q(x), 1);
    INFO("x = " << x);
    const StabilityVerdict v = st::stability_at(s, G);
    const StabilityVerdict w = verdict_with(s, sole_region(s), sole_equilibrium(G, 1), G);  // by hand
    CHECK(v.stability == w.stability);
    CHECK(v.stability == (sole_equilibrium(G, 1).equilibrium ? Stability::Stable : Stability::None));
  }
}

TEST_CASE("root points: the stability region of the sole has an irrational band bound", "[stability]") {
  // the region is the open band 0 < x < 2√5/5 (stable strictly inside the strip, closed form above); its
  // upper bound is irrational: checked against stability_at at rational CGs within 1/1000 either side. On the
  // strip's ends the pivot about that end has a zero first order and the CG on a circle about the corner:
  // stable below it (§4.6 with §4.2 at a corner, J_g = C): the half-line x = 0, y < 0 under the heel. The
  // toe's line x = 2√5/5 holds no rational CG: left out (undecided), with a note. A second route: the same
  // sole on the rational incline (3, 4)/5 has the band and both half-lines.
  const Scene s = sole_on_sqrt5_incline(1);
  const st::StabilityRegion region = st::stability_region(s);
  const Scene r = two(point_contact(0, 0, -4, 3, 2), point_contact(q("3/5"), q("4/5"), -4, 3, 2));
  const st::StabilityRegion rational = st::stability_region(r);
  CHECK(rational.pieces.size() == 3);
  CHECK(rational.complete);
  REQUIRE(region.pieces.size() == 2);
  const st::StabilityPiece& p = region.pieces[0].kind == st::StabilityPiece::Kind::Band ? region.pieces[0]
                                                                                      : region.pieces[1];
  const st::StabilityPiece& h = &p == &region.pieces[0] ? region.pieces[1] : region.pieces[0];
  CHECK(p.kind == st::StabilityPiece::Kind::Band);
  REQUIRE(st::band_lo(p));
  REQUIRE(st::band_hi(p));
  CHECK(*st::band_lo(p) == Root(0));
  CHECK(*st::band_hi(p) == sqrt5 * FT(2) / FT(5));
  CHECK_FALSE(p.s_hi.has_value());  // irrational: only the root form
  CHECK(h.kind == st::StabilityPiece::Kind::HalfLine);
  CHECK(h.s == FT(0));
  CHECK_FALSE(st::piece_from(h).has_value());
  REQUIRE(st::piece_to(h));
  CHECK(st::piece_to(h)->x == Root(0));
  CHECK(st::piece_to(h)->y == Root(0));
  CHECK_FALSE(h.to_closed);
  CHECK(region.complete);  // sound: the undecided line is left out of the pieces
  bool noted = false;
  for (const std::string& n : region.notes) {
    noted = noted || n.find("holds no rational CG") != std::string::npos;
  }
  CHECK(noted);
  const Root x_hi = sqrt5 * FT(2) / FT(5), eps(FT(1) / FT(1000));
  const st::StabilityClassifier cls(region);
  for (const FT& x : {poise::geom::rational_between(x_hi - eps, x_hi), poise::geom::rational_between(x_hi, x_hi + eps),
                      FT(1) / FT(1000), FT(-1) / FT(1000), FT(1) / FT(2), FT(0)}) {
    for (const FT& y : {FT(-1), FT(0), FT(3)}) {
      const Point2 G(x, y);
      INFO("G = (" << poise::geom::to_rational_string(x) << ", " << poise::geom::to_rational_string(y) << ")");
      const Stability v = st::stability_at(s, G).stability;
      CHECK(st::contains(region, G) == (v == Stability::Stable));
      CHECK(cls.contains(G) == (v == Stability::Stable));
      const std::optional<Stability> m = st::map_verdict(region, G);
      REQUIRE(m);
      CHECK(*m == v);
    }
  }
  // certify: a box inside the band is certified (exit status 0 of `poise certify`), one across the
  // irrational bound is not (exit status 1), with an exact rational counterexample beyond it
  const st::Certificate in = st::certify(s, region, st::CgBox{FT(1) / FT(10), FT(0), FT(8) / FT(10), FT(2)});
  INFO(in.explanation);
  CHECK(in.certified);
  const st::Certificate across = st::certify(s, region, st::CgBox{FT(1) / FT(10), FT(0), FT(9) / FT(10), FT(2)});
  INFO(across.explanation);
  CHECK_FALSE(across.certified);
  REQUIRE(across.counterexample);
  CHECK(Root(across.counterexample->p_WG.x()) >= x_hi);
  CHECK(st::stability_at(s, across.counterexample->p_WG).stability != Stability::Stable);
}
