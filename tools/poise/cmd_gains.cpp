// `poise gains SPEC.json --kp a:b:n --kd c:d:m`: the thesis' gain search (Fig. 4.4 flow chart; Tables 4.3,
// 4.4) for the kneed walker of the spec: every (kp, kd) — and optionally every initial hip rate — is walked
// for a number of steps on std::thread workers; prints the feasible region and the actuation powers (issue 6).
// poise-module: gait
// poise-module: viz
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_input.hpp"
#include "command.hpp"
#include "poise/core/check.hpp"
#include "poise/gait/gains_search.hpp"
#include "poise/viz/chart.hpp"
#include "poise/gait/walker_spec.hpp"

namespace {

namespace gait = poise::gait;
namespace viz = poise::viz;

struct GainsCliOptions {
  std::string spec, kp, kd, hip_rate, svg, title;
  int steps = -1;
  int threads = 0;
  bool json = false, quiet = false;
};

gait::GridRange parse_range(const std::string& text, const std::string& option) {
  // a:b:n
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = text.find(':', start);
    parts.push_back(text.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) {
      break;
    }
    start = c + 1;
  }
  auto bad = [&](const std::string& found) {
    return poise::cli::BadInput(option + ": expected a:b:n (from a to b in n values, n >= 1), found " + found);
  };
  if (parts.size() != 3) {
    throw bad("\"" + text + "\"");
  }
  gait::GridRange r;
  try {
    std::size_t used = 0;
    r.min = std::stod(parts[0], &used);
    if (used != parts[0].size()) {
      throw bad("\"" + parts[0] + "\" as a");
    }
    r.max = std::stod(parts[1], &used);
    if (used != parts[1].size()) {
      throw bad("\"" + parts[1] + "\" as b");
    }
    r.n = std::stoi(parts[2], &used);
    if (used != parts[2].size() || r.n < 1 || r.n > 10000) {
      throw bad("\"" + parts[2] + "\" as n");
    }
  } catch (const std::logic_error&) {
    throw bad("\"" + text + "\"");
  }
  if (!std::isfinite(r.min) || !std::isfinite(r.max) || (r.n > 1 && !(r.max > r.min))) {
    throw bad("\"" + text + "\" (need finite a < b when n > 1)");
  }
  return r;
}

