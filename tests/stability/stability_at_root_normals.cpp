// The stability verdict on scenes with irrational contact normal directions (Contact::n_root, issue 11): the
// twist rows (n, C×n), (t, C×t) from the exact normal, σ along it with |n|² = normal_squared_length()
// (rational), the first and second order, the inflection circles and the dynamic criterion in the scene's
// field. Independent routes:
//   (1) a rational direction given as an algebraic unit normal, n_root = (a, b)/√(a² + b²), must give
//       exactly the verdicts, modes and second-order values of the rational contact n_W = (a, b) (the
//       curvature as the same ρ, or σ scaled by the ratio of the lengths);
//   (2) closed forms derived by hand in the comments, on genuinely irrational directions (the unit normal
//       u = (−√(1/3), √(2/3)) of slope −1/√2, and its mirror): a disc rolling on the line of normal u, the
//       four-bar of two corners on the lines of normals u and its mirror, a flat sole tipping about its ends.
// Each equilibrium verdict here is given by hand (equilibrium_at on such scenes is another part's).
#include <catch2/catch.hpp>

#include <chrono>
#include <functional>
#include <random>

#include "poise/core/check.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/stability/dynamic_realizability.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/inflection_circle.hpp"
#include "poise/stability/second_order.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/twist_model.hpp"

#include "dynamic_algebraic_witness.hpp"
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

// u = (−√(1/3), √(2/3)): u·u = 1/3 + 2/3 = 1; its direction has slope −√2 (irrational); tangent
// t = (u_y, −u_x) = (√(2/3), √(1/3)), the line's direction, of slope 1/√2
const Root r13 = sqrt_root(FT(1) / FT(3)), r23 = sqrt_root(FT(2) / FT(3));
const RootPoint u_left{-r13, r23}, u_right{r13, r23};

// a rational stand-in within ~1e-16 of the exact normal, for drawing only: a result that read it would
// differ from the closed forms below
Vector2 stand_in(const RootPoint& n) {
  return Vector2(FT(poise::geom::to_double(n.x)), FT(poise::geom::to_double(n.y)));
}

// contact c with the exact normal n (and its rational stand-in in n_W)
Contact with_normal(Contact c, const RootPoint& n) {
  c.n_root = n;
  c.n_W = stand_in(n);
  return c;
}

Contact corner_on_line(const FT& x, const FT& y, const RootPoint& n, const FT& mu) {
  return with_normal(point_contact(x, y, 0, 1, mu), n);
}

st::EquilibriumRegion line_region(const FT& s) {
  // the Line region {L × G = s} of a vertical unit load (W = 1: L = (0, −1), s(G) = G_x)
  st::EquilibriumRegion R;
  R.kind = st::EquilibriumRegion::Kind::Line;
  R.L_W = Vector2(0, -1);
  R.R_W = Vector2(0, 1);
  R.m_F = FT(0);
  R.s_lo = R.s_hi = s;
  R.algebraic = true;
  return R;
}

// the strip 0 ≤ x ≤ √(2/3) of a sole from H = (0, 0) to T = (√(2/3), √(1/3)) under the unit vertical load, by
// hand (μ = 1 > 1/√2: the load is inside both cones for every CG between the ends' verticals)
st::EquilibriumRegion u_sole_region() {
  st::EquilibriumRegion R;
  R.kind = st::EquilibriumRegion::Kind::Strip;
  R.L_W = Vector2(0, -1);
  R.R_W = Vector2(0, 1);
  R.m_F = FT(0);
  R.s_lo = FT(0);
  R.s_hi_root = r23;
  R.algebraic = true;
  return R;
}


