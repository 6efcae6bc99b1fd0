// Random scenes with real curve sides (ellipse, polynomial, spline and filleted polyline terrain, ellipse,
// polynomial and spline soles, placed by the builders) against the long-double oracle of oracle_random.cpp (oracle_ld.hpp). The oracle derives each
// contact's point, unit normal and radii of curvature from the curve descriptions with its own curve code
// below (its own Horner, its own natural-spline solve, the ellipse's closed-form radius of curvature), never
// the library's; then decides the verdict with its own gap model. Also arcs given by a centre of curvature on
// normals of irrational length, and arcs given by a rational radius on such normals (formerly refused; exact
// in the scene's field of square roots, one or several square classes). Also algebraic contact points: flat
// soles on inclines of irrational direction length, and fillets between legs of irrational length with the
// exact irrational normal u(t) of a foot at t (the oracle's geometry in long double; the library's exact in
// the field of the square roots). Declared band: oracle_random.cpp's (1e-9 < |x| < 1e-6,
// saturated friction), a CG given as a double within 1e-6 m of the equilibrium region's boundary (the
// LP tolerance cannot tell its side), and a double CG within 1e-9 m of (not on) the vertical through a
// contact (its first order about the contact is below the oracle's tolerance) — such CGs are skipped and
// counted; outside it, zero disagreements.
// POISE_ORACLE_SCENES=N sets the number of scenes (default: a CI-sized run).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "oracle_ld.hpp"
#include "poise/io/stance_builder.hpp"
#include "poise/stability/stability_at.hpp"

namespace {

using Real = long double;
namespace orc = poise_test_oracle;
using poise::geom::FT;
using poise::geom::Point2;

struct Rat {
  long p = 0, q = 1;
  Real r() const { return static_cast<Real>(p) / static_cast<Real>(q); }
  std::string s() const { return "\"" + std::to_string(p) + "/" + std::to_string(q) + "\""; }
};

// ---- the oracle's own curve code (long double) -----------------------------------------------------------
Real horner(const std::vector<Rat>& c, Real x, int k) {
  Real acc = 0;
  for (std::size_t i = c.size(); i-- > static_cast<std::size_t>(k);) {
    Real f = 1;
    for (int j = 0; j < k; ++j) f *= static_cast<Real>(static_cast<long>(i) - j);
    acc = acc * x + c[i].r() * f;
  }
  return acc;
}

// natural cubic spline: second derivatives by Gaussian elimination of the tridiagonal system
struct Spline {
  std::vector<Real> x, y, m;
};
Spline natural_spline(const std::vector<Rat>& xs, const std::vector<Rat>& ys) {
  Spline s;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    s.x.push_back(xs[i].r());
    s.y.push_back(ys[i].r());
  }
  const std::size_t n = s.x.size() - 1;
  std::vector<Real> diag(n + 1, 1), up(n + 1, 0), lo(n + 1, 0), rhs(n + 1, 0);
  for (std::size_t i = 1; i < n; ++i) {
    Real h0 = s.x[i] - s.x[i - 1], h1 = s.x[i + 1] - s.x[i];
    lo[i] = h0;
    diag[i] = 2 * (h0 + h1);
    up[i] = h1;
    rhs[i] = 6 * ((s.y[i + 1] - s.y[i]) / h1 - (s.y[i] - s.y[i - 1]) / h0);
  }
  for (std::size_t i = 1; i <= n; ++i) {
    Real f = lo[i] / diag[i - 1];
    diag[i] -= f * up[i - 1];
    rhs[i] -= f * rhs[i - 1];
  }
  s.m.assign(n + 1, 0);
  s.m[n] = rhs[n] / diag[n];
  for (std::size_t i = n; i-- > 0;) s.m[i] = (rhs[i] - up[i] * s.m[i + 1]) / diag[i];
  return s;
}
// y, y', y'' at x
std::array<Real, 3> eval(const Spline& s, Real x) {
  std::size_t i = 0;
  while (i + 2 < s.x.size() && x > s.x[i + 1]) ++i;
  Real h = s.x[i + 1] - s.x[i], a = (s.x[i + 1] - x) / h, b = (x - s.x[i]) / h;
  Real y = a * s.y[i] + b * s.y[i + 1] + ((a * a * a - a) * s.m[i] + (b * b * b - b) * s.m[i + 1]) * h * h / 6;
  Real y1 = (s.y[i + 1] - s.y[i]) / h - (3 * a * a - 1) / 6 * h * s.m[i] + (3 * b * b - 1) / 6 * h * s.m[i + 1];
  Real y2 = a * s.m[i] + b * s.m[i + 1];
  return {y, y1, y2};
}

// ---- random scenes ---------------------------------------------------------------------------------------
class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}
  long uni(long lo, long hi) { return std::uniform_int_distribution<long>(lo, hi)(rng_); }
  bool chance(int percent) { return uni(0, 99) < percent; }
  Rat rat(long lo_num, long hi_num, long den) { return {uni(lo_num, hi_num), den}; }

 private:
  std::mt19937_64 rng_;
};

std::string list(const std::vector<Rat>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i].s();
  return s + "]";
}
std::string points(const std::vector<Rat>& x, const std::vector<Rat>& y) {
  std::string s = "[";
  for (std::size_t i = 0; i < x.size(); ++i) s += std::string(i ? "," : "") + "[" + x[i].s() + "," + y[i].s() + "]";
  return s + "]";
}

struct Case {
  std::string json;                  // the scene for the library (terrain + feet)
  std::vector<orc::Contact> oracle;  // the oracle's own contact data
  std::vector<Rat> exact_x;          // contact abscissas known exactly (CGs right above a contact)
};

// graph terrain y = g(x): (y, y', y'') at x
using GraphEval = std::function<std::array<Real, 3>(Real)>;