void run_gains(const GainsCliOptions& o) {
  gait::WalkerSpec spec;
  try {
    spec = gait::read_walker_spec_file(o.spec);
  } catch (const gait::SpecError& e) {
    throw poise::cli::BadInput(e.what());
  }
  for (const std::string& w : spec.warnings) {
    std::cerr << "poise: warning: " << w << "\n";
  }
  if (spec.walker.model != gait::ModelType::Kneed) {
    throw poise::cli::BadInput(o.spec + ": model: expected \"kneed\" (gains are the kneed walker's hip feedback), found \"" +
                               gait::to_string(spec.walker.model) + "\"");
  }
  gait::GainsGrid grid;
  grid.kp = parse_range(o.kp, "--kp");
  grid.kd = parse_range(o.kd, "--kd");
  if (!o.hip_rate.empty()) {
    const gait::GridRange r = parse_range(o.hip_rate, "--hip-rate");
    for (int i = 0; i < r.n; ++i) {
      grid.hip_rates.push_back(r.value(i));
    }
  }
  const int steps = o.steps > 0 ? o.steps : spec.steps;
  if (steps < 1) {
    throw poise::cli::BadInput(o.spec + ": steps: expected at least 1 step for a gain search, found 0");
  }
  const int threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  const gait::GainsResult res =
      gait::gains_search(spec.walker, gait::initial_state(spec), grid, steps, spec.options, threads,
                         o.quiet ? std::function<void(int, int)>() : [](int done, int total) {
                           poise::cli::ProgressBar("gains", true)(static_cast<std::size_t>(done),
                                                                  static_cast<std::size_t>(total));
                         });

  if (!o.svg.empty()) {
    viz::Chart p;
    p.title = (o.title.empty() ? spec.name : o.title) + ": gains that walk " + std::to_string(steps) + " steps";
    p.x_label = "kp [N m/rad]";
    p.y_label = "kd [N m s/rad]";
    p.headroom = 0.15;
    viz::Series ok, bad;
    ok.label = "walks";
    ok.colour = viz::palette(2);
    bad.label = "falls";
    bad.colour = viz::palette(5);
    ok.style = bad.style = viz::Series::Style::Markers;
    for (const auto& c : res.cells) {
      auto& s = c.walked ? ok : bad;
      s.x.push_back(c.kp);
      s.y.push_back(c.kd);
    }
    p.series = {bad, ok};
    try {
      viz::write_chart(o.svg, p);
    } catch (const poise::InvalidArgument& e) {
      throw poise::cli::BadInput(std::string("--svg: ") + e.what());
    }
  }

  if (o.json) {
    nlohmann::json j;
    j["name"] = spec.name;
    j["ground"] = gait::describe(spec.walker.ground);
    j["steps"] = steps;
    j["feasible"] = res.feasible;
    j["total"] = res.cells.size();
    if (res.feasible > 0) {
      j["kp_range"] = {res.kp_min, res.kp_max};
      j["kd_range"] = {res.kd_min, res.kd_max};
    }
    j["cells"] = nlohmann::json::array();
    for (const auto& c : res.cells) {
      j["cells"].push_back({{"kp", c.kp}, {"kd", c.kd}, {"hip_rate", c.hip_rate}, {"walked", c.walked},
                            {"steps_walked", c.steps_walked}, {"fall_reason", gait::to_string(c.fall)},
                            {"power_repo", c.power_repo}, {"power_hip", c.power_hip},
                            {"last_step_time", c.last_step_time}, {"step_time_change", c.step_time_change},
                            {"mean_speed", c.mean_speed}});
    }
    std::cout << j.dump(2) << "\n";
    return;
  }

  std::cout << spec.name << ": kneed walker on " << gait::describe(spec.walker.ground) << ", " << steps
            << " steps per cell, " << res.cells.size() << " cells on " << threads << " threads\n";
  std::cout << "feasible (walks all steps): " << res.feasible << " of " << res.cells.size() << "\n";
  if (res.feasible > 0) {
    std::cout << "  kp in [" << res.kp_min << ", " << res.kp_max << "], kd in [" << res.kd_min << ", " << res.kd_max
              << "] (bounding box of the feasible cells)\n";
  }
  // map: rows kd (top = largest), columns kp; '#' walks (best hip rate), '.' falls
  const int nr = std::max<int>(1, static_cast<int>(grid.hip_rates.size()));
  std::cout << "map (columns kp " << grid.kp.min << " .. " << grid.kp.max << ", rows kd " << grid.kd.max << " .. "
            << grid.kd.min << "; # walks, . falls):\n";
  for (int ikd = grid.kd.n - 1; ikd >= 0; --ikd) {
    std::ostringstream row;
    row << std::setw(8) << std::fixed << std::setprecision(3) << grid.kd.value(ikd) << " |";
    for (int ikp = 0; ikp < grid.kp.n; ++ikp) {
      bool any = false;
      for (int ir = 0; ir < nr; ++ir) {
        any = any || res.cells[(ikp * grid.kd.n + ikd) * nr + ir].walked;
      }
      row << (any ? '#' : '.');
    }
    std::cout << row.str() << "\n";
  }
  // the thesis' Table 4.4: actuation powers of the walking cells
  if (res.feasible > 0) {
    double pmin = 1e300, pmax = 0, hmin = 1e300, hmax = 0;
    for (const auto& c : res.cells) {
      if (c.walked) {
        pmin = std::min(pmin, c.power_repo);
        pmax = std::max(pmax, c.power_repo);
        hmin = std::min(hmin, c.power_hip);
        hmax = std::max(hmax, c.power_hip);
      }
    }
    std::cout << "actuation power of the walking cells: " << pmin << " .. " << pmax
              << " W (thesis formula), " << hmin << " .. " << hmax << " W (physical |u (dθ1/dt - dθ2/dt)|)\n";
  }
  if (!o.svg.empty()) {
    std::cout << "wrote " << o.svg << "\n";
  }
}

void setup_gains(CLI::App& app) {
  auto o = std::make_shared<GainsCliOptions>();
  auto* cmd = app.add_subcommand(
      "gains", "search the hip-feedback gains (kp, kd) of a kneed walker spec for walking that does not fall "
               "(thesis Fig. 4.4, Tables 4.3 and 4.4); multithreaded, progress bar on stderr");
  cmd->add_option("SPEC", o->spec, "kneed walker spec (poise-walker/1 JSON); its gains are ignored")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--kp", o->kp, "proportional gain range a:b:n (n values from a to b) [N m/rad]")->required();
  cmd->add_option("--kd", o->kd, "derivative gain range c:d:m [N m s/rad]")->required();
  cmd->add_option("--hip-rate", o->hip_rate,
                  "also scan the initial hip joint rate dθ1/dt(0), range a:b:n [rad/s]; default: the spec's");
  cmd->add_option("--steps", o->steps, "steps (half cycles) each cell must walk; default: the spec's steps")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--threads", o->threads, "worker threads; default: all hardware threads")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--json", o->json, "print every cell as JSON instead of the map");
  cmd->add_option("--svg", o->svg, "also draw the feasible region (kp, kd) into this SVG file");
  cmd->add_option("--title", o->title, "title of the --svg figure; default: the spec's name");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress bar");
  cmd->callback([o] { run_gains(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("gains", setup_gains);
