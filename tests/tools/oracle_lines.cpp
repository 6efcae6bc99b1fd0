// Issue 11: the irrational band lines of the stability region (a first-order breakpoint or an equilibrium
// bound at irrational contact points, decided in the scene translated onto the line) against the independent
// long-double oracle of oracle_random.cpp (oracle_ld.hpp: its own gap model, finite differences and GLPK,
// sharing no code with lib/). The oracle gets the scene and the CG as decimals: a CG within 1e-16 m of the
// irrational line has a first order below its zero threshold (1e-9), so it decides the line's second order.
// Every element of every decided irrational line (the open pieces between its roots, and the roots) is asked
// at decimal points of it at least 1e-3 m from its roots; outside the oracle's band the verdicts must agree.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <sstream>

#include "oracle_ld.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/stability/stability_region.hpp"
#include "poise/stability/translated_scene.hpp"

namespace {

namespace st = poise::stability;
namespace orc = poise_test_oracle;
using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Root;
using poise::geom::RootPoint;
using poise::geom::Vector2;
using poise::geom::to_double;

// the scene's contacts in long double (exact points and normals rounded once; radii from ρ or σ|n|)
std::vector<orc::Contact> oracle_contacts(const st::Scene& s) {
  std::vector<orc::Contact> out;
  for (const st::Contact& c : s.contacts) {
    orc::Contact o;
    const RootPoint p = c.point_root(), n = c.normal_root();
    o.cx = to_double(p.x);
    o.cy = to_double(p.y);
    const long double nx = to_double(n.x), ny = to_double(n.y), len = std::sqrt(nx * nx + ny * ny);
    o.nx = nx / len;
    o.ny = ny / len;
    o.mu = CGAL::to_double(c.mu);
    auto side = [&](const st::Curve& k, long double& rho) {
      if (k.is_corner()) return orc::Side::Corner;
      if (k.is_line()) return orc::Side::Line;
      rho = k.sigma ? CGAL::to_double(*k.sigma) * len : k.sigma_root ? to_double(*k.sigma_root) * len
                                                                     : CGAL::to_double(k.rho);
      return orc::Side::Arc;
    };
    o.body = side(c.body, o.rho_body);
    o.ground = side(c.ground, o.rho_ground);
    out.push_back(o);
  }
  return out;
}

// the scene's applied forces in long double (an exact force point, AppliedForce::p_root, rounded once)
std::vector<orc::Force> oracle_forces(const st::Scene& s) {
  std::vector<orc::Force> out;
  for (const st::AppliedForce& a : s.applied) {
    orc::Force f;
    f.fx = CGAL::to_double(a.f_W.x());
    f.fy = CGAL::to_double(a.f_W.y());
    f.at_cg = a.at_cg;
    if (!a.at_cg) {
      const RootPoint p = a.point_root();
      f.px = to_double(p.x);
      f.py = to_double(p.y);
    }
    out.push_back(f);
  }
  return out;
}

struct Tally {
  std::size_t lines = 0, interior = 0, agree = 0, skipped = 0, disagree = 0, stable = 0, not_stable = 0, bound_saturation = 0;
  std::ostringstream failures;
};

// every element of the irrational lines of the map that the region decided, against the oracle
void check_lines(const st::Scene& s, const st::StabilityRegion& r, Tally& t) {
  const st::EquilibriumRegion& R = r.equilibrium;
  const std::vector<orc::Contact> oc = oracle_contacts(s);
  const std::vector<orc::Force> of = oracle_forces(s);
  const long double W = CGAL::to_double(s.weight());
  const Vector2 up = -R.L_W;
  const long double ux = CGAL::to_double(up.x()), uy = CGAL::to_double(up.y()), ul = std::sqrt(ux * ux + uy * uy);
  for (const st::VerdictMap::Line& l : r.verdicts.lines) {
    if (!l.s_root || poise::geom::rational_value(*l.s_root)) continue;
    bool decided = false;
    for (const auto& e : l.elements) decided = decided || e.has_value();
    if (!decided) continue;  // a vanishing line (not stable, no element to ask): not this test's subject
    ++t.lines;
    // a strip end: every CG of it is within the oracle's LP margin of the bound (its declared band), where
    // whether friction must saturate (critical, not stable) can be below its LP's resolution; there its
    // stable and critical are one answer, unstable and none stay exact
    const bool bound = (R.lo() && *R.lo() == *l.s_root) || (R.hi() && *R.hi() == *l.s_root);
    t.interior += !bound;
    const RootPoint P = R.point_on_bound_root(*l.s_root);
    const long double px = to_double(P.x), py = to_double(P.y);
    // the roots as distances along the unit direction up/|up| [m]
    std::vector<long double> rho;
    for (const Root& x : l.roots_root) rho.push_back(to_double(x) * ul);
    auto ask = [&](long double d, const std::optional<st::Stability>& want_exact) {
      if (!want_exact) return;  // an irrational point where a value vanishes: nothing to compare
      const long double gx = px + d * ux / ul, gy = py + d * uy / ul;
      std::string why;
      const std::string o = orc::verdict(W, oc, of, gx, gy, &why);
      if (o == "skip") {
        ++t.skipped;
        return;
      }
      const std::string got = st::to_string(*want_exact);
      const bool merged = bound && o != got && (o == "stable" || o == "critical") && (got == "stable" || got == "critical");
      if (merged) {
        ++t.bound_saturation;
      } else if (o == got) {
        ++t.agree;
        (got == "stable" ? t.stable : t.not_stable)++;
      } else if (++t.disagree <= 10) {
        t.failures << "line s = " << poise::geom::to_exact_string(*l.s_root) << " at " << static_cast<double>(d)
                   << " m along up: region " << got << ", oracle " << o << " (" << why << "); contacts:";
        for (const st::Contact& c : s.contacts) {
          t.failures << " [" << poise::geom::to_exact_string(c.point_root().x) << ", "
                     << poise::geom::to_exact_string(c.point_root().y) << "] n (" << c.n_W << ") mu "
                     << c.mu << (c.body.is_arc() ? " arc " + poise::geom::to_rational_string(c.body.rho) : "");
        }
        for (const st::AppliedForce& a : s.applied) {
          t.failures << " force (" << a.f_W << ") at "
                     << (a.at_cg ? std::string("cg") : poise::geom::to_exact_string(a.point_root().x) + ", " +
                                                          poise::geom::to_exact_string(a.point_root().y));
        }
        t.failures << "\n";
      }
    };
    const std::size_t k = rho.size();
    for (std::size_t i = 0; i <= k; ++i) {
      // the open element between rho[i−1] and rho[i], at two points 1e-3 m or more inside it
      const std::optional<st::Stability>& e = l.elements[2 * i];
      if (k == 0) {
        for (long double d : {-0.7L, 0.0L, 0.45L}) ask(d, e);
      } else if (i == 0) {
        ask(rho[0] - 0.05L, e);
        ask(rho[0] - 0.5L, e);
      } else if (i == k) {
        ask(rho[k - 1] + 0.05L, e);
        ask(rho[k - 1] + 0.5L, e);
      } else if (rho[i] - rho[i - 1] > 4e-3L) {
        ask(rho[i - 1] + (rho[i] - rho[i - 1]) / 3, e);
        ask(rho[i - 1] + 2 * (rho[i] - rho[i - 1]) / 3, e);
      }
      if (i < k) ask(rho[i], l.elements[2 * i + 1]);  // the root itself (often in the oracle's band)
    }
  }
}

// a random stance with irrational contact points: 1–3 feet, each a flat sole (heel and toe corners) or one
// corner or arc, on a ground line of irrational direction d (|d| = √(a² + b²)); points P + t d/|d|
st::Scene draw(std::mt19937_64& rng) {
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  static const int dirs[][2] = {{2, 1}, {1, 2}, {1, 1}, {3, 1}, {1, 3}, {2, -1}, {1, -1}, {3, -1}, {3, 2}, {1, -2}};
  st::Scene s;
  s.mass = FT(1);
  s.gravity = FT(1);
  const int feet = uni(1, 3);
  for (int f = 0; f < feet; ++f) {
    const auto& d = dirs[uni(0, 9)];
    const FT a(d[0]), b(d[1]);
    const Root len = poise::geom::sqrt_root(a * a + b * b);
    const FT px = FT(uni(-8, 8)) / FT(4), py = FT(uni(-2, 2)) / FT(4), mu = FT(uni(0, 3)) / FT(2);
    const int kind = uni(0, 2);  // 0, 1: a flat sole; 2: one corner or arc
    std::vector<FT> ts{FT(uni(-4, 0)) / FT(4)};
    if (kind < 2) ts.push_back(ts[0] + FT(uni(1, 4)) / FT(4));
    const bool arc = kind == 2 && uni(0, 1) == 0;
    for (const FT& t : ts) {
      st::Contact c;
      c.id = "c" + std::to_string(s.contacts.size() + 1);
      c.p_root = RootPoint{Root(px) + Root(t * a) / len, Root(py) + Root(t * b) / len};
      c.p_WC = Point2(FT(to_double(c.p_root->x)), FT(to_double(c.p_root->y)));
      c.n_W = Vector2(-b, a);
      c.mu = mu;
      c.body = arc ? st::Curve::arc(FT(uni(1, 4)) / FT(4)) : st::Curve::corner();
      c.ground = st::Curve::line();
      s.contacts.push_back(c);
    }
  }
  return s;
}

// stances from next() until `want` of them have decided irrational lines (or max_scenes were analysed), each
// against the oracle: the number analysed; with_lines, how many had such lines
template <class Next>
std::size_t check_random(const Next& next, std::size_t want, std::size_t max_scenes, Tally& t, std::size_t& with_lines) {
  std::size_t scenes = 0;
  with_lines = 0;
  while (with_lines < want && scenes < max_scenes) {
    const st::Scene s = next();
    st::StabilityRegion r;
    try {
      r = st::stability_region(s);
    } catch (const poise::InvalidArgument&) {
      continue;  // e.g. interpenetrating curves drawn
    }
    ++scenes;
    const std::size_t before = t.lines;
    check_lines(s, r, t);
    with_lines += t.lines > before;
  }
  return scenes;
}

std::string summary(const Tally& t, std::size_t with_lines) {
  std::ostringstream o;
  o << with_lines << " with decided irrational lines (" << t.lines << " lines, " << t.interior
    << " inside the strip): agree " << t.agree << " (stable " << t.stable << ", not stable " << t.not_stable
    << "), in-band skipped " << t.skipped << " (and " << t.bound_saturation
    << " stable/critical on a strip end), disagree " << t.disagree;
  return o.str();
}

// no disagreement, and enough stances with lines, of each verdict and inside the strip to mean something
void check_tally(const Tally& t, std::size_t with_lines, std::size_t want, std::size_t each, std::size_t interior) {
  INFO(t.failures.str());
  CHECK(t.disagree == 0);
  CHECK(with_lines >= want);
  CHECK(t.stable >= each);
  CHECK(t.not_stable >= each);
  CHECK(t.interior >= interior);
}

}  // namespace

