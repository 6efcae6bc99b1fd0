#include "poise/viz/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <sstream>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"
#include "poise/geom/exact_input.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"
#include "poise/stability/stability_region.hpp"
#include "poise/viz/axes.hpp"
#include "poise/viz/page.hpp"
#include "poise/viz/view.hpp"

namespace poise::viz {

namespace {

// the signed radius ρ along the unit normal, for drawing (the centre form gives σ = ρ/|n|)
double signed_radius_double(const stability::Contact& c, const stability::Curve& cv) {
  if (cv.sigma) {
    return geom::to_double(*cv.sigma) * std::sqrt(geom::to_double(c.n_W.squared_length()));
  }
  if (cv.sigma_root) {
    return geom::to_double(*cv.sigma_root) * std::sqrt(geom::to_double(c.n_W.squared_length()));
  }
  return geom::to_double(cv.rho);
}

using geom::to_double;

struct P {
  double x = 0, y = 0;
};
P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }
P operator-(P a, P b) { return {a.x - b.x, a.y - b.y}; }
P operator*(double s, P a) { return {s * a.x, s * a.y}; }
double norm(P a) { return std::hypot(a.x, a.y); }
P unit(P a) {
  double n = norm(a);
  return n > 0 ? P{a.x / n, a.y / n} : P{0, 0};
}
P dbl(const geom::Point2& p) { return {to_double(p.x()), to_double(p.y())}; }
P dbl(const geom::Vector2& v) { return {to_double(v.x()), to_double(v.y())}; }
// an exact point with coordinates in a field of square roots, as doubles for drawing only
P dbl(const geom::RootPoint& p) { return {geom::to_double(p.x), geom::to_double(p.y)}; }
Pt pt(P p) { return {p.x, p.y}; }

// one colour per layer (also what the SVG structure tests look for)
const Rgb kStrip{0.55, 0.75, 0.95};
const Rgb kStripEdge{0.15, 0.40, 0.75};
const Rgb kStability{0.10, 0.65, 0.25};
const Rgb kGround{0.80, 0.78, 0.74};
const Rgb kGroundEdge{0.35, 0.33, 0.30};
const Rgb kFoot{0.20, 0.20, 0.25};
const Rgb kCone{0.95, 0.60, 0.20};
const Rgb kNormal{0.60, 0.20, 0.60};
const Rgb kApplied{0.85, 0.10, 0.45};
const Rgb kContact{0.05, 0.05, 0.05};
const Rgb kMode{0.45, 0.30, 0.10};
const Rgb kText{0.10, 0.10, 0.10};
const Rgb kGrid{0.88, 0.88, 0.88};
const Rgb kUndecided{0.60, 0.30, 0.80};  // the dynamic criterion's undecided band: apart from strip and region

Rgb class_colour(stability::Stability c) {
  switch (c) {
    case stability::Stability::Stable: return {0.15, 0.70, 0.30};
    case stability::Stability::Critical: return {0.95, 0.75, 0.10};
    case stability::Stability::Unstable: return {0.90, 0.25, 0.20};
    case stability::Stability::None: return {0.70, 0.70, 0.70};
  }
  return {0.5, 0.5, 0.5};
}

// one motion mode, in doubles
struct ModeD {
  std::string name;
  stability::ModeKey key;
  std::optional<P> pole, infl_pole, jg, centre;
  double radius = 0;
};

// everything the figure needs, converted once
struct Data {
  std::vector<P> contact_p, contact_n;
  std::vector<std::array<P, 2>> cone;  // e+, e− (unit), frictional contacts only
  std::vector<bool> frictional;
  std::vector<std::string> ids;
  stability::EquilibriumRegion region;
  P L;  // load direction (vertical for gravity alone)
  std::optional<double> s_lo, s_hi;
  std::optional<P> cg;
  stability::Stability cg_class = stability::Stability::None;
  std::string cg_reason;
  std::vector<ModeD> modes;
  std::string region_text;
  // the stability region: bands (open, between two load lines) and pieces of load lines
  struct PieceD {
    bool band = false;
    std::optional<double> s_lo, s_hi;  // band
    double s = 0;                      // line pieces
    std::optional<P> from, to;         // line pieces: ends along `up` (absent: unbounded)
    bool from_closed = false, to_closed = false;
    P up{0, 1};
  };
  bool have_region = false;
  std::vector<std::string> warnings;
  std::vector<PieceD> pieces;
  std::vector<std::string> stability_text;
  // dynamic criterion: certified stable boxes and the undecided band's boxes (x0, y0, x1, y1)
  bool have_boxes = false;
  std::vector<std::array<double, 4>> stable_boxes, undecided_boxes;
};

std::string fmt(double v, int prec = 4) {
  if (std::fabs(v) < 5e-13) {
    v = 0;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, v);
  return buf;
}

class Figure {
 public:
  Figure(const View& v, double width_px) : view_(v) {
    width_ = width_px;
    plot_w_ = width_ - kLeft - kRight;
    k_ = plot_w_ / (v.xmax - v.xmin);
    plot_h_ = k_ * (v.ymax - v.ymin);
    height_ = plot_h_ + kTop + kBottom;
  }
  static constexpr double kLeft = 70, kRight = 300, kTop = 46, kBottom = 56;

  double width() const { return width_; }
  double height() const { return height_; }
  double k() const { return k_; }
  const View& view() const { return view_; }
  P page(P w) const { return {kLeft + (w.x - view_.xmin) * k_, kTop + (view_.ymax - w.y) * k_}; }
  double plot_w() const { return plot_w_; }
  double plot_h() const { return plot_h_; }

 private:
  View view_;
  double width_, height_, plot_w_, plot_h_, k_;
};

// Sutherland–Hodgman: polygon ∩ {q : a·q ≥ c}
std::vector<P> clip_half(const std::vector<P>& poly, P a, double c) {
  std::vector<P> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    P p = poly[i], q = poly[(i + 1) % poly.size()];
    double fp = a.x * p.x + a.y * p.y - c, fq = a.x * q.x + a.y * q.y - c;
    if (fp >= 0) {
      out.push_back(p);
    }
    if ((fp >= 0) != (fq >= 0)) {
      double t = fp / (fp - fq);
      out.push_back(p + t * (q - p));
    }
  }
  return out;
}

// world-coordinate drawing on the page, and the report's layer counts
class Painter {
 public:
  Painter(Page& page, const Figure& fig, PlotReport& rep) : pg_(page), f_(fig), rep_(rep) {}

  void layer(const std::string& name) {
    rep_.layers.push_back({name, 0});
  }
  void bump(std::size_t n = 1) { rep_.layers.back().elements += n; }

