// The equilibrium region and verdicts on irrational contact NORMALS (Contact::n_root, issue 11), with and
// without irrational points. Expected numbers: closed forms derived by hand next to each check; a rational
// direction written as an algebraic normal against the rational scene (the forces are physical, only the
// edge scale changes); on random scenes a brute-force region coded here (every basic solution and extreme ray
// of the strip-end LPs, in Root arithmetic) and the library's Enumeration support method against its Simplex.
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

FT near(const Root& x) { return FT(poise::geom::to_double(x)); }

// a contact at an exact point P with the exact normal n (n·n rational): p_root / n_root when irrational, the
// rational stand-ins p_WC, n_W rounded (never read by the engine on such contacts)
Contact exact_contact(const RootPoint& P, const RootPoint& n, const FT& mu) {
  Contact c = point_contact(near(P.x), near(P.y), near(n.x), near(n.y), mu);
  if (!P.x.is_rational() || !P.y.is_rational()) c.p_root = P;
  if (!n.x.is_rational() || !n.y.is_rational()) c.n_root = n;
  return c;
}

// the bounds' certificates: α > 0, Σ α e = R, Σ α m + m_F = bound (e, m recomputed here from the contacts)
void check_certificates(const Scene& s, const EquilibriumRegion& r) {
  CHECK(r.at_lo.empty());
  CHECK(r.at_hi.empty());
  for (int end = 0; end < 2; ++end) {
    const auto bound = end == 0 ? r.lo() : r.hi();
    const auto& at = end == 0 ? r.at_lo_root : r.at_hi_root;
    if (!bound) {
      CHECK(at.empty());
      continue;
    }  // (with R = 0 the bound m_F may need no force: α = 0)
    Root fx, fy, mo(r.m_F);
    for (const auto& [j, a] : at) {
      const Contact& c = s.contacts[r.edges[j].contact];
      const RootPoint n = c.normal_root(), C = c.point_root();
      const FT mu = c.mu * r.edges[j].side;
      const RootPoint e{n.x + mu * n.y, n.y - mu * n.x};
      CHECK(a > Root(0));
      fx += a * e.x;
      fy += a * e.y;
      mo += a * cr(C, e);
    }
    CHECK(fx == Root(r.R_W.x()));
    CHECK(fy == Root(r.R_W.y()));
    CHECK(mo == *bound);
  }
}

// a flat sole from the exact heel H along the unit direction d (d·d = 1): both corners with the normal
// (−d_y, d_x)
void add_sole(Scene& s, const RootPoint& H, const RootPoint& d, const FT& len, const FT& mu) {
  const RootPoint n{-d.y, d.x};
  add(s, exact_contact(H, n, mu));
  add(s, exact_contact({H.x + d.x * len, H.y + d.y * len}, n, mu));
}

}  // namespace