// route (1): the scene with every normal n_W = (a, b) given as the exact λ_i (a, b) (λ_i² rational): the same
// geometry, with each centre-form arc's σ (centre C + σ n) divided by λ_i so that its centre stays; radii ρ
// (along n̂) are unchanged
Scene scaled_root_normals(Scene s, const std::function<Root(const Contact&)>& lambda) {
  for (Contact& c : s.contacts) {
    const Root l = lambda(c);
    for (Curve* side : {&c.body, &c.ground}) {
      if (side->sigma) {
        *side = Curve::centred(Root(*side->sigma) / l);
      }
    }
    c.n_root = RootPoint{Root(c.n_W.x()) * l, Root(c.n_W.y()) * l};
  }
  return s;
}
// one factor √2/2 for every normal (n·n = (a² + b²)/2): the engine's choices of representative directions in
// a twist sector are invariant under a common scale of the rows, so every field of the verdict must agree
Scene common_root_normals(const Scene& s) {
  const Root h = sqrt_root(FT(2)) / FT(2);
  return scaled_root_normals(s, [&](const Contact&) { return h; });
}
// each normal as its unit normal (a, b)/√(a² + b²): a different scale per contact moves the representative
// direction inside a sector of a two-parameter family (not the verdict, the twist spaces or their values)
Scene as_unit_root_normals(const Scene& s) {
  return scaled_root_normals(s, [](const Contact& c) { return Root(1) / sqrt_root(c.n_W.squared_length()); });
}

// the flat sole of length 1 on the line of normal u through the heel H = (0, 0): toe T = t = (√(2/3), √(1/3))
Scene sole_on_u_line(const FT& mu) {
  Contact toe = corner_on_line(0, 0, u_left, mu);
  toe.p_root = RootPoint{r23, r13};
  toe.p_WC = Point2(FT(poise::geom::to_double(r23)), FT(poise::geom::to_double(r13)));
  return two(corner_on_line(0, 0, u_left, mu), toe);
}

}  // namespace

TEST_CASE("root normals: the twist rows of a corner on the line of normal u, by hand", "[stability]") {
  // C = (1, 2), n = u = (−√(1/3), √(2/3)): r = (n, C×n) with C×n = C_x n_y − C_y n_x = √(2/3) + 2√(1/3);
  // t = (√(2/3), √(1/3)), C×t = C_x t_y − C_y t_x = √(1/3) − 2√(2/3); C·n = −√(1/3) + 2√(2/3)
  const Scene s = one(corner_on_line(1, 2, u_left, 1));
  const auto c = st::detail::twist_model<Root>(s, Point2(0, 1));
  REQUIRE(c.rn.size() == 1);
  CHECK(c.rn[0][0] == -r13);
  CHECK(c.rn[0][1] == r23);
  CHECK(c.rn[0][2] == r23 + r13 * FT(2));
  CHECK(c.rt[0][0] == r23);
  CHECK(c.rt[0][1] == r13);
  CHECK(c.rt[0][2] == r13 - r23 * FT(2));
  CHECK(c.C_n[0] == r23 * FT(2) - r13);
  CHECK(c.C_t[0] == r23 + r13 * FT(2));
  // the rational twist model refuses it (it would read the stand-in n_W)
  CHECK_THROWS_AS(st::detail::twist_model(s, Point2(0, 1)), poise::InvalidArgument);
  CHECK_THROWS_AS(st::first_order_breakpoints(s), poise::InvalidArgument);
  CHECK_THROWS_AS(st::second_order_form(s, Point2(0, 1), {0}), poise::InvalidArgument);
  CHECK_THROWS_AS(st::kinematic_disturbance(s.contacts[0], st::Twist{}, st::TwistRate{}), poise::InvalidArgument);
  // the pivot about C: null of the two rows, pole C exactly
  const auto B = st::detail::nullspace(std::vector<st::detail::Vec3T<Root>>{c.rn[0], c.rt[0]});
  REQUIRE(B.size() == 1);
  const auto O = st::detail::pole_xy(B[0]);
  CHECK(O[0] == Root(1));
  CHECK(O[1] == Root(2));
}