TEST_CASE("irrational band lines of the flat soles on the incline agree with the long-double oracle",
          "[tools][oracle][lines]") {
  // examples/curves/flat_soles_incline_half.json: the inner heel and toe x = ±(1/4 − 6/125·√5) are
  // first-order breakpoints inside the strip, the outer ones its bounds, all irrational
  const st::Scene s =
      poise::io::read_scene_file(std::string(POISE_SOURCE_DIR) + "/examples/curves/flat_soles_incline_half.json").scene;
  const st::StabilityRegion r = st::stability_region(s);
  Tally t;
  check_lines(s, r, t);
  INFO(t.failures.str());
  CHECK(t.lines == 4);
  CHECK(t.disagree == 0);
  CHECK(t.agree >= 8);
  // the chord of the box −0.2 ≤ x ≤ 0.2, 0.9 ≤ y ≤ 1.1 on the inner lines: stable to the oracle at 0.9, 1, 1.1
  const std::vector<orc::Contact> oc = oracle_contacts(s);
  const long double xi = 0.25L - 6.0L / 125.0L * std::sqrt(5.0L);
  for (long double x : {xi, -xi}) {
    for (long double y : {0.9L, 1.0L, 1.1L}) {
      CHECK(orc::verdict(CGAL::to_double(s.weight()), oc, x, y) == "stable");
    }
  }
}

