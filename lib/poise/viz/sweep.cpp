#include "poise/viz/sweep.hpp"

#include <algorithm>
#include <optional>

#include "poise/core/check.hpp"
#include "poise/core/interrupt.hpp"
#include "poise/core/parallel.hpp"
#include "poise/geom/algebraic_parse.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/stability/analysis.hpp"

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
  if (c.inertia) {
    c.inertia = fresh(*s.inertia);
  }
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
      if (cv->sigma_root) {  // rebuilt from its exact text: no lazy node shared with the original
        std::string error;
        cv->sigma_root = geom::parse_root(geom::to_exact_string(*cv->sigma_root), error)->value;
      }
    }
    if (k.p_root) {  // an algebraic contact point: rebuilt from its exact text as well
      std::string error;
      k.p_root = geom::RootPoint{geom::parse_root(geom::to_exact_string(k.p_root->x), error)->value,
                                 geom::parse_root(geom::to_exact_string(k.p_root->y), error)->value};
    }
    if (k.n_root) {  // an algebraic contact normal: the same
      std::string error;
      k.n_root = geom::RootPoint{geom::parse_root(geom::to_exact_string(k.n_root->x), error)->value,
                                 geom::parse_root(geom::to_exact_string(k.n_root->y), error)->value};
    }
  }
  for (auto& a : c.applied) {
    a.f_W = fresh(a.f_W);
    a.p_WP = fresh(a.p_WP);
    if (a.p_root) {  // an algebraic force point (translated scenes): rebuilt from its exact text as well
      std::string error;
      a.p_root = geom::RootPoint{geom::parse_root(geom::to_exact_string(a.p_root->x), error)->value,
                                 geom::parse_root(geom::to_exact_string(a.p_root->y), error)->value};
    }
  }
  if (c.p_WG) {
    c.p_WG = fresh(*c.p_WG);
  }
  return c;
}


}  // namespace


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


std::size_t SweepResult::count(stability::Stability c) const { return static_cast<std::size_t>(std::count(cls.begin(), cls.end(), c)); }


stability::Stability classify_cg(const stability::Scene& scene, const Point2& p_WG, stability::Criterion criterion) {
  return stability::stability_at(scene, stability::equilibrium_region(scene), p_WG, criterion).stability;
}


SweepResult sweep_cg(const stability::Scene& scene, const GridAxis& x, const GridAxis& y, unsigned threads,
                     const std::function<void(std::size_t, std::size_t)>& progress, stability::Criterion criterion) {
  POISE_CHECK_ARG(x.n >= 1 && y.n >= 1, "the grid needs at least one sample per axis");
  SweepResult r;
  r.x = x;
  r.y = y;
  const std::size_t total = x.n * y.n;
  r.cls.assign(total, stability::Stability::None);
  // one analysis; rows are the tasks of the worker pool. Worker threads touch no shared lazy number: each
  // worker w has its own deep copy of the scene and its own grid axes, rebuilt from the axes' exact text
  const stability::SceneAnalysis analysis = stability::analyse(scene);
  const stability::StabilityClassifier& classifier = analysis.stability;
  const unsigned workers = worker_count(threads, y.n);
  std::vector<stability::Scene> copies;
  copies.reserve(workers);
  for (unsigned w = 0; w < workers; ++w) {
    copies.push_back(deep_copy(scene));
  }
  const std::string ax_text[2] = {geom::to_rational_string(x.a), geom::to_rational_string(x.b)};
  const std::string ay_text[2] = {geom::to_rational_string(y.a), geom::to_rational_string(y.b)};
  struct Axes {
    GridAxis ay;
    std::vector<FT> xs;
    std::optional<stability::EquilibriumRegion> region;  // this worker's own, for the dynamic criterion only
  };
  std::vector<std::optional<Axes>> axes(workers);  // built by the worker itself on its first row
  auto row = [&](unsigned w, std::size_t j) {
    if (!axes[w]) {
      GridAxis ax{*geom::parse_exact(ax_text[0]), *geom::parse_exact(ax_text[1]), x.n};
      Axes a{GridAxis{*geom::parse_exact(ay_text[0]), *geom::parse_exact(ay_text[1]), y.n}, {}, {}};
      if (criterion == stability::Criterion::Dynamic) {
        a.region = stability::equilibrium_region(copies[w]);  // lazy exact numbers are never shared
      }
      a.xs.reserve(ax.n);
      for (std::size_t i = 0; i < ax.n; ++i) {
        a.xs.push_back(ax.at(i));
      }
      axes[w] = std::move(a);
    }
    const stability::Scene& s = copies[w];
    const FT yj = axes[w]->ay.at(j);
    for (std::size_t i = 0; i < x.n; ++i) {
      check_interrupt();  // a worker's throw reaches the caller through parallel_for
      const Point2 G(axes[w]->xs[i], yj);
      // the filtered verdict map decides the kinematic criterion; the dynamic one is decided per CG
      std::optional<stability::Stability> c;
      if (criterion == stability::Criterion::Kinematic) {
        c = classifier.classify(G);
      }
      if (!c) {
        c = axes[w]->region ? stability::stability_at(s, *axes[w]->region, G, criterion).stability
                            : stability::stability_at(s, G).stability;  // kinematic, undecided by the filter
      }
      r.cls[j * x.n + i] = *c;
    }
  };
  std::function<void(std::size_t, std::size_t)> rows_done;
  if (progress) {
    rows_done = [&](std::size_t done, std::size_t) { progress(done * x.n, total); };
  }
  parallel_for(y.n, threads, row, rows_done);
  return r;
}

}  // namespace poise::viz