TEST_CASE("root normals: a disc rolling on the line of normal u, against the closed form", "[stability]") {
  // a disc of radius ρ (body arc) touching the line of unit normal u at C = (0, 0); centre A = C + ρ u;
  // μ = 1 > |u_x/u_y| = 1/√2, so the vertical load (0, −1) through C is inside the cone: the Line region
  // x_G = 0. Rolling with ω = 1, α = 0 (statics.md §4.2): the centre moves along the line at constant
  // speed, so a_G = −(G − A) and V̈/W = ÿ_G = A_y − G_y = ρ√(2/3) − h for G = (0, h): stable iff
  // h < ρ√(2/3), the height of J_g = C + (J·ŷ)ŷ with J = ρ u (the inflection pole is A)
  for (const char* rho_text : {"1", "3/2"}) {
    const FT rho = q(rho_text);
    Scene s = one(with_normal(point_contact(0, 0, 0, 1, 1, Curve::arc(rho), Curve::line()), u_left));
    const st::EquilibriumRegion R = line_region(FT(0));
    st::EquilibriumVerdict e;
    e.equilibrium = true;
    e.on_boundary = true;
    const Root hJ = r23 * rho;
    for (const char* h_text : {"-1", "0", "4/5", "9/10", "1", "5/4", "3"}) {
      const FT h = q(h_text);
      const Point2 G(0, h);
      INFO("rho " << rho_text << " h " << h_text);
      const StabilityVerdict v = verdict_with(s, R, e, G);
      CHECK(v.stability == (Root(h) < hJ ? Stability::Stable : Stability::Unstable));  // hJ irrational: ≠ h
      bool rolling = false;
      for (const st::MotionMode& m : v.modes) {
        if (m.name == "roll on c1") {
          rolling = true;
          CHECK(same_point(m.pole_W, m.pole_root, Point2(0, 0), std::nullopt));
          CHECK(same_point(m.inflection_pole_W, m.inflection_pole_root, std::nullopt,
                           RootPoint{-r13 * rho, r23 * rho}));
          CHECK(same_point(m.J_g_W, m.J_g_root, std::nullopt, RootPoint{Root(0), hJ}));
        }
      }
      CHECK(rolling);
      std::size_t dim1 = 0;
      for (const StabilityVerdict::SecondOrderSample& smp : v.second_order) {
        if (smp.dim == 1) {
          ++dim1;
          CHECK(sample_value(smp) == hJ - Root(h));
        }
      }
      CHECK(dim1 == 2);  // ±ω
      // the §4.5 form on {c1}: basis ξ = (C_y, −C_x, 1) = (0, 0, 1), matrix [ρ√(2/3) − h]
      const auto f = st::second_order_form_root(s, G, {0});
      REQUIRE(f.basis_root.size() == 1);
      CHECK(f.basis_root[0][2] == Root(1));
      REQUIRE(f.matrix.size() == 1);
      CHECK(f.matrix[0][0] == hJ - Root(h));
    }
    // the inflection circle by itself: pole C, J = ρ u, J_g at height ρ√(2/3), radius² ρ²/4
    const st::InflectionCircleRoot ic = st::rolling_inflection_circle_root(s.contacts[0]);
    CHECK(ic.pole_W.x == Root(0));
    CHECK(ic.J_W.x == -r13 * rho);
    CHECK(ic.J_W.y == r23 * rho);
    CHECK(ic.J_g().y == hJ);
    CHECK(ic.squared_radius() == Root(rho * rho / FT(4)));
    CHECK_THROWS_AS(st::rolling_inflection_circle(s.contacts[0]), poise::InvalidArgument);
    // outside the closed forms' scope (the general routine decides it)
    CHECK_FALSE(st::closed_form_stability(s, Point2(0, 0)).has_value());
  }
}