  void move(P w) { pg_.move_to(pt(f_.page(w))); }
  void line(P w) { pg_.line_to(pt(f_.page(w))); }
  void clip_plot() { pg_.push_clip({Figure::kLeft, Figure::kTop, f_.plot_w(), f_.plot_h()}); }
  void unclip() { pg_.pop(); }
  void stroke(const Rgb& c, double w, double alpha = 1, bool dashed = false) {
    pg_.stroke({c, w, alpha, dashed ? viz::dashed() : std::vector<double>{}});
  }
  void fill(const Rgb& c, double alpha = 1) { pg_.fill(c, alpha); }
  void polygon(const std::vector<P>& pts) {
    if (pts.empty()) {
      return;
    }
    move(pts[0]);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      line(pts[i]);
    }
    pg_.close_path();
  }
  void circle_world(P c, double r_world) { pg_.circle(pt(f_.page(c)), r_world * f_.k()); }
  // world CCW arc from angle a0 to a1 (a1 > a0) about c
  void arc_world(P c, double r_world, double a0, double a1) {
    pg_.new_sub_path();
    pg_.arc_negative(pt(f_.page(c)), r_world * f_.k(), -a0, -a1);
  }
  void dot(P w, double r_px) { pg_.circle(pt(f_.page(w)), r_px); }
  // arrow from world point a along unit direction u, page length len
  void arrow(P a, P u, double len, const Rgb& c, double w) {
    P pa = f_.page(a);
    P du{u.x, -u.y};
    P pb = pa + len * du;
    pg_.move_to(pt(pa));
    pg_.line_to(pt(pb));
    stroke(c, w);
    P side{-du.y, du.x};
    P h1 = pb - 9.0 * du + 4.0 * side, h2 = pb - 9.0 * du - 4.0 * side;
    pg_.polyline({pt(pb), pt(h1), pt(h2)}, true);
    fill(c);
  }
  void text_page(P p, const std::string& s, double size, const Rgb& c, double align_x = 0, double align_y = 0,
                 bool bold = false) {
    pg_.text(pt(p), s, Font{size, bold}, c, align_x, align_y);
  }
  // label near a world point with a white halo, offset in page px
  void label(P w, const std::string& s, P off, const Rgb& c, double size = 12) {
    pg_.text_halo(pt(f_.page(w) + off), s, Font{size}, c);
  }
  Page& page() { return pg_; }
  const Figure& fig() const { return f_; }

 private:
  Page& pg_;
  const Figure& f_;
  PlotReport& rep_;
};

// the world rectangle as a polygon (slightly larger than the view so clipped fills reach the frame)
std::vector<P> view_poly(const View& v) {
  double mx = 0.01 * (v.xmax - v.xmin), my = 0.01 * (v.ymax - v.ymin);
  return {{v.xmin - mx, v.ymin - my}, {v.xmax + mx, v.ymin - my}, {v.xmax + mx, v.ymax + my}, {v.xmin - mx, v.ymax + my}};
}

ModeD mode_d(const stability::MotionMode& m) {
  ModeD md;
  md.name = m.name;
  md.key = m.key;
  // on a scene with irrational curvature terms the exact data is in the *_root fields
  if (m.pole_W) {
    md.pole = dbl(*m.pole_W);
  } else if (m.pole_root) {
    md.pole = dbl(*m.pole_root);
  }
  if (m.inflection_pole_W) {
    md.infl_pole = dbl(*m.inflection_pole_W);
  } else if (m.inflection_pole_root) {
    md.infl_pole = dbl(*m.inflection_pole_root);
  }
  if (m.J_g_W) {
    md.jg = dbl(*m.J_g_W);
  } else if (m.J_g_root) {
    md.jg = dbl(*m.J_g_root);
  }
  if (m.inflection_centre_root && m.inflection_radius_squared_root) {
    md.centre = dbl(*m.inflection_centre_root);
    md.radius = std::sqrt(geom::to_double(*m.inflection_radius_squared_root));
  } else if (m.inflection_circle_W) {
    md.centre = dbl(m.inflection_circle_W->center());
    md.radius = std::sqrt(to_double(m.inflection_circle_W->squared_radius()));
  }
  return md;
}

