// Issue 11: the exact verdict on irrational contact points (Contact::p_root) against the independent
// long-double oracle of oracle_random.cpp (oracle_ld.hpp: its own gap model, finite differences and GLPK,
// sharing no code with lib/), fed with the algebraic scenes as decimals. Random scenes of 2–6 contacts on
// straight ground lines of irrational direction d (|d| = √(a² + b²) not rational): C = P + t d/|d| with P and
// t rational, so C is in Q(√(a² + b²)); corners and arcs (a radius on the normal of irrational length).
// A second family has contact NORMALS of irrational direction (Contact::n_root): n = √m·(±√p, √(1 − p)) with
// (1 − p)/p not a rational square (n·n = m rational), contact points C = P + τ t on the line through P along
// the exact tangent t (so C is algebraic too when τ ≠ 0), corners and arcs on straight or round ground.
// The oracle's declared band (oracle_random.cpp) leaves some CGs undecided ("skip"); outside it the verdicts
// must agree exactly: zero disagreements.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <sstream>

#include "oracle_ld.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"

namespace {

namespace st = poise::stability;
using poise::geom::FT;
using poise::geom::Point2;
using poise::geom::Root;
using poise::geom::RootPoint;
using poise::geom::Vector2;

// a scene of unit weight (m = g = 1) and the oracle's copy of its contacts
struct Drawn {
  st::Scene scene = [] {
    st::Scene s;
    s.mass = FT(1);
    s.gravity = FT(1);
    return s;
  }();
  std::vector<poise_test_oracle::Contact> oracle;
};

// the oracle's copy of a contact in long double, from its exact point and normal (normalised here)
poise_test_oracle::Contact oracle_copy(const st::Contact& c) {
  auto side = [](const st::Curve& k) {
    return k.is_arc() ? poise_test_oracle::Side::Arc
                      : (k.is_corner() ? poise_test_oracle::Side::Corner : poise_test_oracle::Side::Line);
  };
  poise_test_oracle::Contact o;
  const RootPoint C = c.point_root(), n = c.normal_root();
  o.cx = static_cast<long double>(poise::geom::to_double(C.x));
  o.cy = static_cast<long double>(poise::geom::to_double(C.y));
  const long double nx = poise::geom::to_double(n.x), ny = poise::geom::to_double(n.y), l = std::hypot(nx, ny);
  o.nx = nx / l;
  o.ny = ny / l;
  o.mu = static_cast<long double>(CGAL::to_double(c.mu));
  o.body = side(c.body);
  o.ground = side(c.ground);
  o.rho_body = c.body.is_arc() ? static_cast<long double>(CGAL::to_double(c.body.rho)) : 0;  // radii along n̂
  o.rho_ground = c.ground.is_arc() ? static_cast<long double>(CGAL::to_double(c.ground.rho)) : 0;
  return o;
}

// a random scene with irrational contact points; the oracle's copy in long double
Drawn draw(std::mt19937_64& rng) {
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  // directions of irrational length (the incline's tangent d; the normal n = (−d_y, d_x) points up)
  static const int dirs[][2] = {{2, 1}, {1, 2}, {1, 1}, {3, 1}, {1, 3}, {2, -1}, {1, -1}, {3, -1}, {3, 2}, {1, -2}};
  Drawn out;
  const int k = uni(2, 6);
  for (int i = 0; i < k; ++i) {
    const auto& d = dirs[uni(0, 9)];
    const FT a(d[0]), b(d[1]), q = a * a + b * b;
    const Root len = poise::geom::sqrt_root(q);
    const FT px = FT(uni(-8, 8)) / FT(4), py = FT(uni(-2, 2)) / FT(4), t = FT(uni(-4, 4)) / FT(4);
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    c.p_root = RootPoint{Root(px) + Root(t * a) / len, Root(py) + Root(t * b) / len};
    c.p_WC = Point2(FT(poise::geom::to_double(c.p_root->x)), FT(poise::geom::to_double(c.p_root->y)));
    c.n_W = Vector2(-b, a);
    const int m = uni(0, 3);
    c.mu = m == 0 ? FT(0) : FT(m) / FT(2);
    const bool arc = uni(0, 2) == 0;
    const FT r = FT(uni(1, 4)) / FT(4);
    c.body = arc ? st::Curve::arc(r) : st::Curve::corner();
    c.ground = st::Curve::line();
    out.scene.contacts.push_back(c);
    out.oracle.push_back(oracle_copy(c));
  }
  return out;
}

// a random scene with irrational contact normal directions; the oracle's copy in long double
Drawn draw_normals(std::mt19937_64& rng) {
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  // p of the unit direction (±√p, √(1 − p)): slopes √2, √(3/2), √5 (fields within Q(√2, √3, √5))
  static const int ps[][2] = {{1, 3}, {2, 5}, {1, 6}};
  Drawn out;
  const int k = uni(1, 5);
  for (int i = 0; i < k; ++i) {
    const auto& pp = ps[uni(0, 2)];
    const FT p = FT(pp[0]) / FT(pp[1]), m(uni(1, 3));
    const Root lam = poise::geom::sqrt_root(m);
    const RootPoint n{lam * poise::geom::sqrt_root(p) * FT(uni(0, 1) ? 1 : -1), lam * poise::geom::sqrt_root(FT(1) - p)};
    st::Contact c;
    c.id = "c" + std::to_string(i + 1);
    c.n_root = n;
    c.n_W = Vector2(FT(poise::geom::to_double(n.x)), FT(poise::geom::to_double(n.y)));  // stand-in only
    const FT px = FT(uni(-8, 8)) / FT(4), py = FT(uni(-2, 2)) / FT(4), tau = FT(uni(-2, 2)) / FT(4);
    if (CGAL::is_zero(tau)) {
      c.p_WC = Point2(px, py);
    } else {
      c.p_root = RootPoint{Root(px) + n.y * tau, Root(py) - n.x * tau};  // P + τ (n_y, −n_x)
      c.p_WC = Point2(FT(poise::geom::to_double(c.p_root->x)), FT(poise::geom::to_double(c.p_root->y)));
    }
    const int mu = uni(0, 3);
    c.mu = mu == 0 ? FT(0) : FT(mu) / FT(2);
    const bool arc = uni(0, 2) == 0, round = uni(0, 2) == 0;
    const FT r = FT(uni(1, 4)) / FT(4), rg = FT(uni(2, 8)) / FT(4);
    c.body = arc ? st::Curve::arc(r) : st::Curve::corner();
    c.ground = round ? st::Curve::arc(-rg) : st::Curve::line();  // convex ground: admissible on either body
    out.scene.contacts.push_back(c);
    out.oracle.push_back(oracle_copy(c));
  }
  return out;
}

// rationals 1/1000 to 2/1000 on either side of x (x itself when rational): nearer ones would sit in the
// oracle's band (it takes |values| ≤ 1e-9 as zero: a CG 1e-16 off an irrational bound is on it to the oracle)
std::vector<FT> around(const Root& x) {
  const Root eps(FT(1) / FT(1000));
  std::vector<FT> v{poise::geom::rational_between(x - eps * FT(2), x - eps),
                    poise::geom::rational_between(x + eps, x + eps * FT(2))};
  if (std::optional<FT> r = poise::geom::rational_value(x)) {
    v.push_back(*r);
  }
  return v;
}

}  // namespace