TEST_CASE("root normals: the four-bar of two corners on the lines of normals u and its mirror", "[stability]") {
  // frictionless body corners at C1 = (−1, 0) on the line of normal u = (−√(1/3), √(2/3)) and C2 = (1, 0) on
  // its mirror (√(1/3), √(2/3)) (a ridge). Pole O = C1 + τ u on the axis x = 0: τ = −√3, O = (0, −√2).
  // §4.4 with corners on lines (σ_m = 0, f flat): J·u_i = (σ_m − τ_i)|u_i|² = √3 for both, so J = (0, J_y)
  // with J_y √(2/3) = √3: J_y = 3√2/2; the inflection pole O + J = (0, √2/2) = J_g on the axis.
  // Equilibrium: the load line x = 0 through O, forces ν(u1 + u2) = (0, 1), ν = √6/4 > 0 (Line s = 0).
  // Stable iff y_G < √2/2.
  const Scene s = two(corner_on_line(-1, 0, u_left, 0), corner_on_line(1, 0, u_right, 0));
  const Root r2 = sqrt_root(FT(2));
  const st::InflectionCircleRoot ic = st::four_bar_inflection_circle_root(s.contacts[0], s.contacts[1]);
  CHECK(ic.pole_W.x == Root(0));
  CHECK(ic.pole_W.y == -r2);
  CHECK(ic.J_W.x == Root(0));
  CHECK(ic.J_W.y == r2 * FT(3) / FT(2));
  CHECK(ic.J_g().y == r2 / FT(2));
  CHECK_THROWS_AS(st::four_bar_inflection_circle(s.contacts[0], s.contacts[1]), poise::InvalidArgument);
  const st::EquilibriumRegion R = line_region(FT(0));
  st::EquilibriumVerdict e;
  e.equilibrium = true;
  e.on_boundary = true;
  for (const char* y : {"-3", "0", "7/10", "71/100", "2"}) {  // √2/2 ≈ 0.7071
    const Point2 G(0, q(y));
    INFO("y_G = " << y);
    const StabilityVerdict v = verdict_with(s, R, e, G);
    bool four_bar = false;
    for (const st::MotionMode& m : v.modes) {
      if (m.name.rfind("four-bar c1-c2", 0) == 0) {
        four_bar = true;
        CHECK(same_point(m.pole_W, m.pole_root, std::nullopt, ic.pole_W));
        CHECK(same_point(m.inflection_pole_W, m.inflection_pole_root, std::nullopt, ic.inflection_pole()));
        CHECK(same_point(m.J_g_W, m.J_g_root, std::nullopt, RootPoint{Root(0), r2 / FT(2)}));
      }
    }
    CHECK(four_bar);
    CHECK(v.stability == (Root(q(y)) < r2 / FT(2) ? Stability::Stable : Stability::Unstable));
  }
}

TEST_CASE("root normals: a flat sole on the line of normal u tips about its ends (closed form)", "[stability]") {
  // statics.md §4.6: two frictional corners H = (0, 0), T = (√(2/3), √(1/3)) on the line of normal u, μ = 1 >
  // 1/√2: the vertical load is inside both cones strictly for every CG strictly between the ends' verticals
  // (0 < x < √(2/3)): both pivots lift the other end and raise the CG: stable, at any height. The first
  // order of the pivot about an end changes sign on its vertical: breakpoints s = x_H = 0 and x_T = √6/3.
  const Scene s = sole_on_u_line(1);
  const st::EquilibriumRegion R = u_sole_region();
  st::EquilibriumVerdict e;
  e.equilibrium = true;
  for (const char* x : {"1/100", "2/5", "4/5", "81/100"}) {  // √(2/3) ≈ 0.8165
    for (const char* y : {"-1", "1/2", "7"}) {
      const Point2 G(q(x), q(y));
      INFO("G (" << x << ", " << y << ")");
      const StabilityVerdict v = verdict_with(s, R, e, G);
      CHECK(v.stability == Stability::Stable);
      std::size_t pivots = 0;
      for (const st::MotionMode& m : v.modes) {
        if (m.name == "pivot about c1 lifting c2") {
          ++pivots;
          CHECK(same_point(m.pole_W, m.pole_root, Point2(0, 0), std::nullopt));
        }
        if (m.name == "pivot about c2 lifting c1") {
          ++pivots;
          CHECK(same_point(m.pole_W, m.pole_root, std::nullopt, RootPoint{r23, r13}));
        }
      }
      CHECK(pivots == 2);
    }
  }
  // beyond the toe's vertical the pivot about the toe lowers the CG at first order (if the CG were in
  // equilibrium there): unstable
  const Point2 out(q("9/10"), 1);
  CHECK(verdict_with(s, R, e, out).stability == Stability::Unstable);
  bool heel = false, toe = false;
  for (const Root& b : st::first_order_breakpoints_root(s)) {
    heel = heel || b == Root(0);
    toe = toe || b == r23;
  }
  CHECK(heel);
  CHECK(toe);
}