// a random sole (ellipse by tangency or sole_t, polynomial, spline) placed at `place`: its JSON foot object
// (foot f) and the oracle's body side and friction, from the oracle's own curve code
void add_sole(Gen& g, orc::Contact& k, std::ostringstream& js, int f, const std::string& place) {
  // the sole
  const int sk = static_cast<int>(g.uni(0, 2));
  std::string sole;
  if (sk == 0) {
    Rat a = g.rat(5, 30, 100), b = g.rat(3, 20, 100);
    const Real A = a.r(), B = b.r();
    Real th;
    if (g.chance(50)) {
      // by tangency (foot frame upright): (cos θ, sin θ) ∥ (a m_x, b m_y), m = −n
      th = std::atan2(-B * k.ny, -A * k.nx);
      sole = "\"tangency\":true";
    } else {
      Rat t = g.rat(-160, -60, 100);  // around the bottom vertex t = −1
      th = 2 * std::atan(t.r());
      sole = "\"sole_t\":" + t.s();
    }
    Real s = std::sin(th), co = std::cos(th);
    k.body = orc::Side::Arc;
    k.rho_body = std::pow(A * A * s * s + B * B * co * co, 1.5L) / (A * B);
    js << (f ? "," : "") << "{\"id\":\"f" << f << "\",\"type\":\"ellipse\",\"semi_axes\":[" << a.s() << "," << b.s()
       << "]," << place << "," << sole;
  } else if (sk == 1) {
    std::vector<Rat> co{{0, 1}, g.rat(-10, 10, 100), g.rat(100, 600, 100), g.rat(-50, 50, 100), g.rat(0, 400, 100)};
    Rat sx = g.rat(-10, 10, 100);
    Real y1 = horner(co, sx.r(), 1), y2 = horner(co, sx.r(), 2), l = std::sqrt(1 + y1 * y1);
    k.body = orc::Side::Arc;
    k.rho_body = l * l * l / y2;  // centre above the sole point: convex for y'' > 0
    js << (f ? "," : "") << "{\"id\":\"f" << f << "\",\"type\":\"polynomial\",\"coefficients\":" << list(co)
       << ",\"from\":\"-3/10\",\"to\":\"3/10\",\"sole_x\":" << sx.s() << "," << place;
  } else {
    std::vector<Rat> xs, ys;
    const long kq = g.uni(100, 500);
    for (int i = -2; i <= 2; ++i) {
      xs.push_back({i, 10});
      ys.push_back({kq * i * i + g.uni(-20, 20), 10000});  // about k x², convex
    }
    Spline s = natural_spline(xs, ys);
    Rat sx = g.rat(-12, 12, 100);
    auto y = eval(s, sx.r());
    Real l = std::sqrt(1 + y[1] * y[1]);
    if (y[2] == 0) {
      k.body = orc::Side::Line;
    } else {
      k.body = orc::Side::Arc;
      k.rho_body = l * l * l / y[2];
    }
    js << (f ? "," : "") << "{\"id\":\"f" << f << "\",\"type\":\"spline\",\"points\":" << points(xs, ys)
       << ",\"sole_x\":" << sx.s() << "," << place;
  }
  Rat mu = g.chance(40) ? Rat{0, 1} : g.rat(30, 100, 100);
  k.mu = mu.r();
  js << ",\"friction\":" << mu.s() << "}";
}

Case random_case(Gen& g) {
  Case c;
  std::ostringstream js;
  js << "{\"format\":\"poise-scene/1\",\"gravity\":1,\"terrain\":";
  // terrain: polynomial, spline or ellipse hill
  const int tk = static_cast<int>(g.uni(0, 2));
  GraphEval ground;
  Real ea = 0, eb = 0;  // ellipse hill semi-axes, centre (0, −b)
  if (tk == 0) {
    std::vector<Rat> co{g.rat(-10, 10, 100), g.rat(-30, 30, 100), g.rat(-40, 40, 100), g.rat(-20, 20, 100)};
    js << "{\"type\":\"polynomial\",\"coefficients\":" << list(co) << ",\"from\":-2,\"to\":2}";
    ground = [co](Real x) { return std::array<Real, 3>{horner(co, x, 0), horner(co, x, 1), horner(co, x, 2)}; };
  } else if (tk == 1) {
    std::vector<Rat> xs, ys;
    for (int i = 0; i <= 6; ++i) {
      xs.push_back({-3 + i, 2});
      ys.push_back(g.rat(-20, 20, 100));
    }
    js << "{\"type\":\"spline\",\"points\":" << points(xs, ys) << "}";
    Spline s = natural_spline(xs, ys);
    ground = [s](Real x) { return eval(s, x); };
  } else {
    Rat a = g.rat(10, 30, 10), b = g.rat(5, 20, 10);
    ea = a.r();
    eb = b.r();
    js << "{\"type\":\"ellipse\",\"center\":[0," << Rat{-b.p, b.q}.s() << "],\"semi_axes\":[" << a.s() << ","
       << b.s() << "],\"side\":\"hill\"}";
  }
  js << ",\"feet\":[";
  const int nf = g.chance(35) ? 1 : 2;
  for (int f = 0; f < nf; ++f) {
    orc::Contact k;
    // placement on the terrain
    Rat at = nf == 1 ? g.rat(-40, 40, 100) : (f == 0 ? g.rat(-100, -20, 100) : g.rat(20, 100, 100));
    std::string place;
    if (tk < 2) {
      auto y = ground(at.r());
      Real l = std::sqrt(1 + y[1] * y[1]);
      k.cx = at.r();
      k.cy = y[0];
      k.nx = -y[1] / l;
      k.ny = 1 / l;
      Real kappa = y[2] / (l * l * l);  // signed curvature along n
      if (y[2] == 0) {
        k.ground = orc::Side::Line;
      } else {
        k.ground = orc::Side::Arc;
        k.rho_ground = 1 / kappa;
      }
      place = "\"x\":" + at.s();
      c.exact_x.push_back(at);
    } else {
      // hill point at θ = 2 atan t about (0, −b): outward normal, centre of curvature inside
      Rat t{at.p / 2, 100};
      // the top of the hill: tan(θ/2) = 1 + t ∈ [1/2, 3/2], θ about (53°, 113°)
      const Real th = 2 * std::atan(1 + t.r());
      const Real px = ea * std::cos(th), py = -eb + eb * std::sin(th);
      const Real nx = eb * std::cos(th), ny = ea * std::sin(th), l = std::hypot(nx, ny);
      const Real R =
          std::pow(ea * ea * std::sin(th) * std::sin(th) + eb * eb * std::cos(th) * std::cos(th), 1.5L) / (ea * eb);
      k.cx = px;
      k.cy = py;
      k.nx = nx / l;
      k.ny = ny / l;
      k.ground = orc::Side::Arc;
      k.rho_ground = -R;
      Rat tt{t.p + t.q, t.q};
      place = "\"t\":" + tt.s();
    }
    add_sole(g, k, js, f, place);
    c.oracle.push_back(k);
  }
  js << "]}";
  c.json = js.str();
  return c;
}