TEST_CASE("root normals equilibrium: two frictionless corners of irrational normals (Cramer)", "[stability]") {
  // n1 = (√6/3, √3/3) at C1 = (0, 0), n2 = (−√3/3, √6/3) at C2 = (1, 1/2); n·n = 2/3 + 1/3 = 1 for both.
  // R = (0, 1) = α1 n1 + α2 n2: det(n1, n2) = 2/3 + 1/3 = 1, α1 = R × n2 = √3/3, α2 = n1 × R = √6/3.
  // Moments m1 = C1 × n1 = 0, m2 = C2 × n2 = √6/3 + √3/6, so s = α2 m2 = 6/9 + √18/18 = 2/3 + √2/6: the
  // line x = 2/3 + √2/6 (also the abscissa where the two lines of action meet, by hand: 1 − (1 − √2/2)/3).
  const Root r3 = sqrt_root(3), r6 = sqrt_root(6);
  Scene s = unit_weight_scene();
  add(s, exact_contact({Root(0), Root(0)}, {r6 / 3, r3 / 3}, 0));
  add(s, exact_contact({Root(1), Root(FT(1) / FT(2))}, {-r3 / 3, r6 / 3}, 0));
  REQUIRE(s.has_root_normals());
  const EquilibriumRegion r = equilibrium_region(s);
  CHECK(r.algebraic);
  CHECK(r.kind == Kind::Line);
  CHECK(text(r.x_lo_root()) == "2/3 + 1/6*sqrt(2)");
  CHECK(text(r.x_hi_root()) == "2/3 + 1/6*sqrt(2)");
  check_certificates(s, r);
  REQUIRE(r.at_lo_root.size() == 2);
  CHECK(r.at_lo_root[0].second == r3 / 3);
  CHECK(r.at_lo_root[1].second == r6 / 3);
  const poise::stability::EquilibriumClassifier cls(r);
  for (const FT& x : around(*r.x_lo_root())) {
    CHECK(r.side_of(Point2(x, 2)) == CGAL::ON_UNBOUNDED_SIDE);
    CHECK(cls.side_of(Point2(x, 2)) == CGAL::ON_UNBOUNDED_SIDE);
    for (SupportMethod m : {SupportMethod::Simplex, SupportMethod::Enumeration, SupportMethod::Interior}) {
      CHECK(!equilibrium_at(s, r, Point2(x, 2), m).equilibrium);
    }
  }
  // a single frictionless contact of irrational normal cannot balance the rational load: empty
  Scene one_foot = unit_weight_scene();
  add(one_foot, s.contacts[1]);
  CHECK(equilibrium_region(one_foot).kind == Kind::Empty);
}

TEST_CASE("root normals equilibrium: a unit normal of rational direction under a load along it", "[stability]") {
  // n = (√2/2)(−1, 1) at the origin, frictionless, a CG force (1, 0): L = (1, −1), R = (−1, 1) = √2 n, so the
  // region is the line L × G = 0 (G_x + G_y = 0) and on it f = R, normal part √2, ν² = (f·n)² = 2
  const Root h = sqrt_root(2) / 2;
  Scene s = unit_weight_scene();
  add(s, exact_contact({Root(0), Root(0)}, {-h, h}, 0));
  add_force_at_cg(s, 1, 0);
  const EquilibriumRegion r = equilibrium_region(s);
  CHECK(r.kind == Kind::Line);
  CHECK(r.s_lo == FT(0));
  CHECK(r.s_hi == FT(0));
  check_certificates(s, r);
  for (SupportMethod m : {SupportMethod::Simplex, SupportMethod::Enumeration, SupportMethod::Interior}) {
    const EquilibriumVerdict v = equilibrium_at(s, r, Point2(2, -2), m);
    CHECK(v.equilibrium);
    CHECK(v.on_boundary);
    check_witness(s, Point2(2, -2), v);
    CHECK(v.f_root[0].x == Root(-1));
    CHECK(v.f_root[0].y == Root(1));
    CHECK(v.normal_part_root[0] == sqrt_root(2));
    CHECK(v.nu_squared_root[0] == Root(2));
    CHECK(poise::stability::nu_text(v.nu_squared_root[0]) == "sqrt(2)");
    CHECK(!equilibrium_at(s, r, Point2(1, 0), m).equilibrium);
  }
}