TEST_CASE("root normals: a rational direction as an algebraic unit normal gives the rational verdicts",
          "[stability]") {
  // route (1) on random scenes of 2–5 contacts (corners and arcs by radius or by centre, on lines and round
  // ground, frictional and frictionless, normals (a, b) mostly of irrational length): the rational engine
  // on n_W = (a, b) and the algebraic one on n_root = (√2/2)(a, b) (σ·√2 for centre-form arcs) must agree in
  // every field of the verdict, and on the unit normals (a, b)/√(a² + b²) in the verdict and the values of
  // the one-dimensional twist spaces; the equilibrium verdict (which depends on the normals' directions
  // only) is the rational scene's
  std::mt19937 rng(20261221);
  std::size_t compared = 0, stable = 0, unstable = 0;
  auto line_samples = [](const StabilityVerdict& v) {
    std::vector<std::pair<StabilityVerdict::SampleKey, Root>> out;
    for (const StabilityVerdict::SecondOrderSample& smp : v.second_order) {
      using D = StabilityVerdict::SampleKey::Direction;
      if (smp.key.direction == D::Plus || smp.key.direction == D::Minus) {
        out.emplace_back(smp.key, sample_value(smp));
      }
    }
    return out;
  };
  for_random_verdicts(
      rng, 120,
      [&](const Scene& s, const st::EquilibriumRegion& R, const Point2& G, const st::EquilibriumVerdict& e,
          const StabilityVerdict& v1) {
        const Scene a = common_root_normals(s), b = as_unit_root_normals(s);
        REQUIRE(a.has_root_normals());
        check_same(v1, st::stability_at(a, R, G, st::Criterion::Kinematic, e), FT(1) / FT(2));
        // per-contact unit normals: the verdict, the symmetry, and the values along the one-dimensional twist
        // spaces (whose bases are the rref nullspaces of the persisting rows: unchanged by row scaling)
        const StabilityVerdict v3 = st::stability_at(b, R, G, st::Criterion::Kinematic, e);
        CHECK(v3.stability == v1.stability);
        CHECK(v3.neutral == v1.neutral);
        const auto s1 = line_samples(v1), s3 = line_samples(v3);
        REQUIRE(s1.size() == s3.size());
        for (std::size_t i = 0; i < s1.size(); ++i) {
          CHECK(s1[i].first == s3[i].first);
          CHECK(s1[i].second == s3[i].second);
        }
        ++compared;
        stable += v1.stability == Stability::Stable;
        unstable += v1.stability == Stability::Unstable;
      },
      [&](const Scene& s, const st::EquilibriumRegion& R, const Point2& G, const st::EquilibriumVerdict& e) {
        CHECK_THROWS_AS(st::stability_at(common_root_normals(s), R, G, st::Criterion::Kinematic, e),
                        poise::InvalidArgument);
      });
  CHECK(compared >= 300);
  CHECK(stable >= 20);
  CHECK(unstable >= 20);
  // the breakpoints of the first order: the same values (rows scaled by 1/|n| do not move them)
  Scene s = two(point_contact(0, 0, 0, 1, 0, Curve::arc(1)), point_contact(2, 0, 1, 2, 0, Curve::arc(1)));
  const std::vector<FT> b1 = st::first_order_breakpoints(s);
  const std::vector<Root> b2 = st::first_order_breakpoints_root(as_unit_root_normals(s));
  REQUIRE(b1.size() == b2.size());
  for (std::size_t i = 0; i < b1.size(); ++i) {
    CHECK(Root(b1[i]) == b2[i]);
  }
}

