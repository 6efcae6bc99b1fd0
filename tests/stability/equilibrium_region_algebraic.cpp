// The equilibrium region and verdicts on irrational contact points (Contact::p_root): flat soles on inclines
// whose directions have irrational lengths. Expected numbers: closed forms derived next to each check by hand,
// and, on random scenes, an independent brute-force route coded here (every basic solution and extreme ray of
// the strip-end LPs, in Root arithmetic) and the library's Enumeration support method against its Simplex.
#include <chrono>
#include <cstdio>
#include <random>

#include <catch2/catch.hpp>

#include "poise/geom/algebraic.hpp"
#include "poise/stability/classifiers.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::geom::Root;
using poise::geom::RootPoint;
using poise::geom::sqrt_root;
using poise::geom::to_exact_string;
using poise::stability::EquilibriumRegion;
using poise::stability::EquilibriumVerdict;
using poise::stability::SupportMethod;
using poise::stability::equilibrium_at;
using poise::stability::equilibrium_region;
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

std::string text(const std::optional<Root>& x) { return x ? to_exact_string(*x) : std::string("inf"); }

// the witness checked independently: force and moment balance recomputed here in Root, forces in the cones,
// the reported parts consistent with the forces
void check_witness(const Scene& s, const Point2& G, const EquilibriumVerdict& v) {
  REQUIRE(v.f_root.size() == s.contacts.size());
  CHECK(v.f_W.empty());
  Root fx, fy, moment;
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const Contact& c = s.contacts[i];
    const RootPoint& f = v.f_root[i];
    const RootPoint C = c.point_root();
    fx += f.x;
    fy += f.y;
    moment += C.x * f.y - C.y * f.x;
    const Root fn = f.x * c.n_W.x() + f.y * c.n_W.y();
    const Root ft = f.x * c.t_W().x() + f.y * c.t_W().y();
    CHECK(fn >= Root(0));
    CHECK(ft * ft <= c.mu * c.mu * fn * fn);
    // f = normal_part n + tangent_part t, |t| = |n|
    CHECK(v.normal_part_root[i] * c.n_W.squared_length() == fn);
    CHECK(v.tangent_part_root[i] * c.n_W.squared_length() == ft);
    CHECK(v.active[i] == (f.x != Root(0) || f.y != Root(0)));
  }
  FT ax = 0, ay = -s.weight(), am = -G.x() * s.weight();
  for (const auto& a : s.applied) {
    const Point2 p = a.at_cg ? G : a.p_WP;
    ax += a.f_W.x();
    ay += a.f_W.y();
    am += p.x() * a.f_W.y() - p.y() * a.f_W.x();
  }
  CHECK(fx + ax == Root(0));
  CHECK(fy + ay == Root(0));
  CHECK(moment + am == Root(0));
}

// the verdict of two support methods (the witnesses may differ)
void same_verdict(const EquilibriumVerdict& a, const EquilibriumVerdict& b) {
  CHECK(a.equilibrium == b.equilibrium);
  CHECK(a.on_boundary == b.on_boundary);
  CHECK(a.friction_saturated == b.friction_saturated);
  CHECK(a.active == b.active);
}

// CGs on the load line direction near s: a rational s' on either side of an irrational s (and s itself when
// rational)
std::vector<FT> around(const Root& s) {
  std::vector<FT> out;
  if (const auto r = poise::geom::rational_value(s)) out.push_back(*r);
  out.push_back(poise::geom::rational_between(s - Root(FT(1) / FT(1000)), s));
  out.push_back(poise::geom::rational_between(s, s + Root(FT(1) / FT(1000))));
  return out;
}