TEST_CASE("root normals equilibrium: a flat sole on an incline of irrational slope", "[stability]") {
  // Incline direction d = (cos θ, sin θ), normal u = (−sin θ, cos θ) (u·u = 1), heel H, toe T = H + len d.
  // By hand: both corners share the cone about u of half-angle atan μ; the vertical load R = (0, 1) lies in
  // it iff μ ≥ tan θ, else the region is empty. The moment of a balance f_H + f_T = R is
  // H × R + len (f_T · u) (d × f = u · f), between H × R (f_T = 0) and T × R (f_H = 0) since f·u ≥ 0 in the
  // cone: the strip is the x-range [H_x, T_x] of the sole.
  //   θ with tan θ = √2/2: d = (√6/3, √3/3), u = (−√3/3, √6/3); H = (0, 0), len 1: x ∈ [0, √6/3];
  //   θ = 30°, tan θ = √3/3: d = (√3/2, 1/2), u = (−1/2, √3/2); H = (1, 2), len 2: x ∈ [1, 1 + √3].
  struct Case {
    RootPoint d;
    RootPoint H;
    FT len;
    const char* lo;
    const char* hi;
    std::vector<const char*> feasible, empty;  // μ on either side of tan θ
  };
  const std::vector<Case> cases{
      {{sqrt_root(6) / 3, sqrt_root(3) / 3}, {Root(0), Root(0)}, 1, "0", "1/3*sqrt(6)", {"71/100", "1", "2"},
       {"7/10", "1/2", "0"}},
      {{sqrt_root(3) / 2, Root(FT(1) / FT(2))}, {Root(1), Root(2)}, 2, "1", "1 + sqrt(3)", {"58/100", "3/4"},
       {"57/100", "1/4"}},
  };
  for (const Case& c : cases) {
    for (const char* mu : c.empty) {
      Scene s = unit_weight_scene();
      add_sole(s, c.H, c.d, c.len, q(mu));
      CHECK(equilibrium_region(s).kind == Kind::Empty);
    }
    for (const char* mu : c.feasible) {
      INFO("mu = " << mu);
      Scene s = unit_weight_scene();
      add_sole(s, c.H, c.d, c.len, q(mu));
      REQUIRE(s.has_root_normals());
      const EquilibriumRegion r = equilibrium_region(s);
      CHECK(r.kind == Kind::Strip);
      CHECK(text(r.x_lo_root()) == c.lo);
      CHECK(text(r.x_hi_root()) == c.hi);
      check_certificates(s, r);
      const poise::stability::EquilibriumClassifier cls(r);
      const Root xhi = *r.x_hi_root(), xlo = *r.x_lo_root();
      for (const FT& x : around(xhi)) {
        const Point2 G(x, 3);
        const bool inside = Root(x) < xhi;
        const auto want = inside ? CGAL::ON_BOUNDED_SIDE : CGAL::ON_UNBOUNDED_SIDE;
        CHECK(r.side_of(G) == want);
        CHECK(cls.side_of(G) == want);
        for (SupportMethod m : {SupportMethod::Simplex, SupportMethod::Enumeration, SupportMethod::Interior}) {
          const EquilibriumVerdict v = equilibrium_at(s, r, G, m);
          CHECK(v.equilibrium == inside);
          if (inside) {
            check_witness(s, G, v);
            CHECK(v.active == std::vector<bool>{true, true});
            CHECK(!v.on_boundary);
            CHECK(!v.friction_saturated);  // R strictly inside the cones (μ > tan θ)
          }
        }
      }
      // on the rational bound x = H_x: only the heel can carry the weight (f_T · u = 0 forces f_T = 0)
      const Point2 G0(*poise::geom::rational_value(xlo), -1);
      for (SupportMethod m : {SupportMethod::Simplex, SupportMethod::Enumeration}) {
        const EquilibriumVerdict v0 = equilibrium_at(s, r, G0, m);
        CHECK(v0.on_boundary);
        check_witness(s, G0, v0);
        CHECK(v0.active == std::vector<bool>{true, false});
        CHECK(v0.f_root[0].y == Root(1));
      }
    }
  }
}

