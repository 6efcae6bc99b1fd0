#include "poise/gait/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>

#include <cairo-svg.h>
#include <cairo.h>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"

namespace poise::gait {

namespace {

struct Rgb {
  double r, g, b;
};
const Rgb kPalette[] = {{0.12, 0.32, 0.62}, {0.84, 0.37, 0.0}, {0.0, 0.55, 0.35}, {0.6, 0.1, 0.45},
                        {0.5, 0.5, 0.5},    {0.8, 0.15, 0.15}};
Rgb colour(int i) { return kPalette[((i % 6) + 6) % 6]; }

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

// a "nice" tick spacing for a span
double nice_step(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double n = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  return n * mag;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int digits = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(v) < step * 1e-6) {
    v = 0;
  }
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align_x, double align_y,
          bool bold = false, double angle = 0) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -e.x_bearing - e.width * align_x, -e.y_bearing - e.height * align_y);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

// data → page mapping of the plot frame
struct Frame {
  double left, top, width, height;
  double x0, x1, y0, y1;
  double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double py(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
};

void range_of(const PlotSpec& p, double& x0, double& x1, double& y0, double& y1) {
  x0 = y0 = 1e300;
  x1 = y1 = -1e300;
  for (const auto& s : p.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]);
        x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, s.y[i]);
        y1 = std::max(y1, s.y[i]);
      }
    }
  }
  POISE_CHECK_ARG(x0 <= x1, "a plot needs data");
  if (p.zero_line) {
    y0 = std::min(y0, 0.0);
    y1 = std::max(y1, 0.0);
  }
  auto pad = [](double& a, double& b) {
    const double span = b - a;
    const double m = span > 0 ? 0.05 * span : std::max(1e-3, 0.05 * std::abs(a));
    a -= m;
    b += m;
  };
  pad(x0, x1);
  pad(y0, y1);
  y1 += p.headroom * (y1 - y0);
}

// frame, ticks, grid, labels; returns the mapping
Frame draw_axes(cairo_t* cr, const PlotSpec& p, double x0, double x1, double y0, double y1) {
  Frame f{78, 44, p.width - 78 - 24, p.height - 44 - 58, x0, x1, y0, y1};
  if (p.equal_aspect) {
    // enlarge one range so that one unit has the same length on both axes
    const double sx = f.width / (x1 - x0), sy = f.height / (y1 - y0);
    if (sx > sy) {
      const double c = 0.5 * (x0 + x1), half = 0.5 * f.width / sy;
      f.x0 = c - half;
      f.x1 = c + half;
    } else {
      const double c = 0.5 * (y0 + y1), half = 0.5 * f.height / sx;
      f.y0 = c - half;
      f.y1 = c + half;
    }
  }
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  // grid and ticks
  const double xs = nice_step(f.x1 - f.x0, 8), ys = nice_step(f.y1 - f.y0, 6);
  cairo_set_line_width(cr, 0.5);
  for (double v = std::ceil(f.x0 / xs) * xs; v <= f.x1 + 1e-12; v += xs) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.px(v), f.top);
    cairo_line_to(cr, f.px(v), f.top + f.height);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, f.px(v), f.top + f.height + 6, tick_label(v, xs), 11, 0.5, 0);
  }
  for (double v = std::ceil(f.y0 / ys) * ys; v <= f.y1 + 1e-12; v += ys) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.left, f.py(v));
    cairo_line_to(cr, f.left + f.width, f.py(v));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, f.left - 6, f.py(v), tick_label(v, ys), 11, 1, 0.5);
  }
  if (p.zero_line && f.y0 < 0 && f.y1 > 0) {
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 0.8);
    cairo_move_to(cr, f.left, f.py(0));
    cairo_line_to(cr, f.left + f.width, f.py(0));
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, f.left, f.top, f.width, f.height);
  cairo_stroke(cr);
  text(cr, f.left + f.width / 2, 14, p.title, 14, 0.5, 0, true);
  text(cr, f.left + f.width / 2, p.height - 8, p.xlabel, 12, 0.5, 1);
  text(cr, 16, f.top + f.height / 2, p.ylabel, 12, 0.5, 0.5, false, -kPi / 2);
  return f;
}

