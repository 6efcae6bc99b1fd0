#include "poise/stability/certify.hpp"

#include "poise/stability/dynamic_region.hpp"

#include <algorithm>
#include <array>
#include <type_traits>

#include <CGAL/Interval_nt.h>

#include "poise/core/check.hpp"
#include "poise/stability/lazy_number.hpp"
#include "poise/stability/translated_scene.hpp"

namespace poise::stability {

namespace {

using geom::to_rational_string;

std::string point_text(const Point2& p) {
  return "(" + to_rational_string(p.x()) + ", " + to_rational_string(p.y()) + ")";
}

std::array<Point2, 4> corners(const CgBox& b) {
  return {Point2(b.x_min, b.y_min), Point2(b.x_max, b.y_min), Point2(b.x_max, b.y_max), Point2(b.x_min, b.y_max)};
}

// the chord of the box on the line s(G) = s: G(λ) = P0 + λ up for λ in [lo, hi]; false when empty
struct Chord {
  Point2 P0;
  Vector2 up;
  FT lo, hi;
  Point2 at(const FT& lambda) const { return P0 + lambda * up; }
};

bool clip(const FT& p, const FT& d, const FT& lo, const FT& hi, std::optional<FT>& l0, std::optional<FT>& l1) {
  // lo ≤ p + λ d ≤ hi
  if (detail::is_zero(d)) {
    return lo <= p && p <= hi;
  }
  FT a = (lo - p) / d, b = (hi - p) / d;
  if (b < a) {
    std::swap(a, b);
  }
  if (!l0 || *l0 < a) l0 = a;
  if (!l1 || b < *l1) l1 = b;
  return true;
}

std::optional<Chord> chord(const EquilibriumRegion& R, const CgBox& box, const FT& s) {
  Chord c{R.point_on_bound(s), -R.L_W, FT(0), FT(0)};
  std::optional<FT> l0, l1;
  if (!clip(c.P0.x(), c.up.x(), box.x_min, box.x_max, l0, l1) ||
      !clip(c.P0.y(), c.up.y(), box.y_min, box.y_max, l0, l1)) {
    return std::nullopt;
  }
  POISE_ASSERT(l0 && l1);  // up ≠ 0, so at least one coordinate clips
  if (*l1 < *l0) {
    return std::nullopt;
  }
  c.lo = *l0;
  c.hi = *l1;
  return c;
}

using geom::Root;

std::optional<FT> rat(const FT& x) { return x; }
std::optional<FT> rat(const Root& x) { return geom::rational_value(x); }

// a rational strictly inside (lo, hi): the midpoint on rationals, rational_between on algebraic ends
FT inside(const FT& lo, const FT& hi) { return (lo + hi) / 2; }
FT inside(const Root& lo, const Root& hi) {
  const std::optional<FT> l = rat(lo), h = rat(hi);
  return l && h ? inside(*l, *h) : geom::rational_between(lo, hi);
}

// an interval of a line coordinate with optional (infinite) and open/closed ends
template <class NT>
struct Interval {
  std::optional<NT> lo, hi;
  bool lo_closed = false, hi_closed = false;
};

// an uncovered point at pos, the gap (pos, gap_end) being uncovered too when pos < gap_end: pos itself when
// rational, else a rational in the gap (a CG stability_at can decide), else pos (an isolated irrational point)
FT uncovered_at(const FT& pos, const FT&) { return pos; }
Root uncovered_at(const Root& pos, const Root& gap_end) {
  return !rat(pos) && pos < gap_end ? Root(inside(pos, gap_end)) : pos;
}

// first point of [a, b] not covered by the (disjoint) intervals, if any
template <class NT>
std::optional<NT> first_uncovered(std::vector<Interval<NT>> pieces, const NT& a, const NT& b) {
  std::sort(pieces.begin(), pieces.end(), [](const Interval<NT>& x, const Interval<NT>& y) {
    if (!x.lo) return bool(y.lo);
    if (!y.lo) return false;
    if (*x.lo != *y.lo) return *x.lo < *y.lo;
    return x.lo_closed && !y.lo_closed;
  });
  NT pos = a;
  bool pos_needed = true;  // whether the point pos itself is still to be covered (else only (pos, b])
  for (const Interval<NT>& p : pieces) {
    if (b < pos || (pos == b && !pos_needed)) {
      return std::nullopt;
    }
    const bool starts_after = p.lo && (pos < *p.lo || (*p.lo == pos && pos_needed && !p.lo_closed));
    if (starts_after) {
      const NT end = *p.lo < b ? *p.lo : b;
      if (pos_needed) return uncovered_at(pos, end);
      return NT(inside(pos, end));  // a point of the gap (pos, min(lo, b))
    }
    if (!p.hi) {
      return std::nullopt;  // covers everything from pos on
    }
    if (pos < *p.hi) {
      pos = *p.hi;
      pos_needed = !p.hi_closed;
    } else if (*p.hi == pos && p.hi_closed) {
      pos_needed = false;
    }
  }
  if (pos < b) {
    return pos_needed ? uncovered_at(pos, b) : NT(inside(pos, b));
  }
  if (pos == b && pos_needed) {
    return pos;
  }
  return std::nullopt;
}

Certificate fail(const Scene& scene, const Point2& G, const std::string& where,
                 Criterion criterion = Criterion::Kinematic) {
  Certificate c;
  c.certified = false;
  StabilityVerdict v = stability_at(scene, equilibrium_region(scene), G, criterion);
  if (v.stability == Stability::Stable) {
    throw InternalError("certify: the stability region excludes " + point_text(G) +
                        " but stability_at calls it stable (" + where + ")");
  }
  const std::string verdict = v.stability == Stability::None ? "not in equilibrium (verdict none)"
                                                              : to_string(v.stability);
  c.explanation = "the CG " + point_text(G) + " in the box is " + verdict + " (" + where + ")";
  c.counterexample = std::move(v);
  return c;
}

// The box meets the irrational line s(G) = s between two bands: its chord there, G(λ) = P + λ up with P =
// point_on_bound_root(s) and λ in [lo, hi] (algebraic ends), must lie in the line's pieces (decided in the
// translated scene, stability_region). An uncovered point is algebraic, not a rational CG: the failure says
// which point and its verdict (stability_at_root), without a counterexample. nullopt: covered.
std::optional<Certificate> cover_irrational_line(const Scene& scene, const StabilityRegion& region, const CgBox& box,
                                                 const Root& s, const std::vector<const StabilityPiece*>& lines,
                                                 std::string& covered) {
  const EquilibriumRegion& R = region.equilibrium;
  const geom::RootPoint P = R.point_on_bound_root(s);
  const Vector2 up = -R.L_W;
  const FT uu = up.squared_length();
  // clip P + λ up to the box, coordinate by coordinate (up ≠ 0)
  std::optional<Root> l0, l1;
  auto clip_root = [&](const Root& p, const FT& d, const FT& lo, const FT& hi) {
    if (detail::is_zero(d)) return Root(lo) <= p && p <= Root(hi);
    Root a = (Root(lo) - p) / d, b = (Root(hi) - p) / d;
    if (b < a) std::swap(a, b);
    if (!l0 || *l0 < a) l0 = a;
    if (!l1 || b < *l1) l1 = b;
    return true;
  };
  const std::string name = "the line L x G = " + geom::to_exact_string(s) + " N m";
  if (!clip_root(P.x, up.x(), box.x_min, box.x_max) || !clip_root(P.y, up.y(), box.y_min, box.y_max) || *l1 < *l0) {
    return std::nullopt;  // s(G) = s only at a corner's s range end, not in the box (cannot happen: s is inside)
  }
  std::vector<Interval<Root>> on_line;
  for (const StabilityPiece* p : lines) {
    if (!p->s_root || *p->s_root != s) continue;
    Interval<Root> iv;
    auto coord = [&](const geom::RootPoint& q) { return ((q.x - P.x) * up.x() + (q.y - P.y) * up.y()) / uu; };
    if (auto q = piece_from(*p)) iv.lo = coord(*q), iv.lo_closed = p->from_closed;
    if (auto q = piece_to(*p)) iv.hi = coord(*q), iv.hi_closed = p->to_closed;
    on_line.push_back(iv);
  }
  if (std::optional<Root> lam = first_uncovered<Root>(on_line, *l0, *l1)) {
    Certificate c;
    const geom::RootPoint G{P.x + *lam * up.x(), P.y + *lam * up.y()};
    const std::string g = "(" + geom::to_exact_string(G.x) + ", " + geom::to_exact_string(G.y) + ")";
    const StabilityVerdict v = stability_at_root(scene, G);
    if (v.stability == Stability::Stable) {
      throw InternalError("certify: the stability region excludes the algebraic CG " + g + " on " + name +
                          " but its verdict in the translated scene is stable");
    }
    c.explanation = "the box meets " + name + " between the stability region's bands at the algebraic CG " + g +
                    ", outside the region's pieces there: " + to_string(v.stability) + " (" + v.reason +
                    "; exact, in the scene translated onto it); no CG on that line is rational, so no rational "
                    "counterexample is given";
    return c;
  }
  covered = "the box lies in the stability region (it meets " + name + " only inside the region's pieces there)";
  return std::nullopt;
}

// Whether the box lies in the region's pieces (NT: FT for rational bounds, Root for algebraic ones): the
// failure with its counterexample, or nullopt with `covered` saying how the box is covered.
template <class NT>
std::optional<Certificate> cover(const Scene& scene, const StabilityRegion& region, const CgBox& box,
                                 std::string& covered) {
  const EquilibriumRegion& R = region.equilibrium;
  const auto C = corners(box);
  auto text = [](const NT& x) {
    if constexpr (std::is_same_v<NT, Root>) {
      return geom::to_exact_string(x);
    } else {
      return to_rational_string(x);
    }
  };
  // the range of s over the box, at the corners
  std::size_t i_min = 0, i_max = 0;
  std::array<FT, 4> s;
  for (std::size_t i = 0; i < 4; ++i) {
    s[i] = R.s_of(C[i]);
    if (s[i] < s[i_min]) i_min = i;
    if (s[i_max] < s[i]) i_max = i;
  }
  const FT s_min = s[i_min], s_max = s[i_max];

  // the part of [s_min, s_max] not covered by the open bands: closed intervals [a, b]
  std::vector<Interval<NT>> bands;
  std::vector<const StabilityPiece*> lines;
  for (const StabilityPiece& p : region.pieces) {
    if (p.kind == StabilityPiece::Kind::Band) {
      if constexpr (std::is_same_v<NT, Root>) {
        bands.push_back({band_lo(p), band_hi(p), false, false});
      } else {
        bands.push_back({p.s_lo, p.s_hi, false, false});
      }
    } else {
      lines.push_back(&p);
    }
  }
  std::sort(bands.begin(), bands.end(), [](const Interval<NT>& x, const Interval<NT>& y) {
    if (!x.lo) return bool(y.lo);
    if (!y.lo) return false;
    return *x.lo < *y.lo;
  });
  std::vector<std::pair<NT, NT>> gaps;
  std::optional<NT> pos = NT(s_min);  // nullopt: +∞ reached
  for (const Interval<NT>& b : bands) {
    if (!pos || *pos > NT(s_max)) break;
    if (b.lo && *b.lo >= *pos) {
      gaps.emplace_back(*pos, std::min(*b.lo, NT(s_max)));
      pos = b.hi;
    } else if (!b.hi || *b.hi > *pos) {
      pos = b.hi;
    }
  }
  if (pos && *pos <= NT(s_max)) {
    gaps.emplace_back(*pos, NT(s_max));
  }

  covered = "the box lies in the stability region";
  for (const auto& [a, b] : gaps) {
    if (a < b) {
      // a gap of positive width: pick a rational s in (a, b) that no line piece has
      FT t = inside(a, b);
      for (std::size_t tries = 0; tries <= lines.size(); ++tries) {
        bool on_piece = std::any_of(lines.begin(), lines.end(), [&](const StabilityPiece* p) {
          return !p->s_root && p->s == t;  // a rational t is never on an irrational line
        });
        if (!on_piece) break;
        t = inside(a, NT(t));
      }
      // a box point with s(G) = t on the segment between the corners of smallest and largest s
      const FT lambda = (t - s_min) / (s_max - s_min);
      const Point2 G = C[i_min] + lambda * (C[i_max] - C[i_min]);
      return fail(scene, G,
                  "the box crosses a part of the plane outside the stability region's bands, with L x G = " +
                      to_rational_string(t) + " N m");
    }
    const std::optional<FT> ar = rat(a);
    if constexpr (std::is_same_v<NT, Root>) {
      if (!ar) {
        // an isolated irrational line between two bands: none of its CGs is rational
        std::optional<Certificate> c = cover_irrational_line(scene, region, box, a, lines, covered);
        if (c) return c;
        continue;
      }
    }
    // an isolated value: the chord of the box on that line must lie in the line pieces at s = a
    std::optional<Chord> ch = chord(R, box, *ar);
    POISE_ASSERT(ch);
    std::vector<Interval<NT>> on_line;
    const FT uu = ch->up.squared_length();
    for (const StabilityPiece* p : lines) {
      if (p->s_root || p->s != *ar) continue;
      Interval<NT> iv;
      // pieces are ordered along up_W = −L, the chord's direction too; λ of an end on the line
      if constexpr (std::is_same_v<NT, Root>) {
        auto coord = [&](const geom::RootPoint& q) {
          return ((q.x - Root(ch->P0.x())) * ch->up.x() + (q.y - Root(ch->P0.y())) * ch->up.y()) / uu;
        };
        if (auto q = piece_from(*p)) iv.lo = coord(*q), iv.lo_closed = p->from_closed;
        if (auto q = piece_to(*p)) iv.hi = coord(*q), iv.hi_closed = p->to_closed;
      } else {
        auto coord = [&](const Point2& q) { return ((q - ch->P0) * ch->up) / uu; };
        if (p->from_W) iv.lo = coord(*p->from_W), iv.lo_closed = p->from_closed;
        if (p->to_W) iv.hi = coord(*p->to_W), iv.hi_closed = p->to_closed;
      }
      on_line.push_back(iv);
    }
    if (std::optional<NT> lam = first_uncovered<NT>(on_line, NT(ch->lo), NT(ch->hi))) {
      const std::string where = "the box meets the line L x G = " + to_rational_string(*ar) +
                                " N m between the stability region's bands at a point outside its pieces there";
      if (std::optional<FT> l = rat(*lam)) {
        return fail(scene, ch->at(*l), where);
      }
      // an isolated irrational point between two pieces: an algebraic root where a value vanishes
      Certificate c;
      c.explanation = where + ": the algebraic point at " + text(*lam) +
                      " along the line, where a second-order value vanishes (not stable); it is not a rational CG, "
                      "so no exact counterexample is given";
      return c;
    }
    covered = "the box lies in the stability region (it meets the line L x G = " + to_rational_string(*ar) +
              " N m only inside the region's pieces there)";
  }
  return std::nullopt;
}

}  // namespace

Certificate certify(const Scene& scene, const CgBox& box) {
  POISE_CHECK_ARG(box.x_min <= box.x_max && box.y_min <= box.y_max,
                  "the CG box needs x_min <= x_max and y_min <= y_max");
  return certify(scene, stability_region(scene), box);
}

Certificate certify(const Scene& scene, const CgBox& box, Criterion criterion) {
  POISE_CHECK_ARG(box.x_min <= box.x_max && box.y_min <= box.y_max,
                  "the CG box needs x_min <= x_max and y_min <= y_max");
  return certify(scene, stability_region(scene, criterion), box);
}

Certificate certify(const Scene& scene, const StabilityRegion& region, const CgBox& box) {
  POISE_CHECK_ARG(box.x_min <= box.x_max && box.y_min <= box.y_max,
                  "the CG box needs x_min <= x_max and y_min <= y_max");
  const EquilibriumRegion& R = region.equilibrium;
  const auto C = corners(box);

  if (region.criterion == Criterion::Dynamic) {
    // an exact counterexample when a corner or the centre is not dynamically stable; no claim otherwise
    std::vector<Point2> probe(C.begin(), C.end());
    probe.push_back(Point2((box.x_min + box.x_max) / FT(2), (box.y_min + box.y_max) / FT(2)));
    for (const Point2& G : probe) {
      if (stability_at(scene, R, G, Criterion::Dynamic).stability != Stability::Stable) {
        return fail(scene, G, "dynamic criterion, checked at the box corners and centre", Criterion::Dynamic);
      }
    }
    // the box itself as the quadtree's window: certified iff every leaf is a certified stable box
    const DynamicRegion d =
        dynamic_region(scene, region, CgRect{box.x_min, box.y_min, box.x_max, box.y_max}, dynamic_certify_depth);
    if (!d.not_stable.empty()) {
      const CgRect& b = d.not_stable.front().box;
      return fail(scene, Point2((b.x_lo + b.x_hi) / 2, (b.y_lo + b.y_hi) / 2),
                  "dynamic criterion, a certified box: " + d.not_stable.front().reason, Criterion::Dynamic);
    }
    Certificate c;
    c.certified = d.undecided.empty();
    c.explanation = c.certified ? "dynamic criterion (" + d.inertia_basis + "): the box is covered by " +
                                      std::to_string(d.stable.size()) +
                                      " certified stable boxes (no start realizable: dual certificates; band verdict "
                                      "stable)"
                                : "dynamic criterion: " + std::to_string(d.undecided.size()) +
                                      " boxes of side <= " + geom::to_rational_string(d.band_width) +
                                      " m stay undecided at depth " + std::to_string(dynamic_certify_depth) +
                                      " (no certificate either way), so the box is not certified";
    return c;
  }

  if (!region.complete) {
    Certificate c;
    c.explanation = "the stability region could not be resolved exactly, so the box is not certified:";
    for (const std::string& n : region.notes) {
      c.explanation += " " + n;
    }
    return c;
  }
  if (detail::is_zero(R.L_W.squared_length())) {
    // no load travels with the CG: the potential and the equilibrium do not depend on it, so one verdict
    // holds for every CG
    StabilityVerdict v = stability_at(scene, C[0]);
    Certificate c;
    c.certified = v.stability == Stability::Stable;
    c.explanation = "no load travels with the CG, so every CG has the verdict of " + point_text(C[0]) + ": " +
                    to_string(v.stability);
    if (!c.certified) c.counterexample = std::move(v);
    return c;
  }

  std::string covered;
  std::optional<Certificate> failed = region.verdicts.algebraic ? cover<Root>(scene, region, box, covered)
                                                                : cover<FT>(scene, region, box, covered);
  if (failed) {
    return *failed;
  }

  // consistency: stability_at agrees at the corners (the verdict's definition)
  for (const Point2& G : C) {
    StabilityVerdict v = stability_at(scene, G);
    if (v.stability != Stability::Stable) {
      throw InternalError("certify: the stability region contains the box corner " + point_text(G) +
                          " but stability_at calls it " + to_string(v.stability));
    }
  }
  Certificate c;
  c.certified = true;
  c.explanation = covered;
  return c;
}

Certificate certify(const std::vector<Scene>& scenes, const CgBox& box, Criterion criterion) {
  return certify(scenes, box, [&](std::size_t i) { return stability_region(scenes[i], criterion); });
}

Certificate certify(const std::vector<Scene>& scenes, const CgBox& box,
                    const std::function<StabilityRegion(std::size_t)>& region_of) {
  POISE_CHECK_ARG(!scenes.empty(), "certify needs at least one scene");
  POISE_CHECK_ARG(box.x_min <= box.x_max && box.y_min <= box.y_max,
                  "the CG box needs x_min <= x_max and y_min <= y_max");
  if (scenes.size() == 1) {
    return certify(scenes[0], region_of(0), box);
  }
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    Certificate c = certify(scenes[i], region_of(i), box);
    if (!c.certified) {
      c.scene_index = i;
      c.explanation = "scene " + std::to_string(i + 1) + " (" + scenes[i].name + "): " + c.explanation;
      return c;
    }
  }
  Certificate c;
  c.certified = true;
  c.explanation = "the box lies in the stability region of every one of the " + std::to_string(scenes.size()) +
                  " scenes";
  return c;
}

}  // namespace poise::stability
