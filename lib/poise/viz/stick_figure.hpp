#pragma once
// Stick figures on Axes: a mechanism drawn as chains of joints (legs, trunk, arms) with optional joint dots,
// for sagittal or frontal snapshots of walkers and balancing bodies. The caller computes the joint
// positions (gait, dyn or sim give them in W); this file only draws.
//
//   viz::StickFigure s;
//   s.x = {0, 0.1, 0.2}; s.y = {0, 0.5, 0};                    // foot, hip, foot [m]
//   s.chains = {{{0, 1}, {viz::palette(0), 1.1, 0.85}}, {{1, 2}, {viz::palette(1), 1.1, 0.85}}};
//   s.dots = {1};
//   viz::draw_stick_figure(page, axes, s);

#include <vector>

#include "poise/viz/axes.hpp"
#include "poise/viz/page.hpp"

namespace poise::viz {

/// One chain of joints stroked as a single path (round joins).
struct StickChain {
  std::vector<int> joints;  ///< indices into StickFigure::x/y, in order along the chain
  Stroke stroke;
};

/// A mechanism snapshot in data coordinates.
struct StickFigure {
  std::vector<double> x, y;        ///< joint positions (data units, e.g. m in W)
  std::vector<StickChain> chains;  ///< drawn in order
  std::vector<int> dots;           ///< joints marked with a dot
  double dot_radius = 1.6;         ///< [pt]
  Rgb dot_colour{0.1, 0.1, 0.1};
};

/// Draws `s` on `ax` (not clipped: push a clip first when the figure may leave the frame).
/// \throws poise::InvalidArgument when x and y differ in size or an index is out of range.
void draw_stick_figure(Page& page, const Axes& ax, const StickFigure& s);

}  // namespace poise::viz
