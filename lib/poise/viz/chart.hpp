#pragma once
// Line and marker charts: one chart per page (write_chart) or charts stacked as panels of one page
// (write_panels), e.g. time series of joint torques, CoM position or momentum. draw_chart draws into any box
// of a Page and returns its Axes, so that a figure can add its own layers (polygons, stick figures, paths)
// on top in data coordinates.
//
//   viz::Chart c;
//   c.title = "hip torque"; c.x_label = "t [s]"; c.y_label = "tau [N m]";
//   c.series.push_back({"hip", t, tau});
//   viz::write_chart("hip.svg", c);

#include <optional>
#include <string>
#include <vector>

#include "poise/viz/axes.hpp"
#include "poise/viz/page.hpp"

namespace poise::viz {

/// One data series: y(x) samples. A NaN in x or y breaks the line (e.g. at impacts).
struct Series {
  std::string label;  ///< legend text ("" = no legend entry)
  std::vector<double> x, y;
  enum class Style { Line, Markers, LineMarkers } style = Style::Line;
  Rgb colour = palette(0);
  bool dashed = false;
};

/// Where the legend goes: inside the frame at the top right (in a box) or in a column right of the frame.
enum class LegendPlace { InsideTopRight, Right };

/// A chart: axes text, series and how to fit the window.
struct Chart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  bool equal_aspect = false;    ///< same scale on both axes (paths, stick figures)
  bool zero_line = false;       ///< draw y = 0 (and keep it in the window)
  double headroom = 0;          ///< extra fraction of the y range above the data (room for the legend)
  std::optional<Range> x_range;  ///< fixed window along x, else fitted to the data (+5 %)
  std::optional<Range> y_range;  ///< fixed window along y (curves are clipped to it), else fitted
  std::string note;             ///< small grey text at the bottom right inside the frame
  LegendPlace legend = LegendPlace::InsideTopRight;
};

/// The data window of `chart` (its series, fixed ranges, zero line, padding and headroom).
/// \throws poise::InvalidArgument when there is no finite data and no fixed range, or a series is ragged.
void chart_ranges(const Chart& chart, Range& x, Range& y);

/// Draws `chart` into `area` of `page` and returns its axes (margins for tick labels and axis labels are
/// taken inside `area`; a Right legend takes a 150 pt column).
Axes draw_chart(Page& page, const Box& area, const Chart& chart);

/// Draws the series of `chart` (clipped to the frame of `ax`) and its legend; draw_chart calls it after the
/// axes. Figures that add layers under the curves call draw_axes, their layers, then this.
void draw_series(Page& page, const Axes& ax, const Chart& chart);

/// One chart on a page of width x height [pt], written to `path` (SVG; PNG when the path ends in ".png").
/// \throws poise::InvalidArgument when the file cannot be written or there is no data.
void write_chart(const std::string& path, const Chart& chart, double width = 640, double height = 420);

/// Charts stacked vertically (each `panel_height` high) under an optional page title; legends at the right.
void write_panels(const std::string& path, const std::string& title, const std::vector<Chart>& panels,
                  double width = 640, double panel_height = 240);

/// SVG unless `path` ends in ".png".
Format format_of(const std::string& path);

}  // namespace poise::viz