// polyline terrain with fillets: 4 vertices at x = −2, −2/3, 2/3, 2 with random heights (legs mostly of
// irrational length: the fillet in the field of their lengths, its contacts algebraic points) and fillet radii at the two interior vertices; feet on a fillet
// (vertex, t) or on a leg (x). The oracle's own fillet: centre V + r/cos(φ/2) · (b̂ − â)/|b̂ − â| on the
// inside bisector, tangent points V ∓ r tan(φ/2) â, b̂, and the point at t where the normal has turned by
// θ = 2 atan(t tan(φ/2)) (the documented parametrisation), by trigonometry.
// whether a leg of the fillet polylines below (dx = 4/3, dy = p/100) has rational length:
// |d|² = (160000 + 9p²)/300², a square iff 160000 + 9p² is
bool rational_leg(long p) {
  const long q = 160000 + 9 * p * p;
  long r = static_cast<long>(std::llround(std::sqrt(static_cast<double>(q))));
  return r * r == q;
}

Case fillet_scene(Gen& g, bool irrational_legs) {
  Case c;
  std::ostringstream js;
  js << "{\"format\":\"poise-scene/1\",\"gravity\":1,\"terrain\":{\"type\":\"polyline\",\"points\":";
  std::vector<Rat> xs{{-2, 1}, {-2, 3}, {2, 3}, {2, 1}}, ys{g.rat(-30, 30, 100), {0, 1}, g.rat(-30, 30, 100),
                                                             g.rat(-30, 30, 100)};
  // no straight vertex (collinear legs take no fillet): y_{i+1} − y_i ≠ y_i − y_{i−1} (equal x spacing); with
  // irrational_legs every leg of irrational length (the fillets then lie in Q(√|d_i|², ...), the fillet
  // contacts are algebraic points)
  auto bad = [&] {
    return ys[2].p == -ys[0].p || 2 * ys[2].p == ys[3].p ||
           (irrational_legs && (rational_leg(ys[0].p) || rational_leg(ys[2].p) || rational_leg(ys[3].p - ys[2].p)));
  };
  while (bad()) {
    ys[0] = g.rat(-30, 30, 100);
    ys[2] = g.rat(-30, 30, 100);
    ys[3] = g.rat(-30, 30, 100);
  }
  std::vector<Rat> radii{g.rat(5, 40, 100), g.rat(5, 40, 100)};
  js << points(xs, ys) << ",\"fillets\":" << list(radii) << "}";
  struct OFillet {
    Real r, tan_half, cx, cy, ux, uy, tin_x, tout_x;
    bool convex;
  };
  std::vector<OFillet> fl;
  for (int v = 1; v <= 2; ++v) {
    Real ax = xs[v].r() - xs[v - 1].r(), ay = ys[v].r() - ys[v - 1].r(), bx = xs[v + 1].r() - xs[v].r(),
         by = ys[v + 1].r() - ys[v].r();
    Real la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    ax /= la, ay /= la, bx /= lb, by /= lb;
    const Real phi = std::atan2(ax * by - ay * bx, ax * bx + ay * by);  // signed turning angle
    OFillet o;
    o.r = radii[static_cast<std::size_t>(v - 1)].r();
    o.convex = phi < 0;
    o.tan_half = std::tan(std::fabs(phi) / 2);
    const Real dx = bx - ax, dy = by - ay, dl = std::hypot(dx, dy), dist = o.r / std::cos(std::fabs(phi) / 2);
    o.cx = xs[v].r() + dist * dx / dl;
    o.cy = ys[v].r() + dist * dy / dl;
    o.ux = -ay, o.uy = ax;  // left normal of the incoming leg
    o.tin_x = xs[v].r() - o.r * o.tan_half * ax;
    o.tout_x = xs[v].r() + o.r * o.tan_half * bx;
    fl.push_back(o);
  }
  js << ",\"feet\":[";
  const int nf = g.chance(35) ? 1 : 2;
  for (int f = 0; f < nf; ++f) {
    orc::Contact k;
    std::string place;
    if (g.chance(irrational_legs ? 70 : 50)) {
      const int v = static_cast<int>(g.uni(1, 2));
      const OFillet& o = fl[static_cast<std::size_t>(v - 1)];
      Rat t = g.rat(5, 95, 100);
      const Real th = 2 * std::atan(t.r() * o.tan_half) * (o.convex ? -1 : 1);
      const Real ux = std::cos(th) * o.ux - std::sin(th) * o.uy, uy = std::sin(th) * o.ux + std::cos(th) * o.uy;
      k.nx = ux;
      k.ny = uy;
      k.cx = o.convex ? o.cx + o.r * ux : o.cx - o.r * ux;
      k.cy = o.convex ? o.cy + o.r * uy : o.cy - o.r * uy;
      k.ground = orc::Side::Arc;
      k.rho_ground = o.convex ? -o.r : o.r;
      place = "\"vertex\":" + std::to_string(v) + ",\"t\":" + t.s();
    } else {
      // a leg point away from the fillets
      Rat at{0, 1};
      for (int tries = 0; tries < 20; ++tries) {
        at = g.rat(-190, 190, 100);
        bool inside = false;
        for (const OFillet& o : fl) inside = inside || (at.r() > o.tin_x - 1e-6L && at.r() < o.tout_x + 1e-6L);
        if (!inside) break;
      }
      const int leg = at.r() < xs[1].r() ? 0 : at.r() < xs[2].r() ? 1 : 2;
      const Real dx = xs[leg + 1].r() - xs[leg].r(), dy = ys[leg + 1].r() - ys[leg].r(), l = std::hypot(dx, dy);
      k.cx = at.r();
      k.cy = ys[leg].r() + (at.r() - xs[leg].r()) * dy / dx;
      k.nx = -dy / l;
      k.ny = dx / l;
      k.ground = orc::Side::Line;
      place = "\"x\":" + at.s();
      c.exact_x.push_back(at);
    }
    add_sole(g, k, js, f, place);
    c.oracle.push_back(k);
  }
  js << "]}";
  c.json = js.str();
  return c;
}

