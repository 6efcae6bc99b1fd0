#pragma once
// Axes on a Page: the map from data coordinates (x right, y up, any unit) to a frame box on the page, the
// tick spacing and tick texts, grid, frame, axis labels, title, and legends. Charts (chart.hpp), stick
// figures and the stance plotter all use these, so every figure has the same ticks and lettering.
//
//   viz::Axes ax = viz::fit_axes({78, 44, 538, 318}, {0, 2}, {-1, 1});
//   viz::draw_axes(page, ax, {"title", "t [s]", "q [rad]"});
//   page.polyline({ax.page(0, 0), ax.page(1, 0.5)});
//   page.stroke({viz::palette(0), 1.6});

#include <string>
#include <vector>

#include "poise/viz/page.hpp"

namespace poise::viz {

/// The tick spacing for about `target` intervals over `span`: the smallest of 1, 2, 2.5, 5, 10 times a
/// power of ten that is at least span / target. \throws poise::InvalidArgument unless span > 0, target ≥ 1.
double nice_step(double span, int target);

/// The text of tick value v for spacing `step`: as many decimals as the step needs ("0.25", "10"), never "-0".
std::string tick_label(double v, double step);

/// A closed interval of data values.
struct Range {
  double lo = 0, hi = 1;
  double span() const { return hi - lo; }
};

/// The smallest range holding the finite values of `values` (NaN and inf are skipped; lo > hi when none).
Range data_range(const std::vector<double>& values);
/// `r` widened by `fraction` of its span on both sides (by 1e-3 or 5 % of |lo| when the span is 0).
Range padded(Range r, double fraction = 0.05);

/// A data window mapped onto a frame box of the page.
struct Axes {
  Box frame;
  Range x, y;
  /// Page point of the data point (x, y).
  Pt page(double dx, double dy) const {
    return {frame.left + (dx - x.lo) / x.span() * frame.width, frame.bottom() - (dy - y.lo) / y.span() * frame.height};
  }
  /// Page length of one data unit along x / y [pt].
  double scale_x() const { return frame.width / x.span(); }
  double scale_y() const { return frame.height / y.span(); }
};

/// Axes on `frame` showing at least x × y; with `equal_aspect` one range is widened about its centre so that
/// a data unit has the same page length on both axes. \throws poise::InvalidArgument on an empty range.
Axes fit_axes(const Box& frame, Range x, Range y, bool equal_aspect = false);

/// What draw_axes writes.
struct AxesText {
  std::string title, x_label, y_label;
  int x_ticks = 8, y_ticks = 6;  ///< about how many tick intervals on each axis
  bool grid = true;              ///< light grid lines at the ticks
  bool zero_line = false;        ///< a darker line at y = 0 when inside
  double title_y = -1;           ///< baseline-top of the title [pt]; < 0: 30 pt above the frame
};

/// Grid, frame, ticks with labels, axis labels and the title of `ax` (tick labels below and left of the
/// frame, the y label turned upright at the page's left edge of the frame area).
void draw_axes(Page& page, const Axes& ax, const AxesText& text);

/// One legend line: a swatch and its text.
struct LegendEntry {
  enum class Swatch { Line, Marker, Box } swatch = Swatch::Line;
  std::string label;
  Rgb colour;
  bool dashed = false;
  double alpha = 1;
};

/// Legend whose top-left corner is `at`, entries `row` pt apart; with `boxed` a white translucent box of
/// `width` behind it.
void draw_legend(Page& page, Pt at, const std::vector<LegendEntry>& entries, bool boxed, double width = 172,
                 double row = 16);

}  // namespace poise::viz