TEST_CASE("irrational band lines of the pushed flat soles agree with the long-double oracle",
          "[tools][oracle][lines]") {
  // tests/tools/data/flat_soles_incline_pushed.json: the flat soles above pushed by (12, −5) N at the fixed
  // body point (0.1, 1.5): every band line is irrational, and deciding one translates the push's point by an
  // irrational offset (AppliedForce::p_root). The inner lines stay inside the strip; the oracle calls the chord
  // of the box −0.2 ≤ x ≤ 0.2, 0.9 ≤ y ≤ 1.1 on them stable, so `poise certify` exits 0 on that box
  // (cli_exit_codes.sh)
  const st::Scene s =
      poise::io::read_scene_file(std::string(POISE_SOURCE_DIR) + "/tests/tools/data/flat_soles_incline_pushed.json").scene;
  REQUIRE(s.applied.size() == 1);
  REQUIRE_FALSE(s.applied[0].at_cg);
  const st::StabilityRegion r = st::stability_region(s);
  CHECK(r.complete);
  Tally t;
  check_lines(s, r, t);
  INFO(t.failures.str());
  CHECK(t.lines == 4);
  CHECK(t.interior == 2);
  CHECK(t.disagree == 0);
  CHECK(t.agree >= 8);
  const std::vector<orc::Contact> oc = oracle_contacts(s);
  const std::vector<orc::Force> of = oracle_forces(s);
  const long double W = CGAL::to_double(s.weight());
  std::size_t inner = 0;
  for (const st::VerdictMap::Line& l : r.verdicts.lines) {
    const st::EquilibriumRegion& R = r.equilibrium;
    if (!l.s_root || *l.s_root == *R.lo() || *l.s_root == *R.hi()) continue;
    const long double x = to_double(*l.s_root) / W;  // L = (0, −W): s = W x
    if (x < -0.2L || x > 0.2L) continue;
    ++inner;
    for (long double y : {0.9L, 1.0L, 1.1L}) {
      CHECK(orc::verdict(W, oc, of, x, y) == "stable");
    }
  }
  CHECK(inner == 2);
}