Case fillet_case(Gen& g) { return fillet_scene(g, false); }
Case fillet_irrational_case(Gen& g) { return fillet_scene(g, true); }

// flat soles (and point feet) on an incline whose direction (run, rise) has irrational length: the sole's ends
// P ∓ (L/2)·u/|u| are algebraic points. The oracle's own geometry: the ends in long double, corners on a line
// of unit normal (−rise, run)/|u|.
Case incline_flat_case(Gen& g) {
  static const long dirs[][2] = {{2, 1}, {1, 2}, {3, 1}, {1, 3}, {3, 2}, {2, 3}, {1, 1}, {4, 1}, {2, -1}, {3, -1}, {3, -2}};
  const long* d = dirs[g.uni(0, 10)];
  const Rat oy = g.rat(-20, 20, 100);
  const Real len = std::sqrt(static_cast<Real>(d[0] * d[0] + d[1] * d[1]));
  const Real ux = d[0] / len, uy = d[1] / len;
  Case c;
  std::ostringstream js;
  js << "{\"format\":\"poise-scene/1\",\"gravity\":1,\"terrain\":{\"type\":\"incline\",\"origin\":[0," << oy.s()
     << "],\"rise\":" << d[1] << ",\"run\":" << d[0] << "},\"feet\":[";
  const int nf = g.chance(40) ? 1 : 2;
  for (int f = 0; f < nf; ++f) {
    const Rat x = nf == 1 ? g.rat(-40, 40, 100) : (f == 0 ? g.rat(-100, -50, 100) : g.rat(50, 100, 100));
    const Rat mu = g.chance(30) ? Rat{0, 1} : g.rat(20, 100, 100);
    const Real px = x.r(), py = oy.r() + x.r() * d[1] / d[0];
    orc::Contact k;
    k.nx = -uy;
    k.ny = ux;
    k.mu = mu.r();
    k.body = orc::Side::Corner;
    k.ground = orc::Side::Line;
    const bool flat = f == 0 || g.chance(60);
    js << (f ? "," : "") << "{\"id\":\"f" << f << "\",\"x\":" << x.s() << ",\"friction\":" << mu.s();
    if (flat) {
      const Rat L = g.rat(10, 60, 100);
      js << ",\"type\":\"flat\",\"length\":" << L.s() << "}";
      for (int e : {-1, 1}) {
        k.cx = px + e * L.r() / 2 * ux;
        k.cy = py + e * L.r() / 2 * uy;
        c.oracle.push_back(k);
      }
    } else {
      js << ",\"type\":\"point\"}";
      k.cx = px;
      k.cy = py;
      c.oracle.push_back(k);
      c.exact_x.push_back(x);  // a rational contact: CGs right above it
    }
  }
  js << "]}";
  c.json = js.str();
  return c;
}

// one low-level contact of a random scene (contact i of n) on the direction d (sign by i: the first on the
// left pointing right, the second on the right pointing left; a lone or third contact either way): its
// point, normal and friction for the library (the JSON head, to be completed with the sides) and the
// oracle's point, unit normal and friction
struct ContactHead {
  orc::Contact k;
  long nx = 0, ny = 0;
  Rat px, py;
  Real l = 1;  // |n|
  std::string json;
};
ContactHead contact_head(Gen& g, Case& c, const long* d, int n, int i) {
  ContactHead h;
  const long sx = (n == 1 || i >= 2) ? (g.chance(50) ? 1 : -1) : (i == 0 ? 1 : -1);
  h.nx = sx * d[0];
  h.ny = d[1];
  h.px = i == 0 ? g.rat(-100, 0, 100) : (i == 1 ? g.rat(0, 100, 100) : g.rat(-50, 50, 100));
  h.py = g.rat(-20, 20, 100);
  c.exact_x.push_back(h.px);
  h.l = std::sqrt(static_cast<Real>(h.nx * h.nx + h.ny * h.ny));
  h.k.cx = h.px.r();
  h.k.cy = h.py.r();
  h.k.nx = h.nx / h.l;
  h.k.ny = h.ny / h.l;
  Rat mu = g.chance(40) ? Rat{0, 1} : g.rat(30, 100, 100);
  h.k.mu = mu.r();
  h.json = std::string(i ? "," : "") + "{\"point\":[" + h.px.s() + "," + h.py.s() + "],\"normal\":[" +
           std::to_string(h.nx) + "," + std::to_string(h.ny) + "],\"friction\":" + mu.s();
  return h;
}

// arcs given by their centre of curvature on normals of irrational length (|n|² not a square)
Case irrational_case(Gen& g) {
  Case c;
  std::ostringstream js;
  js << "{\"format\":\"poise-scene/1\",\"gravity\":1,\"contacts\":[";
  static const long dirs[][2] = {{1, 1}, {1, 2}, {2, 3}, {1, 3}, {0, 1}, {2, 1}};
  const int n = g.chance(35) ? 1 : 2;
  for (int i = 0; i < n; ++i) {
    ContactHead h = contact_head(g, c, dirs[g.uni(0, 5)], n, i);
    Rat sm = g.rat(2, 60, 100);                               // body convex: centre inside the body
    Rat sf = g.chance(30) ? Rat{0, 1} : g.rat(-100, 200, 100);  // ground: line, convex or concave
    if (sf.p != 0 && sf.r() > 0 && sf.r() <= sm.r()) sf = Rat{0, 1};
    h.k.body = orc::Side::Arc;
    h.k.rho_body = sm.r() * h.l;
    h.k.ground = sf.p == 0 ? orc::Side::Line : orc::Side::Arc;
    h.k.rho_ground = sf.r() * h.l;
    auto centre = [&](const Rat& s) {
      // C + σ n, exact as rationals p/q with q = s.q · px.q · py.q
      long q = s.q * h.px.q * h.py.q;
      long cx = h.px.p * s.q * h.py.q + s.p * h.nx * h.px.q * h.py.q,
           cy = h.py.p * s.q * h.px.q + s.p * h.ny * h.px.q * h.py.q;
      return "[" + Rat{cx, q}.s() + "," + Rat{cy, q}.s() + "]";
    };
    js << h.json << ",\"body\":{\"shape\":\"arc\",\"centre\":" << centre(sm) << "},\"ground\":"
       << (sf.p == 0 ? std::string("{\"shape\":\"line\"}") : "{\"shape\":\"arc\",\"centre\":" + centre(sf) + "}")
       << "}";
    c.oracle.push_back(h.k);
  }
  js << "]}";
  c.json = js.str();
  return c;
}