TEST_CASE("root normals: the inflection circles of route (1) equal the rational ones", "[stability]") {
  // a rolling arc on a round ground and a four-bar of two arcs, n = (1, 2) (|n| = √5) and (−1, 1) (√2):
  // given as unit algebraic normals with the same radii, the circles are the same points
  const Contact c1 = point_contact(0, 0, 1, 2, 0, Curve::arc(q("1/2")), Curve::arc(-2));
  const Contact c2 = point_contact(3, 1, -1, 1, 0, Curve::arc(1), Curve::line());
  const Scene a = as_unit_root_normals(two(c1, c2));
  for (int i = 0; i < 2; ++i) {
    const st::InflectionCircleRoot r = st::rolling_inflection_circle_root(i == 0 ? c1 : c2);
    const st::InflectionCircleRoot e = st::rolling_inflection_circle_root(a.contacts[i]);
    CHECK(r.J_W.x == e.J_W.x);
    CHECK(r.J_W.y == e.J_W.y);
  }
  const st::InflectionCircleRoot r = st::four_bar_inflection_circle_root(c1, c2);
  const st::InflectionCircleRoot e = st::four_bar_inflection_circle_root(a.contacts[0], a.contacts[1]);
  CHECK(r.pole_W.x == e.pole_W.x);
  CHECK(r.pole_W.y == e.pole_W.y);
  CHECK(r.J_W.x == e.J_W.x);
  CHECK(r.J_W.y == e.J_W.y);
}

TEST_CASE("root normals: a long sole of 256 corners on the line of normal u (timing logged)", "[stability]") {
  // corners at (i/255)·t, t = (√(2/3), √(1/3)), i = 0..255, all on the line of normal u: as the two-corner
  // sole (the interior corners are lifted by both pivots): stable strictly inside
  Scene s = unit_weight_scene();
  const std::size_t k = 256;
  for (std::size_t i = 0; i < k; ++i) {
    const FT f = FT(static_cast<int>(i)) / FT(static_cast<int>(k - 1));
    Contact c = corner_on_line(0, 0, u_left, 1);
    c.p_root = RootPoint{r23 * f, r13 * f};
    c.p_WC = Point2(FT(poise::geom::to_double(c.p_root->x)), FT(poise::geom::to_double(c.p_root->y)));
    add(s, c);
  }
  const st::EquilibriumRegion R = u_sole_region();
  st::EquilibriumVerdict e;
  e.equilibrium = true;
  const Point2 G(q("1/2"), 1);
  const auto t0 = std::chrono::steady_clock::now();
  const StabilityVerdict v = verdict_with(s, R, e, G);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  WARN("stability_at on " << k << " corners with irrational normals: " << ms << " ms");
  CHECK(v.stability == Stability::Stable);
}

// --- the dynamic criterion ---

namespace {

std::vector<std::string> start_names(const std::vector<st::DynamicStart>& v) {
  std::vector<std::string> out;
  for (const st::DynamicStart& d : v) out.push_back(d.name);
  return out;
}

}  // namespace

