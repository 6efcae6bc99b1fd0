#pragma once
// Filtered per-CG classifiers against a computed region: the exact answer, decided first with interval
// arithmetic on s(G) = L × G against the region's bounds and, only when an interval comparison is undecided
// (the CG within rounding of a bound), exactly. The exact path uses GMP rationals copied at construction
// (never the region's lazy numbers), so one classifier may be shared by threads that each pass their own
// points. On a region with algebraic bounds (irrational curvature terms) the answers come from the exact
// routines of stability_region.hpp, under a lock (still shareable, serialised). Frame W, SI units.

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <CGAL/enum.h>

#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_region.hpp"

namespace poise::stability {

/// Per-CG equilibrium verdict: the same answer as region.side_of(p_WG), also on an algebraic region.
class EquilibriumClassifier {
 public:
  /// \param[in] region  equilibrium_region(scene) of some scene (kept by value).
  explicit EquilibriumClassifier(EquilibriumRegion region);
  /// As EquilibriumRegion::side_of (exact).
  CGAL::Bounded_side side_of(const Point2& p_WG) const;
  const EquilibriumRegion& region() const { return region_; }

 private:
  using ET = FT::ET;
  EquilibriumRegion region_;
  bool filter_ = false;  // Line/Strip/HalfPlane with L ≠ 0: the interval filter applies
  double Lx_inf_ = 0, Lx_sup_ = 0, Ly_inf_ = 0, Ly_sup_ = 0;
  bool has_lo_ = false, has_hi_ = false;
  double lo_inf_ = 0, lo_sup_ = 0, hi_inf_ = 0, hi_sup_ = 0;
  ET Lx_, Ly_, lo_, hi_;
  /// an irrational bound (irrational contact points): its interval from geom::to_interval, and the exact
  /// comparison in the region's field by region_.side_of under this lock (the Root's numbers are shared)
  bool root_bound_ = false;
  std::shared_ptr<std::mutex> exact_lock_;
};

/// Per-CG stability: membership in the stability region (contains) and the full verdict class (classify)
/// from the region's verdict map, in O(log k) per CG.
class StabilityClassifier {
 public:
  /// \param[in] region  stability_region(scene) of some scene (kept by value).
  explicit StabilityClassifier(StabilityRegion region);
  /// True iff the CG [m, W] lies in the stability region: the same answer as contains(region, p_WG) (exact).
  bool contains(const Point2& p_WG) const;
  /// The verdict of stability_at(scene, p_WG) (exact), or nullopt where the region computation left the
  /// verdict unresolved (a non-uniform band, L = 0): then ask stability_at.
  std::optional<Stability> classify(const Point2& p_WG) const;
  const StabilityRegion& region() const { return region_; }

 private:
  using ET = FT::ET;
  struct Bound {
    bool finite = false;
    double inf = 0, sup = 0;  // an interval enclosing the exact bound
  };
  struct BandBounds {
    Bound lo, hi;
  };
  struct Line {
    double inf = 0, sup = 0;            // s of the line
    ET s;
    std::vector<ET> roots;              // along up, as (G · up) values
    std::vector<std::optional<Stability>> elements;
  };
  CGAL::Comparison_result compare_s(const Point2& p_WG, double s_inf, double s_sup, const ET& s_exact,
                                    bool& exact_done, ET& s_of_p) const;
  StabilityRegion region_;
  bool never_ = false;          // empty equilibrium region or no load on the CG: contains() is false
  bool empty_ = false;          // empty equilibrium region: classify() is None
  bool algebraic_ = false;      // algebraic bounds (irrational curvature terms): the exact routines answer
  // they read the region's lazy numbers, which threads must not evaluate at once: one lock per region
  std::shared_ptr<std::mutex> exact_lock_;
  double Lx_inf_ = 0, Lx_sup_ = 0, Ly_inf_ = 0, Ly_sup_ = 0;
  ET Lx_, Ly_, upx_, upy_;
  std::vector<BandBounds> bands_;
  std::vector<Bound> lines_;    // s of each line piece
  std::vector<Line> map_lines_;
  std::vector<std::optional<Stability>> map_bands_;
};

}  // namespace poise::stability
