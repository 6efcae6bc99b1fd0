#include "poise/viz/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "poise/core/check.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"

namespace poise::viz {

namespace {

using geom::FT;
using geom::Point2;
using geom::Vector2;

// a fresh lazy number with the same exact value, sharing no node with x
FT fresh(const FT& x) { return FT(CGAL::exact(x)); }
Point2 fresh(const Point2& p) { return Point2(fresh(p.x()), fresh(p.y())); }
Vector2 fresh(const Vector2& v) { return Vector2(fresh(v.x()), fresh(v.y())); }

stability::Scene deep_copy(const stability::Scene& s) {
  stability::Scene c = s;
  c.mass = fresh(s.mass);
  c.gravity = fresh(s.gravity);
  for (auto& k : c.contacts) {
    k.p_WC = fresh(k.p_WC);
    k.n_W = fresh(k.n_W);
    k.mu = fresh(k.mu);
    k.body.rho = fresh(k.body.rho);
    k.ground.rho = fresh(k.ground.rho);
    for (auto* cv : {&k.body, &k.ground}) {
      if (cv->sigma) {
        cv->sigma = fresh(*cv->sigma);
      }
    }
  }
  for (auto& a : c.applied) {
    a.f_W = fresh(a.f_W);
    a.p_WP = fresh(a.p_WP);
  }
  if (c.p_WG) {
    c.p_WG = fresh(*c.p_WG);
  }
  return c;
}


}  // namespace


std::string to_string(CgClass c) {
  switch (c) {
    case CgClass::Stable: return "stable";
    case CgClass::Critical: return "critical";
    case CgClass::Unstable: return "unstable";
    case CgClass::None: return "none";
    case CgClass::Equilibrium: return "equilibrium";
  }
  return "none";
}


FT GridAxis::at(std::size_t i) const {
  if (n <= 1) {
    return a;
  }
  return a + (b - a) * FT(static_cast<long>(i)) / FT(static_cast<long>(n - 1));
}


GridAxis parse_grid_axis(const std::string& text, const std::string& option) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t c = text.find(':', start);
    parts.push_back(text.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) {
      break;
    }
    start = c + 1;
  }
  POISE_CHECK_ARG(parts.size() == 3, option + ": expected a:b:n, found '" + text + "'");
  auto a = geom::parse_exact(parts[0]), b = geom::parse_exact(parts[1]);
  POISE_CHECK_ARG(a && b, option + ": expected exact numbers a and b in a:b:n, found '" + text + "'");
  auto n = geom::parse_exact(parts[2]);
  POISE_CHECK_ARG(n && geom::is_integer(*n) && *n >= FT(1) && *n <= FT(4000),
                  option + ": expected an integer n in [1, 4000] in a:b:n, found '" + text + "'");
  POISE_CHECK_ARG(*a < *b || (*n == FT(1) && *a == *b),
                  option + ": expected a < b (or a = b with n = 1), found '" + text + "'");
  GridAxis g;
  g.a = *a;
  g.b = *b;
  g.n = static_cast<std::size_t>(geom::to_double(*n) + 0.5);
  return g;
}


std::size_t SweepResult::count(CgClass c) const { return static_cast<std::size_t>(std::count(cls.begin(), cls.end(), c)); }


bool sweep_decides_stability() {
  return true;
}


CgClass classify_cg(const stability::Scene& scene, const Point2& p_WG) {
  switch (stability::stability_at(scene, p_WG).stability) {
    case stability::Stability::Stable: return CgClass::Stable;
    case stability::Stability::Critical: return CgClass::Critical;
    case stability::Stability::Unstable: return CgClass::Unstable;
    case stability::Stability::None: return CgClass::None;
  }
  return CgClass::None;
}


SweepResult sweep_cg(const stability::Scene& scene, const GridAxis& x, const GridAxis& y, unsigned threads,
                     const std::function<void(std::size_t, std::size_t)>& progress) {
  POISE_CHECK_ARG(x.n >= 1 && y.n >= 1, "the grid needs at least one sample per axis");
  SweepResult r;
  r.x = x;
  r.y = y;
  const std::size_t total = x.n * y.n;
  r.cls.assign(total, CgClass::None);
  if (threads == 0) {
    threads = std::max(1u, std::thread::hardware_concurrency());
  }
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, total));
  // rows are handed out one at a time; each worker has its own scene copy
  std::atomic<std::size_t> next_row{0}, done{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> errors(threads);
  std::vector<stability::Scene> copies;
  copies.reserve(threads);
  for (unsigned t = 0; t < threads; ++t) {
    copies.push_back(deep_copy(scene));
  }
  GridAxis gx = x, gy = y;
  auto work = [&](unsigned t) {
    try {
      const stability::Scene& s = copies[t];
      GridAxis ax{fresh(gx.a), fresh(gx.b), gx.n}, ay{fresh(gy.a), fresh(gy.b), gy.n};
      for (std::size_t j = next_row++; j < ay.n; j = next_row++) {
        FT yj = ay.at(j);
        for (std::size_t i = 0; i < ax.n; ++i) {
          Point2 G(ax.at(i), yj);
          r.cls[j * ax.n + i] = classify_cg(s, G);
          ++done;
        }
      }
    } catch (...) {
      errors[t] = std::current_exception();
      failed = true;
      next_row = gy.n;  // the others stop at their next row
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back(work, t);
  }
  if (progress) {
    while (done.load() < total && !failed.load()) {
      progress(done.load(), total);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  for (auto& th : pool) {
    th.join();
  }
  for (const auto& e : errors) {
    if (e) {
      std::rethrow_exception(e);
    }
  }
  if (progress) {
    progress(total, total);
  }
  return r;
}

}  // namespace poise::viz
