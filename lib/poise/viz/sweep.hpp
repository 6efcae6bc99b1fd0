#pragma once
// CG sweep: the verdict of scene-format.md (stable / critical / unstable / none) on a grid of CG positions,
// computed exactly at every grid point, in parallel (std::thread).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "poise/stability/dynamic_criterion.hpp"
#include "poise/stability/scene.hpp"

namespace poise::viz {

/// Class of one CG position.
enum class CgClass {
  Stable,       ///< every admissible disturbance raises the CG
  Critical,     ///< on a stability boundary (second order undecided)
  Unstable,     ///< some admissible disturbance lowers the CG
  None,         ///< no equilibrium
  Equilibrium,  ///< in equilibrium, stability not decided (only when built without the stability core)
};

/// "stable", "critical", "unstable", "none", "equilibrium".
std::string to_string(CgClass c);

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
  std::vector<CgClass> cls;
  CgClass at(std::size_t i, std::size_t j) const { return cls[j * x.n + i]; }
  /// How many grid points have class c.
  std::size_t count(CgClass c) const;
};

/// The exact verdict at one CG (stability_at when the stability core is built in, else equilibrium_at).
CgClass classify_cg(const stability::Scene& scene, const geom::Point2& p_WG,
                    stability::Criterion criterion = stability::Criterion::Kinematic);

/// Whether classify_cg decides stability (built with the stability core) or only equilibrium.
bool sweep_decides_stability();

/// Classifies every grid point with `threads` worker threads (0: hardware concurrency). Each thread works on
/// its own deep copy of the scene (CGAL's lazy numbers are not shared across threads).
/// \param[in] progress  called from the calling thread about every 0.1 s with (done, total); may be empty.
/// \param[in] criterion  the stability criterion of every verdict (stability_at).
SweepResult sweep_cg(const stability::Scene& scene, const GridAxis& x, const GridAxis& y, unsigned threads = 0,
                     const std::function<void(std::size_t, std::size_t)>& progress = {},
                     stability::Criterion criterion = stability::Criterion::Kinematic);

}  // namespace poise::viz