// arcs given by their radius (rational) on normals of irrational length, formerly refused: σ = ρ/|n| lies in
// Q(√(n·n)); the contacts on the directions `dirs` (given per contact)
Case radius_scene(Gen& g, const std::vector<const long*>& dirs) {
  Case c;
  std::ostringstream js;
  js << "{\"format\":\"poise-scene/1\",\"gravity\":1,\"contacts\":[";
  const int n = static_cast<int>(dirs.size());
  for (int i = 0; i < n; ++i) {
    ContactHead h = contact_head(g, c, dirs[static_cast<std::size_t>(i)], n, i);
    Rat rm = g.rat(2, 60, 100);                 // body convex
    Rat rf = g.rat(5, 200, 100);                // ground radius
    const int ground = g.uni(0, 2);             // 0 line, 1 convex, 2 concave
    const bool concave = ground == 2 && rm.r() < rf.r();
    const bool line = ground == 0 || (ground == 2 && !concave);
    h.k.body = orc::Side::Arc;
    h.k.rho_body = rm.r();
    h.k.ground = line ? orc::Side::Line : orc::Side::Arc;
    h.k.rho_ground = line ? 0 : (concave ? rf.r() : -rf.r());  // scene.hpp: ground convex → −r, concave → +r
    js << h.json << ",\"body\":{\"shape\":\"arc\",\"radius\":" << rm.s() << ",\"side\":\"convex\"},\"ground\":"
       << (line ? std::string("{\"shape\":\"line\"}")
                : "{\"shape\":\"arc\",\"radius\":" + rf.s() + ",\"side\":\"" + (concave ? "concave" : "convex") + "\"}")
       << "}";
    c.oracle.push_back(h.k);
  }
  js << "]}";
  c.json = js.str();
  return c;
}

// directions of normals of irrational length by square class (|n|² = 2, 5, 10, 13, 17), and of rational length
const long kClasses[][2][2] = {{{1, 1}, {1, 1}}, {{1, 2}, {2, 1}}, {{1, 3}, {3, 1}}, {{2, 3}, {3, 2}}, {{1, 4}, {4, 1}}};
const long kRationalDirs[][2] = {{0, 1}, {3, 4}};

// one or two contacts, the irrational ones of one square class, mixed with normals of rational length
Case radius_case(Gen& g) {
  const auto& cls = kClasses[g.uni(0, 3)];
  const int n = g.chance(35) ? 1 : 2;
  std::vector<const long*> dirs;
  for (int i = 0; i < n; ++i) {
    dirs.push_back((i == 1 && g.chance(30)) ? kRationalDirs[g.uni(0, 1)] : cls[g.uni(0, 1)]);
  }
  return radius_scene(g, dirs);
}

// two or three contacts with arcs by radius on normals of at least two square classes (the field of the
// scene has two or three generators), a third contact of any class or of rational length
Case radius_classes_case(Gen& g) {
  const int a = static_cast<int>(g.uni(0, 4));
  const int b = (a + 1 + static_cast<int>(g.uni(0, 3))) % 5;  // another class
  std::vector<const long*> dirs{kClasses[a][g.uni(0, 1)], kClasses[b][g.uni(0, 1)]};
  if (g.chance(40)) {
    dirs.push_back(g.chance(25) ? kRationalDirs[g.uni(0, 1)] : kClasses[g.uni(0, 4)][g.uni(0, 1)]);
  }
  return radius_scene(g, dirs);
}

// exact unit normals with irrational coordinates (u·u = 1), as terms c·√m of each coordinate (m = 1: a
// rational term): the scene file writes them as "a*sqrt(m) + ...", the oracle takes their long-double values
struct Term {
  long p, q, m;
};
struct UnitNormal {
  std::vector<Term> x, y;
};
const UnitNormal kUnitNormals[] = {
    {{{1, 3, 6}}, {{1, 3, 3}}},                 // (√(2/3), √(1/3))
    {{{1, 3, 3}}, {{1, 3, 6}}},                 // (√(1/3), √(2/3))
    {{{1, 2, 2}}, {{1, 2, 2}}},                 // 45°
    {{{1, 2, 1}}, {{1, 2, 3}}},                 // 60°
    {{{1, 2, 3}}, {{1, 2, 1}}},                 // 30°
    {{{-1, 4, 2}, {1, 4, 6}}, {{1, 4, 2}, {1, 4, 6}}},  // 75°: ((√6 − √2)/4, (√6 + √2)/4)
    {{{1, 5, 5}}, {{2, 5, 5}}},                 // (1, 2)/√5
    {{{3, 10, 10}}, {{1, 10, 10}}},             // (3, 1)/√10
};
std::string terms_text(const std::vector<Term>& t, long sign) {
  std::string out;
  for (const Term& k : t) {
    const long p = sign * k.p;
    out += (out.empty() ? (p < 0 ? "-" : "") : (p < 0 ? " - " : " + ")) + std::to_string(std::labs(p)) + "/" +
           std::to_string(k.q) + (k.m == 1 ? "" : "*sqrt(" + std::to_string(k.m) + ")");
  }
  return "\"" + out + "\"";
}
Real terms_value(const std::vector<Term>& t, long sign) {
  Real v = 0;
  for (const Term& k : t) v += sign * static_cast<Real>(k.p) / k.q * std::sqrt(static_cast<Real>(k.m));
  return v;
}

