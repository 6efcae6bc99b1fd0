#include "poise/stability/stability_region.hpp"

#include <algorithm>
#include <map>
#include <memory>

#include "poise/core/check.hpp"
#include "poise/stability/lazy_number.hpp"

namespace poise::stability {

namespace {

using Sample = StabilityVerdict::SecondOrderSample;

struct LessFT {
  bool operator()(const FT& a, const FT& b) const { return a < b; }
};

struct Frame {
  const Scene& scene;
  const EquilibriumRegion& region;
  Vector2 up;  // −L
  Criterion criterion = Criterion::Kinematic;
  // the equilibrium verdict (and its witness) per load line: it depends on the CG only through s(G)
  mutable std::map<FT, EquilibriumVerdict, LessFT> equilibria{};
  // the CG-independent part of every verdict (twist rows, persisting sets, twist spaces), once
  mutable std::unique_ptr<VerdictContext> context{};
};

Point2 at(const Frame& f, const FT& s, const FT& tau) { return f.region.point_on_bound(s) + tau * f.up; }

StabilityVerdict verdict(const Frame& f, const FT& s, const FT& tau) {
  const Point2 G = at(f, s, tau);
  auto it = f.equilibria.find(s);
  if (it == f.equilibria.end()) {
    it = f.equilibria.emplace(s, equilibrium_at(f.scene, f.region, G, SupportMethod::Interior)).first;
  }
  if (!f.context) {
    f.context = std::make_unique<VerdictContext>(f.scene);
  }
  return stability_at(*f.context, f.region, G, f.criterion, it->second);
}

std::map<StabilityVerdict::SampleKey, Sample> samples(const StabilityVerdict& v) {
  std::map<StabilityVerdict::SampleKey, Sample> m;
  for (const Sample& s : v.second_order) {
    m[s.key] = s;
  }
  return m;
}

void sort_unique(std::vector<FT>& v) {
  std::sort(v.begin(), v.end(), [](const FT& a, const FT& b) { return a < b; });
  v.erase(std::unique(v.begin(), v.end(), [](const FT& a, const FT& b) { return a == b; }), v.end());
}

void add_modes(StabilityRegion& out, const StabilityVerdict& v) {
  for (const MotionMode& m : v.modes) {
    bool dup = false;
    for (const MotionMode& k : out.modes) {
      dup = dup || k.key == m.key;
    }
    if (!dup) {
      out.modes.push_back(m);
    }
  }
}

// roots in τ of the second-order values along the line s (affine in τ; determinants of 2-D forms may be
// quadratic: exact roots when the discriminant is a rational square, else a note)
std::vector<FT> line_roots(const Frame& f, const FT& s, StabilityRegion& out) {
  StabilityVerdict v0 = verdict(f, s, 0), v1 = verdict(f, s, 1), v2 = verdict(f, s, 2);
  add_modes(out, v0);
  auto m0 = samples(v0), m1 = samples(v1), m2 = samples(v2);
  std::vector<FT> roots;
  auto affine_root = [&](const FT& a0, const FT& a1) {
    if (a0 != a1) {
      roots.push_back(a0 / (a0 - a1));
    }
  };
  for (const auto& [key, a] : m0) {
    auto b = m1.find(key);
    if (b == m1.end()) {
      continue;
    }
    if (a.dim == 1) {
      affine_root(a.value, b->second.value);
      continue;
    }
    for (std::size_t k = 0; k < 3; ++k) {
      affine_root(a.form[k], b->second.form[k]);
    }
    auto c = m2.find(key);
    if (c == m2.end()) {
      continue;
    }
    auto det = [](const Sample& x) { return x.form[0] * x.form[2] - x.form[1] * x.form[1]; };
    FT d0 = det(a), d1 = det(b->second), d2 = det(c->second);
    FT qa = (d2 - FT(2) * d1 + d0) / FT(2), qb = d1 - d0 - qa, qc = d0;
    if (detail::is_zero(qa)) {
      if (!detail::is_zero(qb)) {
        roots.push_back(-qc / qb);
      }
      continue;
    }
    FT disc = qb * qb - FT(4) * qa * qc, r;
    if (CGAL::is_negative(disc)) {
      continue;
    }
    if (geom::exact_sqrt(disc, r)) {
      roots.push_back((-qb - r) / (FT(2) * qa));
      roots.push_back((-qb + r) / (FT(2) * qa));
    } else {
      out.complete = false;
      out.notes.push_back("a second-order boundary on the line s = " + geom::to_rational_string(s) +
                          " is irrational (discriminant " + geom::to_rational_string(disc) +
                          "); the pieces there are not split at it");
    }
  }
  sort_unique(roots);
  return roots;
}

StabilityPiece line_piece(const Frame& f, const FT& s, const std::optional<FT>& lo, bool lo_closed,
                          const std::optional<FT>& hi, bool hi_closed) {
  StabilityPiece p;
  p.s = s;
  p.up_W = f.up;
  if (f.region.is_vertical()) {
    p.x = s / -f.region.L_W.y();
  }
  if (lo) {
    p.from_W = at(f, s, *lo);
    p.from_closed = lo_closed;
  }
  if (hi) {
    p.to_W = at(f, s, *hi);
    p.to_closed = hi_closed;
  }
  if (!lo && !hi) {
    p.kind = StabilityPiece::Kind::Line;
  } else if (!lo || !hi) {
    p.kind = StabilityPiece::Kind::HalfLine;
  } else {
    p.kind = *lo == *hi ? StabilityPiece::Kind::Point : StabilityPiece::Kind::Segment;
  }
  return p;
}

// the stable pieces of the line s(G) = s; the verdict of every element of the line goes to out.verdicts
std::vector<StabilityPiece> analyse_line(const Frame& f, const FT& s, StabilityRegion& out) {
  std::vector<FT> r = line_roots(f, s, out);
  const std::size_t k = r.size();
  // elements: I_0 = (−∞, r_0), P_0 = r_0, I_1, ..., P_{k−1}, I_k
  struct Element {
    bool point;
    std::size_t i;
    bool stable;
  };
  std::vector<Element> el;
  VerdictMap::Line line;
  line.s = s;
  line.roots = r;
  auto stable_at = [&](const FT& tau) {
    const Stability v = verdict(f, s, tau).stability;
    line.elements.push_back(v);
    return v == Stability::Stable;
  };
  for (std::size_t i = 0; i <= k; ++i) {
    FT tau = k == 0 ? FT(0) : (i == 0 ? r[0] - 1 : (i == k ? r[k - 1] + 1 : (r[i - 1] + r[i]) / 2));
    el.push_back({false, i, stable_at(tau)});
    if (i < k) {
      el.push_back({true, i, stable_at(r[i])});
    }
  }
  out.verdicts.lines.push_back(std::move(line));
  std::vector<StabilityPiece> pieces;
  for (std::size_t a = 0; a < el.size();) {
    if (!el[a].stable) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < el.size() && el[b + 1].stable) {
      ++b;
    }
    std::optional<FT> lo, hi;
    bool lo_closed = false, hi_closed = false;
    if (el[a].point) {
      lo = r[el[a].i];
      lo_closed = true;
    } else if (el[a].i > 0) {
      lo = r[el[a].i - 1];
    }
    if (el[b].point) {
      hi = r[el[b].i];
      hi_closed = true;
    } else if (el[b].i < k) {
      hi = r[el[b].i];
    }
    pieces.push_back(line_piece(f, s, lo, lo_closed, hi, hi_closed));
    a = b + 1;
  }
  return pieces;
}

// roots in s of the second-order values of translation modes (affine in s inside a band)
std::vector<FT> band_roots(const Frame& f, const FT& s0, const FT& s1) {
  auto m0 = samples(verdict(f, s0, 0)), m1 = samples(verdict(f, s1, 0));
  std::vector<FT> roots;
  for (const auto& [key, a] : m0) {
    auto b = m1.find(key);
    if (b != m1.end() && a.dim == 1 && a.value != b->second.value) {
      // value(s) = a + (b − a)(s − s0)/(s1 − s0)
      roots.push_back(s0 - a.value * (s1 - s0) / (b->second.value - a.value));
    }
  }
  return roots;
}

bool inside_open(const EquilibriumRegion& r, const FT& s) {
  return (!r.s_lo || *r.s_lo < s) && (!r.s_hi || s < *r.s_hi);
}

}  // namespace