TEST_CASE("root normals equilibrium: a rational direction as an algebraic normal gives the rational region",
          "[stability]") {
  // route (1): normals (±1, 1) written as the unit normals (√2/2)(±1, 1); the region depends on the
  // directions only (same bounds, kind), the verdicts too. With μ < 1 every edge points up, so the
  // force-and-moment LP has no ray and Enumeration's witness (the mean of its vertices, balances of physical
  // forces) is the same force vector on both scenes; ν² too (it does not depend on the normal's scale).
  std::mt19937 rng(11);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const std::vector<std::array<int, 2>> normals{{-1, 1}, {1, 1}, {0, 1}};
  const std::vector<const char*> mus{"0", "1/4", "1/2", "3/4"};
  const Root h = sqrt_root(2) / 2;
  int compared = 0;
  for (int n_scene = 0; n_scene < 40; ++n_scene) {
    Scene a = unit_weight_scene(), b = unit_weight_scene();
    const int k = pick(1, 5);
    for (int i = 0; i < k; ++i) {
      const auto& n = normals[pick(0, 2)];
      const FT x = FT(pick(-8, 8)) / FT(4), y = FT(pick(-4, 4)) / FT(4), mu = q(mus[pick(0, 3)]);
      add(a, point_contact(x, y, n[0], n[1], mu));
      add(b, n[0] == 0 ? point_contact(x, y, 0, 1, mu)
                       : exact_contact({Root(x), Root(y)}, {h * n[0], h * n[1]}, mu));
    }
    if (pick(0, 3) == 0) add_force_at_cg(a, FT(pick(-2, 2)) / FT(4), 0);
    b.applied = a.applied;
    if (!b.has_root_normals()) continue;
    const EquilibriumRegion ra = equilibrium_region(a), rb = equilibrium_region(b);
    CHECK(rb.algebraic);
    CHECK(ra.kind == rb.kind);
    CHECK(text(ra.lo()) == text(rb.lo()));
    CHECK(text(ra.hi()) == text(rb.hi()));
    if (rb.kind == Kind::Empty) continue;
    check_certificates(b, rb);
    std::vector<FT> ss{FT(0), FT(1) / FT(3), FT(-5) / FT(4)};
    for (const auto& bound : {ra.lo(), ra.hi()}) {
      if (bound) for (const FT& t : around(*bound)) ss.push_back(t);
    }
    for (const FT& t : ss) {
      const Point2 G = ra.point_on_bound(t) + FT(1) / FT(2) * (-ra.L_W);  // s(G) = t
      for (SupportMethod m : {SupportMethod::Simplex, SupportMethod::Enumeration}) {
        const EquilibriumVerdict va = equilibrium_at(a, ra, G, m), vb = equilibrium_at(b, rb, G, m);
        same_verdict(va, vb);
        if (!vb.equilibrium) continue;
        check_witness(b, G, vb);
        if (m != SupportMethod::Enumeration) continue;
        ++compared;
        for (std::size_t i = 0; i < a.contacts.size(); ++i) {
          CHECK(vb.f_root[i].x == Root(va.f_W[i].x()));
          CHECK(vb.f_root[i].y == Root(va.f_W[i].y()));
          CHECK(vb.nu_squared_root[i] == Root(va.nu_squared[i]));
        }
      }
    }
  }
  std::printf("root normals equilibrium, rational directions: %d Enumeration witnesses compared\n", compared);
  CHECK(compared > 30);
}

