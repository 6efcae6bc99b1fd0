// The equilibrium region and verdicts on irrational contact points (Contact::p_root): flat soles on inclines
// whose directions have irrational lengths. Expected numbers: closed forms derived next to each check by hand,
// and, on random scenes, an independent brute-force route (equilibrium_checks.hpp: every basic solution and
// extreme ray of the strip-end LPs, in Root arithmetic) and the library's Enumeration support method against
// its Simplex.
#include <array>
#include <chrono>
#include <cstdio>
#include <random>

#include <catch2/catch.hpp>

#include "poise/geom/algebraic.hpp"
#include "poise/stability/classifiers.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "equilibrium_checks.hpp"
#include "scene_builders.hpp"

using namespace poise::test;  // with the names of equilibrium_checks.hpp
using Kind = EquilibriumRegion::Kind;

namespace {

// a contact at an exact (possibly irrational) point; p_WC a rational point near it (never used by the engine)
Contact root_contact(const RootPoint& P, const FT& nx, const FT& ny, const FT& mu) {
  Contact c = point_contact(FT(poise::geom::to_double(P.x)), FT(poise::geom::to_double(P.y)), nx, ny, mu);
  if (!P.x.is_rational() || !P.y.is_rational()) {
    c.p_root = P;
  }
  return c;
}

// a flat sole of length len from the heel H along the unit direction d/|d| (|d|² = d2 irrational in general):
// both corners with the incline's normal (−d_y, d_x)
void add_sole(Scene& s, const RootPoint& H, const FT& dx, const FT& dy, const FT& len, const FT& mu) {
  const Root u = sqrt_root(dx * dx + dy * dy);
  const RootPoint T{H.x + len * dx / u, H.y + len * dy / u};
  add(s, root_contact(H, -dy, dx, mu));
  add(s, root_contact(T, -dy, dx, mu));
}

}  // namespace

TEST_CASE("algebraic equilibrium: a flat sole on the incline d = (2, 1)", "[stability]") {
  // heel H = (0, 0), length 2: toe T = 2 d/√5 = (4/5 √5, 2/5 √5). Closed form (statics.md §2.3): with
  // μ ≥ tan θ = 1/2 every point of the sole can carry the weight alone and the friction cones hold no
  // horizontal pair beyond the sole, so the strip is the x-range [H_x, T_x] = [0, 4/5 √5]; μ < 1/2: empty.
  for (const char* mu : {"1/2", "1", "3"}) {
    Scene s = unit_weight_scene();
    add_sole(s, {Root(0), Root(0)}, 2, 1, 2, q(mu));
    const EquilibriumRegion r = equilibrium_region(s);
    CHECK(r.algebraic);
    CHECK(r.kind == Kind::Strip);
    CHECK(r.s_lo);  // 0 is rational
    CHECK(!r.s_hi);
    REQUIRE(r.s_hi_root);
    CHECK(text(r.x_lo_root()) == "0");
    CHECK(text(r.x_hi_root()) == "4/5*sqrt(5)");
    CHECK(to_exact_string(r.point_on_bound_root(*r.hi()).x) == "4/5*sqrt(5)");
    for (const FT& x : around(*r.x_hi_root())) {
      const Point2 G(x, 1);
      const bool inside = Root(x) < *r.x_hi_root();
      CHECK(r.side_of(G) == (inside ? CGAL::ON_BOUNDED_SIDE : CGAL::ON_UNBOUNDED_SIDE));
      for (SupportMethod m : {SupportMethod::Simplex, SupportMethod::Enumeration, SupportMethod::Interior}) {
        const EquilibriumVerdict v = equilibrium_at(s, r, G, m);
        CHECK(v.equilibrium == inside);
        if (inside) {
          check_witness(s, G, v);
          CHECK(v.active == std::vector<bool>{true, true});
          CHECK(!v.on_boundary);
          // μ = 1/2: the weight is vertical, on the cone edge n + t/2 = (0, 5/2) of both corners: saturated
          CHECK(v.friction_saturated == (std::string(mu) == "1/2"));
        }
      }
    }
    // on the rational bound x = 0: only the heel can carry the weight
    const EquilibriumVerdict v0 = equilibrium_at(s, r, Point2(0, 5));
    CHECK(v0.on_boundary);
    check_witness(s, Point2(0, 5), v0);
    CHECK(v0.active == std::vector<bool>{true, false});
  }
  Scene s = unit_weight_scene();
  add_sole(s, {Root(0), Root(0)}, 2, 1, 2, q("49/100"));
  CHECK(equilibrium_region(s).kind == Kind::Empty);
}