Data prepare(const stability::Scene& scene, const PlotResults& results, const PlotOptions& o) {
  Data d;
  for (const auto& c : scene.contacts) {
    P n = unit(dbl(c.n_W));
    d.contact_p.push_back(dbl(c.p_WC));
    d.contact_n.push_back(n);
    d.ids.push_back(c.id);
    bool fr = !c.is_frictionless();
    d.frictional.push_back(fr);
    P t{n.y, -n.x};
    double mu = to_double(c.mu);
    d.cone.push_back({unit(n + mu * t), unit(n - mu * t)});
  }
  d.region = results.equilibrium;
  d.L = dbl(d.region.L_W);
  // the strip is drawn from doubles of the bounds, rational or algebraic (irrational contact points)
  if (const auto lo = d.region.lo()) {
    d.s_lo = geom::to_double(*lo);
  }
  if (const auto hi = d.region.hi()) {
    d.s_hi = geom::to_double(*hi);
  }
  using K = stability::EquilibriumRegion::Kind;
  std::ostringstream rt;
  rt << "equilibrium: " << stability::to_string(d.region.kind);
  if (d.region.is_vertical() && d.region.kind != K::Empty && d.region.kind != K::Plane) {
    auto xl = d.region.x_lo_root(), xh = d.region.x_hi_root();
    if (d.region.kind == K::Line && xl) {
      rt << " x = " << fmt(geom::to_double(*xl), 6);
    } else {
      rt << " x in [" << (xl ? fmt(geom::to_double(*xl), 6) : "-inf") << ", "
         << (xh ? fmt(geom::to_double(*xh), 6) : "+inf") << "]";
    }
  }
  d.region_text = rt.str();
  if (o.p_WG) {
    d.cg = dbl(*o.p_WG);
  }
  if (results.stability) {
    const stability::StabilityRegion& sr = *results.stability;
    d.have_region = true;
    for (const auto& pc : sr.pieces) {
      Data::PieceD q;
      q.band = pc.kind == stability::StabilityPiece::Kind::Band;
      // exact bounds and ends (rational or algebraic) as doubles for drawing
      if (const auto lo = stability::band_lo(pc)) {
        q.s_lo = geom::to_double(*lo);
      }
      if (const auto hi = stability::band_hi(pc)) {
        q.s_hi = geom::to_double(*hi);
      }
      q.s = geom::to_double(stability::piece_s(pc));  // an irrational line's s too (s_root)
      if (const auto from = stability::piece_from(pc)) {
        q.from = dbl(*from);
      }
      if (const auto to = stability::piece_to(pc)) {
        q.to = dbl(*to);
      }
      q.from_closed = pc.from_closed;
      q.to_closed = pc.to_closed;
      q.up = unit(dbl(pc.up_W));
      d.pieces.push_back(q);
      // in words, decimals for people
      std::string t = "stable: " + stability::describe_kind(pc);
      if (q.band && (pc.x_lo || pc.x_lo_root) && (pc.x_hi || pc.x_hi_root)) {
        auto x = [](const std::optional<geom::FT>& v, const std::optional<geom::Root>& r) {
          return v ? to_double(*v) : geom::to_double(*r);
        };
        t += " x in (" + fmt(x(pc.x_lo, pc.x_lo_root)) + ", " + fmt(x(pc.x_hi, pc.x_hi_root)) + ")";
      } else if (!q.band && stability::piece_x(pc)) {
        t += " x = " + fmt(geom::to_double(*stability::piece_x(pc)));
        if (q.to && !q.from) {
          t += std::string(", y ") + (q.to_closed ? "<= " : "< ") + fmt(q.to->y);
        } else if (q.from && !q.to) {
          t += std::string(", y ") + (q.from_closed ? ">= " : "> ") + fmt(q.from->y);
        } else if (q.from && q.to) {
          t += ", y in [" + fmt(q.from->y) + ", " + fmt(q.to->y) + "]";
        }
      }
      d.stability_text.push_back(t);
    }
    if (sr.pieces.empty()) {
      d.stability_text.push_back("stable: none");
    }
    for (const auto& m : sr.modes) {
      d.modes.push_back(mode_d(m));
    }
    if (results.dynamic) {
      // the certified boxes replace the sampled bands
      const stability::DynamicRegion& dr = *results.dynamic;
      d.have_boxes = true;
      auto box = [](const stability::CgRect& b) {
        return std::array<double, 4>{to_double(b.x_lo), to_double(b.y_lo), to_double(b.x_hi), to_double(b.y_hi)};
      };
      for (const auto& b : dr.stable) d.stable_boxes.push_back(box(b.box));
      for (const auto& b : dr.undecided) d.undecided_boxes.push_back(box(b));
      d.stability_text.push_back("dynamic: " + std::to_string(dr.stable.size()) + " certified stable boxes, undecided band of boxes <= " +
                                 fmt(to_double(dr.band_width)) + " m");
    } else if (!sr.complete) {
      d.stability_text.push_back("(stability region incomplete)");
    }
  } else {
    // the equilibrium picture is still worth drawing; say why the stability layers are missing
    d.stability_text.push_back("stability not computed (see warning)");
    d.warnings.push_back("stability region not computed: " + results.stability_missing);
  }
  if (o.p_WG) {
    POISE_CHECK_ARG(results.cg.has_value(), "plot_scene: a CG to mark needs its verdict in PlotResults::cg");
    const stability::StabilityVerdict& v = *results.cg;
    d.cg_class = v.stability;
    d.cg_reason = v.reason;
    // the mode that decided the verdict, when it has an inflection circle the region did not already show
    if (v.deciding_mode && *v.deciding_mode < v.modes.size()) {
      ModeD md = mode_d(v.modes[*v.deciding_mode]);
      bool seen = false;
      for (const auto& m : d.modes) {
        seen = seen || m.key == md.key;
      }
      if (!seen && (md.centre || md.jg)) {
        d.modes.push_back(md);
      }
    }
  }
  return d;
}

// what the automatic window must show (contacts, CG, feet, applied points) and would like to (strip bounds at
// the contacts' heights, ends of region pieces, poles, J_g, inflection circles)
ViewHints view_hints(const stability::Scene& scene, const io::StanceGeometry& g, const Data& d) {
  ViewHints h;
  auto vp = [](P p) { return ViewPoint{p.x, p.y}; };
  for (P p : d.contact_p) {
    h.required.push_back(vp(p));
  }
  if (d.cg) {
    h.required.push_back(vp(*d.cg));
  }
  for (const auto& f : g.feet) {
    h.required.push_back(vp(dbl(f.p_W)));
    if (f.kind == io::FootShape::Kind::Flat) {
      h.required.push_back(vp(dbl(f.heel_W)));
      h.required.push_back(vp(dbl(f.toe_W)));
    }
    for (const auto& q : f.outline_W) {
      h.required.push_back(ViewPoint{q[0], q[1]});
    }
  }
  for (const auto& a : scene.applied) {
    if (!a.at_cg) {
      h.required.push_back(vp(dbl(a.p_WP)));
    }
  }
  double ylo = h.required.empty() ? 0 : h.required[0].y, yhi = ylo;
  for (ViewPoint q : h.required) {
    ylo = std::min(ylo, q.y);
    yhi = std::max(yhi, q.y);
  }
  if (d.region.is_vertical()) {
    for (double y : {ylo, yhi}) {
      for (const auto& s : {d.s_lo, d.s_hi}) {
        if (s && std::fabs(d.L.y) > 0) {
          h.optional.push_back({*s / (-d.L.y), y});
        }
      }
    }
  }
  for (const auto& pc : d.pieces) {
    for (const auto& q : {pc.from, pc.to}) {
      if (q) {
        h.optional.push_back(vp(*q));
      }
    }
  }
  for (const auto& m : d.modes) {
    for (const auto& q : {m.pole, m.jg, m.infl_pole}) {
      if (q) {
        h.optional.push_back(vp(*q));
      }
    }
    if (m.centre) {
      h.circles.push_back({vp(*m.centre), m.radius});
    }
  }
  return h;
}

// a closed terrain outline (an ellipse): the ground is its inside (hill) or its outside (valley)
void draw_outline(Painter& pt, Page& pg, const View& v, const io::TerrainPiece& piece) {
  std::vector<P> pts;
  for (const auto& q : piece.points) {
    pts.push_back(dbl(q));
  }
  if (pts.size() < 3) {
    return;
  }
  if (piece.hill) {
    pt.polygon(pts);
    pt.fill(kGround);
  } else {
    pg.set_even_odd(true);
    P lo = pts[0], hi = pts[0];
    for (P q : pts) {
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    }
    lo = {std::min(v.xmin, lo.x) - 1, std::min(v.ymin, lo.y) - 1};
    hi = {std::max(v.xmax, hi.x) + 1, std::max(v.ymax, hi.y) + 1};
    pt.polygon({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}});
    pt.polygon(pts);
    pt.fill(kGround);
    pg.set_even_odd(false);
  }
  pt.polygon(pts);
  pt.stroke(kGroundEdge, 2);
  pt.bump();
}

// a curve sole as placed (the true curve, sampled): translucent fill, dark rim
void draw_sole(Painter& pt, const io::FootShape& ft) {
  std::vector<P> pts;
  for (const auto& q : ft.outline_W) {
    pts.push_back({q[0], q[1]});
  }
  if (pts.size() < 2) {
    return;
  }
  pt.polygon(pts);
  pt.fill(kFoot, 0.25);
  pt.polygon(pts);
  pt.stroke(kFoot, 2.5);
}

