#pragma once
// Deterministic SVG line plots with Cairo for the dynamics figures (time histories of several series).

#include <string>
#include <vector>

namespace poise::dyn::plot {

/// One curve: y(x) samples, legend label, RGB colour in [0, 1], dashed or solid.
struct Series {
  std::string label;
  std::vector<double> x, y;
  double r = 0.0, g = 0.0, b = 0.0;
  bool dashed = false;
};

/// One panel of a figure: axis labels and its series.
struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  /// Fixed y range when y_lo < y_hi (curves are clipped to it), else fitted to the data.
  double y_lo = 0.0, y_hi = 0.0;
  /// Optional note drawn at the bottom right inside the frame (e.g. "impact peaks off-scale").
  std::string note;
};

/// Writes `panels` stacked vertically into an SVG file of width x (panel height * panels) points.
/// Throws poise::InvalidArgument when the file cannot be written or a series is empty/ragged.
void write_svg(const std::string& path, const std::string& title, const std::vector<Panel>& panels,
               double width = 640.0, double panel_height = 240.0);

}  // namespace poise::dyn::plot