std::string to_string(StabilityPiece::Kind k) {
  switch (k) {
    case StabilityPiece::Kind::Band: return "band";
    case StabilityPiece::Kind::Line: return "line";
    case StabilityPiece::Kind::HalfLine: return "half-line";
    case StabilityPiece::Kind::Segment: return "segment";
    case StabilityPiece::Kind::Point: return "point";
  }
  return "?";
}


std::string describe_kind(const StabilityPiece& p) {
  if (p.kind != StabilityPiece::Kind::Band) {
    return to_string(p.kind);
  }
  if (p.s_lo && p.s_hi) {
    return "strip interior";
  }
  if (p.s_lo || p.s_hi) {
    return "half-plane interior";
  }
  return "plane";
}


StabilityRegion stability_region(const Scene& scene, Criterion criterion) {
  StabilityRegion out;
  out.criterion = criterion;
  out.equilibrium = equilibrium_region(scene);
  const EquilibriumRegion& R = out.equilibrium;
  if (R.kind == EquilibriumRegion::Kind::Empty) {
    return out;
  }
  if (detail::is_zero(R.L_W.squared_length())) {
    out.complete = false;
    out.notes.push_back("the loads that travel with the CG cancel (L = 0): the verdict does not depend on a "
                        "load line; use stability_at for a given CG");
    return out;
  }
  if (const geom::FieldPtr f = scene_field(scene)) {
    out.complete = false;
    out.notes.push_back("curvature terms in " + geom::to_string(f) +
                        " (an arc given by its radius on a normal of irrational length): the region's "
                        "boundaries would be algebraic and are not computed; stability_at (poise analyze, "
                        "sweep) decides every given CG exactly");
    return out;
  }
  const Frame f{scene, R, -R.L_W, criterion};
  const bool dynamic = criterion == Criterion::Dynamic;
  // the dynamic verdicts are exact at every CG asked, but the map between them is sampled: not resolved
  out.verdicts.resolved = !dynamic;
  if (dynamic) {
    out.complete = false;
    out.notes.push_back("dynamic criterion: whether a motion can start from rest is decided exactly at each "
                        "sampled CG, but its boundaries inside a band or along a line are algebraic curves, not "
                        "pieces: bands and lines are sampled at more CGs and any variation found is reported; the "
                        "certified region is the box quadtree of dynamic_region (poise region --criterion dynamic)");
  }
  if (R.kind == EquilibriumRegion::Kind::Line) {
    out.pieces = analyse_line(f, *R.s_lo, out);
    out.verdicts.bands = {Stability::None, Stability::None};
    return out;
  }

  // band boundaries: region bounds, first-order roots, translation-mode second-order roots
  std::vector<FT> cuts;
  for (const FT& s : first_order_breakpoints(scene)) {
    if (inside_open(R, s)) {
      cuts.push_back(s);
    }
  }
  sort_unique(cuts);
  auto band_mid = [&](std::size_t i, const std::vector<FT>& c, FT& lo_ref, FT& hi_ref) {
    // band i lies between c[i−1] (or s_lo / −∞) and c[i] (or s_hi / +∞); returns two interior test values
    std::optional<FT> lo = i == 0 ? R.s_lo : std::optional<FT>(c[i - 1]);
    std::optional<FT> hi = i == c.size() ? R.s_hi : std::optional<FT>(c[i]);
    if (lo && hi) {
      lo_ref = *lo + (*hi - *lo) / FT(3);
      hi_ref = *lo + FT(2) * (*hi - *lo) / FT(3);
    } else if (lo) {
      lo_ref = *lo + 1;
      hi_ref = *lo + 2;
    } else if (hi) {
      lo_ref = *hi - 2;
      hi_ref = *hi - 1;
    } else {
      lo_ref = 0;
      hi_ref = 1;
    }
  };
  for (int round = 0; round < 3; ++round) {
    std::vector<FT> extra;
    for (std::size_t i = 0; i <= cuts.size(); ++i) {
      FT a, b;
      band_mid(i, cuts, a, b);
      for (const FT& s : band_roots(f, a, b)) {
        bool in_band = (i == 0 ? (!R.s_lo || *R.s_lo < s) : cuts[i - 1] < s) &&
                       (i == cuts.size() ? (!R.s_hi || s < *R.s_hi) : s < cuts[i]);
        if (in_band) {
          extra.push_back(s);
        }
      }
    }
    if (extra.empty()) {
      break;
    }
    cuts.insert(cuts.end(), extra.begin(), extra.end());
    sort_unique(cuts);
  }

  // items in order of s: [bound line] band_0 cut_0 band_1 ... band_k [bound line]
  struct Item {
    bool band;
    std::vector<StabilityPiece> pieces;  // band: one piece if stable; line: its pieces
    bool full = false;                   // band stable / line stable everywhere
  };
  std::vector<Item> items;
  auto line_item = [&](const FT& s) {
    Item it{false, analyse_line(f, s, out)};
    it.full = it.pieces.size() == 1 && it.pieces[0].kind == StabilityPiece::Kind::Line;
    return it;
  };
  if (R.s_lo) {
    out.verdicts.bands.push_back(Stability::None);
    items.push_back(line_item(*R.s_lo));
  }
  for (std::size_t i = 0; i <= cuts.size(); ++i) {
    FT a, b;
    band_mid(i, cuts, a, b);
    std::vector<Stability> seen;
    std::vector<FT> heights{FT(0), FT(1), FT(-1), FT(7)};
    std::vector<FT> across{a, b};
    if (dynamic) {
      heights.insert(heights.end(), {FT(1) / FT(3), FT(-5) / FT(2), FT(3), FT(-20), FT(30)});
      across.push_back((a + b) / FT(2));
    }
    for (const FT& s : across) {
      for (const FT& tau : heights) {
        seen.push_back(verdict(f, s, tau).stability);
      }
    }
    bool all_stable = std::all_of(seen.begin(), seen.end(), [](Stability x) { return x == Stability::Stable; });
    bool uniform = std::all_of(seen.begin(), seen.end(), [&](Stability x) { return x == seen[0]; });
    out.verdicts.bands.push_back(uniform ? std::optional<Stability>(seen[0]) : std::nullopt);
    if (!uniform) {
      out.complete = false;
      out.notes.push_back("the verdict varies inside the band around s = " + geom::to_rational_string(a) +
                          " in a way not captured by the exact boundaries; that band is left out");
    }
    Item it{true, {}};
    if (all_stable) {
      StabilityPiece p;
      p.kind = StabilityPiece::Kind::Band;
      p.s_lo = i == 0 ? R.s_lo : std::optional<FT>(cuts[i - 1]);
      p.s_hi = i == cuts.size() ? R.s_hi : std::optional<FT>(cuts[i]);
      p.up_W = f.up;
      it.pieces.push_back(p);
      it.full = true;
    }
    items.push_back(it);
    if (i < cuts.size()) {
      items.push_back(line_item(cuts[i]));
    }
  }
  if (R.s_hi) {
    items.push_back(line_item(*R.s_hi));
    out.verdicts.bands.push_back(Stability::None);
  }
  // merge stable bands across fully stable cut lines
  std::vector<StabilityPiece> merged;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Item& it = items[i];
    if (it.band && it.full) {
      StabilityPiece p = it.pieces[0];
      while (i + 2 < items.size() && !items[i + 1].band && items[i + 1].full && items[i + 2].band &&
             items[i + 2].full) {
        p.s_hi = items[i + 2].pieces[0].s_hi;
        i += 2;
      }
      merged.push_back(p);
    } else {
      merged.insert(merged.end(), it.pieces.begin(), it.pieces.end());
    }
  }
  for (StabilityPiece& p : merged) {
    if (p.kind == StabilityPiece::Kind::Band && R.is_vertical()) {
      FT w = -R.L_W.y();
      if (p.s_lo) p.x_lo = *p.s_lo / w;
      if (p.s_hi) p.x_hi = *p.s_hi / w;
    }
  }
  out.pieces = merged;
  return out;
}


bool contains(const StabilityRegion& region, const Point2& p_WG) {
  const EquilibriumRegion& R = region.equilibrium;
  if (R.kind == EquilibriumRegion::Kind::Empty || detail::is_zero(R.L_W.squared_length())) {
    return false;
  }
  const FT s = R.s_of(p_WG);
  for (const StabilityPiece& p : region.pieces) {
    if (p.kind == StabilityPiece::Kind::Band) {
      if ((!p.s_lo || *p.s_lo < s) && (!p.s_hi || s < *p.s_hi)) {
        return true;
      }
      continue;
    }
    if (s != p.s) {
      continue;
    }
    const FT t = (p_WG - CGAL::ORIGIN) * p.up_W;
    bool ok = true;
    if (p.from_W) {
      FT t0 = (*p.from_W - CGAL::ORIGIN) * p.up_W;
      ok = ok && (p.from_closed ? t0 <= t : t0 < t);
    }
    if (p.to_W) {
      FT t1 = (*p.to_W - CGAL::ORIGIN) * p.up_W;
      ok = ok && (p.to_closed ? t <= t1 : t < t1);
    }
    if (ok) {
      return true;
    }
  }
  return false;
}

}  // namespace poise::stability
