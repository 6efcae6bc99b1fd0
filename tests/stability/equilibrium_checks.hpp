#pragma once
// Independent checks shared by the equilibrium tests on algebraic scenes (irrational contact points and
// normals): the witness's balance and cones recomputed in Root, a brute-force region (every basic solution
// and extreme ray of the strip-end LPs), rational CGs around an irrational bound.
#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "poise/geom/algebraic.hpp"
#include "poise/stability/classifiers.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "scene_builders.hpp"

namespace poise::test {

using geom::Root;
using geom::RootPoint;
using geom::sqrt_root;
using geom::to_exact_string;
using stability::EquilibriumRegion;
using stability::EquilibriumVerdict;
using stability::SupportMethod;
using stability::equilibrium_at;
using stability::equilibrium_region;

inline std::string text(const std::optional<Root>& x) { return x ? geom::to_exact_string(*x) : std::string("inf"); }

inline Root cr(const RootPoint& a, const RootPoint& b) { return a.x * b.y - a.y * b.x; }
inline Root dot(const RootPoint& a, const RootPoint& b) { return a.x * b.x + a.y * b.y; }

// the witness checked independently: force and moment balance recomputed here in Root, each force in its
// cone about the exact normal, the reported parts consistent with the forces
inline void check_witness(const Scene& s, const Point2& G, const stability::EquilibriumVerdict& v) {
  REQUIRE(v.f_root.size() == s.contacts.size());
  CHECK(v.f_W.empty());
  Root fx, fy, moment;
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const Contact& c = s.contacts[i];
    const RootPoint& f = v.f_root[i];
    const RootPoint C = c.point_root(), n = c.normal_root(), t{n.y, -n.x};
    fx += f.x;
    fy += f.y;
    moment += C.x * f.y - C.y * f.x;
    const Root fn = dot(f, n), ft = dot(f, t), nn = dot(n, n);
    CHECK(fn >= Root(0));
    CHECK(ft * ft <= c.mu * c.mu * fn * fn);
    // f = normal_part n + tangent_part t, |t| = |n|; ν² = (f·n)²/(n·n W²)
    CHECK(v.normal_part_root[i] * nn == fn);
    CHECK(v.tangent_part_root[i] * nn == ft);
    CHECK(v.nu_squared_root[i] * nn * s.weight() * s.weight() == fn * fn);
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

// the verdict of two support methods or two descriptions of one scene (the witnesses may differ)
inline void same_verdict(const stability::EquilibriumVerdict& a, const stability::EquilibriumVerdict& b) {
  CHECK(a.equilibrium == b.equilibrium);
  CHECK(a.on_boundary == b.on_boundary);
  CHECK(a.friction_saturated == b.friction_saturated);
  CHECK(a.active == b.active);
}

// rational abscissae on either side of an irrational x (and x itself when rational)
inline std::vector<FT> around(const Root& x) {
  std::vector<FT> out;
  if (const auto r = geom::rational_value(x)) out.push_back(*r);
  out.push_back(geom::rational_between(x - Root(FT(1) / FT(1000)), x));
  out.push_back(geom::rational_between(x, x + Root(FT(1) / FT(1000))));
  return out;
}

// Brute-force strip ends (independent of the simplex): min and max of Σ α m over the basic solutions of
// Σ α e = R (one generator along R, or two with R in their cone), −∞ / +∞ when an extreme ray of
// {β ≥ 0 : Σ β e = 0} (two opposite generators, or three positively spanning 0) has a moment of that sign.
struct Brute {
  bool feasible = false;
  std::optional<Root> lo, hi;
};
inline Brute brute_region(const Scene& s) {
  std::vector<RootPoint> e;
  std::vector<Root> m;
  for (const Contact& c : s.contacts) {
    const RootPoint n = c.normal_root(), C = c.point_root();
    for (int side : c.mu == 0 ? std::vector<int>{0} : std::vector<int>{1, -1}) {
      const FT mu = c.mu * side;
      e.push_back({n.x + mu * n.y, n.y - mu * n.x});
      m.push_back(cr(C, e.back()));
    }
  }
  // R = −L − Σ F_fixed with L = −W ŷ + Σ F_cg; m_F = Σ P × F over the fixed forces
  FT Rx = 0, Ry = s.weight(), mF = 0;
  for (const auto& a : s.applied) {
    Rx -= a.f_W.x();
    Ry -= a.f_W.y();
    if (!a.at_cg) mF += a.p_WP.x() * a.f_W.y() - a.p_WP.y() * a.f_W.x();
  }
  const RootPoint R{Root(Rx), Root(Ry)};
  const std::size_t k = e.size();
  Brute out;
  bool lo_inf = false, hi_inf = false;
  std::vector<Root> vals;
  if (Rx == 0 && Ry == 0) vals.push_back(Root(0));
  for (std::size_t a = 0; a < k; ++a) {
    if (cr(e[a], R) == Root(0) && dot(e[a], R) > Root(0)) vals.push_back(m[a] * (dot(e[a], R) / dot(e[a], e[a])));
    for (std::size_t b = a + 1; b < k; ++b) {
      const Root d = cr(e[a], e[b]);
      if (d == Root(0)) {
        if (dot(e[a], e[b]) < Root(0)) {
          const Root mo = m[a] * -dot(e[a], e[b]) + m[b] * dot(e[a], e[a]);  // wa e_a + wb e_b = 0
          lo_inf = lo_inf || mo < Root(0);
          hi_inf = hi_inf || mo > Root(0);
        }
        continue;
      }
      const Root x = cr(R, e[b]) / d, y = cr(e[a], R) / d;
      if (x >= Root(0) && y >= Root(0)) vals.push_back(m[a] * x + m[b] * y);
      for (std::size_t c = b + 1; c < k; ++c) {
        const Root xa = cr(e[b], e[c]) / d, yb = cr(e[c], e[a]) / d;  // −e_c = xa e_a + yb e_b
        if (xa > Root(0) && yb > Root(0)) {
          const Root mo = m[a] * xa + m[b] * yb + m[c];
          lo_inf = lo_inf || mo < Root(0);
          hi_inf = hi_inf || mo > Root(0);
        }
      }
    }
  }
  if (vals.empty()) return out;
  out.feasible = true;
  if (!lo_inf) out.lo = *std::min_element(vals.begin(), vals.end()) + Root(mF);
  if (!hi_inf) out.hi = *std::max_element(vals.begin(), vals.end()) + Root(mF);
  return out;
}

// The region of s against the brute-force one (its kind counted in kinds): the same feasibility, and the same
// bounds when L ≠ 0. Returns b, or nullopt when either is empty.
inline std::optional<Brute> check_against_brute(const Scene& s, const EquilibriumRegion& r,
                                                std::array<int, 5>& kinds) {
  const Brute b = brute_region(s);
  REQUIRE(r.algebraic);
  ++kinds[static_cast<int>(r.kind)];
  CHECK((r.kind != EquilibriumRegion::Kind::Empty) == b.feasible);
  if (r.kind == EquilibriumRegion::Kind::Empty || !b.feasible) return std::nullopt;
  if (r.L_W != Vector2(0, 0)) {
    CHECK(text(r.lo()) == text(b.lo));
    CHECK(text(r.hi()) == text(b.hi));
  }
  return b;
}

struct VerdictCounts {
  int verdicts = 0, in_eq = 0, saturated = 0;
};

// Every verdict route at rational CGs with s(G) ∈ {0, ±1} and around the finite bounds (moved along the load
// by pick(-2, 2)/2 · L), against the brute-force bounds b: region.side_of and the classifier give the exact
// side, Simplex, Enumeration and Interior the same verdict, the witnesses balance. \pre L ≠ 0
template <class Pick>
void check_verdicts_around(const Scene& s, const stability::EquilibriumRegion& r, const Brute& b, Pick&& pick,
                           VerdictCounts& n) {
  using stability::SupportMethod;
  const stability::EquilibriumClassifier cls(r);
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
    const auto a = stability::equilibrium_at(s, r, G, SupportMethod::Simplex);
    const auto e = stability::equilibrium_at(s, r, G, SupportMethod::Enumeration);
    const auto i = stability::equilibrium_at(s, r, G, SupportMethod::Interior);
    ++n.verdicts;
    CHECK(a.equilibrium == !out);
    CHECK(a.on_boundary == (!out && (on || r.kind == stability::EquilibriumRegion::Kind::Line)));
    same_verdict(a, e);
    same_verdict(a, i);
    if (a.equilibrium) {
      ++n.in_eq;
      n.saturated += a.friction_saturated ? 1 : 0;
      check_witness(s, G, a);
      check_witness(s, G, e);
    }
  }
}

}  // namespace poise::test