void draw_series(cairo_t* cr, const Frame& f, const PlotSeries& s) {
  const Rgb c = colour(s.colour);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  const std::size_t n = std::min(s.x.size(), s.y.size());
  if (s.style != PlotSeries::Style::Markers) {
    cairo_set_line_width(cr, 1.6);
    bool pen = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        pen = false;
        continue;
      }
      if (pen) {
        cairo_line_to(cr, f.px(s.x[i]), f.py(s.y[i]));
      } else {
        cairo_move_to(cr, f.px(s.x[i]), f.py(s.y[i]));
        pen = true;
      }
    }
    cairo_stroke(cr);
  }
  if (s.style != PlotSeries::Style::Line) {
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        cairo_arc(cr, f.px(s.x[i]), f.py(s.y[i]), 3.2, 0, 2 * kPi);
        cairo_fill(cr);
      }
    }
  }
}

void draw_legend(cairo_t* cr, const Frame& f, const std::vector<PlotSeries>& series) {
  int n = 0;
  for (const auto& s : series) {
    n += s.label.empty() ? 0 : 1;
  }
  if (n == 0) {
    return;
  }
  // white box behind the entries
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, f.left + f.width - 176, f.top + 4, 172, 16.0 * n + 2);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 0.6);
  cairo_stroke(cr);
  double y = f.top + 12;
  for (const auto& s : series) {
    if (s.label.empty()) {
      continue;
    }
    const Rgb c = colour(s.colour);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    if (s.style == PlotSeries::Style::Markers) {
      cairo_arc(cr, f.left + f.width - 160, y, 3.2, 0, 2 * kPi);
      cairo_fill(cr);
    } else {
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, f.left + f.width - 170, y);
      cairo_line_to(cr, f.left + f.width - 150, y);
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, f.left + f.width - 145, y, s.label, 11, 0, 0.5);
    y += 16;
  }
}

// Cairo numbers SVG surfaces with a process-wide counter (id="surfaceN"): the page is written to memory
// and those ids are renumbered in order of appearance, so that the bytes depend only on the picture
struct Page {
  std::string path;
  std::string bytes;
  SurfacePtr surface{nullptr, cairo_surface_destroy};
  ContextPtr cr{nullptr, cairo_destroy};
};

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::unique_ptr<Page> open_page(const std::string& path, double w, double h) {
  auto pg = std::make_unique<Page>();
  pg->path = path;
  pg->surface.reset(cairo_svg_surface_create_for_stream(append_bytes, &pg->bytes, w, h));
  POISE_CHECK_ARG(cairo_surface_status(pg->surface.get()) == CAIRO_STATUS_SUCCESS, "cannot draw " + path);
  cairo_svg_surface_restrict_to_version(pg->surface.get(), CAIRO_SVG_VERSION_1_1);
  pg->cr.reset(cairo_create(pg->surface.get()));
  return pg;
}

std::string renumber_surfaces(const std::string& in) {
  std::map<std::string, int> ids;
  std::string out;
  const std::string key = "surface";
  std::size_t i = 0;
  while (i < in.size()) {
    const std::size_t k = in.find(key, i);
    if (k == std::string::npos) {
      out.append(in, i, std::string::npos);
      break;
    }
    std::size_t e = k + key.size();
    while (e < in.size() && std::isdigit(static_cast<unsigned char>(in[e]))) {
      ++e;
    }
    out.append(in, i, k + key.size() - i);
    if (e > k + key.size()) {
      const std::string num = in.substr(k + key.size(), e - k - key.size());
      const auto it = ids.emplace(num, static_cast<int>(ids.size()) + 1).first;
      out += std::to_string(it->second);
    }
    i = e;
  }
  return out;
}