namespace {

struct Tally {
  std::size_t scenes = 0, agree = 0, skipped = 0, disagree = 0, by_stable = 0, by_unstable = 0, non_empty = 0;
  std::ostringstream failures;
};

// `count` random scenes of `draw_scene`, four CGs each, against the oracle
template <class Draw>
void run_family(std::mt19937_64& rng, std::size_t count, Draw draw_scene, Tally& t) {
  auto &scenes = t.scenes, &agree = t.agree, &skipped = t.skipped, &disagree = t.disagree, &by_stable = t.by_stable,
       &by_unstable = t.by_unstable, &non_empty = t.non_empty;
  std::ostringstream& failures = t.failures;
  std::size_t refused = 0;
  while (scenes < count) {
    Drawn d = draw_scene(rng);
    st::EquilibriumRegion R;
    try {
      R = st::equilibrium_region(d.scene);
    } catch (const poise::InvalidArgument& e) {
      if (++refused > 10 * count) {  // a family the library refuses wholesale: fail, never loop forever
        FAIL_CHECK("the library refuses every scene of the family: " << e.what());
        return;
      }
      continue;  // e.g. interpenetrating curves drawn
    }
    ++scenes;
    if (R.kind == st::EquilibriumRegion::Kind::Empty) {
      continue;
    }
    ++non_empty;
    // CGs on lines near the bounds (either side of an irrational one), in between, and at the contacts
    std::vector<FT> s_values;
    for (const std::optional<Root>& b : {R.lo(), R.hi()}) {
      if (b) {
        for (const FT& s : around(*b)) s_values.push_back(s);
      }
    }
    if (R.lo() && R.hi() && *R.lo() < *R.hi()) {  // inside a strip, off its middle (often a breakpoint)
      const Root w = (*R.hi() - *R.lo()) / FT(10);
      s_values.push_back(poise::geom::rational_between(*R.lo() + w * FT(3), *R.lo() + w * FT(4)));
    }
    // either side of the first-order breakpoints (where a motion's first order changes sign: the verdict's
    // boundaries inside the strip, irrational in general)
    for (const Root& b : st::first_order_breakpoints_root(d.scene)) {
      if ((!R.lo() || *R.lo() < b) && (!R.hi() || b < *R.hi())) {
        for (const FT& v : around(b)) s_values.push_back(v);
      }
    }
    for (const st::Contact& c : d.scene.contacts) {
      const RootPoint C = c.point_root();
      const Root s = C.y * R.L_W.x() - C.x * R.L_W.y();  // L × C
      for (const FT& v : around(s)) s_values.push_back(v);
    }
    const Vector2 L = R.L_W;
    const FT LL = L.squared_length();
    for (int t = 0; t < 4; ++t) {
      const FT s = s_values[static_cast<std::size_t>(std::uniform_int_distribution<int>(0, static_cast<int>(s_values.size()) - 1)(rng))];
      const FT u = FT(std::uniform_int_distribution<int>(-12, 24)(rng)) / FT(8);
      const Point2 G(-s * L.y() / LL + u * L.x(), s * L.x() / LL + u * L.y());
      std::string why;
      const std::string want = poise_test_oracle::verdict(1.0L, d.oracle, static_cast<long double>(CGAL::to_double(G.x())),
                                                          static_cast<long double>(CGAL::to_double(G.y())), &why);
      if (want == "skip") {
        ++skipped;
        continue;
      }
      const st::StabilityVerdict v = st::stability_at(d.scene, G);
      const std::string got = st::to_string(v.stability);
      if (got == want) {
        ++agree;
        by_stable += got == "stable";
        by_unstable += got == "unstable";
      } else {
        ++disagree;
        if (disagree <= 10) {
          failures << "scene " << scenes << " G (" << poise::geom::to_rational_string(G.x()) << ", "
                   << poise::geom::to_rational_string(G.y()) << "): library " << got << " (" << v.reason
                   << "), oracle " << want << " (" << why << "); region [" << (R.lo() ? poise::geom::to_decimal_string(*R.lo()) : "-inf")
                   << ", " << (R.hi() ? poise::geom::to_decimal_string(*R.hi()) : "inf") << "]; contacts:";
          for (const auto& o : d.oracle) {
            failures << " [C=(" << static_cast<double>(o.cx) << "," << static_cast<double>(o.cy) << ") n=(" << static_cast<double>(o.nx) << ","
                     << static_cast<double>(o.ny) << ") mu=" << static_cast<double>(o.mu) << " arc=" << (o.body == poise_test_oracle::Side::Arc) << " rho=" << static_cast<double>(o.rho_body)
                     << " rho_g=" << static_cast<double>(o.rho_ground) << "]";
          }
          failures << "\n";
        }
      }
    }
  }
}

}  // namespace