// what every layer group draws from
// The layer's members by their short names. Plain references, not a structured binding: C++17 lambdas may
// not capture structured bindings (clang rejects it; GCC accepts it as an extension).
#define POISE_LAYER_NAMES(L)                                                                               \
  [[maybe_unused]] Painter& pt = (L).pt;                                                                   \
  [[maybe_unused]] const stability::Scene& scene = (L).scene;                                              \
  [[maybe_unused]] const io::StanceGeometry& g = (L).g;                                                    \
  [[maybe_unused]] const PlotOptions& o = (L).o;                                                           \
  [[maybe_unused]] const Data& d = (L).d;                                                                  \
  [[maybe_unused]] PlotReport& rep = (L).rep;                                                              \
  [[maybe_unused]] const Figure& f = (L).f;                                                                \
  [[maybe_unused]] const View& v = (L).v;                                                                  \
  [[maybe_unused]] Page& pg = (L).pg;                                                                      \
  [[maybe_unused]] const double scale_w = (L).scale_w
struct Layers {
  Painter& pt;
  const stability::Scene& scene;
  const io::StanceGeometry& g;
  const PlotOptions& o;
  const Data& d;
  PlotReport& rep;
  const Figure& f;
  const View& v;  // the world window
  Page& pg;
  double scale_w;  // world width of the view [m]
};

using K = stability::EquilibriumRegion::Kind;

// the tick spacing of grid and axes
double grid_step(const View& v) { return nice_step(std::max(v.xmax - v.xmin, v.ymax - v.ymin), 8); }

// the normal a = (−L_y, L_x) of the load lines: L × q = a·q
P load_normal(const Data& d) { return {-d.L.y, d.L.x}; }

// the light grid at the tick spacing
void draw_grid(Layers& L) {
  POISE_LAYER_NAMES(L);
  // grid lines
  pt.layer("grid");
  const double step = grid_step(v);
  for (double x = std::ceil(v.xmin / step) * step; x <= v.xmax + 1e-12; x += step) {
    pt.move({x, v.ymin});
    pt.line({x, v.ymax});
    pt.bump();
  }
  for (double y = std::ceil(v.ymin / step) * step; y <= v.ymax + 1e-12; y += step) {
    pt.move({v.xmin, y});
    pt.line({v.xmax, y});
    pt.bump();
  }
  pt.stroke(kGrid, 1);
}

// the CG map, the equilibrium strip and the hatched stability bands (clipped to the plot)
void draw_regions(Layers& L) {
  POISE_LAYER_NAMES(L);
  const P a = load_normal(d);
  pt.clip_plot();
  // sweep map
  if (o.sweep) {
    pt.layer("sweep");
    const SweepResult& s = *o.sweep;
    double x0 = to_double(s.x.a), x1 = to_double(s.x.b), y0 = to_double(s.y.a), y1 = to_double(s.y.b);
    double dx = s.x.n > 1 ? (x1 - x0) / double(s.x.n - 1) : (v.xmax - v.xmin);
    double dy = s.y.n > 1 ? (y1 - y0) / double(s.y.n - 1) : (v.ymax - v.ymin);
    for (stability::Stability c : {stability::Stability::None, stability::Stability::Unstable, stability::Stability::Critical, stability::Stability::Stable}) {
      bool any = false;
      // one rectangle per run of equal cells in a row (small SVGs for fine grids)
      for (std::size_t j = 0; j < s.y.n; ++j) {
        for (std::size_t i = 0; i < s.x.n; ++i) {
          if (s.at(i, j) != c) {
            continue;
          }
          std::size_t i1 = i;
          while (i1 + 1 < s.x.n && s.at(i1 + 1, j) == c) {
            ++i1;
          }
          double cx0 = s.x.n > 1 ? x0 + dx * double(i) : x0, cx1 = s.x.n > 1 ? x0 + dx * double(i1) : x0;
          double cy = s.y.n > 1 ? y0 + dy * double(j) : y0;
          P a = f.page({cx0 - dx / 2, cy + dy / 2}), b = f.page({cx1 + dx / 2, cy - dy / 2});
          // a hair of overlap so neighbouring cells leave no seams
          pg.rectangle({a.x - 0.25, a.y - 0.25, b.x - a.x + 0.5, b.y - a.y + 0.5});
          any = true;
          pt.bump(i1 - i + 1);
          i = i1;
        }
      }
      if (any) {
        pt.fill(class_colour(c), c == stability::Stability::None ? 0.35 : 0.6);
      }
    }
  }

  // equilibrium strip: {q : s_lo ≤ L × q ≤ s_hi}, L × q = L_x q_y − L_y q_x = a·q with a = (−L_y, L_x)
  pt.layer("strip");
  if (d.region.kind == K::Plane) {
    pt.polygon(view_poly(v));
    pt.fill(kStrip, o.sweep ? 0.25 : 0.45);
    pt.bump();
  } else if (d.region.kind == K::Line && d.s_lo) {
    // a thick line along L through the bound
    double na = norm(a);
    P foot = (*d.s_lo / (na * na)) * a;
    P u = unit(d.L);
    double far = 10 * (scale_w + (v.ymax - v.ymin)) + norm(foot);
    pt.move(foot - far * u);
    pt.line(foot + far * u);
    pt.stroke(kStripEdge, o.sweep ? 2.5 : 5, o.sweep ? 0.6 : 0.9);
    pt.bump();
  } else if (d.region.kind != K::Empty) {
    std::vector<P> poly = view_poly(v);
    if (d.s_lo) {
      poly = clip_half(poly, a, *d.s_lo);
    }
    if (d.s_hi) {
      poly = clip_half(poly, -1.0 * a, -*d.s_hi);
    }
    if (poly.size() >= 3) {
      pt.polygon(poly);
      pt.fill(kStrip, o.sweep ? 0.25 : 0.45);
      pt.bump();
      double na = norm(a);
      P u = unit(d.L);
      double far = 10 * (scale_w + (v.ymax - v.ymin));
      for (const auto& s : {d.s_lo, d.s_hi}) {
        if (s) {
          P foot = (*s / (na * na)) * a;
          pt.move(foot - (far + norm(foot)) * u);
          pt.line(foot + (far + norm(foot)) * u);
          pt.stroke(kStripEdge, 1.5, 0.9, true);
          pt.bump();
        }
      }
    }
  }

  // stability region, bands: hatched over the strip (the line pieces come later, on top); the dynamic
  // criterion's certified boxes instead, the undecided band in its own colour
  pt.layer("stability");
  if (d.have_boxes) {
    for (const auto* set : {&d.undecided_boxes, &d.stable_boxes}) {
      for (const auto& b : *set) {
        P p0 = f.page({b[0], b[3]}), p1 = f.page({b[2], b[1]});
        pg.rectangle({p0.x - 0.25, p0.y - 0.25, p1.x - p0.x + 0.5, p1.y - p0.y + 0.5});
        pt.bump();
      }
      if (!set->empty()) {
        pt.fill(set == &d.stable_boxes ? kStability : kUndecided, set == &d.stable_boxes ? 0.45 : 0.55);
      }
    }
  }
  for (const auto& q : d.pieces) {
    if (!q.band || d.have_boxes) {
      continue;
    }
    std::vector<P> poly = view_poly(v);
    if (q.s_lo) {
      poly = clip_half(poly, a, *q.s_lo);
    }
    if (q.s_hi) {
      poly = clip_half(poly, -1.0 * a, -*q.s_hi);
    }
    if (poly.size() < 3) {
      continue;
    }
    pt.polygon(poly);
    pt.fill(kStability, 0.16);
    pt.polygon(poly);
    pg.push_clip_path();
    for (double t = -f.height(); t < f.width() + f.height(); t += 14) {
      pg.move_to({t, 0});
      pg.line_to({t + f.height(), f.height()});
    }
    pt.stroke(kStability, 1.2, 0.55);
    pg.pop();
    pt.bump();
  }
}

