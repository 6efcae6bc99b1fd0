#include "poise/viz/push_figures.hpp"

#include <cmath>

#include "poise/core/check.hpp"
#include "poise/dyn/model.hpp"
#include "poise/viz/chart.hpp"
#include "poise/viz/stick_figure.hpp"

namespace poise::viz {

namespace {

// both formats of one figure
template <class Draw>
void both(const std::string& stem, std::vector<std::string>& written, Draw draw) {
  for (const char* ext : {".svg", ".png"}) {
    draw(stem + ext);
    written.push_back(stem + ext);
  }
}

std::vector<double> column(const sim::PushResult& r, double (*f)(const sim::PushSample&)) {
  std::vector<double> v;
  for (const sim::PushSample& s : r.samples) v.push_back(f(s));
  return v;
}

std::vector<double> times(const sim::PushResult& r) {
  return column(r, [](const sim::PushSample& s) { return s.t; });
}

// the push interval as a note
std::string push_note(const sim::PushScenario& sc, const sim::PushResult& r) {
  char buf[200];
  std::snprintf(buf, sizeof(buf), "push %.3g N s from %.3g s; %s", r.impulse, sc.push_start,
                r.recovered ? "recovered" : ("fell: " + r.fall_reason).c_str());
  return buf;
}

// joint chains of one leg from its foot link up to the floating-base body, and the sole centre
std::vector<int> leg_chain(const dyn::Model& model, int foot) {
  std::vector<int> c;
  for (int j = foot; j > 5; j = model.links[j].parent) c.insert(c.begin(), j);
  return c;
}

void sticks(Page& page, const Box& area, const sim::PushScenario& sc, const sim::PushResult& r, int horizontal,
            const std::string& title) {
  const dyn::Model& model = sc.model;
  dyn::Data data = dyn::make_data(model);
  // snapshot instants: push start, push end, then evenly to the end
  std::vector<std::size_t> at;
  const std::size_t n = r.samples.size();
  for (double t : {sc.push_start, sc.push_start + sc.push_duration, sc.push_start + 0.3, sc.push_start + 0.8,
                   r.samples.back().t}) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (std::abs(r.samples[k].t - t) < std::abs(r.samples[best].t - t)) best = k;
    }
    if (at.empty() || at.back() != best) at.push_back(best);
  }
  std::vector<StickFigure> figs;
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < at.size(); ++i) {
    dyn::forward_kinematics(model, data, r.samples[at[i]].q);
    StickFigure f;
    const auto add = [&](const Eigen::Vector3d& p) {
      f.x.push_back(p[horizontal]);
      f.y.push_back(p.z());
      xs.push_back(p[horizontal]);
      ys.push_back(p.z());
      return static_cast<int>(f.x.size()) - 1;
    };
    const Eigen::Vector3d torso = data.p_WO[5] + data.d_W[5];
    const int t = add(torso);
    const Stroke st(palette(static_cast<int>(i)), 1.4, 0.9);
    for (std::size_t k = 0; k < sc.feet.size(); ++k) {
      StickChain c;
      c.stroke = st;
      c.joints.push_back(t);
      // through the link CoMs (some URDF joint origins lie far along their own axes)
      for (int j : leg_chain(model, sc.feet[k].link)) c.joints.push_back(add(data.p_WO[j] + data.d_W[j]));
      const int l = sc.feet[k].link;
      c.joints.push_back(add(data.p_WO[l] + data.R_WL[l] * sc.feet[k].sole_L));
      f.chains.push_back(c);
    }
    f.dots = {t};
    figs.push_back(f);
  }
  xs.push_back(xs.front() - 0.05);
  xs.push_back(xs.front() + 0.05);
  ys.push_back(0.0);
  const Axes ax = fit_axes(area, padded(data_range(xs), 0.1), padded(data_range(ys), 0.1), true);
  draw_axes(page, ax, {title, horizontal == 1 ? "W y [m] (forward: -y)" : "W x [m]", "W z [m]"});
  // ground (and box top)
  page.move_to(ax.page(ax.x.lo, 0.0));
  page.line_to(ax.page(ax.x.hi, 0.0));
  page.stroke(Stroke(kBlack, 1.2));
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < figs.size(); ++i) {
    draw_stick_figure(page, ax, figs[i]);
    char buf[40];
    std::snprintf(buf, sizeof(buf), "t = %.2f s", r.samples[at[i]].t);
    legend.push_back({LegendEntry::Swatch::Line, buf, palette(static_cast<int>(i))});
  }
  draw_legend(page, {area.right() - 110, area.top + 10}, legend, true, 100);
}

}  // namespace