TEST_CASE("stability_at on irrational contact points agrees with the long-double oracle", "[tools][random][oracle]") {
  std::mt19937_64 rng(11);
  Tally t;
  run_family(rng, 600, draw, t);
  WARN(t.scenes << " random algebraic scenes (" << t.non_empty << " with equilibria): agree " << t.agree << " (stable "
                << t.by_stable << ", unstable " << t.by_unstable << "), in-band skipped " << t.skipped << ", disagree "
                << t.disagree);
  INFO(t.failures.str());
  CHECK(t.disagree == 0);
  CHECK(t.scenes >= 500);
  CHECK(t.by_stable >= 20);
  CHECK(t.by_unstable >= 20);
}

TEST_CASE("stability_at on irrational contact normals agrees with the long-double oracle", "[tools][random][oracle]") {
  std::mt19937_64 rng(611);
  Tally t;
  run_family(rng, 600, draw_normals, t);
  WARN(t.scenes << " random scenes with irrational normal directions (" << t.non_empty << " with equilibria): agree "
                << t.agree << " (stable " << t.by_stable << ", unstable " << t.by_unstable << "), in-band skipped "
                << t.skipped << ", disagree " << t.disagree);
  INFO(t.failures.str());
  CHECK(t.disagree == 0);
  CHECK(t.scenes >= 600);
  CHECK(t.by_stable >= 20);
  CHECK(t.by_unstable >= 20);
}