// terrain, feet (or the curves at the contacts) and the body
void draw_stance(Layers& L) {
  POISE_LAYER_NAMES(L);
  // terrain (from the builder), else the local ground curve at each contact
  pt.layer("terrain");
  std::vector<P> vp = view_poly(v);
  double below = v.ymin - (v.ymax - v.ymin);
  for (const auto& piece : g.terrain) {
    if (piece.kind == io::TerrainPiece::Kind::Polyline) {
      std::vector<P> pts;
      for (const auto& q : piece.points) {
        pts.push_back(dbl(q));
      }
      if (pts.size() < 2) {
        continue;
      }
      std::vector<P> poly = pts;
      poly.push_back({pts.back().x, below});
      poly.push_back({pts.front().x, below});
      pt.polygon(poly);
      pt.fill(kGround);
      pt.move(pts[0]);
      for (std::size_t i = 1; i < pts.size(); ++i) {
        pt.line(pts[i]);
      }
      pt.stroke(kGroundEdge, 2);
      pt.bump();
    } else if (piece.kind == io::TerrainPiece::Kind::Outline) {
      draw_outline(pt, pg, v, piece);
    } else {
      P c = dbl(piece.centre);
      double r = to_double(piece.radius);
      if (piece.hill) {
        pt.circle_world(c, r);
        pt.fill(kGround);
      } else {
        pg.set_even_odd(true);
        P lo{std::min(v.xmin, c.x - r) - 1, std::min(v.ymin, c.y - r) - 1};
        P hi{std::max(v.xmax, c.x + r) + 1, std::max(v.ymax, c.y + r) + 1};
        pt.polygon({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}});
        pt.circle_world(c, r);
        pt.fill(kGround);
        pg.set_even_odd(false);
      }
      pt.circle_world(c, r);
      pt.stroke(kGroundEdge, 2);
      pt.bump();
    }
  }
  if (g.terrain.empty()) {
    const double half = 0.12 * scale_w;
    for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
      const auto& c = scene.contacts[i];
      P p = d.contact_p[i], n = d.contact_n[i], t{n.y, -n.x};
      if (c.ground.is_arc()) {
        double rho = signed_radius_double(c, c.ground);
        P centre = p + rho * n;
        double r = std::fabs(rho);
        double phi = std::atan2(p.y - centre.y, p.x - centre.x);
        double da = std::min(half / r, kPi);
        // a band on the ground side: inside the circle for a convex hill (rho < 0), outside for a valley
        double depth = std::min(0.05 * scale_w, 0.5 * r);
        double r_in = rho < 0 ? r - depth : r, r_out = rho < 0 ? r : r + depth;
        P p0 = centre + r_out * P{std::cos(phi - da), std::sin(phi - da)};
        pt.move(p0);
        P pc = f.page(centre);
        pg.arc_negative({pc.x, pc.y}, r_out * f.k(), -(phi - da), -(phi + da));
        pg.arc({pc.x, pc.y}, r_in * f.k(), -(phi + da), -(phi - da));
        pg.close_path();
        pt.fill(kGround, 0.8);
        pt.arc_world(centre, r, phi - da, phi + da);
        pt.stroke(kGroundEdge, 2);
      } else if (c.ground.is_line()) {
        double depth = 0.05 * scale_w;
        pt.polygon({p - half * t, p + half * t, p + half * t - depth * n, p - half * t - depth * n});
        pt.fill(kGround, 0.8);
        pt.move(p - half * t);
        pt.line(p + half * t);
        pt.stroke(kGroundEdge, 2);
      } else {  // a fixed corner (peg edge) under a body curve
        double s = 0.05 * scale_w;
        pt.polygon({p, p - s * n + s * t, p - s * n - s * t});
        pt.fill(kGround);
        pt.polygon({p, p - s * n + s * t, p - s * n - s * t});
        pt.stroke(kGroundEdge, 1.5);
      }
      pt.bump();
    }
  }

  // feet (builder), else the body's curve at each contact
  pt.layer("feet");
  const double foot_h = 0.025 * scale_w;
  auto corner_marker = [&](P p, P n) {
    double s = 0.035 * scale_w;
    P t{n.y, -n.x};
    pt.polygon({p, p + s * n + 0.6 * s * t, p + s * n - 0.6 * s * t});
    pt.fill(kFoot);
  };
  for (const auto& ft : g.feet) {
    P n = unit(dbl(ft.n_W));
    if (ft.kind == io::FootShape::Kind::Flat) {
      P h = dbl(ft.heel_W), t = dbl(ft.toe_W);
      pt.polygon({h, t, t + foot_h * n, h + foot_h * n});
      pt.fill(kFoot);
    } else if (ft.kind == io::FootShape::Kind::Sole) {
      draw_sole(pt, ft);
    } else if (ft.kind == io::FootShape::Kind::Arc) {
      // the sole circle: a translucent disc with a dark rim
      double r = to_double(ft.radius);
      P c = dbl(ft.p_W) + r * n;
      pt.circle_world(c, r);
      pt.fill(kFoot, 0.25);
      pt.circle_world(c, r);
      pt.stroke(kFoot, 2.5);
    } else {
      corner_marker(dbl(ft.p_W), n);
    }
    pt.bump();
  }
  if (g.feet.empty()) {
    const double half = 0.08 * scale_w;
    for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
      const auto& c = scene.contacts[i];
      P p = d.contact_p[i], n = d.contact_n[i], t{n.y, -n.x};
      if (c.body.is_corner()) {
        corner_marker(p, n);
      } else if (c.body.is_line()) {
        pt.polygon({p - half * t, p + half * t, p + half * t + foot_h * n, p - half * t + foot_h * n});
        pt.fill(kFoot);
      } else {
        // a thick stroke along the body's osculating circle near the contact
        double rho = signed_radius_double(c, c.body);
        P centre = p + rho * n;
        double r = std::fabs(rho);
        double phi = std::atan2(p.y - centre.y, p.x - centre.x);
        double da = std::min(2.0 * half / r, kPi);
        pt.arc_world(centre, r, phi - da, phi + da);
        pt.stroke(kFoot, 5);
      }
      pt.bump();
    }
  }

  // the body: legs from each foot to the CG, or a line joining the feet
  pt.layer("body");
  {
    std::vector<P> feet_pts;
    if (!g.feet.empty()) {
      for (const auto& ft : g.feet) {
        P n = unit(dbl(ft.n_W));
        P base = dbl(ft.p_W);
        if (ft.kind == io::FootShape::Kind::Sole && ft.centre_W) {
          base = dbl(*ft.centre_W);
        } else if (ft.kind == io::FootShape::Kind::Arc) {
          base = base + to_double(ft.radius) * n;
        } else if (ft.kind == io::FootShape::Kind::Flat) {
          base = base + foot_h * n;
        }
        feet_pts.push_back(base);
      }
    } else {
      for (std::size_t i = 0; i < d.contact_p.size(); ++i) {
        feet_pts.push_back(d.contact_p[i] + 0.035 * scale_w * d.contact_n[i]);
      }
    }
    if (d.cg) {
      for (P q : feet_pts) {
        pt.move(q);
        pt.line(*d.cg);
        pt.stroke(kFoot, 2.5, 0.55);
        pt.bump();
      }
    } else if (feet_pts.size() >= 2) {
      std::vector<P> s = feet_pts;
      std::sort(s.begin(), s.end(), [](P a1, P b1) { return a1.x < b1.x; });
      pt.move(s[0]);
      for (std::size_t i = 1; i < s.size(); ++i) {
        pt.line(s[i]);
      }
      pt.stroke(kFoot, 2, 0.55, true);
      pt.bump();
    }
  }
}