TEST_CASE("irrational band lines of random stances with forces at fixed points agree with the long-double oracle",
          "[tools][random][oracle][lines]") {
  // the stances of draw() with one or two forces at fixed rational body points: an irrational line is then
  // decided in a translate whose force points are irrational (AppliedForce::p_root, the exact m_F and Σ F·P)
  std::mt19937_64 rng(1106);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto next = [&] {
    st::Scene s = draw(rng);
    const int forces = uni(1, 2);
    for (int i = 0; i < forces; ++i) {
      st::AppliedForce a;
      a.f_W = Vector2(FT(uni(-3, 3)) / FT(10), FT(uni(-3, 1)) / FT(10));
      a.p_WP = Point2(FT(uni(-8, 8)) / FT(4), FT(uni(-4, 8)) / FT(4));
      s.applied.push_back(a);
    }
    return s;
  };
  Tally t;
  std::size_t with_lines = 0;
  const std::size_t scenes = check_random(next, 200, 4000, t, with_lines);
  WARN(scenes << " random stances with fixed forces, " << summary(t, with_lines));
  check_tally(t, with_lines, 200, 10, 50);
}

TEST_CASE("irrational band lines of random stances agree with the long-double oracle", "[tools][random][oracle][lines]") {
  std::mt19937_64 rng(611);
  Tally t;
  std::size_t with_lines = 0;
  const std::size_t scenes = check_random([&] { return draw(rng); }, 300, 3000, t, with_lines);
  WARN(scenes << " random stances, " << summary(t, with_lines));
  check_tally(t, with_lines, 300, 20, 100);
}