void close_page(std::unique_ptr<Page>& pg, const std::string& path) {
  pg->cr.reset();
  cairo_surface_finish(pg->surface.get());
  POISE_CHECK_ARG(cairo_surface_status(pg->surface.get()) == CAIRO_STATUS_SUCCESS, "cannot draw " + path);
  pg->surface.reset();
  std::ofstream out(path, std::ios::binary);
  out << renumber_surfaces(pg->bytes);
  out.close();
  POISE_CHECK_ARG(static_cast<bool>(out), "cannot write " + path);
}

// joint positions of a sample in W: stance foot, hip, knee (kneed), swing foot
std::vector<Eigen::Vector2d> stick_points(const Walker& w, const Sample& s) {
  std::vector<Eigen::Vector2d> pts{s.p_WS};
  if (w.model == ModelType::Simplest) {
    // slope frame (x downhill in the walking direction, y normal) → W, walking toward −x
    const double g = w.simplest.slope, th = s.theta(0), ph = s.theta(1);
    const Eigen::Vector2d hip_s(-std::sin(th), std::cos(th));
    const Eigen::Vector2d foot_s = hip_s + Eigen::Vector2d(-std::sin(ph - th), -std::cos(ph - th));
    auto to_w = [&](const Eigen::Vector2d& q) {
      // slope descends toward −x: x̂ = (−cos γ, −sin γ), n̂ = (−sin γ, cos γ)
      return Eigen::Vector2d(-std::cos(g) * q.x() - std::sin(g) * q.y(), -std::sin(g) * q.x() + std::cos(g) * q.y());
    };
    const Eigen::Vector2d base = to_w(Eigen::Vector2d(s.p_WS.x(), 0));
    pts[0] = base;
    pts.push_back(base + to_w(hip_s));
    pts.push_back(base + to_w(foot_s));
    return pts;
  }
  const Chain& ch = w.model == ModelType::Kneed ? w.kneed.phase1 : w.compass.chain;
  for (int i = 0; i < static_cast<int>(ch.links.size()); ++i) {
    pts.push_back(s.p_WS + joint_position(ch, s.theta, i));
  }
  return pts;
}

double simplest_ground_y(const Walker& w, double x) { return std::tan(w.simplest.slope) * x; }
}  // namespace


void write_plot_svg(const std::string& path, const PlotSpec& p) {
  double x0, x1, y0, y1;
  range_of(p, x0, x1, y0, y1);
  auto pg = open_page(path, p.width, p.height);
  cairo_t* cr = pg->cr.get();
  const Frame f = draw_axes(cr, p, x0, x1, y0, y1);
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.width, f.height);
  cairo_clip(cr);
  for (const auto& s : p.series) {
    draw_series(cr, f, s);
  }
  cairo_restore(cr);
  draw_legend(cr, f, p.series);
  close_page(pg, path);
}