// the one-dimensional pieces of the stability region, on top of the stance
void draw_stability_lines(Layers& L) {
  POISE_LAYER_NAMES(L);
  const P a = load_normal(d);
  // stability region, line pieces: thick lines with end markers (filled: the end is stable, open: not)
  pt.layer("stability");
  {
    double na = norm(a);
    double far = 10 * (scale_w + (v.ymax - v.ymin));
    for (const auto& q : d.pieces) {
      if (q.band || na == 0) {
        continue;
      }
      P foot = (q.s / (na * na)) * a;
      P lo = q.from ? *q.from : foot - (far + norm(foot)) * q.up;
      P hi = q.to ? *q.to : foot + (far + norm(foot)) * q.up;
      pt.move(lo);
      pt.line(hi);
      pt.stroke(kStability, o.sweep ? 3 : 6, o.sweep ? 0.6 : 0.85);
      for (int end = 0; end < 2; ++end) {
        const std::optional<P>& e = end == 0 ? q.from : q.to;
        bool closed = end == 0 ? q.from_closed : q.to_closed;
        if (!e) {
          continue;
        }
        pt.dot(*e, 6);
        pt.fill(closed ? kStability : Rgb{1, 1, 1});
        pt.dot(*e, 6);
        pt.stroke(kStability, 2.5);
      }
      pt.bump();
    }
  }
}

// friction cones, normals, applied forces, contact points with ids
void draw_contacts(Layers& L) {
  POISE_LAYER_NAMES(L);
  // friction cones
  pt.layer("cones");
  for (std::size_t i = 0; i < d.contact_p.size(); ++i) {
    if (!d.frictional[i]) {
      continue;
    }
    P c = f.page(d.contact_p[i]);
    double len = 62;
    P e1{d.cone[i][0].x, -d.cone[i][0].y}, e2{d.cone[i][1].x, -d.cone[i][1].y};
    double a1 = std::atan2(e1.y, e1.x), a2 = std::atan2(e2.y, e2.x);
    pg.move_to({c.x, c.y});
    pg.arc({c.x, c.y}, len, a2, a1);  // e− → e+ is clockwise on the page
    pg.close_path();
    pt.fill(kCone, 0.35);
    pg.move_to({c.x + len * e1.x, c.y + len * e1.y});
    pg.line_to({c.x, c.y});
    pg.line_to({c.x + len * e2.x, c.y + len * e2.y});
    pt.stroke(kCone, 1.5);
    pt.bump();
  }
  // normals
  pt.layer("normals");
  for (std::size_t i = 0; i < d.contact_p.size(); ++i) {
    pt.arrow(d.contact_p[i], d.contact_n[i], 44, kNormal, 2);
    pt.bump();
  }
  // applied forces
  pt.layer("applied");
  for (const auto& ap : scene.applied) {
    std::optional<P> at;
    if (ap.at_cg) {
      at = d.cg;
    } else {
      at = dbl(ap.p_WP);
    }
    P fv = dbl(ap.f_W);
    if (!at || norm(fv) == 0) {
      continue;
    }
    pt.arrow(*at, unit(fv), 50, kApplied, 2.5);
    pt.dot(*at, 3);
    pt.fill(kApplied);
    double w = to_double(scene.weight());
    pt.label(*at, "F = " + fmt(norm(fv) / w, 3) + " W", {8, 16}, kApplied, 11);
    pt.bump();
  }
  // contacts with ids
  pt.layer("contacts");
  for (std::size_t i = 0; i < d.contact_p.size(); ++i) {
    pt.dot(d.contact_p[i], 4);
    pt.fill(kContact);
    P n = d.contact_n[i];
    P off{-n.x * 14 - 4, n.y * 14 + 12};
    pt.label(d.contact_p[i], d.ids[i], off, kContact, 12);
    pt.bump();
  }
}

