#include "poise/dyn/plot/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <cairo-svg.h>
#include <cairo.h>

#include "poise/core/check.hpp"

namespace poise::dyn::plot {

namespace {

// "nice" tick step (1, 2 or 5 times a power of ten) for about `target` intervals on [lo, hi]
double tick_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(v) < 0.5 * step) v = 0.0;  // avoid "-0"
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void text_at(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay, double size,
             bool bold = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - ax * e.x_advance, y + ay * e.height);
  cairo_show_text(cr, s.c_str());
}

void draw_panel(cairo_t* cr, const Panel& p, double x0, double y0, double w, double h) {
  const double left = x0 + 70, right = x0 + w - 150, top = y0 + 28, bottom = y0 + h - 42;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const Series& s : p.series) {
    POISE_CHECK_ARG(!s.x.empty() && s.x.size() == s.y.size(), "series '" + s.label + "' is empty or ragged");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  }
  if (p.y_lo < p.y_hi) {
    ymin = p.y_lo;
    ymax = p.y_hi;
  }
  if (ymax - ymin < 1e-12) {
    ymin -= 1.0;
    ymax += 1.0;
  }
  const double pad = 0.05 * (ymax - ymin);
  ymin -= pad;
  ymax += pad;
  const double xs = tick_step(xmin, xmax, 8), ys = tick_step(ymin, ymax, 5);
  ymin = std::floor(ymin / ys) * ys;
  ymax = std::ceil(ymax / ys) * ys;
  auto X = [&](double x) { return left + (x - xmin) / (xmax - xmin) * (right - left); };
  auto Y = [&](double y) { return bottom - (y - ymin) / (ymax - ymin) * (bottom - top); };
  // grid and ticks
  cairo_set_line_width(cr, 0.5);
  for (double t = std::ceil(xmin / xs) * xs; t <= xmax + 1e-9 * xs; t += xs) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, X(t), top);
    cairo_line_to(cr, X(t), bottom);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, tick_label(t, xs), X(t), bottom + 6, 0.5, 1.0, 11);
  }
  for (double t = ymin; t <= ymax + 1e-9 * ys; t += ys) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, Y(t));
    cairo_line_to(cr, right, Y(t));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, tick_label(t, ys), left - 6, Y(t), 1.0, 0.5, 11);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  text_at(cr, p.title, 0.5 * (left + right), y0 + 8, 0.5, 1.0, 13, true);
  if (!p.note.empty()) {
    cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
    text_at(cr, p.note, right - 6, bottom - 6, 1.0, 0.0, 10);
    cairo_set_source_rgb(cr, 0, 0, 0);
  }
  text_at(cr, p.x_label, 0.5 * (left + right), bottom + 24, 0.5, 1.0, 12);
  cairo_save(cr);
  cairo_translate(cr, x0 + 16, 0.5 * (top + bottom));
  cairo_rotate(cr, -1.5707963267948966);
  text_at(cr, p.y_label, 0, 0, 0.5, 0.5, 12);
  cairo_restore(cr);
  // curves, clipped to the frame
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Series& s : p.series) {
    cairo_set_source_rgb(cr, s.r, s.g, s.b);
    cairo_set_line_width(cr, 1.6);
    const double dash[2] = {6.0, 3.0};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (i == 0) {
        cairo_move_to(cr, X(s.x[i]), Y(s.y[i]));
      } else {
        cairo_line_to(cr, X(s.x[i]), Y(s.y[i]));
      }
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  // legend to the right of the frame
  double ly = top + 8;
  for (const Series& s : p.series) {
    cairo_set_source_rgb(cr, s.r, s.g, s.b);
    cairo_set_line_width(cr, 2.0);
    const double dash[2] = {6.0, 3.0};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
    cairo_move_to(cr, right + 10, ly);
    cairo_line_to(cr, right + 36, ly);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, s.label, right + 42, ly, 0.0, 0.5, 11);
    ly += 18;
  }
}

cairo_status_t write_to_file(void* closure, const unsigned char* data, unsigned int length) {
  return std::fwrite(data, 1, length, static_cast<std::FILE*>(closure)) == length ? CAIRO_STATUS_SUCCESS
                                                                                 : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

void write_svg(const std::string& path, const std::string& title, const std::vector<Panel>& panels, double width,
               double panel_height) {
  POISE_CHECK_ARG(!panels.empty(), "no panels to draw");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  POISE_CHECK_ARG(f != nullptr, "cannot write '" + path + "'");
  const double head = title.empty() ? 0.0 : 30.0;
  const double height = head + panel_height * static_cast<double>(panels.size());
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(write_to_file, f, width, height);
  cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  if (!title.empty()) {
    // shrink the title until it fits the width
    double size = 14;
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    for (; size > 8; size -= 0.5) {
      cairo_set_font_size(cr, size);
      cairo_text_extents_t e;
      cairo_text_extents(cr, title.c_str(), &e);
      if (e.x_advance < width - 20) break;
    }
    text_at(cr, title, 0.5 * width, 10, 0.5, 1.0, size, true);
  }
  for (std::size_t k = 0; k < panels.size(); ++k)
    draw_panel(cr, panels[k], 0.0, head + panel_height * static_cast<double>(k), width, panel_height);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  std::fclose(f);
  POISE_CHECK_ARG(st == CAIRO_STATUS_SUCCESS, "cairo failed writing '" + path + "'");
}

}  // namespace poise::dyn::plot
