// Random scenes with real curve sides (ellipse, polynomial and spline terrain and soles, placed by the
// builders) against the long-double oracle of oracle_random.cpp (oracle_ld.hpp). The oracle derives each
// contact's point, unit normal and radii of curvature from the curve descriptions with its own curve code
// below (its own Horner, its own natural-spline solve, the ellipse's closed-form radius of curvature), never
// the library's; then decides the verdict with its own gap model. Also arcs given by a centre of curvature on
// normals of irrational length (formerly refused). Declared band: oracle_random.cpp's (1e-9 < |x| < 1e-6,
// saturated friction) — such CGs are skipped and counted; outside it, zero disagreements.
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
    c.oracle.push_back(k);
  }
  js << "]}";
  c.json = js.str();
  return c;
}

// arcs given by their centre of curvature on normals of irrational length (|n|² not a square)
Case irrational_case(Gen& g) {
  Case c;
  std::ostringstream js;
  js << "{\"format\":\"poise-scene/1\",\"gravity\":1,\"contacts\":[";
  static const long dirs[][2] = {{1, 1}, {1, 2}, {2, 3}, {1, 3}, {0, 1}, {2, 1}};
  const int n = g.chance(35) ? 1 : 2;
  for (int i = 0; i < n; ++i) {
    const auto& d = dirs[g.uni(0, 5)];
    long nx = (n == 1 ? (g.chance(50) ? 1 : -1) : (i == 0 ? 1 : -1)) * d[0], ny = d[1];
    Rat px = i == 0 ? g.rat(-100, 0, 100) : g.rat(0, 100, 100), py = g.rat(-20, 20, 100);
    c.exact_x.push_back(px);
    Rat sm = g.rat(2, 60, 100);                               // body convex: centre inside the body
    Rat sf = g.chance(30) ? Rat{0, 1} : g.rat(-100, 200, 100);  // ground: line, convex or concave
    if (sf.p != 0 && sf.r() > 0 && sf.r() <= sm.r()) sf = Rat{0, 1};
    Real l = std::sqrt(static_cast<Real>(nx * nx + ny * ny));
    orc::Contact k;
    k.cx = px.r();
    k.cy = py.r();
    k.nx = nx / l;
    k.ny = ny / l;
    k.body = orc::Side::Arc;
    k.rho_body = sm.r() * l;
    k.ground = sf.p == 0 ? orc::Side::Line : orc::Side::Arc;
    k.rho_ground = sf.r() * l;
    Rat mu = g.chance(40) ? Rat{0, 1} : g.rat(30, 100, 100);
    k.mu = mu.r();
    auto centre = [&](const Rat& s) {
      // C + σ n, exact as rationals p/q with q = s.q · px.q · py.q
      long q = s.q * px.q * py.q;
      long cx = px.p * s.q * py.q + s.p * nx * px.q * py.q, cy = py.p * s.q * px.q + s.p * ny * px.q * py.q;
      return "[" + Rat{cx, q}.s() + "," + Rat{cy, q}.s() + "]";
    };
    js << (i ? "," : "") << "{\"point\":[" << px.s() << "," << py.s() << "],\"normal\":[" << nx << "," << ny
       << "],\"friction\":" << mu.s() << ",\"body\":{\"shape\":\"arc\",\"centre\":" << centre(sm) << "},\"ground\":"
       << (sf.p == 0 ? std::string("{\"shape\":\"line\"}") : "{\"shape\":\"arc\",\"centre\":" + centre(sf) + "}")
       << "}";
    c.oracle.push_back(k);
  }
  js << "]}";
  c.json = js.str();
  return c;
}

struct Tally {
  long agree = 0, skipped = 0, disagree = 0, threw = 0, rejected = 0, by[4] = {0, 0, 0, 0};
  std::ostringstream failures;
  int printed = 0;
};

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
    if (!c.exact_x.empty() && g.chance(40)) {
      const Rat& x = c.exact_x[static_cast<std::size_t>(g.uni(0, static_cast<long>(c.exact_x.size()) - 1))];
      gx_exact = FT(x.p) / FT(x.q);
      gx_oracle = x.r();
      gx = static_cast<double>(gx_oracle);
    }
    std::string why;
    std::string want = orc::verdict(1, c.oracle, gx_oracle, gy, &why);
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
                   << " (" << why << ")\n  " << c.json << "\n";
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
    << ", unstable " << t.by[2] << ", critical " << t.by[3] << "), in-band skipped " << t.skipped << ", interpenetrating (refused by both) "
    << t.rejected << ", disagree "
    << t.disagree << ", threw " << t.threw;
  return s.str();
}

}  // namespace

TEST_CASE("curve sides: the builders' contacts agree with an oracle on the real curves", "[tools][random][oracle][curves]") {
  Gen g(271828);
  const int n = scenes_from_env(300);
  Tally t;
  for (int i = 0; i < n; ++i) run(random_case(g), g, t);
  WARN(summary("real curves (ellipse, polynomial, spline)", n, t));
  INFO(t.failures.str());
  CHECK(t.disagree == 0);
  CHECK(t.threw == 0);
  CHECK(t.by[1] > 0);
  CHECK(t.by[2] > 0);
}

TEST_CASE("arcs on normals of irrational length (centre form) agree with the oracle", "[tools][random][oracle][curves]") {
  Gen g(161803);
  const int n = scenes_from_env(300);
  Tally t;
  for (int i = 0; i < n; ++i) run(irrational_case(g), g, t);
  WARN(summary("arcs with irrational |n|", n, t));
  INFO(t.failures.str());
  CHECK(t.disagree == 0);
  CHECK(t.threw == 0);
  CHECK(t.by[1] > 0);
  CHECK(t.by[2] > 0);
}