// motion modes (pole, inflection circle, J_g) and the CG marker; ends the plot clip
void draw_modes_and_cg(Layers& L) {
  POISE_LAYER_NAMES(L);
  // motion modes: pole O, inflection circle, J_g
  pt.layer("modes");
  for (const auto& m : d.modes) {
    if (m.centre && m.radius > 0) {
      pt.circle_world(*m.centre, m.radius);
      pt.stroke(kMode, 1.5, 0.9, true);
      pt.bump();
    }
    if (m.pole) {
      P p = f.page(*m.pole);
      pg.new_sub_path();
      pg.arc({p.x, p.y}, 5, 0, 2 * kPi);
      pt.stroke(kMode, 2);
      pg.move_to({p.x - 7, p.y});
      pg.line_to({p.x + 7, p.y});
      pg.move_to({p.x, p.y - 7});
      pg.line_to({p.x, p.y + 7});
      pt.stroke(kMode, 1.2);
      bool same = m.jg && norm(*m.jg - *m.pole) < 1e-12 * (1 + norm(*m.pole));
      pt.label(*m.pole, same ? "O = J_g" : "O", {7, -7}, kMode);
      pt.bump();
    }
    if (m.jg) {
      P p = f.page(*m.jg);
      pg.move_to({p.x, p.y - 7});
      pg.line_to({p.x + 7, p.y});
      pg.line_to({p.x, p.y + 7});
      pg.line_to({p.x - 7, p.y});
      pg.close_path();
      pt.fill(kStability);
      if (!(m.pole && norm(*m.jg - *m.pole) < 1e-12 * (1 + norm(*m.pole)))) {
        pt.label(*m.jg, "J_g", {9, -6}, kStability);
      }
      pt.bump();
    }
  }
  // the CG: the quartered disc, coloured by its verdict
  pt.layer("cg");
  if (d.cg) {
    P p = f.page(*d.cg);
    Rgb c = class_colour(d.cg_class);
    pg.new_sub_path();
    pg.arc({p.x, p.y}, 9, 0, 2 * kPi);
    pt.fill({1, 1, 1});
    pg.move_to({p.x, p.y});
    pg.arc({p.x, p.y}, 9, 0, kPi / 2);
    pg.close_path();
    pg.move_to({p.x, p.y});
    pg.arc({p.x, p.y}, 9, kPi, 1.5 * kPi);
    pg.close_path();
    pt.fill(c);
    pg.new_sub_path();
    pg.arc({p.x, p.y}, 9, 0, 2 * kPi);
    pt.stroke(c, 2.5);
    pt.label(*d.cg, "G (" + to_string(d.cg_class) + ")", {12, -10}, {0.1, 0.1, 0.1}, 12);
    pt.bump();
    rep.cg_verdict = to_string(d.cg_class);
  }
  pt.unclip();
}

// the frame with ticks and axis labels
void draw_frame(Layers& L) {
  POISE_LAYER_NAMES(L);
  const double step = grid_step(v);
  // axes: frame, ticks, labels
  pt.layer("axes");
  pg.rectangle({Figure::kLeft, Figure::kTop, f.plot_w(), f.plot_h()});
  pt.stroke({0.2, 0.2, 0.2}, 1.2);
  auto tick_text = [&](double t) { return tick_label(t, step); };
  for (double x = std::ceil(v.xmin / step) * step; x <= v.xmax + 1e-12; x += step) {
    P p = f.page({x, v.ymin});
    pg.move_to({p.x, p.y});
    pg.line_to({p.x, p.y + 6});
    pt.stroke({0.2, 0.2, 0.2}, 1.2);
    pt.text_page({p.x, p.y + 20}, tick_text(x), 12, kText, 0.5);
    pt.bump();
  }
  for (double y = std::ceil(v.ymin / step) * step; y <= v.ymax + 1e-12; y += step) {
    P p = f.page({v.xmin, y});
    pg.move_to({p.x, p.y});
    pg.line_to({p.x - 6, p.y});
    pt.stroke({0.2, 0.2, 0.2}, 1.2);
    pt.text_page({p.x - 9, p.y}, tick_text(y), 12, kText, 1.0, 0.5);
    pt.bump();
  }
  pt.text_page({Figure::kLeft + f.plot_w() / 2, f.height() - 12}, "x [m]", 13, kText, 0.5);
  pg.push_transform({18, Figure::kTop + f.plot_h() / 2}, -kPi / 2);
  pt.text_page({0, 0}, "y [m]", 13, kText, 0.5);
  pg.pop();
}

// the legend column and the results in words
void draw_legend(Layers& L) {
  POISE_LAYER_NAMES(L);
  // legend (outside the plot, right)
  pt.layer("legend");
  double lx = Figure::kLeft + f.plot_w() + 18, ly = Figure::kTop + 8;
  auto entry = [&](const std::string& text, const std::function<void(P)>& swatch) {
    swatch({lx + 12, ly});
    pt.text_page({lx + 32, ly}, text, 12, kText, 0, 0.5);
    rep.legend.push_back(text);
    ly += 21;
    pt.bump();
  };
  auto box = [&](const Rgb& c, double alpha) {
    return [&pt, &pg, c, alpha](P q) {
      pg.rectangle({q.x - 10, q.y - 7, 20, 14});
      pt.fill(c, alpha);
    };
  };
  auto seg = [&](const Rgb& c, double w, bool dashed) {
    return [&pt, &pg, c, w, dashed](P q) {
      pg.move_to({q.x - 10, q.y});
      pg.line_to({q.x + 10, q.y});
      pt.stroke(c, w, 1, dashed);
    };
  };
  if (d.region.kind == K::Line) {
    entry("equilibrium line", seg(kStripEdge, 5, false));
  } else if (d.region.kind == K::Empty) {
    entry("no equilibrium region", [&pt, &pg](P q) {
      pg.rectangle({q.x - 10, q.y - 7, 20, 14});
      pt.stroke(kStripEdge, 1.2, 1, true);
    });
  } else {
    entry("equilibrium region", box(kStrip, 0.6));
  }
  if (d.have_boxes) {
    // the dynamic criterion draws boxes, not the sampled bands
    if (!d.stable_boxes.empty()) {
      entry("certified stable boxes", box(kStability, 0.45));
    }
    if (!d.undecided_boxes.empty()) {
      entry("undecided band", box(kUndecided, 0.55));
    }
  }
  if (rep.count("stability") && !d.have_boxes) {
    bool band = std::any_of(d.pieces.begin(), d.pieces.end(), [](const Data::PieceD& q) { return q.band; });
    if (band) {
      entry("stability region (hatched)", [&pt, &pg](P q) {
        pg.rectangle({q.x - 10, q.y - 7, 20, 14});
        pt.fill(kStability, 0.16);
        pg.push_clip({q.x - 10, q.y - 7, 20, 14});
        for (double t = -14; t < 20; t += 7) {
          pg.move_to({q.x - 10 + t, q.y - 7});
          pg.line_to({q.x - 10 + t + 14, q.y + 7});
        }
        pt.stroke(kStability, 1.2, 0.55);
        pg.pop();
      });
    } else {
      entry("stability region (thick)", seg(kStability, 6, false));
    }
  }
  if (rep.count("terrain")) {
    entry("ground", box(kGround, 1));
  }
  if (rep.count("feet")) {
    entry(g.feet.empty() ? "body curve at contact" : "foot", box(kFoot, 1));
  }
  entry("contact point", [&](P q) {
    pg.new_sub_path();
    pg.arc({q.x, q.y}, 4, 0, 2 * kPi);
    pt.fill(kContact);
  });
  entry("contact normal", seg(kNormal, 2, false));
  if (rep.count("cones")) {
    entry("friction cone", box(kCone, 0.5));
  }
  if (rep.count("applied")) {
    entry("applied force", seg(kApplied, 2.5, false));
  }
  bool circle = false, pole = false;
  for (const auto& m : d.modes) {
    circle = circle || (m.centre && m.radius > 0);
    pole = pole || m.pole;
  }
  if (pole) {
    entry("pole O", [&](P q) {
      pg.new_sub_path();
      pg.arc({q.x, q.y}, 5, 0, 2 * kPi);
      pt.stroke(kMode, 2);
    });
  }
  if (circle) {
    entry("inflection circle", seg(kMode, 1.5, true));
  }
  if (rep.count("modes") && std::any_of(d.modes.begin(), d.modes.end(), [](const ModeD& m) { return m.jg.has_value(); })) {
    entry("J_g (stability limit)", [&](P q) {
      pg.move_to({q.x, q.y - 7});
      pg.line_to({q.x + 7, q.y});
      pg.line_to({q.x, q.y + 7});
      pg.line_to({q.x - 7, q.y});
      pg.close_path();
      pt.fill(kStability);
    });
  }
  if (d.cg) {
    entry("CG: " + to_string(d.cg_class), box(class_colour(d.cg_class), 1));
  }
  if (o.sweep) {
    ly += 6;
    pt.text_page({lx, ly}, "CG map (" + std::to_string(o.sweep->x.n) + " x " + std::to_string(o.sweep->y.n) + ")",
                 12, kText, 0, 0.5, true);
    ly += 21;
    for (stability::Stability c : {stability::Stability::Stable, stability::Stability::Critical, stability::Stability::Unstable, stability::Stability::None}) {
      std::size_t n = o.sweep->count(c);
      entry(to_string(c) + ": " + std::to_string(n), box(class_colour(c), c == stability::Stability::None ? 0.35 : 0.6));
    }
  }
  // exact results in words (decimals for people), wrapped to the legend column
  ly += 8;
  const double max_w = f.width() - lx - 8;
  auto para = [&](const std::string& text, double indent) {
    std::string line, word;
    std::istringstream words(text);
    bool first = true;
    auto flush = [&]() {
      pt.text_page({lx + (first ? 0 : indent + 10), ly}, line, 11, kText, 0, 0.5);
      ly += 15;
      line.clear();
      first = false;
    };
    while (words >> word) {
      std::string trial = line.empty() ? word : line + " " + word;
      if (!line.empty() && pg.text_width(trial, Font{11}) > max_w - (first ? 0 : indent + 10)) {
        flush();
        line = word;
      } else {
        line = trial;
      }
    }
    if (!line.empty()) {
      flush();
    }
    ly += 2;
  };
  para(d.region_text, 0);
  for (const auto& t : d.stability_text) {
    para(t, 0);
  }
  for (const auto& m : d.modes) {
    if (m.jg) {
      para(m.name + ": J_g = (" + fmt(m.jg->x) + ", " + fmt(m.jg->y) + ")", 0);
    }
  }
}