void write_stick_svg(const std::string& path, const Walker& w, const WalkResult& walk, double every,
                     const std::string& title) {
  POISE_CHECK_ARG(!walk.samples.empty(), "a stick diagram needs recorded samples");
  // snapshots
  std::vector<std::vector<Eigen::Vector2d>> sticks;
  std::vector<int> phase;
  double next = walk.samples.front().t;
  for (const auto& s : walk.samples) {
    if (s.t + 1e-12 >= next) {
      sticks.push_back(stick_points(w, s));
      phase.push_back(s.phase);
      next += every;
    }
  }
  PlotSpec p;
  p.title = title;
  p.xlabel = w.model == ModelType::Simplest ? "x [leg lengths]" : "x [m]";
  p.ylabel = w.model == ModelType::Simplest ? "y [leg lengths]" : "y [m]";
  p.equal_aspect = true;
  p.headroom = 0.3;
  p.width = 900;
  p.height = 380;
  // data range: the sticks and the ground under them
  PlotSeries all;
  for (const auto& st : sticks) {
    for (const auto& q : st) {
      all.x.push_back(q.x());
      all.y.push_back(q.y());
    }
  }
  p.series.push_back(all);
  double x0, x1, y0, y1;
  range_of(p, x0, x1, y0, y1);

  auto pg = open_page(path, p.width, p.height);
  cairo_t* cr = pg->cr.get();
  const Frame f = draw_axes(cr, p, x0, x1, y0, y1);
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.width, f.height);
  cairo_clip(cr);
  // ground
  cairo_set_source_rgb(cr, 0.35, 0.25, 0.15);
  cairo_set_line_width(cr, 2.5);
  for (int i = 0; i <= 400; ++i) {
    const double x = f.x0 + (f.x1 - f.x0) * i / 400.0;
    const double y = w.model == ModelType::Simplest ? simplest_ground_y(w, x) : ground_y(w.ground, x);
    if (i == 0) {
      cairo_move_to(cr, f.px(x), f.py(y));
    } else {
      cairo_line_to(cr, f.px(x), f.py(y));
    }
  }
  cairo_stroke(cr);
  // sticks: stance leg dark, swing leg coloured (orange knee free, green knee locked)
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t k = 0; k < sticks.size(); ++k) {
    const auto& st = sticks[k];
    cairo_set_line_width(cr, 1.1);
    const Rgb a = colour(0);
    cairo_set_source_rgba(cr, a.r, a.g, a.b, 0.85);
    cairo_move_to(cr, f.px(st[0].x()), f.py(st[0].y()));
    cairo_line_to(cr, f.px(st[1].x()), f.py(st[1].y()));
    cairo_stroke(cr);
    const Rgb b = colour(phase[k] == 1 ? 1 : 2);
    cairo_set_source_rgba(cr, b.r, b.g, b.b, 0.85);
    cairo_move_to(cr, f.px(st[1].x()), f.py(st[1].y()));
    for (std::size_t i = 2; i < st.size(); ++i) {
      cairo_line_to(cr, f.px(st[i].x()), f.py(st[i].y()));
    }
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_arc(cr, f.px(st[1].x()), f.py(st[1].y()), 1.6, 0, 2 * kPi);
    cairo_fill(cr);
  }
  // contact points
  cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
  for (const auto& c : walk.contacts) {
    double x = c.x(), y = c.y();
    if (w.model == ModelType::Simplest) {
      x = -std::cos(w.simplest.slope) * c.x();
      y = -std::sin(w.simplest.slope) * c.x();
    }
    cairo_arc(cr, f.px(x), f.py(y), 2.8, 0, 2 * kPi);
    cairo_fill(cr);
  }
  cairo_restore(cr);
  // legend
  PlotSeries l1, l2, l3, l4;
  l1.label = "stance leg";
  l1.colour = 0;
  l4.label = "contact points";
  l4.colour = 5;
  if (w.model == ModelType::Kneed) {
    l2.label = "swing leg, knee free";
    l2.colour = 1;
    l3.label = "swing leg, knee locked";
    l3.colour = 2;
    draw_legend(cr, f, {l1, l2, l3, l4});
  } else {
    l2.label = "swing leg";
    l2.colour = 1;
    draw_legend(cr, f, {l1, l2, l4});
  }
  close_page(pg, path);
}


