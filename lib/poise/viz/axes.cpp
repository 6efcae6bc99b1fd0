#include "poise/viz/axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"

namespace poise::viz {

double nice_step(double span, int target) {
  POISE_CHECK_ARG(span > 0 && std::isfinite(span) && target >= 1, "nice_step needs a positive finite span");
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw) {
      return m * mag;
    }
  }
  return 10 * mag;
}

std::string tick_label(double v, double step) {
  int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::fabs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-9) {
    ++decimals;  // 2.5 × 10^k needs one more
  }
  char b[40];
  std::snprintf(b, sizeof b, "%.*f", decimals, std::fabs(v) < 1e-9 * step ? 0.0 : v);
  return b;
}

Range data_range(const std::vector<double>& values) {
  Range r{HUGE_VAL, -HUGE_VAL};
  for (double v : values) {
    if (std::isfinite(v)) {
      r.lo = std::min(r.lo, v);
      r.hi = std::max(r.hi, v);
    }
  }
  return r;
}

Range padded(Range r, double fraction) {
  const double span = r.hi - r.lo;
  const double m = span > 0 ? fraction * span : std::max(1e-3, fraction * std::abs(r.lo));
  return {r.lo - m, r.hi + m};
}

Axes fit_axes(const Box& frame, Range x, Range y, bool equal_aspect) {
  POISE_CHECK_ARG(x.lo < x.hi && y.lo < y.hi && frame.width > 0 && frame.height > 0,
                  "axes need non-empty ranges and a frame");
  Axes ax{frame, x, y};
  if (equal_aspect) {
    const double sx = frame.width / x.span(), sy = frame.height / y.span();
    if (sx > sy) {
      const double c = 0.5 * (x.lo + x.hi), half = 0.5 * frame.width / sy;
      ax.x = {c - half, c + half};
    } else {
      const double c = 0.5 * (y.lo + y.hi), half = 0.5 * frame.height / sx;
      ax.y = {c - half, c + half};
    }
  }
  return ax;
}

void draw_axes(Page& page, const Axes& ax, const AxesText& t) {
  const Box& f = ax.frame;
  const Rgb grid{0.88, 0.88, 0.88}, ink{0.1, 0.1, 0.1};
  const double xs = nice_step(ax.x.span(), t.x_ticks), ys = nice_step(ax.y.span(), t.y_ticks);
  const Font tick{11};
  for (double v = std::ceil(ax.x.lo / xs) * xs; v <= ax.x.hi + 1e-9 * xs; v += xs) {
    const Pt p = ax.page(v, ax.y.lo);
    if (t.grid) {
      page.move_to({p.x, f.top});
      page.line_to({p.x, f.bottom()});
      page.stroke({grid, 0.5});
    }
    page.text({p.x, f.bottom() + 16}, tick_label(v, xs), tick, ink, 0.5);
  }
  for (double v = std::ceil(ax.y.lo / ys) * ys; v <= ax.y.hi + 1e-9 * ys; v += ys) {
    const Pt p = ax.page(ax.x.lo, v);
    if (t.grid) {
      page.move_to({f.left, p.y});
      page.line_to({f.right(), p.y});
      page.stroke({grid, 0.5});
    }
    page.text({f.left - 6, p.y}, tick_label(v, ys), tick, ink, 1, 0.5);
  }
  if (t.zero_line && ax.y.lo < 0 && ax.y.hi > 0) {
    page.move_to(ax.page(ax.x.lo, 0));
    page.line_to(ax.page(ax.x.hi, 0));
    page.stroke({{0.3, 0.3, 0.3}, 0.8});
  }
  page.rectangle(f);
  page.stroke({kBlack, 1});
  const double cx = f.left + f.width / 2;
  if (!t.title.empty()) {
    const Font title{14, true};
    const double size = page.fit_text(t.title, title, page.width() - 20, 8);
    page.text({cx, t.title_y >= 0 ? t.title_y : f.top - 30}, t.title, {size, true}, kBlack, 0.5, 1);
  }
  page.text({cx, f.bottom() + 36}, t.x_label, Font{12}, kBlack, 0.5, 1);
  page.push_transform({f.left - 56, f.top + f.height / 2}, -kPi / 2);
  page.text({0, 0}, t.y_label, Font{12}, kBlack, 0.5, 0.5);
  page.pop();
}

void draw_legend(Page& page, Pt at, const std::vector<LegendEntry>& entries, bool boxed, double width, double row) {
  if (entries.empty()) {
    return;
  }
  if (boxed) {
    page.rectangle({at.x, at.y, width, row * static_cast<double>(entries.size()) + 2});
    page.fill(kWhite, 0.9, true);
    page.stroke({{0.6, 0.6, 0.6}, 0.6});
  }
  double y = at.y + row / 2 + 1;
  for (const LegendEntry& e : entries) {
    switch (e.swatch) {
      case LegendEntry::Swatch::Marker:
        page.circle({at.x + 16, y}, 3.2);
        page.fill(e.colour, e.alpha);
        break;
      case LegendEntry::Swatch::Box:
        page.rectangle({at.x + 6, y - 5, 20, 10});
        page.fill(e.colour, e.alpha);
        break;
      case LegendEntry::Swatch::Line:
        page.move_to({at.x + 6, y});
        page.line_to({at.x + 26, y});
        page.stroke({e.colour, 2, e.alpha, e.dashed ? dashed() : std::vector<double>{}});
        break;
    }
    page.text({at.x + 31, y}, e.label, Font{11}, {0.1, 0.1, 0.1}, 0, 0.5);
    y += row;
  }
}

}  // namespace poise::viz
