#include "poise/viz/chart.hpp"

#include <algorithm>
#include <cmath>

#include "poise/core/check.hpp"

namespace poise::viz {

namespace {

constexpr double kMarker = 3.2;  // marker radius [pt]

Box frame_in(const Box& area, LegendPlace legend) {
  if (legend == LegendPlace::Right) {
    return {area.left + 70, area.top + 30, area.width - 70 - 150, area.height - 30 - 50};
  }
  return {area.left + 78, area.top + 44, area.width - 78 - 24, area.height - 44 - 58};
}

bool finite(double a, double b) { return std::isfinite(a) && std::isfinite(b); }

}  // namespace

Format format_of(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".png") == 0 ? Format::Png : Format::Svg;
}

void chart_ranges(const Chart& c, Range& x, Range& y) {
  x = {HUGE_VAL, -HUGE_VAL};
  y = x;
  for (const Series& s : c.series) {
    POISE_CHECK_ARG(s.x.size() == s.y.size(), "series '" + s.label + "' has " + std::to_string(s.x.size()) +
                                                  " x values and " + std::to_string(s.y.size()) + " y values");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (finite(s.x[i], s.y[i])) {
        x = {std::min(x.lo, s.x[i]), std::max(x.hi, s.x[i])};
        y = {std::min(y.lo, s.y[i]), std::max(y.hi, s.y[i])};
      }
    }
  }
  if (c.x_range) {
    x = *c.x_range;
  }
  if (c.y_range) {
    y = *c.y_range;
  }
  POISE_CHECK_ARG(x.lo <= x.hi && y.lo <= y.hi, "a chart needs data");
  if (c.zero_line && !c.y_range) {
    y = {std::min(y.lo, 0.0), std::max(y.hi, 0.0)};
  }
  if (!c.x_range) {
    x = padded(x);
  }
  if (!c.y_range) {
    y = padded(y);
    y.hi += c.headroom * y.span();
  }
}

void draw_series(Page& page, const Axes& ax, const Chart& c) {
  page.push_clip(ax.frame);
  for (const Series& s : c.series) {
    if (s.style != Series::Style::Markers) {
      bool pen = false;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!finite(s.x[i], s.y[i])) {
          pen = false;
          continue;
        }
        pen ? page.line_to(ax.page(s.x[i], s.y[i])) : page.move_to(ax.page(s.x[i], s.y[i]));
        pen = true;
      }
      page.stroke({s.colour, 1.6, 1, s.dashed ? dashed() : std::vector<double>{}});
    }
    if (s.style != Series::Style::Line) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (finite(s.x[i], s.y[i])) {
          page.circle(ax.page(s.x[i], s.y[i]), kMarker);
          page.fill(s.colour);
        }
      }
    }
  }
  page.pop();
  if (!c.note.empty()) {
    page.text({ax.frame.right() - 6, ax.frame.bottom() - 6}, c.note, Font{10}, {0.35, 0.35, 0.35}, 1);
  }
  std::vector<LegendEntry> entries;
  for (const Series& s : c.series) {
    if (!s.label.empty()) {
      entries.push_back({s.style == Series::Style::Markers ? LegendEntry::Swatch::Marker : LegendEntry::Swatch::Line,
                         s.label, s.colour, s.dashed, 1});
    }
  }
  if (c.legend == LegendPlace::Right) {
    draw_legend(page, {ax.frame.right() + 4, ax.frame.top}, entries, false, 0, 18);
  } else {
    draw_legend(page, {ax.frame.right() - 176, ax.frame.top + 4}, entries, true);
  }
}

Axes draw_chart(Page& page, const Box& area, const Chart& c) {
  Range x, y;
  chart_ranges(c, x, y);
  const Axes ax = fit_axes(frame_in(area, c.legend), x, y, c.equal_aspect);
  AxesText t;
  t.title = c.title;
  t.x_label = c.x_label;
  t.y_label = c.y_label;
  t.zero_line = c.zero_line;
  t.y_ticks = c.legend == LegendPlace::Right ? 5 : 6;
  t.title_y = area.top + 12;
  draw_axes(page, ax, t);
  draw_series(page, ax, c);
  return ax;
}

void write_chart(const std::string& path, const Chart& c, double width, double height) {
  Page page(width, height, format_of(path));
  draw_chart(page, {0, 0, width, height}, c);
  page.write(path);
}

void write_panels(const std::string& path, const std::string& title, const std::vector<Chart>& panels, double width,
                  double panel_height) {
  POISE_CHECK_ARG(!panels.empty(), "no panels to draw");
  const double head = title.empty() ? 0.0 : 30.0;
  Page page(width, head + panel_height * static_cast<double>(panels.size()), format_of(path));
  if (!title.empty()) {
    const double size = page.fit_text(title, Font{14, true}, width - 20, 8);
    page.text({0.5 * width, 10 + 0.72 * size}, title, Font{size, true}, kBlack, 0.5);
  }
  for (std::size_t k = 0; k < panels.size(); ++k) {
    Chart c = panels[k];
    c.legend = LegendPlace::Right;
    draw_chart(page, {0, head + panel_height * static_cast<double>(k), width, panel_height}, c);
  }
  page.write(path);
}

}  // namespace poise::viz