std::vector<std::string> write_walk_figures(const std::string& dir, const std::string& prefix, const Walker& w,
                                            const WalkResult& walk, int phase_step, const std::string& title) {
  POISE_CHECK_ARG(!walk.samples.empty(), "walk figures need recorded samples (StepOptions::record)");
  std::vector<std::string> out;
  const bool simplest = w.model == ModelType::Simplest;
  const std::string tu = simplest ? " [√(l/g)]" : " [s]";
  auto path = [&](const std::string& q) { return dir + "/" + prefix + "_" + q + ".svg"; };

  // stick diagram
  const double every = simplest ? 0.4 : 0.1;
  write_stick_svg(path("stick"), w, walk, every, title + ": stick diagram");
  out.push_back(path("stick"));

  // phase planes of one step
  const int last = std::max(0, static_cast<int>(walk.steps.size()) - 1);
  const int ps = std::clamp(phase_step, 0, walk.fell ? walk.fall_step : last);
  PlotSeries a, b;
  a.label = b.label = "";
  for (const auto& s : walk.samples) {
    if (s.step != ps) {
      continue;
    }
    if (simplest) {
      a.x.push_back(s.theta(0));
      a.y.push_back(s.theta_dot(0));
      b.x.push_back(s.theta(1));
      b.y.push_back(s.theta_dot(1));
    } else {
      a.x.push_back(s.theta(0) - kPi);
      a.y.push_back(s.theta_dot(0));
      const int j = static_cast<int>(s.theta.size()) - 1;
      b.x.push_back(s.theta(j));
      b.y.push_back(s.theta_dot(j));
    }
  }
  const std::string step_txt = " (step " + std::to_string(ps + 1) + ")";
  PlotSpec pa;
  pa.title = title + ": stance-leg phase plane" + step_txt;
  pa.xlabel = simplest ? "θ [rad]" : "θ1 − π [rad]";
  pa.ylabel = simplest ? "dθ/dt [rad/√(l/g)]" : "dθ1/dt [rad/s]";
  pa.series = {a};
  write_plot_svg(path("phase_stance"), pa);
  out.push_back(path("phase_stance"));
  PlotSpec pb;
  pb.title = title + (w.model == ModelType::Kneed ? ": swing-shank phase plane" : simplest
                                                                                     ? ": inter-leg angle phase plane"
                                                                                     : ": swing-leg phase plane") +
             step_txt;
  pb.xlabel = w.model == ModelType::Kneed ? "θ3 [rad]" : simplest ? "φ [rad]" : "θ2 [rad]";
  pb.ylabel = w.model == ModelType::Kneed ? "dθ3/dt [rad/s]" : simplest ? "dφ/dt [rad/√(l/g)]" : "dθ2/dt [rad/s]";
  b.colour = 1;
  pb.series = {b};
  write_plot_svg(path("phase_swing"), pb);
  out.push_back(path("phase_swing"));

  // step length per step
  if (!walk.steps.empty()) {
    PlotSpec pl;
    pl.title = title + ": step length";
    pl.xlabel = "step";
    pl.ylabel = simplest ? "step length [l]" : "step length [m]";
    PlotSeries s;
    s.style = PlotSeries::Style::LineMarkers;
    for (std::size_t k = 0; k < walk.steps.size(); ++k) {
      s.x.push_back(static_cast<double>(k + 1));
      s.y.push_back(walk.steps[k].length);
    }
    pl.series = {s};
    write_plot_svg(path("step_length"), pl);
    out.push_back(path("step_length"));
  }

  // swing-foot clearance and hip velocity over time
  PlotSpec pc, ph;
  pc.title = title + ": swing-leg clearance";
  pc.xlabel = "time" + tu;
  pc.ylabel = simplest ? "swing-foot height [l]" : "swing-foot height [m]";
  pc.zero_line = true;
  ph.title = title + ": hip velocity along x";
  ph.xlabel = "time" + tu;
  ph.ylabel = simplest ? "hip velocity [√(gl)]" : "hip velocity [m/s]";
  ph.zero_line = true;
  PlotSeries c, v;
  v.colour = 2;
  int step = 0;
  for (const auto& s : walk.samples) {
    if (s.step != step) {
      // break the curves at heel strikes
      c.x.push_back(NAN);
      c.y.push_back(NAN);
      v.x.push_back(NAN);
      v.y.push_back(NAN);
      step = s.step;
    }
    c.x.push_back(s.t);
    c.y.push_back(s.foot_height);
    v.x.push_back(s.t);
    v.y.push_back(s.hip_vx);
  }
  pc.series = {c};
  ph.series = {v};
  write_plot_svg(path("clearance"), pc);
  out.push_back(path("clearance"));
  write_plot_svg(path("hip_velocity"), ph);
  out.push_back(path("hip_velocity"));
  return out;
}

}  // namespace poise::gait
