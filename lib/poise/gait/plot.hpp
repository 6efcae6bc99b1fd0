#pragma once
// Gait figures as SVG (Cairo SVG surface): line/marker plots, stick diagrams, and the per-walk figure set
// (thesis Figs 4.6–4.33: stick diagram, phase planes, step length, swing clearance, hip velocity).
// Output is deterministic: same input, same bytes.

#include <string>
#include <vector>

#include "poise/gait/walker.hpp"

namespace poise::gait {

/// One data series of a plot.
struct PlotSeries {
  std::string label;          ///< legend text ("" = no legend entry)
  std::vector<double> x, y;
  enum class Style { Line, Markers, LineMarkers } style = Style::Line;
  int colour = 0;             ///< palette index
};

/// A 2-D plot.
struct PlotSpec {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  bool equal_aspect = false;  ///< same scale on both axes
  bool zero_line = false;     ///< draw y = 0
  double headroom = 0;        ///< extra fraction of the y range above the data (room for the legend)
  double width = 640, height = 420;  ///< page size [pt]
};

/// Writes the plot as an SVG file.
/// \throws poise::InvalidArgument if the file cannot be written or there is no data.
void write_plot_svg(const std::string& path, const PlotSpec& plot);

/// Stick diagram of a walk: snapshots every `every` seconds (model time) over the ground.
void write_stick_svg(const std::string& path, const Walker& walker, const WalkResult& walk, double every,
                     const std::string& title);

/// Writes the figure set of a walk into dir as <prefix>_<quantity>.svg; phase planes are drawn for step
/// `phase_step` (0-based; clamped to the last completed step). Needs walk.samples (StepOptions::record).
/// \return the paths written.
std::vector<std::string> write_walk_figures(const std::string& dir, const std::string& prefix,
                                            const Walker& walker, const WalkResult& walk, int phase_step,
                                            const std::string& title);

}  // namespace poise::gait
