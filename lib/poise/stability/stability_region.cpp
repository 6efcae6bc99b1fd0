#include "poise/stability/stability_region.hpp"

#include <algorithm>
#include <array>
#include <type_traits>
#include <map>
#include <memory>

#include "poise/core/check.hpp"
#include "poise/stability/equilibrium_witness.hpp"
#include "poise/stability/lazy_number.hpp"
#include "poise/stability/translated_scene.hpp"

namespace poise::stability {

namespace {

using Sample = StabilityVerdict::SecondOrderSample;

using geom::Root;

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
  // a frame translated by −offset (analyse_translated_line): the line s = 0 here is s(G) = line_s in W
  std::optional<Root> line_s{};
  std::optional<geom::RootPoint> offset{};
  // the verdicts at τ = 0 by s: band_roots and the band samples ask them both, band_roots again in each
  // round of new cuts (the other heights repeat less; kept too, they would double a region's memory at k = 256)
  mutable std::map<FT, StabilityVerdict, LessFT> verdicts{};
  // the CG-independent part of the witnesses on an algebraic region (strip ends per allowed set), once
  mutable std::unique_ptr<WitnessCache> witness_cache{};
};

// the line s(G) = s of this frame, in W, for notes
std::string line_text(const Frame& f, const FT& s) {
  return f.line_s ? geom::to_exact_string(*f.line_s) : geom::to_rational_string(s);
}

Point2 at(const Frame& f, const FT& s, const FT& tau) { return f.region.point_on_bound(s) + tau * f.up; }

// The callers read a verdict's stability, second-order samples and modes only. A verdict reads its
// equilibrium verdict through `equilibrium` (the CG's side of the region) and, when no motion lowers the CG,
// friction_saturated (then Critical, not Stable); so the witness (equilibrium_at's force search, the
// costliest part on an algebraic scene) is computed only for a sample found stable without it. The other
// samples keep the stand-in (no witness, and no friction note in a Critical reason).
StabilityVerdict verdict_uncached(const Frame& f, const FT& s, const FT& tau) {
  const Point2 G = at(f, s, tau);
  if (!f.context) {
    f.context = std::make_unique<VerdictContext>(f.scene);
  }
  auto it = f.equilibria.find(s);
  if (it != f.equilibria.end()) {
    return stability_at(*f.context, f.region, G, f.criterion, it->second);
  }
  auto witness = [&]() -> const EquilibriumVerdict& {
    if (!f.witness_cache) {
      f.witness_cache = std::make_unique<WitnessCache>();
    }
    return f.equilibria.emplace(s, equilibrium_at(f.scene, f.region, G, SupportMethod::Interior, *f.witness_cache))
        .first->second;
  };
  if (f.region.side_of(G) == CGAL::ON_UNBOUNDED_SIDE) {
    return stability_at(*f.context, f.region, G, f.criterion, witness());  // no force search there
  }
  EquilibriumVerdict stand_in;
  stand_in.equilibrium = true;
  StabilityVerdict v = stability_at(*f.context, f.region, G, f.criterion, stand_in);
  if (v.stability != Stability::Stable) {
    return v;
  }
  const EquilibriumVerdict& eq = witness();
  if (eq.friction_saturated) {
    return stability_at(*f.context, f.region, G, f.criterion, eq);
  }
  v.equilibrium = eq;  // what stability_at would have copied; nothing else depends on it when not saturated
  return v;
}
StabilityVerdict verdict(const Frame& f, const FT& s, const FT& tau) {
  if (!CGAL::is_zero(tau)) {
    return verdict_uncached(f, s, tau);
  }
  auto it = f.verdicts.find(s);
  if (it == f.verdicts.end()) {
    it = f.verdicts.emplace(s, verdict_uncached(f, s, tau)).first;
  }
  return it->second;
}

std::map<StabilityVerdict::SampleKey, Sample> samples(const StabilityVerdict& v) {
  std::map<StabilityVerdict::SampleKey, Sample> m;
  for (const Sample& s : v.second_order) {
    m[s.key] = s;
  }
  return m;
}

// --- the number type of the roots: FT on rational scenes, Root on scenes with irrational curvature ---

std::optional<FT> rat(const FT& x) { return x; }
std::optional<FT> rat(const Root& x) { return geom::rational_value(x); }

FT value_of(const Sample& s, FT*) { return s.value; }
Root value_of(const Sample& s, Root*) { return s.value_root ? *s.value_root : Root(s.value); }
std::array<FT, 3> form_of(const Sample& s, FT*) { return s.form; }
std::array<Root, 3> form_of(const Sample& s, Root*) {
  if (s.form_root) {
    return *s.form_root;
  }
  return {Root(s.form[0]), Root(s.form[1]), Root(s.form[2])};
}

template <class NT>
void sort_unique(std::vector<NT>& v) {
  std::sort(v.begin(), v.end(), [](const NT& a, const NT& b) { return a < b; });
  v.erase(std::unique(v.begin(), v.end(), [](const NT& a, const NT& b) { return a == b; }), v.end());
}

// a rational strictly inside (lo, hi) (absent = infinite); on rational bounds the points the rational path
// has always used (midpoint, lo + 1, hi − 1, 0)
FT inside(const std::optional<FT>& lo, const std::optional<FT>& hi) {
  if (lo && hi) return (*lo + *hi) / 2;
  if (lo) return *lo + 1;
  if (hi) return *hi - 1;
  return FT(0);
}
FT inside(const std::optional<Root>& lo, const std::optional<Root>& hi) {
  const std::optional<FT> l = lo ? rat(*lo) : std::nullopt, h = hi ? rat(*hi) : std::nullopt;
  if ((!lo || l) && (!hi || h)) {
    return inside(l, h);
  }
  if (lo && hi) return geom::rational_between(*lo, *hi);
  if (lo) return geom::rational_between(*lo, *lo + Root(1));
  return geom::rational_between(*hi - Root(1), *hi);
}

void set_value(std::optional<FT>& q, std::optional<Root>&, const FT& v) { q = v; }
void set_value(std::optional<FT>& q, std::optional<Root>& r, const Root& v) {
  r = v;
  if (std::optional<FT> x = rat(v)) {
    q = *x;
  }
}

void add_modes(const Frame& f, StabilityRegion& out, const StabilityVerdict& v) {
  for (MotionMode m : v.modes) {
    if (f.offset) {
      translate_back(m, *f.offset);  // a translated frame's poles and circles, back in W
    }
    bool dup = false;
    for (const MotionMode& k : out.modes) {
      dup = dup || k.key == m.key;
    }
    if (!dup) {
      out.modes.push_back(m);
    }
  }
}

// a candidate root τ on a line; `vanishing`: a second-order value of an admissible direction is zero there
// (a 1-D value, an edge value A or C of a sector form, or its determinant where B < 0), so the CG is not
// stable there — what an irrational root, where no rational CG lies to ask stability_at, relies on
template <class NT>
struct Cut {
  NT tau;
  bool vanishing;
};

// A second-order value of `key` is the minimum of an LP whose constraints do not involve the CG and whose
// objective is affine in it: concave along a line s(G) = s (in τ) and across lines (in s, on a translation
// mode, whose value does not depend on τ). Given its values v0, v1 at rationals x0 < x1, the secant g
// through them and an irrational root r of g, where no rational CG lies to ask stability_at: f − g is
// concave and zero at x0, x1; one more rational x2 with f(x2) = g(x2) chosen so that r lies in the hull of
// {x0, x1, x2} makes three zeros of a concave function, which force it to vanish on their hull: f(r) = 0.
// value_at(x) is the sample at x, when the key is there.
template <class ValueAt>
bool secant_vanishes(const FT& x0, const Root& v0, const FT& x1, const Root& v1, const Root& r, ValueAt value_at) {
  const Root lo = Root(CGAL::min(x0, x1)), hi = Root(CGAL::max(x0, x1));
  const FT x2 = r < lo ? geom::rational_between(r - Root(1), r)
                : hi < r ? geom::rational_between(r, r + Root(1))
                         : (x0 + x1) / FT(2);
  const std::optional<Root> v = value_at(x2);
  return v && *v == v0 + (v1 - v0) * ((x2 - x0) / (x1 - x0));
}

// the 1-D value of `key` in a verdict, if sampled there
std::optional<Root> value_in(const StabilityVerdict& v, const StabilityVerdict::SampleKey& key) {
  for (const Sample& smp : v.second_order) {
    if (smp.key == key) {
      return smp.dim == 1 ? std::optional<Root>(value_of(smp, static_cast<Root*>(nullptr))) : std::nullopt;
    }
  }
  return std::nullopt;
}

// roots in τ of the second-order values along the line s (affine in τ; determinants of 2-D forms may be
// quadratic: exact roots when the discriminant is a square in the field, else a note)
template <class NT>
std::vector<Cut<NT>> line_roots(const Frame& f, const FT& s, StabilityRegion& out) {
  constexpr bool algebraic = std::is_same_v<NT, Root>;
  const StabilityVerdict &v0 = verdict(f, s, 0), &v1 = verdict(f, s, 1), &v2 = verdict(f, s, 2);
  add_modes(f, out, v0);
  auto m0 = samples(v0), m1 = samples(v1), m2 = samples(v2);
  std::vector<Cut<NT>> roots;
  auto affine_root = [&](const NT& a0, const NT& a1, bool vanishing) {
    if (a0 != a1) {
      const NT r = a0 / (a0 - a1);
      // on an algebraic line, an irrational root of B (the off-diagonal of a copositive test on a, b ≥ 0)
      // is no boundary: B = 0 with A, C > 0 is copositive on both sides, and A ≤ 0 or C ≤ 0 is a root of
      // its own or not stable on both sides
      if (vanishing || !algebraic || rat(r)) {
        roots.push_back({r, vanishing});
      }
    }
  };
  NT* tag = nullptr;
  for (const auto& [key, a] : m0) {
    auto b = m1.find(key);
    if (b == m1.end()) {
      continue;
    }
    if (a.dim == 1) {
      const NT va = value_of(a, tag), vb = value_of(b->second, tag);
      if constexpr (algebraic) {
        // an irrational root is kept as a non-stable point without a CG to ask: confirm that the value
        // (an LP minimum, concave in τ) equals its secant there (secant_vanishes)
        const auto along_line = [&, k = key](const FT& t) { return value_in(verdict(f, s, t), k); };
        if (va != vb && !rat(va / (va - vb)) && !secant_vanishes(FT(0), va, FT(1), vb, va / (va - vb), along_line)) {
          out.complete = false;
          out.notes.push_back("on the line s = " + line_text(f, s) + " N m a second-order value " +
                              "has the irrational root tau = " + geom::to_exact_string(va / (va - vb)) +
                              " but is not affine around it; the line's pieces there may be wrong");
        }
      }
      affine_root(va, vb, true);
      continue;
    }
    const std::array<NT, 3> fa = form_of(a, tag), fb = form_of(b->second, tag);
    for (std::size_t k = 0; k < 3; ++k) {
      affine_root(fa[k], fb[k], k != 1);
    }
    auto c = m2.find(key);
    if (c == m2.end()) {
      continue;
    }
    const std::array<NT, 3> fc = form_of(c->second, tag);
    auto det = [](const std::array<NT, 3>& x) { return x[0] * x[2] - x[1] * x[1]; };
    NT d0 = det(fa), d1 = det(fb), d2 = det(fc);
    NT qa = (d2 - d1 * FT(2) + d0) / FT(2), qb = d1 - d0 - qa, qc = d0;
    // a determinant root r is a boundary only where B(r) < 0 (B ≥ 0 with A, C > 0 is copositive whatever
    // the determinant): then the form is semidefinite with a null direction in the sector, not stable
    auto det_root = [&](const NT& r) {
      if (!algebraic || rat(r)) {
        roots.push_back({r, true});
        return;
      }
      const NT B = fa[1] + r * (fb[1] - fa[1]);
      if (CGAL::is_negative(B)) {
        roots.push_back({r, true});
      }
    };
    if (detail::is_zero(qa)) {
      if (!detail::is_zero(qb)) {
        det_root(-qc / qb);
      }
      continue;
    }
    NT disc = qb * qb - qa * qc * FT(4);
    if (CGAL::is_negative(disc)) {
      continue;
    }
    std::optional<FT> dr = rat(disc);
    FT r;
    if (detail::is_zero(disc)) {
      det_root(-qb / (qa * FT(2)));
    } else if (dr && geom::exact_sqrt(*dr, r)) {
      det_root((-qb - NT(r)) / (qa * FT(2)));
      det_root((-qb + NT(r)) / (qa * FT(2)));
    } else {
      out.complete = false;
      out.notes.push_back("a second-order boundary on the line s = " + line_text(f, s) +
                          " is irrational (discriminant " + geom::to_exact_string(Root(disc)) +
                          "); the pieces there are not split at it");
    }
  }
  std::sort(roots.begin(), roots.end(), [](const Cut<NT>& a, const Cut<NT>& b) { return a.tau < b.tau; });
  std::vector<Cut<NT>> unique;
  for (const Cut<NT>& c : roots) {
    if (!unique.empty() && unique.back().tau == c.tau) {
      unique.back().vanishing = unique.back().vanishing || c.vanishing;
    } else {
      unique.push_back(c);
    }
  }
  return unique;
}

template <class NT>
StabilityPiece line_piece(const Frame& f, const FT& s, const std::optional<NT>& lo, bool lo_closed,
                          const std::optional<NT>& hi, bool hi_closed) {
  StabilityPiece p;
  p.s = s;
  p.up_W = f.up;
  if (f.region.is_vertical()) {
    p.x = s / -f.region.L_W.y();
  }
  const Point2 P = f.region.point_on_bound(s);
  auto end = [&](const NT& tau, std::optional<Point2>& q, std::optional<geom::RootPoint>& r) {
    if constexpr (std::is_same_v<NT, Root>) {
      r = geom::RootPoint{tau * f.up.x() + P.x(), tau * f.up.y() + P.y()};
    }
    if (std::optional<FT> t = rat(tau)) {
      q = at(f, s, *t);
    }
  };
  if (lo) {
    end(*lo, p.from_W, p.from_root);
    p.from_closed = lo_closed;
  }
  if (hi) {
    end(*hi, p.to_W, p.to_root);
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
template <class NT>
std::vector<StabilityPiece> analyse_line(const Frame& f, const FT& s, StabilityRegion& out) {
  const std::vector<Cut<NT>> cuts = line_roots<NT>(f, s, out);
  std::vector<NT> r;
  for (const Cut<NT>& c : cuts) {
    r.push_back(c.tau);
  }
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
  if constexpr (std::is_same_v<NT, Root>) {
    line.s_root = Root(s);
    line.roots_root = r;
  } else {
    line.roots = r;
  }
  auto stable_at = [&](const FT& tau) {
    const Stability v = verdict(f, s, tau).stability;
    line.elements.push_back(v);
    return v == Stability::Stable;
  };
  for (std::size_t i = 0; i <= k; ++i) {
    el.push_back({false, i,
                  stable_at(inside(i == 0 ? std::nullopt : std::optional<NT>(r[i - 1]),
                                   i == k ? std::nullopt : std::optional<NT>(r[i])))});
    if (i < k) {
      if (std::optional<FT> t = rat(r[i])) {
        el.push_back({true, i, stable_at(*t)});
      } else {
        // no rational CG lies there; not stable (cuts[i].vanishing: only such irrational roots are kept)
        POISE_ASSERT(cuts[i].vanishing);
        line.elements.push_back(std::nullopt);
        el.push_back({true, i, false});
      }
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
    std::optional<NT> lo, hi;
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
    pieces.push_back(line_piece<NT>(f, s, lo, lo_closed, hi, hi_closed));
    a = b + 1;
  }
  return pieces;
}

// A line s(G) = s* of irrational s* holds no rational CG of W. In the scene translated by −P, P =
// point_on_bound_root(s*) (the foot of the perpendicular from the origin, so τ keeps its meaning), it is the
// line s' = 0 through the new origin (s' = s − s*: the loads that travel with the CG do not change, L × P =
// s*), and its points τ·up are rational there: analyse_line runs on it unchanged. `on_bound`: the line is an
// end of the equilibrium strip (else strictly inside it), checked on the translated region. The map line and
// the pieces come back with s_root = s* and their ends (and the modes, add_modes) moved by +P.
std::vector<StabilityPiece> analyse_translated_line(const Frame& f, const Root& s, bool on_bound,
                                                    StabilityRegion& out) {
  const geom::RootPoint P = f.region.point_on_bound_root(s);
  const Scene t = translated_scene(f.scene, P);
  const EquilibriumRegion Rt = equilibrium_region(t);
  const Point2 O(0, 0);
  if (Rt.L_W != f.region.L_W || Rt.side_of(O) != (on_bound ? CGAL::ON_BOUNDARY : CGAL::ON_BOUNDED_SIDE)) {
    throw InternalError("stability region: the scene translated onto the line s = " + geom::to_exact_string(s) +
                        " N m does not have that line " + (on_bound ? "as a bound" : "inside") +
                        " of its equilibrium region");
  }
  const Frame g{t, Rt, f.up, f.criterion, {}, {}, s, P};
  std::vector<StabilityPiece> pieces = analyse_line<Root>(g, FT(0), out);
  VerdictMap::Line& line = out.verdicts.lines.back();
  line.s = FT(0);
  line.s_root = s;
  auto back = [&](std::optional<Point2>& q, std::optional<geom::RootPoint>& r) {
    if (!q && !r) return;
    const geom::RootPoint m = r ? *r : geom::RootPoint{Root(q->x()), Root(q->y())};
    r = geom::RootPoint{m.x + P.x, m.y + P.y};
    q.reset();  // an end on an irrational line is irrational
  };
  for (StabilityPiece& p : pieces) {
    p.s = FT(0);
    p.s_root = s;
    p.x.reset();
    if (f.region.is_vertical()) {
      p.x_root = s / -f.region.L_W.y();
    }
    back(p.from_W, p.from_root);
    back(p.to_W, p.to_root);
  }
  return pieces;
}

// roots in s of the second-order values of translation modes (affine in s inside a band); an irrational
// one comes with whether secant_vanishes confirmed it
template <class NT>
std::vector<std::pair<NT, bool>> band_roots(const Frame& f, const FT& s0, const FT& s1) {
  auto m0 = samples(verdict(f, s0, 0)), m1 = samples(verdict(f, s1, 0));
  std::vector<std::pair<NT, bool>> roots;
  NT* tag = nullptr;
  for (const auto& [key, a] : m0) {
    auto b = m1.find(key);
    if (b == m1.end() || a.dim != 1) {
      continue;
    }
    const NT va = value_of(a, tag), vb = value_of(b->second, tag);
    if (va != vb) {
      // value(s) = a + (b − a)(s − s0)/(s1 − s0)
      const NT r = NT(s0) - va * (s1 - s0) / (vb - va);
      bool ok = true;
      if constexpr (std::is_same_v<NT, Root>) {
        const auto across = [&, k = key](const FT& x) { return value_in(verdict(f, x, 0), k); };
        ok = rat(r) || secant_vanishes(s0, va, s1, vb, r, across);
      }
      roots.emplace_back(r, ok);
    }
  }
  return roots;
}

// the bounds of the equilibrium region in NT (irrational ones only on a scene with irrational contact points,
// analysed in Root)
template <class NT>
std::optional<NT> region_bound(const EquilibriumRegion& r, bool upper) {
  if constexpr (std::is_same_v<NT, Root>) {
    return upper ? r.hi() : r.lo();
  } else {
    POISE_ASSERT(!r.s_lo_root && !r.s_hi_root);
    return upper ? r.s_hi : r.s_lo;
  }
}

template <class NT>
bool inside_open(const EquilibriumRegion& r, const NT& s) {
  const std::optional<NT> lo = region_bound<NT>(r, false), hi = region_bound<NT>(r, true);
  return (!lo || *lo < s) && (!hi || s < *hi);
}

// the bands, lines and pieces of a strip, half-plane or plane region (R.kind not Line)
template <class NT>
void analyse_bands(const Frame& f, const Scene& scene, StabilityRegion& out) {
  const EquilibriumRegion& R = out.equilibrium;
  constexpr bool algebraic = std::is_same_v<NT, Root>;
  const bool dynamic = f.criterion == Criterion::Dynamic;
  const std::optional<NT> R_lo = region_bound<NT>(R, false);
  const std::optional<NT> R_hi = region_bound<NT>(R, true);

  // band boundaries: region bounds, first-order roots (rational, or algebraic on irrational contact
  // points), translation-mode second-order roots
  std::vector<NT> cuts;
  std::vector<NT> unconfirmed;  // irrational cuts whose line could not be shown to vanish
  std::vector<NT> vanishing;    // irrational cuts along which a second-order value vanishes (not stable)
  if constexpr (algebraic) {
    for (const Root& s : first_order_breakpoints_root(scene)) {
      if (inside_open(R, s)) {
        cuts.push_back(s);
      }
    }
  } else {
    for (const FT& s : first_order_breakpoints(scene)) {
      if (inside_open(R, s)) {
        cuts.push_back(NT(s));
      }
    }
  }
  sort_unique(cuts);
  auto bound_lo = [&](std::size_t i, const std::vector<NT>& c) { return i == 0 ? R_lo : std::optional<NT>(c[i - 1]); };
  auto bound_hi = [&](std::size_t i, const std::vector<NT>& c) {
    return i == c.size() ? R_hi : std::optional<NT>(c[i]);
  };
  auto band_mid = [&](std::size_t i, const std::vector<NT>& c, FT& lo_ref, FT& hi_ref) {
    // band i lies between c[i−1] (or s_lo / −∞) and c[i] (or s_hi / +∞); returns two interior test values
    const std::optional<NT> lo = bound_lo(i, c), hi = bound_hi(i, c);
    const std::optional<FT> l = lo ? rat(*lo) : std::nullopt, h = hi ? rat(*hi) : std::nullopt;
    if ((lo && !l) || (hi && !h)) {
      // an algebraic bound: three rationals in order strictly inside (rational_between)
      const FT m = inside(lo, hi);
      lo_ref = inside(lo, std::optional<NT>(NT(m)));
      hi_ref = inside(std::optional<NT>(NT(m)), hi);
    } else if (l && h) {
      lo_ref = *l + (*h - *l) / FT(3);
      hi_ref = *l + FT(2) * (*h - *l) / FT(3);
    } else if (l) {
      lo_ref = *l + 1;
      hi_ref = *l + 2;
    } else if (h) {
      lo_ref = *h - 2;
      hi_ref = *h - 1;
    } else {
      lo_ref = 0;
      hi_ref = 1;
    }
  };
  for (int round = 0; round < 3; ++round) {
    std::vector<NT> extra;
    for (std::size_t i = 0; i <= cuts.size(); ++i) {
      FT a, b;
      band_mid(i, cuts, a, b);
      for (const auto& [s, confirmed] : band_roots<NT>(f, a, b)) {
        const std::optional<NT> lo = bound_lo(i, cuts), hi = bound_hi(i, cuts);
        if ((!lo || *lo < s) && (!hi || s < *hi)) {
          extra.push_back(s);
          (confirmed ? vanishing : unconfirmed).push_back(s);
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
  auto line_item = [&](const NT& s, bool on_bound) {
    auto item = [](std::vector<StabilityPiece> pieces) {
      Item it{false, std::move(pieces)};
      it.full = it.pieces.size() == 1 && it.pieces[0].kind == StabilityPiece::Kind::Line;
      return it;
    };
    if (std::optional<FT> sr = rat(s)) {
      return item(analyse_line<NT>(f, *sr, out));
    }
    // an irrational line: no rational CG. Not stable where a second-order value vanishes along it
    // (secant_vanishes: no piece, the map leaves it unknown); every other one is decided in the translated
    // scene (exact for every scene, forces at fixed points included)
    VerdictMap::Line line;
    if constexpr (algebraic) {
      line.s_root = s;
      const bool confirmed = std::find(vanishing.begin(), vanishing.end(), s) != vanishing.end();
      if (!confirmed) {
        return item(analyse_translated_line(f, s, on_bound, out));
      }
      if (std::find(unconfirmed.begin(), unconfirmed.end(), s) != unconfirmed.end()) {
        out.complete = false;
        out.notes.push_back("the band boundary s = " + geom::to_exact_string(s) +
                            " N m is irrational and the second-order value there could not be shown to vanish "
                            "along it; the line is left out");
      }
    }
    line.elements.push_back(std::nullopt);
    out.verdicts.lines.push_back(std::move(line));
    return Item{false, {}};
  };
  if (R_lo) {
    out.verdicts.bands.push_back(Stability::None);
    items.push_back(line_item(*R_lo, true));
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
      if (const std::optional<NT> lo = bound_lo(i, cuts)) set_value(p.s_lo, p.s_lo_root, *lo);
      if (const std::optional<NT> hi = bound_hi(i, cuts)) set_value(p.s_hi, p.s_hi_root, *hi);
      p.up_W = f.up;
      it.pieces.push_back(p);
      it.full = true;
    }
    items.push_back(it);
    if (i < cuts.size()) {
      items.push_back(line_item(cuts[i], false));
    }
  }
  if (R_hi) {
    items.push_back(line_item(*R_hi, true));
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
        p.s_hi_root = items[i + 2].pieces[0].s_hi_root;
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
      if (p.s_lo_root) p.x_lo_root = *p.s_lo_root / w;
      if (p.s_hi_root) p.x_hi_root = *p.s_hi_root / w;
    }
  }
  out.pieces = merged;
}


// band bounds and line-piece ends along up_W: the rational fields on a rational region (its fast path),
// every bound exactly (rational or algebraic) on an algebraic one
const std::optional<FT>& lower(const StabilityPiece& p, FT*) { return p.s_lo; }
const std::optional<FT>& upper(const StabilityPiece& p, FT*) { return p.s_hi; }
std::optional<Root> lower(const StabilityPiece& p, Root*) { return band_lo(p); }
std::optional<Root> upper(const StabilityPiece& p, Root*) { return band_hi(p); }
std::optional<FT> along(const std::optional<Point2>& q, const StabilityPiece& p, FT*) {
  return q ? std::optional<FT>((*q - CGAL::ORIGIN) * p.up_W) : std::nullopt;
}
std::optional<Root> along(const std::optional<geom::RootPoint>& q, const StabilityPiece& p, Root*) {
  return q ? std::optional<Root>(q->x * p.up_W.x() + q->y * p.up_W.y()) : std::nullopt;
}

// contains() on the pieces, s = s(G)
template <class NT>
bool contains_in(const StabilityRegion& region, const FT& s, const Point2& p_WG) {
  NT* tag = nullptr;
  for (const StabilityPiece& p : region.pieces) {
    if (p.kind == StabilityPiece::Kind::Band) {
      const auto& lo = lower(p, tag);
      const auto& hi = upper(p, tag);
      if ((!lo || *lo < s) && (!hi || s < *hi)) {
        return true;
      }
      continue;
    }
    if constexpr (std::is_same_v<NT, Root>) {
      if (Root(s) != piece_s(p)) {
        continue;  // a rational CG is never on an irrational line
      }
    } else if (s != p.s) {
      continue;
    }
    const FT t = (p_WG - CGAL::ORIGIN) * p.up_W;
    std::optional<NT> t0, t1;
    if constexpr (std::is_same_v<NT, Root>) {
      t0 = along(piece_from(p), p, tag);
      t1 = along(piece_to(p), p, tag);
    } else {
      t0 = along(p.from_W, p, tag);
      t1 = along(p.to_W, p, tag);
    }
    if ((!t0 || (p.from_closed ? *t0 <= t : *t0 < t)) && (!t1 || (p.to_closed ? t <= *t1 : t < *t1))) {
      return true;
    }
  }
  return false;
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
  const bool lo = p.s_lo || p.s_lo_root, hi = p.s_hi || p.s_hi_root;
  if (lo && hi) {
    return "strip interior";
  }
  if (lo || hi) {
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
  const bool algebraic = scene_field(scene) != nullptr || scene.has_root_points();
  const bool dynamic = criterion == Criterion::Dynamic;
  const Frame f{scene, R, -R.L_W, criterion};
  // the dynamic verdicts are exact at every CG asked, but the map between them is sampled: not resolved
  out.verdicts.resolved = !dynamic;
  out.verdicts.algebraic = algebraic;
  if (dynamic) {
    out.complete = false;
    out.notes.push_back("dynamic criterion: whether a motion can start from rest is decided exactly at each "
                        "sampled CG, but its boundaries inside a band or along a line are algebraic curves, not "
                        "pieces: bands and lines are sampled at more CGs and any variation found is reported; the "
                        "certified region is the box quadtree of dynamic_region (poise region --criterion dynamic)");
  }
  if (R.kind == EquilibriumRegion::Kind::Line) {
    out.verdicts.bands = {Stability::None, Stability::None};
    if (!R.s_lo) {
      // an irrational line (irrational contact or force points): decided in the translated scene
      out.pieces = analyse_translated_line(f, *R.s_lo_root, true, out);
      return out;
    }
    out.pieces = algebraic ? analyse_line<Root>(f, *R.s_lo, out) : analyse_line<FT>(f, *R.s_lo, out);
    return out;
  }
  if (algebraic) {
    analyse_bands<Root>(f, scene, out);
  } else {
    analyse_bands<FT>(f, scene, out);
  }
  return out;
}


std::optional<geom::Root> band_lo(const StabilityPiece& p) {
  return p.s_lo_root ? p.s_lo_root : (p.s_lo ? std::optional<Root>(Root(*p.s_lo)) : std::nullopt);
}
std::optional<geom::Root> band_hi(const StabilityPiece& p) {
  return p.s_hi_root ? p.s_hi_root : (p.s_hi ? std::optional<Root>(Root(*p.s_hi)) : std::nullopt);
}
std::optional<geom::RootPoint> piece_from(const StabilityPiece& p) {
  if (p.from_root) return p.from_root;
  if (p.from_W) return geom::RootPoint{Root(p.from_W->x()), Root(p.from_W->y())};
  return std::nullopt;
}
geom::Root piece_s(const StabilityPiece& p) { return p.s_root ? *p.s_root : Root(p.s); }
std::optional<geom::Root> piece_x(const StabilityPiece& p) {
  return p.x_root ? p.x_root : (p.x ? std::optional<Root>(Root(*p.x)) : std::nullopt);
}
std::optional<geom::RootPoint> piece_to(const StabilityPiece& p) {
  if (p.to_root) return p.to_root;
  if (p.to_W) return geom::RootPoint{Root(p.to_W->x()), Root(p.to_W->y())};
  return std::nullopt;
}


bool contains(const StabilityRegion& region, const Point2& p_WG) {
  const EquilibriumRegion& R = region.equilibrium;
  if (R.kind == EquilibriumRegion::Kind::Empty || detail::is_zero(R.L_W.squared_length())) {
    return false;
  }
  const FT s = R.s_of(p_WG);
  return region.verdicts.algebraic ? contains_in<Root>(region, s, p_WG) : contains_in<FT>(region, s, p_WG);
}


std::optional<Stability> map_verdict(const StabilityRegion& region, const Point2& p_WG) {
  const EquilibriumRegion& R = region.equilibrium;
  if (R.kind == EquilibriumRegion::Kind::Empty) {
    return Stability::None;
  }
  const VerdictMap& m = region.verdicts;
  if (!m.resolved || detail::is_zero(R.L_W.squared_length())) {
    return std::nullopt;
  }
  const FT s = R.s_of(p_WG);
  const Vector2 up = -R.L_W;
  for (std::size_t i = 0; i < m.lines.size(); ++i) {
    const VerdictMap::Line& l = m.lines[i];
    const int c = m.algebraic ? CGAL::compare(Root(s), *l.s_root) : CGAL::compare(s, l.s);
    if (c > 0) {
      continue;
    }
    if (c < 0) {
      return m.bands[i];
    }
    // on the line: τ of G = point_on_bound(s) + τ up (point_on_bound ⊥ up)
    const FT tau = ((p_WG - CGAL::ORIGIN) * up) / up.squared_length();
    const std::size_t k = m.algebraic ? l.roots_root.size() : l.roots.size();
    for (std::size_t j = 0; j < k; ++j) {
      const int d = m.algebraic ? CGAL::compare(Root(tau), l.roots_root[j]) : CGAL::compare(tau, l.roots[j]);
      if (d < 0) return l.elements[2 * j];
      if (d == 0) return l.elements[2 * j + 1];
    }
    return l.elements[2 * k];
  }
  return m.bands[m.lines.size()];
}

}  // namespace poise::stability