TEST_CASE("root normals: realizable starts equal those of the rational scene (route 1)", "[stability]") {
  // random scenes of 1–4 contacts: the candidate starts and the realizable ones (unknown inertia, and a given
  // one) of the n_root scene are those of the rational scene, in the same order; every witness of the
  // n_root scene satisfies Newton–Euler exactly along the exact normals
  std::mt19937 rng(611);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::size_t compared = 0, realizable = 0, none = 0;
  for (int sc = 0; sc < 60; ++sc) {
    Scene s = unit_weight_scene();
    const int k = pick(1, 4);
    for (int i = 0; i < k; ++i) {
      const FT x = FT(pick(-4, 4)) / FT(4), y = FT(pick(-1, 1)) / FT(4);
      const FT nx = FT(pick(-2, 2)), ny = FT(pick(1, 3));
      const FT mu = pick(0, 2) == 0 ? FT(0) : FT(pick(1, 4)) / FT(4);
      add(s, point_contact(x, y, nx, ny, mu));
    }
    const Scene a = as_unit_root_normals(s);
    const std::vector<st::MotionStart> c1 = st::candidate_starts(s), c2 = st::candidate_starts(a);
    REQUIRE(c1.size() == c2.size());
    for (std::size_t i = 0; i < c1.size(); ++i) {
      CHECK(c1[i].contacts == c2[i].contacts);
    }
    for (int j = 0; j < 3; ++j) {
      const Point2 G(FT(pick(-4, 4)) / FT(4), FT(pick(1, 8)) / FT(4));
      for (const st::InertiaModel& I : {st::InertiaModel{}, st::InertiaModel{FT(1) / FT(3)}}) {
        const std::vector<st::DynamicStart> d1 = st::realizable_starts(s, G, I), d2 = st::realizable_starts(a, G, I);
        CHECK(start_names(d1) == start_names(d2));
        for (const st::DynamicStart& d : d2) {
          require_valid_witness(a, G, d);
          if (I.known()) CHECK(d.inertia() == Root(*I.I_G));
        }
        ++compared;
        (d1.empty() ? none : realizable) += 1;
      }
    }
  }
  CHECK(compared == 360);
  CHECK(realizable >= 30);
  CHECK(none >= 30);
}

TEST_CASE("root normals: a corner on the line of normal u slips from rest iff μ < 1/√2", "[stability]") {
  // one frictional corner C = (0, 0) on the line of normal u = (−√(1/3), √(2/3)) (tan β = 1/√2), CG G = (0, 1)
  // above it, m = W = 1, any inertia I (κ = 1 + 1/I > 1). By hand: the force f at C has the moment f_x about
  // G, so α = f_x/I and a_C = a_G + α k×(C − G) = (f_x κ, f_y − 1). Free fall penetrates (a_C·n = −u_y);
  // sticking needs a_C = 0, so f_x = 0 and a_G = 0: no start. Slipping keeps a_C·n = 0, which gives
  // f_y − 1 = f_x κ/√2, and then a_C·t = f_x κ(√(2/3) + √(1/3)/√2) has the sign of f_x. Down the slope
  // (a_C·t < 0) the force is ν(u + μ t) with f_x = ν(μ√(2/3) − √(1/3)): realizable iff μ < 1/√2 (then
  // ν > 0 solves a_C·n = 0); up the slope f = ν(u − μ t) has f_x < 0 against a_C·t > 0: never. So some start
  // is realizable (for every inertia) iff μ < 1/√2.
  for (const char* mu : {"7/10", "71/100"}) {  // 1/√2 ≈ 0.7071
    const Scene s = one(corner_on_line(0, 0, u_left, q(mu)));
    const Point2 G(0, 1);
    const std::vector<st::DynamicStart> d = st::realizable_starts(s, G, st::InertiaModel{});
    INFO("mu " << mu);
    const bool slips = Root(q(mu)) < r13 / r23;
    CHECK(!d.empty() == slips);
    for (const st::DynamicStart& x : d) {
      require_valid_witness(s, G, x);
    }
  }
}
