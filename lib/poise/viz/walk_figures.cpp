#include "poise/viz/walk_figures.hpp"

#include <algorithm>
#include <cmath>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"
#include "poise/gait/stick.hpp"
#include "poise/viz/chart.hpp"
#include "poise/viz/stick_figure.hpp"

namespace poise::viz {

using gait::ModelType;
using gait::Walker;
using gait::WalkResult;

void write_stick_diagram(const std::string& path, const Walker& w, const WalkResult& walk, double every,
                         const std::string& title) {
  POISE_CHECK_ARG(!walk.samples.empty(), "a stick diagram needs recorded samples");
  // snapshots
  std::vector<std::vector<Eigen::Vector2d>> sticks;
  std::vector<int> phase;
  double next = walk.samples.front().t;
  for (const auto& s : walk.samples) {
    if (s.t + 1e-12 >= next) {
      sticks.push_back(gait::stick_points(w, s));
      phase.push_back(s.phase);
      next += every;
    }
  }
  Chart c;
  c.title = title;
  c.x_label = w.model == ModelType::Simplest ? "x [leg lengths]" : "x [m]";
  c.y_label = w.model == ModelType::Simplest ? "y [leg lengths]" : "y [m]";
  c.equal_aspect = true;
  c.headroom = 0.3;
  // data range: the sticks (the ground is drawn across the whole window)
  Series all;
  for (const auto& st : sticks) {
    for (const auto& q : st) {
      all.x.push_back(q.x());
      all.y.push_back(q.y());
    }
  }
  c.series.push_back(all);
  Range xr, yr;
  chart_ranges(c, xr, yr);
  const double width = 900, height = 380;
  Page page(width, height, format_of(path));
  const Axes ax = fit_axes({78, 44, width - 78 - 24, height - 44 - 58}, xr, yr, true);
  AxesText t;
  t.title = c.title;
  t.x_label = c.x_label;
  t.y_label = c.y_label;
  t.title_y = 12;
  draw_axes(page, ax, t);
  page.push_clip(ax.frame);
  // ground
  std::vector<Pt> ground;
  for (int i = 0; i <= 400; ++i) {
    const double x = ax.x.lo + ax.x.span() * i / 400.0;
    ground.push_back(ax.page(x, gait::walker_ground_y(w, x)));
  }
  page.polyline(ground);
  page.stroke({{0.35, 0.25, 0.15}, 2.5});
  // sticks: stance leg dark, swing leg coloured (orange knee free, green knee locked)
  for (std::size_t k = 0; k < sticks.size(); ++k) {
    StickFigure f;
    StickChain stance{{0, 1}, {palette(0), 1.1, 0.85, {}}}, swing{{1}, {palette(phase[k] == 1 ? 1 : 2), 1.1, 0.85, {}}};
    for (std::size_t i = 0; i < sticks[k].size(); ++i) {
      f.x.push_back(sticks[k][i].x());
      f.y.push_back(sticks[k][i].y());
      if (i >= 2) {
        swing.joints.push_back(static_cast<int>(i));
      }
    }
    f.chains = {stance, swing};
    f.dots = {1};
    draw_stick_figure(page, ax, f);
  }
  // contact points
  for (const auto& p : walk.contacts) {
    const Eigen::Vector2d q = gait::contact_in_world(w, p);
    page.circle(ax.page(q.x(), q.y()), 2.8);
    page.fill(palette(5));
  }
  page.pop();
  std::vector<LegendEntry> legend{{LegendEntry::Swatch::Line, "stance leg", palette(0)}};
  if (w.model == ModelType::Kneed) {
    legend.push_back({LegendEntry::Swatch::Line, "swing leg, knee free", palette(1)});
    legend.push_back({LegendEntry::Swatch::Line, "swing leg, knee locked", palette(2)});
  } else {
    legend.push_back({LegendEntry::Swatch::Line, "swing leg", palette(1)});
  }
  legend.push_back({LegendEntry::Swatch::Marker, "contact points", palette(5)});
  draw_legend(page, {ax.frame.right() - 176, ax.frame.top + 4}, legend, true);
  page.write(path);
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
  write_stick_diagram(path("stick"), w, walk, every, title + ": stick diagram");
  out.push_back(path("stick"));

  // phase planes of one step
  const int last = std::max(0, static_cast<int>(walk.steps.size()) - 1);
  const int ps = std::clamp(phase_step, 0, walk.fell ? walk.fall_step : last);
  Series a, b;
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
  Chart pa;
  pa.title = title + ": stance-leg phase plane" + step_txt;
  pa.x_label = simplest ? "θ [rad]" : "θ1 − π [rad]";
  pa.y_label = simplest ? "dθ/dt [rad/√(l/g)]" : "dθ1/dt [rad/s]";
  pa.series = {a};
  write_chart(path("phase_stance"), pa);
  out.push_back(path("phase_stance"));
  Chart pb;
  pb.title = title + (w.model == ModelType::Kneed ? ": swing-shank phase plane" : simplest
                                                                                     ? ": inter-leg angle phase plane"
                                                                                     : ": swing-leg phase plane") +
             step_txt;
  pb.x_label = w.model == ModelType::Kneed ? "θ3 [rad]" : simplest ? "φ [rad]" : "θ2 [rad]";
  pb.y_label = w.model == ModelType::Kneed ? "dθ3/dt [rad/s]" : simplest ? "dφ/dt [rad/√(l/g)]" : "dθ2/dt [rad/s]";
  b.colour = palette(1);
  pb.series = {b};
  write_chart(path("phase_swing"), pb);
  out.push_back(path("phase_swing"));

  // step length per step
  if (!walk.steps.empty()) {
    Chart pl;
    pl.title = title + ": step length";
    pl.x_label = "step";
    pl.y_label = simplest ? "step length [l]" : "step length [m]";
    Series s;
    s.style = Series::Style::LineMarkers;
    for (std::size_t k = 0; k < walk.steps.size(); ++k) {
      s.x.push_back(static_cast<double>(k + 1));
      s.y.push_back(walk.steps[k].length);
    }
    pl.series = {s};
    write_chart(path("step_length"), pl);
    out.push_back(path("step_length"));
  }

  // swing-foot clearance and hip velocity over time
  Chart pc, ph;
  pc.title = title + ": swing-leg clearance";
  pc.x_label = "time" + tu;
  pc.y_label = simplest ? "swing-foot height [l]" : "swing-foot height [m]";
  pc.zero_line = true;
  ph.title = title + ": hip velocity along x";
  ph.x_label = "time" + tu;
  ph.y_label = simplest ? "hip velocity [√(gl)]" : "hip velocity [m/s]";
  ph.zero_line = true;
  Series c, v;
  v.colour = palette(2);
  int step = 0;
  for (const auto& s : walk.samples) {
    if (s.step != step) {
      // break the curves at heel strikes
      c.x.push_back(std::nan(""));
      c.y.push_back(std::nan(""));
      v.x.push_back(std::nan(""));
      v.y.push_back(std::nan(""));
      step = s.step;
    }
    c.x.push_back(s.t);
    c.y.push_back(s.foot_height);
    v.x.push_back(s.t);
    v.y.push_back(s.hip_vx);
  }
  pc.series = {c};
  ph.series = {v};
  write_chart(path("clearance"), pc);
  out.push_back(path("clearance"));
  write_chart(path("hip_velocity"), ph);
  out.push_back(path("hip_velocity"));
  return out;
}

}  // namespace poise::viz