std::vector<std::string> write_push_figures(const sim::PushScenario& sc, const sim::PushResult& r,
                                            const std::string& dir) {
  POISE_CHECK_ARG(!r.samples.empty(), "no logged samples to plot");
  std::vector<std::string> written;
  const std::string stem = dir + "/" + r.name + "_" + r.controller;
  const std::vector<double> t = times(r);
  const std::string note = push_note(sc, r);

  // CoM and momentum versus time
  {
    Chart com;
    com.title = r.name + " (" + r.controller + "): CoM";
    com.x_label = "t [s]";
    com.y_label = "CoM - CoM(0) [m]";
    com.zero_line = true;
    const Eigen::Vector3d c0 = r.samples.front().p_WG;
    for (int a = 0; a < 3; ++a) {
      Series s;
      s.label = std::string("G_") + "xyz"[a];
      s.colour = palette(a);
      for (const auto& x : r.samples) {
        s.x.push_back(x.t);
        s.y.push_back(x.p_WG[a] - c0[a]);
      }
      com.series.push_back(s);
    }
    Chart mom;
    mom.title = "linear momentum L = M v_G, angular momentum about G";
    mom.x_label = "t [s]";
    mom.y_label = "L [kg m/s], k [kg m^2/s x 10]";
    mom.zero_line = true;
    mom.note = note;
    for (int a = 0; a < 3; ++a) {
      Series s;
      s.label = std::string("L_") + "xyz"[a];
      s.colour = palette(a);
      s.x = t;
      for (const auto& x : r.samples) s.y.push_back(x.L_W[a]);
      mom.series.push_back(s);
    }
    Series k;
    k.label = "|k_G| x 10";
    k.colour = palette(3);
    k.dashed = true;
    k.x = t;
    for (const auto& x : r.samples) k.y.push_back(10.0 * x.k_G_W.norm());
    mom.series.push_back(k);
    com.legend = mom.legend = LegendPlace::Right;
    both(stem + "_com_momentum", written, [&](const std::string& p) { write_panels(p, "", {com, mom}, 720, 260); });
  }

  // joint torques
  {
    Chart c;
    c.title = r.name + " (" + r.controller + "): joint torques";
    c.x_label = "t [s]";
    c.y_label = "tau [N m]";
    c.zero_line = true;
    c.note = note;
    c.legend = LegendPlace::Right;
    const int nb = sc.model.num_floating;
    for (int j = 0; j < static_cast<int>(r.samples.front().tau.size()); ++j) {
      Series s;
      s.label = sc.model.links[nb + j].joint_name;
      s.colour = palette(j % 6);
      s.dashed = j >= 6;
      s.x = t;
      for (const auto& x : r.samples) s.y.push_back(x.tau[j]);
      c.series.push_back(s);
    }
    both(stem + "_torques", written, [&](const std::string& p) { write_chart(p, c, 760, 420); });
  }

  // VZMP path inside the support polygon (VHP polygon with two planes)
  {
    Chart c;
    c.title = r.name + " (" + r.controller + "): VZMP and support polygon";
    c.x_label = "W x [m]";
    c.y_label = "W y [m]";
    c.equal_aspect = true;
    c.note = note;
    Series poly;
    poly.label = "support polygon at the push";
    poly.colour = kBlack;
    for (const auto& p : r.initial_support) {
      poly.x.push_back(p.x());
      poly.y.push_back(p.y());
    }
    if (!r.initial_support.empty()) {
      poly.x.push_back(r.initial_support.front().x());
      poly.y.push_back(r.initial_support.front().y());
    }
    Series vz, vc, com;
    vz.label = "VZMP (consistent)";
    vz.colour = palette(0);
    vc.label = "VZMP (coded)";
    vc.colour = palette(1);
    vc.dashed = true;
    com.label = "CoM ground projection";
    com.colour = palette(2);
    for (const auto& x : r.samples) {
      if (!x.has_vzmp) continue;
      vz.x.push_back(x.vzmp.x());
      vz.y.push_back(x.vzmp.y());
      vc.x.push_back(x.vzmp_coded.x());
      vc.y.push_back(x.vzmp_coded.y());
      com.x.push_back(x.p_WG.x());
      com.y.push_back(x.p_WG.y());
    }
    c.series = {poly, vz, vc, com};
    for (auto& s : c.series) {
      if (s.x.empty()) {
        s.x = {r.samples.front().p_WG.x()};
        s.y = {r.samples.front().p_WG.y()};
      }
    }
    c.legend = LegendPlace::Right;
    both(stem + "_vzmp", written, [&](const std::string& p) { write_chart(p, c, 760, 480); });
  }

  // stick figures: sagittal (W y-z) and frontal (W x-z)
  both(stem + "_sticks", written, [&](const std::string& p) {
    Page page(900, 420, format_of(p));
    sticks(page, {60, 50, 380, 320}, sc, r, 1, "sagittal plane");
    sticks(page, {500, 50, 380, 320}, sc, r, 0, "frontal plane");
    page.write(p);
  });
  return written;
}


std::vector<std::string> write_capacity_figure(const sim::PushCapacity& cap, const std::string& dir) {
  POISE_CHECK_ARG(!cap.entries.empty(), "no capacity entries");
  std::vector<std::string> written;
  Chart c;
  c.title = cap.name + ": push capacity I_max / (M sqrt(g h_G)) per direction";
  c.x_label = "along W x";
  c.y_label = "along W y";
  c.equal_aspect = true;
  c.zero_line = true;
  char buf[160];
  std::snprintf(buf, sizeof(buf), "M = %.4g kg, h_G = %.3g m, M sqrt(g h_G) = %.3g N s, push %.3g s", cap.mass,
                cap.com_height, cap.reference, cap.duration);
  c.note = buf;
  int colour = 0;
  for (std::size_t i = 0; i < cap.entries.size();) {
    Series s;
    s.style = Series::Style::LineMarkers;
    s.colour = palette(colour++);
    const ctrl::ControllerKind kind = cap.entries[i].controller;
    s.label = ctrl::to_string(kind);
    std::size_t first = i;
    for (; i < cap.entries.size() && cap.entries[i].controller == kind; ++i) {
      s.x.push_back(cap.entries[i].ratio * std::cos(cap.entries[i].phi));
      s.y.push_back(cap.entries[i].ratio * std::sin(cap.entries[i].phi));
    }
    s.x.push_back(s.x.front());
    s.y.push_back(s.y.front());
    (void)first;
    c.series.push_back(s);
  }
  c.legend = LegendPlace::Right;
  both(dir + "/" + cap.name + "_capacity", written, [&](const std::string& p) { write_chart(p, c, 720, 560); });
  return written;
}

}  // namespace poise::viz
