#pragma once
// CG sweep: the verdict of scene-format.md (stable / critical / unstable / none) on a grid of CG positions,
// exact at every grid point. The scene is analysed once (stability/analysis.hpp); every grid point is then
// classified by the filtered verdict map, on core/parallel's worker pool. Worker threads touch no shared lazy
// CGAL number: the classifier's exact path reads GMP copies, and the grid coordinates and any fallback
// verdict (stability_at where the map is unresolved) use the thread's own deep copy of the scene.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "poise/stability/dynamic_criterion.hpp"
#include "poise/stability/stability_at.hpp"

namespace poise::viz {

/// One axis of the grid: n ≥ 1 exact samples a + i (b − a)/(n − 1), i = 0..n−1 (just a when n = 1).
struct GridAxis {
  geom::FT a, b;       ///< first and last sample [m], W
  std::size_t n = 1;   ///< number of samples, ≥ 1
  geom::FT at(std::size_t i) const;
};

/// Parses "a:b:n" (a, b exact decimals or rationals, n a positive integer).
/// \throws poise::InvalidArgument naming `option` when the text is not of that form.
GridAxis parse_grid_axis(const std::string& text, const std::string& option);

/// The classes on the grid, row-major with y outer: cls[j * x.n + i] is the CG (x.at(i), y.at(j)).
struct SweepResult {
  GridAxis x, y;
  std::vector<stability::Stability> cls;
  stability::Stability at(std::size_t i, std::size_t j) const { return cls[j * x.n + i]; }
  /// How many grid points have class c.
  std::size_t count(stability::Stability c) const;
};

/// The exact verdict at one CG (stability_at) under the criterion.
stability::Stability classify_cg(const stability::Scene& scene, const geom::Point2& p_WG,
                                 stability::Criterion criterion = stability::Criterion::Kinematic);

/// Classifies every grid point on the worker pool, one grid row per task (threads = 0: all hardware threads).
/// \param[in] progress  called from the calling thread about every 0.1 s with (done, total); may be empty.
/// \param[in] criterion  the stability criterion of every verdict (stability_at).
SweepResult sweep_cg(const stability::Scene& scene, const GridAxis& x, const GridAxis& y, unsigned threads = 0,
                     const std::function<void(std::size_t, std::size_t)>& progress = {},
                     stability::Criterion criterion = stability::Criterion::Kinematic);

}  // namespace poise::viz
