#include "poise/stability/dynamic_region.hpp"

#include <algorithm>
#include <map>

#include "poise/core/check.hpp"
#include "poise/core/interrupt.hpp"

namespace poise::stability {

namespace {

struct Item {
  CgRect box;
  int level;
  std::vector<std::size_t> open;  // candidate starts not yet certified nowhere on the box (nor its parents)
};

std::string text(const FT& x) { return geom::to_rational_string(x); }

Point2 centre(const CgRect& b) { return Point2((b.x_lo + b.x_hi) / FT(2), (b.y_lo + b.y_hi) / FT(2)); }

}  // namespace


// (a window, not a certified number: the rational p_WC of irrational contact points will do)
CgRect default_dynamic_window(const Scene& scene) {
  POISE_CHECK_ARG(!scene.contacts.empty(), "dynamic region: the scene has no contact");
  FT x0 = scene.contacts[0].p_WC.x(), x1 = x0, y0 = scene.contacts[0].p_WC.y(), y1 = y0;
  for (const Contact& c : scene.contacts) {
    x0 = std::min(x0, c.p_WC.x());
    x1 = std::max(x1, c.p_WC.x());
    y0 = std::min(y0, c.p_WC.y());
    y1 = std::max(y1, c.p_WC.y());
  }
  const FT d = std::max(FT(1), std::max(x1 - x0, y1 - y0));
  return CgRect{x0 - d, y0 - d, x1 + d, y1 + d};
}


DynamicRegion dynamic_region(const Scene& scene, const StabilityRegion& region, const CgRect& window, int depth,
                             const std::function<void(std::size_t, std::size_t)>& progress) {
  POISE_CHECK_ARG(depth >= 0 && depth <= max_dynamic_region_depth,
                  "dynamic region: depth " + std::to_string(depth) + " outside 0 … " +
                      std::to_string(max_dynamic_region_depth));
  POISE_CHECK_ARG(window.x_lo <= window.x_hi && window.y_lo <= window.y_hi,
                  "dynamic region: the window needs x_lo <= x_hi and y_lo <= y_hi");
  const std::vector<MotionStart> candidates = candidate_starts(scene);  // checks the contact limit
  const InertiaModel inertia = inertia_of(scene);
  const EquilibriumRegion& R = region.equilibrium;
  std::size_t bound = 0;
  for (int l = 0, p = 1; l <= depth; ++l, p *= 4) {
    bound += static_cast<std::size_t>(p);
  }
  DynamicRegion out;
  out.window = window;
  out.depth = depth;
  out.inertia_basis = scene.inertia ? "the scene's inertia I_G = " + text(*scene.inertia) + " kg m^2"
                                    : "every positive mass and rotational inertia";
  // the band lines and strip ends: rationals (the fast path), or exact algebraic numbers on a scene with
  // irrational curvature terms or contact points (a box straddling an irrational line is split like any other)
  const bool algebraic = region.verdicts.algebraic || R.algebraic;
  std::vector<FT> lines;
  std::vector<geom::Root> lines_root;
  for (const VerdictMap::Line& l : region.verdicts.lines) {
    if (algebraic) {
      lines_root.push_back(l.s_root ? *l.s_root : geom::Root(l.s));
    } else {
      lines.push_back(l.s);
    }
  }
  const std::optional<geom::Root> R_lo = R.lo(), R_hi = R.hi();
  auto below_strip = [&](const FT& smax) { return algebraic ? R_lo && geom::Root(smax) < *R_lo : R.s_lo && smax < *R.s_lo; };
  auto above_strip = [&](const FT& smin) { return algebraic ? R_hi && *R_hi < geom::Root(smin) : R.s_hi && smin > *R.s_hi; };
  auto inside_strip = [&](const FT& smin, const FT& smax) {
    return algebraic ? (!R_lo || *R_lo < geom::Root(smin)) && (!R_hi || geom::Root(smax) < *R_hi)
                     : (!R.s_lo || *R.s_lo < smin) && (!R.s_hi || smax < *R.s_hi);
  };
  auto meets_line = [&](const FT& smin, const FT& smax) {
    if (algebraic) {
      return std::any_of(lines_root.begin(), lines_root.end(),
                         [&](const geom::Root& l) { return geom::Root(smin) <= l && l <= geom::Root(smax); });
    }
    return std::any_of(lines.begin(), lines.end(), [&](const FT& l) { return smin <= l && l <= smax; });
  };
  // D per band (the index of the first line above it): the verdict at a CG of the band with no start
  std::map<std::size_t, StabilityVerdict> band_verdict;
  auto band_of = [&](const FT& s) {
    if (algebraic) {
      return static_cast<std::size_t>(std::count_if(lines_root.begin(), lines_root.end(),
                                                    [&](const geom::Root& l) { return l < geom::Root(s); }));
    }
    return static_cast<std::size_t>(std::count_if(lines.begin(), lines.end(), [&](const FT& l) { return l < s; }));
  };
  std::vector<Item> stack{{window, 0, {}}};
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    stack.back().open.push_back(k);
  }
  auto split = [&](const Item& it) {
    if (it.level >= depth) {
      out.undecided.push_back(it.box);
      out.band_width = std::max(out.band_width, std::max(it.box.x_hi - it.box.x_lo, it.box.y_hi - it.box.y_lo));
      return;
    }
    const Point2 c = centre(it.box);
    for (const CgRect& b : {CgRect{it.box.x_lo, it.box.y_lo, c.x(), c.y()}, CgRect{c.x(), it.box.y_lo, it.box.x_hi, c.y()},
                            CgRect{it.box.x_lo, c.y(), c.x(), it.box.y_hi}, CgRect{c.x(), c.y(), it.box.x_hi, it.box.y_hi}}) {
      stack.push_back({b, it.level + 1, it.open});
    }
  };
  while (!stack.empty()) {
    check_interrupt();
    Item it = std::move(stack.back());
    stack.pop_back();
    ++out.boxes_examined;
    if (progress) {
      progress(out.boxes_examined, bound);
    }
    const CgRect& b = it.box;
    FT smin, smax;
    bool first = true;
    for (const Point2& p : {Point2(b.x_lo, b.y_lo), Point2(b.x_hi, b.y_lo), Point2(b.x_lo, b.y_hi), Point2(b.x_hi, b.y_hi)}) {
      const FT s = R.s_of(p);
      smin = first ? s : std::min(smin, s);
      smax = first ? s : std::max(smax, s);
      first = false;
    }
    // outside the closed equilibrium strip: none, exactly
    if (R.kind == EquilibriumRegion::Kind::Empty || below_strip(smax) || above_strip(smin)) {
      out.not_stable.push_back({b, Stability::None, "outside the equilibrium strip"});
      continue;
    }
    // inside one open band of the strip, or subdivide
    const bool inside = R.kind != EquilibriumRegion::Kind::Line && inside_strip(smin, smax) && !meets_line(smin, smax);
    if (!inside || CGAL::is_zero(R.L_W.squared_length())) {
      split(it);
      continue;
    }
    const std::size_t band = band_of(smin);
    const Point2 G = centre(b);
    // the starts realizable at the centre, and D of the band where none is
    std::vector<std::size_t> at_centre;
    for (std::size_t k : it.open) {
      if (realize_start(scene, G, inertia, candidates[k])) {
        at_centre.push_back(k);
      }
    }
    if (at_centre.empty() && !band_verdict.count(band)) {
      band_verdict.emplace(band, stability_at(scene, R, G, Criterion::Dynamic));
    }
    auto bv = band_verdict.find(band);
    if (bv != band_verdict.end() && bv->second.stability != Stability::Stable) {
      // every CG of the box: a start (unstable) or D (not stable)
      out.not_stable.push_back({b, bv->second.stability,
                                "band verdict " + to_string(bv->second.stability) + " (" + bv->second.reason +
                                    "), unstable wherever a start is realizable"});
      continue;
    }
    bool unstable = false;
    for (std::size_t k : at_centre) {
      if (start_on_box(scene, b, inertia, candidates[k], true) == BoxStarts::RealizableEverywhere) {
        out.not_stable.push_back({b, Stability::Unstable,
                                  "a start realizable at every CG of the box (bilinear witness): " +
                                      realize_start(scene, G, inertia, candidates[k])->name});
        unstable = true;
        break;
      }
    }
    if (unstable) {
      continue;
    }
    std::vector<std::size_t> still;
    for (std::size_t k : it.open) {
      if (std::find(at_centre.begin(), at_centre.end(), k) != at_centre.end() ||
          start_on_box(scene, b, inertia, candidates[k], false) != BoxStarts::Nowhere) {
        still.push_back(k);
      }
    }
    it.open = still;
    if (it.open.empty() && bv != band_verdict.end()) {
      out.stable.push_back({b, Stability::Stable,
                            "no start realizable in the box (dual certificates), band verdict stable"});
      continue;
    }
    split(it);
  }
  return out;
}


bool contains(const DynamicRegion& region, const Point2& p_WG) {
  return std::any_of(region.stable.begin(), region.stable.end(), [&](const DynamicBox& b) {
    return b.box.x_lo <= p_WG.x() && p_WG.x() <= b.box.x_hi && b.box.y_lo <= p_WG.y() && p_WG.y() <= b.box.y_hi;
  });
}

}  // namespace poise::stability