// the title
void draw_title(Layers& L) {
  POISE_LAYER_NAMES(L);
  // title
  pt.layer("title");
  {
    // shrink a long title to fit the page (down to 11 pt)
    std::string title = o.title.empty() ? scene.name : o.title;
    const double size = pg.fit_text(title, Font{16, true}, f.width() - Figure::kLeft - 12, 11);
    pt.text_page({Figure::kLeft, 28}, title, size, kText, 0, 0, true);
  }
  pt.bump();
}

void draw_all(Layers& L) {
  draw_grid(L);
  draw_regions(L);
  draw_stance(L);
  draw_stability_lines(L);
  draw_contacts(L);
  draw_modes_and_cg(L);
  draw_frame(L);
  draw_legend(L);
  draw_title(L);
}

}  // namespace


std::size_t PlotReport::count(const std::string& name) const {
  std::size_t n = 0;
  for (const auto& l : layers) {
    if (l.name == name) {
      n += l.elements;
    }
  }
  return n;
}


std::string layer_colour_svg(const std::string& layer) {
  auto pct = [](double c) {
    char b[16];
    std::snprintf(b, sizeof b, "%g%%", std::round(c * 1000) / 10);
    return std::string(b);
  };
  auto text = [&](const Rgb& c) { return "rgb(" + pct(c.r) + "," + pct(c.g) + "," + pct(c.b) + ")"; };
  static const std::map<std::string, Rgb> colours = {
      {"strip", kStrip},   {"stability", kStability}, {"terrain", kGround},   {"feet", kFoot},
      {"cones", kCone},    {"normals", kNormal},      {"applied", kApplied}, {"contacts", kContact},
      {"modes", kMode},    {"undecided", kUndecided}};
  auto it = colours.find(layer);
  if (it != colours.end()) {
    return text(it->second);
  }
  for (stability::Stability c : {stability::Stability::Stable, stability::Stability::Critical, stability::Stability::Unstable, stability::Stability::None}) {
    if (layer == "cg:" + to_string(c)) {
      return text(class_colour(c));
    }
  }
  return "";
}




PlotResults analyse_for_plot(const stability::Scene& scene, const std::optional<geom::Point2>& p_WG,
                             stability::Criterion criterion) {
  PlotResults r;
  r.equilibrium = stability::equilibrium_region(scene);
  try {
    r.stability = stability::stability_region(scene, criterion);
  } catch (const InvalidArgument& e) {
    r.stability_missing = e.what();
  }
  if (p_WG) {
    r.cg = stability::stability_at(scene, r.equilibrium, *p_WG, criterion);
  }
  return r;
}


PlotReport plot_scene(const stability::Scene& scene, const io::StanceGeometry& geometry, const PlotResults& results,
                      const PlotOptions& options, const PlotFiles& files) {
  POISE_CHECK_ARG(!files.svg.empty() || !files.png.empty(), "plot_scene needs an SVG or a PNG path");
  POISE_CHECK_ARG(options.width_px >= 400 && options.width_px <= 8000, "the page width must be in [400, 8000] px");
  const Data d = prepare(scene, results, options);
  // equal scales on both axes; a very flat or very tall window is widened to a readable page
  const View view = page_shape(options.view ? *options.view : fit_view(view_hints(scene, geometry, d)));
  Figure fig(view, options.width_px);
  PlotReport report;
  auto render = [&](Format format, const std::string& path, PlotReport& rep) {
    Page page(fig.width(), fig.height(), format);
    Painter painter(page, fig, rep);
    Layers layers{painter, scene, geometry, options, d, rep, fig, fig.view(), page, fig.view().xmax - fig.view().xmin};
    draw_all(layers);
    page.write(path);
  };
  if (!files.svg.empty()) {
    render(Format::Svg, files.svg, report);
  }
  if (!files.png.empty()) {
    PlotReport png_report;
    render(Format::Png, files.png, files.svg.empty() ? report : png_report);
  }
  report.view = view;
  report.warnings = d.warnings;
  report.width_px = fig.width();
  report.height_px = fig.height();
  return report;
}

}  // namespace poise::viz