// one to three low-level contacts whose normals are exact irrational unit vectors (Contact::n_root): corners
// or arcs by radius on lines or arcs by radius, some at algebraic points (x + √2/10)
Case algebraic_normal_case(Gen& g) {
  Case c;
  std::ostringstream js;
  js << "{\"format\":\"poise-scene/1\",\"gravity\":1,\"contacts\":[";
  const int n = g.chance(25) ? 1 : (g.chance(70) ? 2 : 3);
  for (int i = 0; i < n; ++i) {
    const UnitNormal& u = kUnitNormals[g.uni(0, 7)];
    const long sx = (n == 1 || i >= 2) ? (g.chance(50) ? 1 : -1) : (i == 0 ? 1 : -1);
    const Rat px = i == 0 ? g.rat(-100, 0, 100) : (i == 1 ? g.rat(0, 100, 100) : g.rat(-50, 50, 100));
    const Rat py = g.rat(-20, 20, 100);
    const bool alg_point = g.chance(25);
    orc::Contact k;
    k.cx = px.r() + (alg_point ? std::sqrt(2.0L) / 10 : 0);
    k.cy = py.r();
    k.nx = terms_value(u.x, sx);
    k.ny = terms_value(u.y, 1);
    if (!alg_point) c.exact_x.push_back(px);
    const Rat mu = g.chance(40) ? Rat{0, 1} : g.rat(30, 100, 100);
    k.mu = mu.r();
    js << (i ? "," : "") << "{\"point\":[" << (alg_point ? "\"" + std::to_string(px.p) + "/" + std::to_string(px.q) +
                                                          " + 1/10*sqrt(2)\""
                                                    : px.s())
       << "," << py.s() << "],\"normal\":[" << terms_text(u.x, sx) << "," << terms_text(u.y, 1)
       << "],\"friction\":" << mu.s();
    const bool corner = g.chance(40);
    const Rat rm = g.rat(2, 60, 100), rf = g.rat(5, 200, 100);
    const int ground = g.uni(0, 2);  // 0 line, 1 convex, 2 concave
    const bool concave = ground == 2 && (corner || rm.r() < rf.r());
    const bool line = ground == 0 || (ground == 2 && !concave);
    k.body = corner ? orc::Side::Corner : orc::Side::Arc;
    k.rho_body = corner ? 0 : rm.r();
    k.ground = line ? orc::Side::Line : orc::Side::Arc;
    k.rho_ground = line ? 0 : (concave ? rf.r() : -rf.r());  // scene.hpp: ground convex → −r, concave → +r
    js << ",\"body\":"
       << (corner ? std::string("{\"shape\":\"corner\"}")
                  : "{\"shape\":\"arc\",\"radius\":" + rm.s() + ",\"side\":\"convex\"}")
       << ",\"ground\":"
       << (line ? std::string("{\"shape\":\"line\"}")
                : "{\"shape\":\"arc\",\"radius\":" + rf.s() + ",\"side\":\"" + (concave ? "concave" : "convex") + "\"}")
       << "}";
    c.oracle.push_back(k);
  }
  js << "]}";
  c.json = js.str();
  return c;
}

struct Tally {
  long agree = 0, skipped = 0, near_boundary = 0, disagree = 0, threw = 0, rejected = 0, by[4] = {0, 0, 0, 0};
  std::ostringstream failures;
  int printed = 0;
};

// A CG the oracle finds in equilibrium but within 1e-6 m of the equilibrium region's boundary (a CG shifted
// by 1e-6 m is not clearly in): its LP (GLPK in doubles, feasibility tolerance 1e-7) cannot tell on the
// boundary from just outside, so unless the CG is known to be exactly where a boundary may be (right above a
// contact), it is in the band. The load is gravity only: the boundary lines are vertical, the shift is along x.
bool boundary_band(const Case& c, Real gx, Real gy) {
  return !orc::in_equilibrium(1, c.oracle, gx - 1e-6L, gy) || !orc::in_equilibrium(1, c.oracle, gx + 1e-6L, gy);
}

void run(const Case& c, Gen& g, Tally& t) {
  poise::stability::Scene scene;
  try {
    scene = poise::io::read_scene_with_builders_string(c.json, "random.json").read.scene;
  } catch (const std::exception& e) {
    // the builder refuses locally interpenetrating or conforming curves: the oracle must find k_m − k_f ≤ 0
    bool invalid = false;
    for (const auto& k : c.oracle) {
      const Real km = k.body == orc::Side::Arc ? 1 / k.rho_body : 0, kf = k.ground == orc::Side::Arc ? 1 / k.rho_ground : 0;
      invalid = invalid || km - kf < 1e-9L;
    }
    if (invalid && std::string(e.what()).find("interpenetrat") != std::string::npos) {
      ++t.rejected;
      return;
    }
    ++t.threw;
    if (t.printed++ < 10) t.failures << "builder threw: " << e.what() << "\n  " << c.json << "\n";
    return;
  }
  Real xlo = 1e9, xhi = -1e9, ylo = 1e9;
  for (const auto& k : c.oracle) {
    xlo = std::min(xlo, k.cx);
    xhi = std::max(xhi, k.cx);
    ylo = std::min(ylo, k.cy);
  }
  for (int i = 0; i < 3; ++i) {
    // a CG over the feet (a double: the library reads it exactly), or right above a contact (exact rational)
    double gx = static_cast<double>(xlo) + (static_cast<double>(xhi - xlo) + 0.4) * g.uni(0, 63) / 63.0 - 0.2;
    double gy = static_cast<double>(ylo) + 0.05 + 1.5 * g.uni(0, 64) / 64.0;
    FT gx_exact(gx);
    Real gx_oracle = gx;
    bool exact_cg = false;
    if (!c.exact_x.empty() && g.chance(40)) {
      const Rat& x = c.exact_x[static_cast<std::size_t>(g.uni(0, static_cast<long>(c.exact_x.size()) - 1))];
      gx_exact = FT(x.p) / FT(x.q);
      gx_oracle = x.r();
      gx = static_cast<double>(gx_oracle);
      exact_cg = true;
    }
    std::string why;
    std::string want = orc::verdict(1, c.oracle, gx_oracle, gy, &why);
    if (want != "skip" && want != "none" && !exact_cg && boundary_band(c, gx_oracle, gy)) {
      want = "skip";
      ++t.near_boundary;
    }
    // a double CG within 1e-9 m of the vertical through a contact, but not on it (e.g. −0.27 in binary is
    // 1.8e-17 m off −27/100): the first order about that contact is ±1e-17, exact in the library, zero
    // for the oracle's tolerance
    for (const auto& k : c.oracle) {
      if (want != "skip" && !exact_cg && std::fabs(static_cast<Real>(gx) - k.cx) < 1e-9L) {
        want = "skip";
      }
    }
    if (want == "skip") {
      ++t.skipped;
      continue;
    }
    std::string got, reason;
    try {
      auto v = poise::stability::stability_at(scene, Point2(gx_exact, FT(gy)));
      got = poise::stability::to_string(v.stability);
      reason = v.reason;
    } catch (const std::exception& e) {
      ++t.threw;
      if (t.printed++ < 10) t.failures << "stability_at threw: " << e.what() << "\n  " << c.json << "\n";
      continue;
    }
    if (got == want) {
      ++t.agree;
      t.by[want == "none" ? 0 : want == "stable" ? 1 : want == "unstable" ? 2 : 3]++;
    } else {
      ++t.disagree;
      if (t.printed++ < 10) {
        t.failures << "CG (" << gx << ", " << gy << "): library " << got << " (" << reason << "), oracle " << want
                   << " (" << why << ")" << (exact_cg ? " [exact CG]" : "") << "\n  " << c.json << "\n";
      }
    }
  }
}