TEST_CASE("algebraic equilibrium: frictionless soles and an applied force", "[stability]") {
  {
    // frictionless on flat ground at x = √2 and x = 1 + √3: normals vertical, the strip is [√2, 1 + √3]
    Scene s = unit_weight_scene();
    add(s, root_contact({sqrt_root(2), Root(0)}, 0, 1, 0));
    add(s, root_contact({Root(1) + sqrt_root(3), Root(0)}, 0, 1, 0));
    const EquilibriumRegion r = equilibrium_region(s);
    CHECK(r.kind == Kind::Strip);
    CHECK(text(r.x_lo_root()) == "sqrt(2)");
    CHECK(text(r.x_hi_root()) == "1 + sqrt(3)");
    const EquilibriumVerdict v = equilibrium_at(s, r, Point2(2, 0));
    CHECK(v.equilibrium);
    check_witness(s, Point2(2, 0), v);
    // one frictionless foot at x = √2: the line x = √2, which no rational CG is on
    Scene one_foot = unit_weight_scene();
    add(one_foot, s.contacts[0]);
    const EquilibriumRegion l = equilibrium_region(one_foot);
    CHECK(l.kind == Kind::Line);
    CHECK(text(l.x_lo_root()) == "sqrt(2)");
    for (const FT& x : around(sqrt_root(2))) {
      CHECK(l.side_of(Point2(x, 0)) == CGAL::ON_UNBOUNDED_SIDE);
      CHECK(!equilibrium_at(one_foot, l, Point2(x, 0)).equilibrium);
    }
  }
  {
    // the frictionless sole on d = (2, 1) cannot hold gravity alone (its normal is not vertical): empty
    Scene s = unit_weight_scene();
    add_sole(s, {Root(0), Root(0)}, 2, 1, 2, 0);
    CHECK(equilibrium_region(s).kind == Kind::Empty);
    // with a CG force (1/2, 0): L = (1/2, −1), R = −L = n/2; α_H + α_T = 1/2 with moments H × n = 0 and
    // T × n = 2 T_x + T_y = 2√5 (by hand): s(G) = L × G = G_x + G_y/2 ∈ [0, √5], a tilted strip
    add_force_at_cg(s, q("1/2"), 0);
    const EquilibriumRegion r = equilibrium_region(s);
    CHECK(r.kind == Kind::Strip);
    CHECK(!r.is_vertical());
    CHECK(text(r.lo()) == "0");
    CHECK(text(r.hi()) == "sqrt(5)");
    for (const FT& t : around(sqrt_root(5))) {
      const Point2 G(t - 1, 2);  // s = t
      const bool inside = Root(t) < sqrt_root(5);
      const EquilibriumVerdict v = equilibrium_at(s, r, G);
      CHECK(v.equilibrium == inside);
      if (inside) check_witness(s, G, v);
    }
  }
}

TEST_CASE("algebraic equilibrium: two feet on inclines of two square classes", "[stability]") {
  // foot A on d = (2, 1) from (0, 0), length 2, μ = 1/2: edges (0, 5/2) and (−2, 3/2) at H1 and
  // T1 = (4/5 √5, 2/5 √5); foot B on d = (1, −1) (normal (1, 1)) from H2 = (−3 − √2/2, √2/2), length 1 (toe
  // T2 = (−3, 0)), μ = 1: edges (2, 0) and (0, 2). R = (0, 1) is carried by a vertical edge alone
  // (x ∈ {0, T1_x, H2_x, −3}) or by (−2, 3/2) at A with (2, 0) at B, α = 2/3 each: moment
  // (2/3)(1.5 x_A + 2 y_A − 2 y_B) ∈ {0, 4/3 √5, −2/3 √2, 4/3 √5 − 2/3 √2}; no other pair holds R, all edges
  // point up (no ray). By hand: the strip is [−3 − √2/2, 4/3 √5].
  Scene s = unit_weight_scene();
  add_sole(s, {Root(0), Root(0)}, 2, 1, 2, q("1/2"));
  add_sole(s, {Root(-3) - sqrt_root(2) / 2, sqrt_root(2) / 2}, 1, -1, 1, 1);
  const EquilibriumRegion r = equilibrium_region(s);
  CHECK(r.kind == Kind::Strip);
  REQUIRE(r.x_lo_root());
  REQUIRE(r.x_hi_root());
  CHECK(text(r.x_lo_root()) == "-3 - 1/2*sqrt(2)");
  CHECK(text(r.x_hi_root()) == "4/3*sqrt(5)");
  const poise::stability::EquilibriumClassifier cls(r);
  for (const auto& b : {*r.x_lo_root(), *r.x_hi_root()}) {
    for (const FT& x : around(b)) {
      const Point2 G(x, 1);
      const bool inside = Root(x) > *r.x_lo_root() && Root(x) < *r.x_hi_root();
      const auto want = inside ? CGAL::ON_BOUNDED_SIDE : CGAL::ON_UNBOUNDED_SIDE;
      CHECK(r.side_of(G) == want);
      CHECK(cls.side_of(G) == want);
      const EquilibriumVerdict a = equilibrium_at(s, r, G, SupportMethod::Simplex);
      const EquilibriumVerdict e = equilibrium_at(s, r, G, SupportMethod::Enumeration);
      CHECK(a.equilibrium == inside);
      same_verdict(a, e);
      if (inside) {
        check_witness(s, G, a);
        check_witness(s, G, e);
      }
    }
  }
}

