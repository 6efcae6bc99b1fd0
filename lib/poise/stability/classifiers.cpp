#include "poise/stability/classifiers.hpp"

#include <utility>

#include <CGAL/Interval_nt.h>
#include "poise/stability/lazy_number.hpp"

namespace poise::stability {

namespace {

using IntervalNT = CGAL::Interval_nt<false>;

// s(G) = L × G as an interval, under the caller's rounding protection
IntervalNT s_interval(double Lx_inf, double Lx_sup, double Ly_inf, double Ly_sup, const Point2& p) {
  const auto& a = CGAL::approx(p);
  return IntervalNT(Lx_inf, Lx_sup) * a.y() - IntervalNT(Ly_inf, Ly_sup) * a.x();
}

}  // namespace


EquilibriumClassifier::EquilibriumClassifier(EquilibriumRegion region) : region_(std::move(region)) {
  using Kind = EquilibriumRegion::Kind;
  filter_ = region_.kind != Kind::Empty && region_.kind != Kind::Plane && !detail::is_zero(region_.L_W.squared_length());
  const std::pair<double, double> Lx = CGAL::to_interval(region_.L_W.x()), Ly = CGAL::to_interval(region_.L_W.y());
  Lx_inf_ = Lx.first, Lx_sup_ = Lx.second, Ly_inf_ = Ly.first, Ly_sup_ = Ly.second;
  Lx_ = CGAL::exact(region_.L_W.x());
  Ly_ = CGAL::exact(region_.L_W.y());
  if (region_.s_lo) {
    const std::pair<double, double> i = CGAL::to_interval(*region_.s_lo);
    has_lo_ = true, lo_inf_ = i.first, lo_sup_ = i.second;
    lo_ = CGAL::exact(*region_.s_lo);
  }
  if (region_.s_hi) {
    const std::pair<double, double> i = CGAL::to_interval(*region_.s_hi);
    has_hi_ = true, hi_inf_ = i.first, hi_sup_ = i.second;
    hi_ = CGAL::exact(*region_.s_hi);
  }
  if (region_.s_lo_root) {
    const std::pair<double, double> i = geom::to_interval(*region_.s_lo_root);
    has_lo_ = true, lo_inf_ = i.first, lo_sup_ = i.second;
  }
  if (region_.s_hi_root) {
    const std::pair<double, double> i = geom::to_interval(*region_.s_hi_root);
    has_hi_ = true, hi_inf_ = i.first, hi_sup_ = i.second;
  }
  root_bound_ = region_.s_lo_root || region_.s_hi_root;
  if (root_bound_) {
    exact_lock_ = std::make_shared<std::mutex>();
  }
}


CGAL::Bounded_side EquilibriumClassifier::side_of(const Point2& p_WG) const {
  using Kind = EquilibriumRegion::Kind;
  if (region_.kind == Kind::Empty) {
    return CGAL::ON_UNBOUNDED_SIDE;
  }
  if (region_.kind == Kind::Plane) {
    return CGAL::ON_BOUNDED_SIDE;
  }
  if (filter_) {
    CGAL::Protect_FPU_rounding<true> rounding;
    const IntervalNT s = s_interval(Lx_inf_, Lx_sup_, Ly_inf_, Ly_sup_, p_WG);
    const bool below = has_lo_ && s.sup() < lo_inf_, above = has_hi_ && s.inf() > hi_sup_;
    if (below || above) {
      return CGAL::ON_UNBOUNDED_SIDE;
    }
    const bool in_lo = !has_lo_ || s.inf() > lo_sup_, in_hi = !has_hi_ || s.sup() < hi_inf_;
    if (in_lo && in_hi) {
      return CGAL::ON_BOUNDED_SIDE;
    }
  }
  if (root_bound_) {
    // undecided near an irrational bound: exactly in the region's field
    const std::lock_guard<std::mutex> lock(*exact_lock_);
    return region_.side_of(p_WG);
  }
  // undecided by the intervals: exactly, on GMP rationals (L = 0 gives s ≡ 0)
  const ET s = Lx_ * CGAL::exact(p_WG.y()) - Ly_ * CGAL::exact(p_WG.x());
  const int lo = has_lo_ ? (s < lo_ ? -1 : (s == lo_ ? 0 : 1)) : 1;
  const int hi = has_hi_ ? (s > hi_ ? 1 : (s == hi_ ? 0 : -1)) : -1;
  if (lo < 0 || hi > 0) {
    return CGAL::ON_UNBOUNDED_SIDE;
  }
  return lo == 0 || hi == 0 ? CGAL::ON_BOUNDARY : CGAL::ON_BOUNDED_SIDE;
}


StabilityClassifier::StabilityClassifier(StabilityRegion region) : region_(std::move(region)) {
  const EquilibriumRegion& R = region_.equilibrium;
  empty_ = R.kind == EquilibriumRegion::Kind::Empty;
  never_ = empty_ || detail::is_zero(R.L_W.squared_length());
  algebraic_ = region_.verdicts.algebraic;
  if (algebraic_) {
    // no interval filter on algebraic bounds: contains() and classify() go to the exact routines
    exact_lock_ = std::make_shared<std::mutex>();
    return;
  }
  const IntervalNT Lx = CGAL::to_interval(R.L_W.x()), Ly = CGAL::to_interval(R.L_W.y());
  Lx_inf_ = Lx.inf(), Lx_sup_ = Lx.sup(), Ly_inf_ = Ly.inf(), Ly_sup_ = Ly.sup();
  Lx_ = CGAL::exact(R.L_W.x());
  Ly_ = CGAL::exact(R.L_W.y());
  upx_ = -Lx_;
  upy_ = -Ly_;
  auto bound = [](const std::optional<FT>& v) {
    Bound b;
    if (v) {
      const std::pair<double, double> i = CGAL::to_interval(*v);
      b = {true, i.first, i.second};
    }
    return b;
  };
  for (const StabilityPiece& p : region_.pieces) {
    if (p.kind == StabilityPiece::Kind::Band) {
      bands_.push_back({bound(p.s_lo), bound(p.s_hi)});
    } else {
      lines_.push_back(bound(p.s));
    }
  }
  if (region_.verdicts.resolved) {
    const ET up2 = upx_ * upx_ + upy_ * upy_;
    for (const VerdictMap::Line& l : region_.verdicts.lines) {
      Line m;
      const std::pair<double, double> i = CGAL::to_interval(l.s);
      m.inf = i.first;
      m.sup = i.second;
      m.s = CGAL::exact(l.s);
      for (const FT& r : l.roots) {
        m.roots.push_back(CGAL::exact(r) * up2);  // G · up at point_on_bound(s) + τ up (point_on_bound ⊥ up)
      }
      m.elements = l.elements;
      map_lines_.push_back(std::move(m));
    }
    map_bands_ = region_.verdicts.bands;
  }
}


bool StabilityClassifier::contains(const Point2& p_WG) const {
  if (never_) {
    return false;
  }
  if (algebraic_) {
    const std::lock_guard<std::mutex> lock(*exact_lock_);
    return stability::contains(region_, p_WG);
  }
  bool undecided = false;
  {
    CGAL::Protect_FPU_rounding<true> rounding;
    const IntervalNT s = s_interval(Lx_inf_, Lx_sup_, Ly_inf_, Ly_sup_, p_WG);
    for (const BandBounds& b : bands_) {
      // s > lo and s < hi, each decided by the intervals when they do not overlap
      int lo = 1, hi = 1;  // 1 true, 0 false, −1 undecided
      if (b.lo.finite) lo = s.inf() > b.lo.sup ? 1 : s.sup() <= b.lo.inf ? 0 : -1;
      if (b.hi.finite) hi = s.sup() < b.hi.inf ? 1 : s.inf() >= b.hi.sup ? 0 : -1;
      if (lo == 1 && hi == 1) return true;
      if (lo != 0 && hi != 0) undecided = true;
    }
    for (const Bound& l : lines_) {
      if (!(s.sup() < l.inf || s.inf() > l.sup)) undecided = true;  // possibly on that line
    }
  }
  return undecided && stability::contains(region_, p_WG);
}


std::optional<Stability> StabilityClassifier::classify(const Point2& p_WG) const {
  if (empty_) {
    return Stability::None;
  }
  if (!region_.verdicts.resolved || never_) {
    return std::nullopt;
  }
  if (algebraic_) {
    const std::lock_guard<std::mutex> lock(*exact_lock_);
    return map_verdict(region_, p_WG);
  }
  // first line with s_line ≥ s (binary search; interval comparisons, exact when undecided)
  bool have_exact = false;
  ET s_exact;
  auto exact_s = [&]() -> const ET& {
    if (!have_exact) {
      s_exact = Lx_ * CGAL::exact(p_WG.y()) - Ly_ * CGAL::exact(p_WG.x());
      have_exact = true;
    }
    return s_exact;
  };
  IntervalNT s;
  {
    CGAL::Protect_FPU_rounding<true> rounding;
    s = s_interval(Lx_inf_, Lx_sup_, Ly_inf_, Ly_sup_, p_WG);
  }
  auto cmp = [&](const Line& l) {  // sign of s − s_line
    if (s.sup() < l.inf) return -1;
    if (s.inf() > l.sup) return 1;
    const ET& e = exact_s();
    return e < l.s ? -1 : (e == l.s ? 0 : 1);
  };
  std::size_t lo = 0, hi = map_lines_.size();
  int at = 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    const int c = cmp(map_lines_[mid]);
    if (c == 0) {
      lo = mid;
      at = 0;
      break;
    }
    if (c > 0) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  if (at != 0) {
    return map_bands_[lo];
  }
  // on line lo: the element from G · up against the roots (exact: CGs exactly on a line are rare)
  const Line& l = map_lines_[lo];
  const ET t = upx_ * CGAL::exact(p_WG.x()) + upy_ * CGAL::exact(p_WG.y());
  std::size_t j = 0;
  while (j < l.roots.size() && l.roots[j] < t) {
    ++j;
  }
  if (j < l.roots.size() && l.roots[j] == t) {
    return l.elements[2 * j + 1];
  }
  return l.elements[2 * j];
}

}  // namespace poise::stability