TEST_CASE("root normals equilibrium: random scenes, Simplex against Enumeration and a brute-force region",
          "[stability]") {
  std::mt19937 rng(20261221);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  // exact normals: rational ones, unit normals of rational direction (a, b)/√(a² + b²), and irrational
  // directions with rational n·n: (√2, 1), (−1, √2), (√3/2, 1/2), (−√3/3, √6/3), (1, −√3); all in
  // Q(√2, √3) with the points (the enumeration oracle's cost grows with the field's degree)
  const Root r2 = sqrt_root(2), r3 = sqrt_root(3), r6 = sqrt_root(6);
  const std::vector<RootPoint> normals{
      {Root(0), Root(1)},      {Root(-1), Root(2)},     {Root(1), Root(1)},       {Root(1), Root(0)},
      {r2 / 2, r2 / 2},        {-r2 / 2, r2 / 2},       {r2 / 2, -r2 / 2},        {r2, Root(1)},
      {Root(-1), r2},          {r3 / 2, Root(1) / 2},   {-r3 / 3, r6 / 3},        {Root(1), -r3},
      {-r3 / 2, Root(1) / 2},  {Root(0), Root(-1)}};
  const std::vector<const char*> mus{"0", "1/4", "1/2", "1", "2"};
  int scenes = 0, with_points = 0, zero_R = 0;
  VerdictCounts counts;
  std::array<int, 5> kinds{};
  while (scenes < 220) {
    Scene s = unit_weight_scene();
    const int k = pick(2, pick(0, 2) ? 5 : 8);
    for (int i = 0; i < k; ++i) {
      // mostly upward normals (feasible regions), some sideways and downward ones (half-planes, planes)
      const RootPoint& n = normals[pick(0, pick(0, 2) ? 11 : static_cast<int>(normals.size()) - 1)];
      auto coord = [&] {
        return Root(FT(pick(-6, 6)) / FT(4)) + (pick(0, 5) == 0 ? Root(FT(pick(-4, 4)) / FT(4)) * r2 : Root(0));
      };
      add(s, exact_contact({coord(), coord()}, n, q(mus[pick(0, pick(0, 1) ? 2 : 4)])));
    }
    if (pick(0, 4) == 0) add_force_at_cg(s, FT(pick(-2, 2)) / FT(4), 0);
    if (pick(0, 4) == 0) add_force(s, FT(pick(-2, 2)) / FT(4), FT(pick(-2, 2)) / FT(4), FT(pick(-2, 2)), 0);
    if (pick(0, 14) == 0) {
      // the weight held by a fixed force: R = 0, the balances a cone (rays only)
      s.applied.clear();
      add_force(s, 0, 1, FT(pick(-2, 2)), 0);
    }
    if (!s.has_root_normals()) continue;
    ++scenes;
    zero_R += s.applied.size() == 1 && s.applied[0].f_W == Vector2(0, 1) ? 1 : 0;
    with_points += s.has_root_points() ? 1 : 0;
    const EquilibriumRegion r = equilibrium_region(s);
    const std::optional<Brute> b = check_against_brute(s, r, kinds);
    if (!b) continue;
    const bool L_zero = r.L_W == Vector2(0, 0);
    check_certificates(s, r);
    if (L_zero) continue;
    check_verdicts_around(s, r, *b, pick, counts);
  }
  std::printf("root normals equilibrium random: %d scenes (%d with irrational points, %d with R = 0), %d "
              "verdicts, %d in equilibrium, %d saturated\n",
              scenes, with_points, zero_R, counts.verdicts, counts.in_eq, counts.saturated);
  std::printf("  kinds: %d empty, %d line, %d strip, %d half-plane, %d plane\n", kinds[0], kinds[1], kinds[2],
              kinds[3], kinds[4]);
  CHECK(counts.in_eq > 100);
  CHECK(with_points > 20);
  CHECK(zero_R > 3);
  CHECK(kinds[static_cast<int>(Kind::Strip)] > 0);
  CHECK(kinds[static_cast<int>(Kind::HalfPlane)] > 0);
  CHECK(kinds[static_cast<int>(Kind::Plane)] > 0);
  CHECK(counts.saturated >= 5);
}

TEST_CASE("root normals equilibrium: 1024 contacts of irrational normal (timed in the log)", "[stability]") {
  // 512 soles of length 1 on one 30° incline through the origin (d = (√3/2, 1/2), u = (−1/2, √3/2)), heel i
  // at 2i d, μ = 1 > tan 30°: all corners lie on one line with one cone, so by the single sole's closed form
  // (above) the strip is the x-range of the corners, [0, (1022 + 1)·√3/2] = [0, 1023/2 √3].
  Scene s = unit_weight_scene();
  const RootPoint d{sqrt_root(3) / 2, Root(FT(1) / FT(2))};
  for (int i = 0; i < 512; ++i) add_sole(s, {d.x * (2 * i), d.y * (2 * i)}, d, 1, 1);
  REQUIRE(s.contacts.size() == 1024);
  const auto t0 = std::chrono::steady_clock::now();
  const EquilibriumRegion r = equilibrium_region(s);
  const auto t1 = std::chrono::steady_clock::now();
  CHECK(text(r.x_lo_root()) == "0");
  CHECK(text(r.x_hi_root()) == "1023/2*sqrt(3)");
  const Point2 G(FT(301), 3);
  const EquilibriumVerdict v = equilibrium_at(s, r, G);
  const auto t2 = std::chrono::steady_clock::now();
  CHECK(v.equilibrium);
  CHECK(!v.friction_saturated);
  check_witness(s, G, v);
  std::printf("root normals equilibrium k = 1024: region %.3f s, verdict %.3f s\n",
              std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
}