int scenes_from_env(int fallback) {
  const char* e = std::getenv("POISE_ORACLE_SCENES");
  return e ? std::max(1, std::atoi(e)) : fallback;
}

std::string summary(const std::string& what, int n, const Tally& t) {
  std::ostringstream s;
  s << what << ": " << n << " scenes, agree " << t.agree << " (none " << t.by[0] << ", stable " << t.by[1]
    << ", unstable " << t.by[2] << ", critical " << t.by[3] << "), in-band skipped " << t.skipped << " (of which within 1e-6 m of the "
    << "equilibrium boundary " << t.near_boundary << "), interpenetrating (refused by both) "
    << t.rejected << ", disagree "
    << t.disagree << ", threw " << t.threw;
  return s.str();
}

// n random scenes of one family against the oracle: no disagreement outside the band, no throw, both
// verdicts met
void oracle_run(const std::string& what, unsigned seed, Case (*make)(Gen&), int scenes = 300) {
  Gen g(seed);
  const int n = scenes_from_env(scenes);
  Tally t;
  for (int i = 0; i < n; ++i) run(make(g), g, t);
  WARN(summary(what, n, t));
  INFO(t.failures.str());
  CHECK(t.disagree == 0);
  CHECK(t.threw == 0);
  CHECK(t.by[1] > 0);
  CHECK(t.by[2] > 0);
}

}  // namespace

TEST_CASE("curve sides: the builders' contacts agree with an oracle on the real curves", "[tools][random][oracle][curves]") {
  oracle_run("real curves (ellipse, polynomial, spline)", 271828, random_case);
}

TEST_CASE("polylines with fillets: the builders' contacts agree with the oracle's own fillet geometry",
          "[tools][random][oracle][curves]") {
  oracle_run("polylines with fillets", 141421, fillet_case);
}

TEST_CASE("flat soles on inclines of irrational direction length (algebraic contact points) agree with the oracle",
          "[tools][random][oracle][curves][algebraic-points]") {
  // 1,000 scenes by default: the heel and toe are exact in Q(√(run² + rise²))
  oracle_run("flat soles on inclines of irrational direction length (exact points in Q(sqrt m))", 314159,
             incline_flat_case, 1000);
}

TEST_CASE("fillets between legs of irrational length (algebraic contact normals and points) agree with the oracle",
          "[tools][random][oracle][curves][algebraic-points][algebraic-normals]") {
  // 1,000 scenes by default: every leg of irrational length, the fillet exact in the field of the legs'
  // lengths; a foot at t has the exact unit normal u(t) and point C ∓ r·u(t) there (Contact::n_root, p_root),
  // the oracle the same normal at t from its own long-double fillet geometry
  oracle_run("fillets on legs of irrational length (exact normals and points in Q(sqrt b_1, ...))", 271801,
             fillet_irrational_case, 1000);
}

TEST_CASE("low-level contacts with exact irrational unit normals (scene files) agree with the oracle",
          "[tools][random][oracle][curves][algebraic-normals]") {
  // 1,000 scenes by default: normals such as (√(2/3), √(1/3)) and ((√6 − √2)/4, (√6 + √2)/4) written as
  // algebraic text (Contact::n_root), corners and arcs by radius, some at algebraic points
  oracle_run("low-level contacts with exact irrational unit normals (Q(sqrt 2, sqrt 3, sqrt 5, ...))", 577215,
             algebraic_normal_case, 1000);
}

TEST_CASE("arcs on normals of irrational length (centre form) agree with the oracle", "[tools][random][oracle][curves]") {
  oracle_run("arcs with irrational |n|", 161803, irrational_case);
}

TEST_CASE("Arcs with irrational normal lengths, formerly refused, now agree with the oracle",
          "[tools][random][oracle][curves]") {
  oracle_run("arcs by radius on irrational |n| (exact in Q(sqrt(m)))", 173205, radius_case);
}

TEST_CASE("Radius arcs in two or more square classes agree with the oracle", "[tools][random][oracle][curves]") {
  // 2,000 scenes by default (the family the multi-quadratic field opened; ~7 s)
  oracle_run("arcs by radius in two or more square classes (exact in Q(sqrt(b_1), ..., sqrt(b_n)))", 223606,
             radius_classes_case, 2000);
}