// Brute-force strip ends (independent of the simplex): min and max of Σ α m over the basic solutions of
// Σ α e = R (one generator along R, or two with R in their cone), −∞ / +∞ when an extreme ray of
// {β ≥ 0 : Σ β e = 0} (two opposite generators, or three positively spanning 0) has a moment of that sign.
struct Brute {
  bool feasible = false;
  std::optional<Root> lo, hi;
};
Brute brute_region(const Scene& s, const EquilibriumRegion& r) {
  std::vector<Vector2> e;
  std::vector<Root> m;
  for (const auto& edge : r.edges) {
    e.push_back(edge.e_W(s));
    const RootPoint C = s.contacts[edge.contact].point_root();
    m.push_back(C.x * e.back().y() - C.y * e.back().x());
  }
  const Vector2 R = r.R_W;
  const std::size_t k = e.size();
  auto cr = [](const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); };
  Brute out;
  bool lo_inf = false, hi_inf = false;
  std::vector<Root> vals;
  if (R == Vector2(0, 0)) vals.push_back(Root(0));
  for (std::size_t a = 0; a < k; ++a) {
    if (cr(e[a], R) == 0 && e[a] * R > 0) vals.push_back(m[a] * ((e[a] * R) / e[a].squared_length()));
    for (std::size_t b = a + 1; b < k; ++b) {
      const FT d = cr(e[a], e[b]);
      if (d == 0) {
        if (e[a] * e[b] < 0) {  // opposite: the ray |e_b| e_a + |e_a| e_b ∝ (e_b·e_b) e_a − (e_a·e_b) e_b... any positive multiple
          const FT wa = -(e[a] * e[b]), wb = e[a].squared_length();  // wa e_a + wb e_b = 0
          const Root mo = m[a] * wa + m[b] * wb;
          lo_inf = lo_inf || mo < Root(0);
          hi_inf = hi_inf || mo > Root(0);
        }
        continue;
      }
      const FT x = cr(R, e[b]) / d, y = cr(e[a], R) / d;
      if (x >= 0 && y >= 0) vals.push_back(m[a] * x + m[b] * y);
      for (std::size_t c = b + 1; c < k; ++c) {
        // 0 = x e_a + y e_b + e_c with x, y > 0
        const FT xa = cr(e[b], e[c]) / d, yb = cr(e[c], e[a]) / d;  // −e_c = xa e_a + yb e_b
        if (xa > 0 && yb > 0) {
          const Root mo = m[a] * xa + m[b] * yb + m[c];
          lo_inf = lo_inf || mo < Root(0);
          hi_inf = hi_inf || mo > Root(0);
        }
      }
    }
  }
  if (vals.empty()) return out;
  out.feasible = true;
  if (!lo_inf) out.lo = *std::min_element(vals.begin(), vals.end()) + Root(r.m_F);
  if (!hi_inf) out.hi = *std::max_element(vals.begin(), vals.end()) + Root(r.m_F);
  return out;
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
  int scenes = 0, verdicts = 0, in_eq = 0, saturated = 0;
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
    const Brute b = brute_region(s, r);
    REQUIRE(r.algebraic);
    CHECK((r.kind != Kind::Empty) == b.feasible);
    if (r.kind == Kind::Empty || !b.feasible) continue;
    const bool L_zero = r.L_W == Vector2(0, 0);
    if (!L_zero) {
      CHECK(text(r.lo()) == text(b.lo));
      CHECK(text(r.hi()) == text(b.hi));
    }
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
    const poise::stability::EquilibriumClassifier cls(r);
    std::vector<FT> ss{FT(0), FT(1), FT(-1)};
    for (const auto& bound : {r.lo(), r.hi()}) {
      if (bound) for (const FT& t : around(*bound)) ss.push_back(t);
    }
    for (const FT& t : ss) {
      const Point2 G = r.point_on_bound(t) + FT(pick(-2, 2)) / FT(2) * (-r.L_W);
      // the exact side of s(G) = t from the brute-force bounds
      const Root sv(t);
      const bool out = (b.lo && sv < *b.lo) || (b.hi && sv > *b.hi);
      const bool on = (b.lo && sv == *b.lo) || (b.hi && sv == *b.hi);
      const auto want = out ? CGAL::ON_UNBOUNDED_SIDE : on ? CGAL::ON_BOUNDARY : CGAL::ON_BOUNDED_SIDE;
      CHECK(r.side_of(G) == want);
      CHECK(cls.side_of(G) == want);
      const EquilibriumVerdict a = equilibrium_at(s, r, G, SupportMethod::Simplex);
      const EquilibriumVerdict e = equilibrium_at(s, r, G, SupportMethod::Enumeration);
      const EquilibriumVerdict i = equilibrium_at(s, r, G, SupportMethod::Interior);
      ++verdicts;
      CHECK(a.equilibrium == !out);
      same_verdict(a, e);
      same_verdict(a, i);
      if (a.equilibrium) {
        ++in_eq;
        saturated += a.friction_saturated ? 1 : 0;
        check_witness(s, G, a);
        check_witness(s, G, e);
      }
    }
  }
  std::printf("algebraic equilibrium random: %d scenes, %d verdicts, %d in equilibrium, %d saturated\n", scenes,
              verdicts, in_eq, saturated);
  CHECK(in_eq > 100);
  CHECK(saturated >= 5);  // the saturated path is exercised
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