TEST_CASE("algebraic equilibrium: random scenes, Simplex against Enumeration and a brute-force region",
          "[stability]") {
  std::mt19937 rng(20261220);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const std::vector<std::array<int, 2>> normals{{0, 1}, {-1, 2}, {1, 2}, {1, 1}, {-1, 1}, {1, 3}, {2, -1}, {-1, 0}};
  const std::vector<const char*> mus{"0", "1/4", "1/2", "1", "2"};
  const std::vector<int> radicands{2, 5, 10};
  int scenes = 0;
  VerdictCounts counts;
  std::array<int, 5> kinds{};  // by EquilibriumRegion::Kind
  while (scenes < 220) {
    Scene s = unit_weight_scene();
    const int k = pick(2, 8);
    for (int i = 0; i < k; ++i) {
      const auto& n = normals[pick(0, pick(0, 1) ? 2 : static_cast<int>(normals.size()) - 1)];
      const int r = radicands[pick(0, 2)];
      auto coord = [&] {
        return Root(FT(pick(-6, 6)) / FT(4)) + (pick(0, 2) ? Root(FT(pick(-4, 4)) / FT(4)) * sqrt_root(r) : Root(0));
      };
      add(s, root_contact({coord(), coord()}, n[0], n[1], q(mus[pick(0, 4)])));
    }
    if (pick(0, 4) == 0) add_force_at_cg(s, FT(pick(-2, 2)) / FT(4), 0);
    if (pick(0, 4) == 0) add_force(s, FT(pick(-2, 2)) / FT(4), FT(pick(-2, 2)) / FT(4), FT(pick(-2, 2)), 0);
    if (!s.has_root_points()) continue;
    ++scenes;
    const EquilibriumRegion r = equilibrium_region(s);
    const std::optional<Brute> b = check_against_brute(s, r, kinds);
    if (!b) continue;
    const bool L_zero = r.L_W == Vector2(0, 0);
    // the certificates attain the bounds: Σ α e = R, Σ α m + m_F = bound
    for (int end = 0; end < 2; ++end) {
      const auto bound = end == 0 ? r.lo() : r.hi();
      if (!bound) continue;
      const auto& at = end == 0 ? r.at_lo : r.at_hi;
      Vector2 f(0, 0);
      Root mo(r.m_F);
      for (const auto& [j, a] : at) {
        CHECK(a > 0);
        f = f + a * r.edges[j].e_W(s);
        mo += a * r.edges[j].m_root(s);
      }
      CHECK(f == r.R_W);
      CHECK(mo == *bound);
    }
    if (L_zero) continue;
    check_verdicts_around(s, r, *b, pick, counts);
  }
  std::printf("algebraic equilibrium random: %d scenes, %d verdicts, %d in equilibrium, %d saturated\n", scenes,
              counts.verdicts, counts.in_eq, counts.saturated);
  std::printf("  kinds: %d empty, %d line, %d strip, %d half-plane, %d plane\n", kinds[0], kinds[1], kinds[2],
              kinds[3], kinds[4]);
  CHECK(counts.in_eq > 100);
  CHECK(kinds[static_cast<int>(Kind::Strip)] > 0);
  CHECK(kinds[static_cast<int>(Kind::HalfPlane)] > 0);
  CHECK(kinds[static_cast<int>(Kind::Plane)] > 0);
  CHECK(counts.saturated >= 5);  // the saturated path is exercised
}

TEST_CASE("algebraic equilibrium: 1024 irrational points (timed in the log)", "[stability]") {
  // 512 soles of length 1 on d = (2, 1), heels at x = i (rational), toes at i + 2/√5: μ = 1 holds each point
  // alone and no pair reaches beyond the soles (as in the single sole above), so the strip is
  // [0, 511 + 2/5 √5] by the closed form of one sole.
  Scene s = unit_weight_scene();
  for (int i = 0; i < 512; ++i) add_sole(s, {Root(i), Root(FT(i) / FT(2))}, 2, 1, 1, 1);
  const auto t0 = std::chrono::steady_clock::now();
  const EquilibriumRegion r = equilibrium_region(s);
  const auto t1 = std::chrono::steady_clock::now();
  CHECK(text(r.x_lo_root()) == "0");
  CHECK(text(r.x_hi_root()) == "511 + 2/5*sqrt(5)");
  const Point2 G(FT(1001) / FT(4), 3);
  const EquilibriumVerdict v = equilibrium_at(s, r, G);
  const auto t2 = std::chrono::steady_clock::now();
  CHECK(v.equilibrium);
  CHECK(!v.friction_saturated);
  check_witness(s, G, v);
  std::printf("algebraic equilibrium k = 1024: region %.3f s, verdict %.3f s\n",
              std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
}