namespace {
// the two scenes of the 2,000-scene run that once disagreed
const char* kNearlyConforming =
    R"({"format":"poise-scene/1","gravity":1,"contacts":[{"point":["-85/100","-16/100"],"normal":[0,1],)"
    R"("friction":"65/100","body":{"shape":"arc","centre":["-85/100","-6/100"]},"ground":{"shape":"arc",)"
    R"("centre":["-85/100","-5/100"]}},{"point":["49/100","-20/100"],"normal":[-1,3],"friction":0,)"
    R"("body":{"shape":"arc","centre":["5/100","112/100"]},"ground":{"shape":"line"}}]})";
const char* kStripEnd =
    R"({"format":"poise-scene/1","gravity":1,"contacts":[{"point":["-60/100","8/100"],"normal":[1,3],)"
    R"("friction":"65/100","body":{"shape":"arc","centre":["-44/100","56/100"]},"ground":{"shape":"arc",)"
    R"("centre":["11/100","221/100"]}},{"point":["5/100","-5/100"],"normal":[0,1],"friction":"55/100",)"
    R"("body":{"shape":"arc","centre":["5/100","37/100"]},"ground":{"shape":"arc","centre":["5/100","-61/100"]}}]})";

std::vector<orc::Contact> nearly_conforming_oracle() {
  const Real l = std::sqrt(10.0L);
  return {{-0.85L, -0.16L, 0, 1, 0.65L, orc::Side::Arc, orc::Side::Arc, 0.1L, 0.11L},
          {0.49L, -0.2L, -1 / l, 3 / l, 0, orc::Side::Arc, orc::Side::Line, 0.44L * l, 0}};
}
}  // namespace

TEST_CASE("regression: a nearly conforming arc pair under a CG right above it is stable", "[tools][curves]") {
  // c1: body arc of radius 1/10 in a valley of radius 11/100 (k_m − k_f = 10 − 100/11 = 10/11 per m), the
  // CG right above it at height h = 0.806875 m; c2 frictionless and unloaded (its moment about c1 is not
  // zero, so λ2 = 0, λ1 = W). Hand computation (statics.md §2, the second-order form on the Lagrangian
  // V − λ·g): rolling on c1 is stable iff h < 1/(k_m − k_f) = 11/10 m (s_lim − s = 11/10 − h = 0.293125 m);
  // the one motion keeping both contacts at first order is the rotation about the meeting point of the two
  // normal lines, Q = (−0.85, 3.82); it slips at c1, so c1 must separate at second order, and along it
  // V'' ≥ W·|QG| + λ1·(−g1''_rot) = W·3.173125 + W·1501.6 > 0 (g1 along the pure rotation: the body centre
  // moves 3.88·θ sideways from 1/100 below the valley's centre, g1 ≈ −750.8 θ²). So: stable. The oracle once
  // said "unstable": its finite differences (step 1e-3) were too coarse for the 1/100 m scale of the pair,
  // and a first-order rate that is zero came out −1.3e-6; its step is now a hundredth of |ρ_m − ρ_f|.
  auto scene = poise::io::read_scene_with_builders_string(kNearlyConforming, "nearly_conforming.json").read.scene;
  const Point2 G(FT(-85) / FT(100), FT(0.646875));
  auto v = poise::stability::stability_at(scene, G);
  CHECK(v.stability == poise::stability::Stability::Stable);
  REQUIRE(v.s_lim_minus_s);
  CHECK(*v.s_lim_minus_s == FT(11) / FT(10) - (FT(0.646875) + FT(16) / FT(100)));
  CHECK(orc::verdict(1, nearly_conforming_oracle(), -0.85L, 0.646875L) == "stable");
}

TEST_CASE("regression: a CG a double's ulp beyond a strip end is out of equilibrium, on the end it is not",
          "[tools][curves]") {
  // c2's normal is vertical and the CG right above it: the load is carried by c2 alone. x_G·W = Σ C × F with
  // F1 = (h, v1) in c1's cone (h ≥ −0.26·v1) gives x_G = 0.05 − (0.65·v1 + 0.13·h)/W ≤ 0.05: the strip's
  // right end is x = 1/20 exactly. The random run's CG was the double 0.05000000000000009992 (the harness'
  // −0.6 + 1.05·51/63 − 0.2), outside by 1e-16: the library's "none" is right, the oracle's LP (GLPK, tolerance
  // 1e-7) cannot tell, so such CGs are now in its band. On the end itself (x = 1/20 exactly) the CG is in
  // equilibrium and rolling on c2 (body radius 0.42 on a hill of radius 0.56) is stable only below
  // 1/(1/0.42 + 1/0.56) = 0.24 m above c2, i.e. y < 0.19: at y = 0.84375 unstable.
  auto scene = poise::io::read_scene_with_builders_string(kStripEnd, "strip_end.json").read.scene;
  const double gx = 0x1.99999999999a8p-5;
  REQUIRE(FT(gx) > FT(1) / FT(20));
  auto out = poise::stability::stability_at(scene, Point2(FT(gx), FT(0.84375)));
  CHECK(out.stability == poise::stability::Stability::None);
  auto on = poise::stability::stability_at(scene, Point2(FT(1) / FT(20), FT(0.84375)));
  CHECK(on.stability == poise::stability::Stability::Unstable);
  REQUIRE(on.s_lim_minus_s);
  CHECK(*on.s_lim_minus_s == FT(24) / FT(100) - (FT(0.84375) + FT(5) / FT(100)));
  // the oracle's side: in equilibrium at both CGs to its tolerance, but not clearly so 1e-6 m to the right
  const Real l = std::sqrt(10.0L);
  std::vector<orc::Contact> k{{-0.6L, 0.08L, 1 / l, 3 / l, 0.65L, orc::Side::Arc, orc::Side::Arc, 0.16L * l, 0.71L * l},
                              {0.05L, -0.05L, 0, 1, 0.55L, orc::Side::Arc, orc::Side::Arc, 0.42L, -0.56L}};
  CHECK(orc::in_equilibrium(1, k, 0.05L - 1e-6L, 0.84375L));
  CHECK_FALSE(orc::in_equilibrium(1, k, 0.05L + 1e-6L, 0.84375L));
  CHECK(orc::verdict(1, k, 0.05L, 0.84375L) == "unstable");
}
