// `poise push SPEC.json`: a push-recovery experiment of the 12-DoF biped (MuJoCo plant, poise::ctrl controller),
// poise-module: sim
// poise-module: viz
// recovered or fell with recovery time, peak CoM excursion, minimum VZMP margin and friction violations; with
// --capacity the largest recoverable push impulse per horizontal direction for each controller (bisection).
#include <algorithm>
#include <filesystem>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "poise/core/limits.hpp"
#include "poise/sim/push_scenario.hpp"
#include "poise/sim/push_spec.hpp"
#include "poise/sim/push_capacity.hpp"
#include "poise/viz/push_figures.hpp"

namespace {

using poise::cli::BadInput;
namespace sim = poise::sim;
namespace ctrl = poise::ctrl;

using nlohmann::json;

// rounded to 1e-9 so that the JSON bytes do not depend on the last bits of a double sum order
double r9(double x) { return std::round(x * 1e9) / 1e9; }

json result_json(const sim::PushResult& r) {
  json j;
  j["format"] = "poise-push-result/1";
  j["name"] = r.name;
  j["controller"] = r.controller;
  j["stance"] = r.stance;
  j["recovered"] = r.recovered;
  j["fell"] = r.recovered ? json(nullptr) : json{{"reason", r.fall_reason}, {"time_s", r9(r.fall_time)}};
  j["recovery_time_s"] = r.recovery_time < 0.0 ? json(nullptr) : json(r9(r.recovery_time));
  j["peak_com_excursion_m"] = r9(r.peak_com_excursion);
  j["min_vzmp_margin_m"] = r9(r.min_vzmp_margin);
  j["friction_violations"] = r.friction_violations;
  j["statics"] = {{"left_strip_at_s", r.statics_left_at < 0.0 ? json(nullptr) : json(r9(r.statics_left_at))},
                  {"samples_outside", r.statics_samples_out}};
  j["impulse_Ns"] = r9(r.impulse);
  j["mass_kg"] = r9(r.mass);
  j["delta_v_mps"] = r9(r.impulse / r.mass);
  j["com_height_m"] = r9(r.com_height);
  j["plant_step_s"] = r9(r.plant_step);
  j["simulated_s"] = r9(r.final_time);
  return j;
}

std::string result_text(const sim::PushResult& r) {
  std::ostringstream os;
  os << std::setprecision(4);
  os << r.name << " (" << r.stance << " stance, controller " << r.controller << "): "
     << (r.recovered ? "recovered" : "FELL (" + r.fall_reason + ")") << "\n";
  if (!r.recovered) os << "  fell at            " << r.fall_time << " s\n";
  os << "  push               " << r.impulse << " N s (dv = I/M = " << r.impulse / r.mass << " m/s, M = " << r.mass
     << " kg)\n";
  os << "  recovery time      ";
  if (r.recovery_time < 0.0) {
    os << "- (momentum not back under the threshold)\n";
  } else {
    os << r.recovery_time << " s after the push start\n";
  }
  os << "  peak CoM excursion " << r.peak_com_excursion << " m\n";
  os << "  min VZMP margin    " << r.min_vzmp_margin << " m (> 0: inside the support polygon)\n";
  os << "  friction violations " << r.friction_violations << " control steps\n";
  os << "  statics link       CoM left the exact equilibrium strip at ";
  if (r.statics_left_at < 0.0) {
    os << "- (never)\n";
  } else {
    os << r.statics_left_at << " s (" << r.statics_samples_out << " samples outside)\n";
  }
  return os.str();
}

json capacity_json(const sim::PushCapacity& c) {
  json j;
  j["format"] = "poise-push-capacity/1";
  j["name"] = c.name;
  j["definition"] = "ratio = largest recovered impulse / (M sqrt(g h_G)) (ours)";
  j["mass_kg"] = r9(c.mass);
  j["com_height_m"] = r9(c.com_height);
  j["reference_Ns"] = r9(c.reference);
  j["push_duration_s"] = r9(c.duration);
  json e = json::array();
  for (const sim::CapacityEntry& x : c.entries) {
    e.push_back({{"controller", ctrl::to_string(x.controller)}, {"phi_rad", r9(x.phi)}, {"impulse_Ns", r9(x.impulse)},
                 {"impulse_fail_Ns", r9(x.impulse_fail)}, {"ratio", r9(x.ratio)}, {"runs", x.runs}});
  }
  j["entries"] = e;
  return j;
}

std::string capacity_text(const sim::PushCapacity& c) {
  std::ostringstream os;
  os << std::setprecision(4);
  os << c.name << ": push capacity (largest recovered impulse per direction; ratio = I / (M sqrt(g h_G)), M = "
     << c.mass << " kg, h_G = " << c.com_height << " m, M sqrt(g h_G) = " << c.reference << " N s)\n";
  os << "  phi [deg]";
  std::vector<std::string> names;
  for (const auto& x : c.entries) {
    const std::string n = ctrl::to_string(x.controller);
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  for (const auto& n : names) os << "  " << std::setw(22) << (n + " I [N s] (ratio)");
  os << "\n";
  const std::size_t per = c.entries.size() / std::max<std::size_t>(names.size(), 1);
  for (std::size_t d = 0; d < per; ++d) {
    os << "  " << std::setw(9) << std::fixed << std::setprecision(1) << c.entries[d].phi * 180.0 / M_PI;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto& x = c.entries[k * per + d];
      std::ostringstream cell;
      cell << std::fixed << std::setprecision(3) << x.impulse << " (" << std::setprecision(2) << x.ratio << ")";
      os << "  " << std::setw(22) << cell.str();
    }
    os << "\n";
  }
  return os.str();
}

struct Options {
  std::string spec, plot, controller;
  bool json = false, capacity = false;
  int directions = 16, threads = 0;
};

void run(const Options& o) {
  sim::PushSpec spec;
  try {
    spec = sim::read_push_spec_file(o.spec);
  } catch (const poise::InputError& e) {
    throw BadInput(e.what());
  }
  for (const std::string& w : spec.warnings) std::cerr << "poise push: warning: " << w << "\n";
  sim::PushScenario& sc = spec.scenario;
  if (!o.controller.empty() && !ctrl::parse_controller_kind(o.controller, sc.controller)) {
    throw BadInput("--controller: expected momentum, posture_hold or capture_point, found '" + o.controller + "'");
  }
  if (!o.plot.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.plot, ec);
    if (ec) throw BadInput("--plot: cannot create directory '" + o.plot + "': " + ec.message());
  }
  if (o.capacity) {
    if (o.directions < 1 || o.directions > poise::limits::max_push_directions) {
      throw BadInput("--directions: expected 1.." + std::to_string(poise::limits::max_push_directions) + ", found " +
                     std::to_string(o.directions));
    }
    unsigned threads = o.threads > 0 ? static_cast<unsigned>(o.threads) : std::max(1u, std::thread::hardware_concurrency());
    if (threads > poise::limits::max_push_threads) {
      throw BadInput("--threads: expected 1.." + std::to_string(poise::limits::max_push_threads) + ", found " +
                     std::to_string(threads));
    }
    const std::vector<ctrl::ControllerKind> kinds{ctrl::ControllerKind::momentum, ctrl::ControllerKind::posture_hold,
                                                  ctrl::ControllerKind::capture_point};
    const sim::PushCapacity cap = sim::push_capacity(sc, kinds, o.directions, threads, 7, [](int done, int total) {
      poise::cli::progress_line("poise push --capacity: " + std::to_string(done) + "/" + std::to_string(total) +
                                    " directions x controllers", done == total);
    });
    if (!o.plot.empty()) {
      for (const std::string& f : poise::viz::write_capacity_figure(cap, o.plot)) std::cerr << "poise push: wrote " << f << "\n";
    }
    if (o.json) {
      std::cout << capacity_json(cap).dump(2) << "\n";
    } else {
      std::cout << capacity_text(cap);
    }
    return;
  }
  const sim::PushResult res = sim::run_push(sc, true, true);
  if (!o.plot.empty()) {
    for (const std::string& f : poise::viz::write_push_figures(sc, res, o.plot)) std::cerr << "poise push: wrote " << f << "\n";
  }
  if (o.json) {
    std::cout << result_json(res).dump(2) << "\n";
  } else {
    std::cout << result_text(res);
  }
  if (!res.recovered) throw poise::cli::ExitStatus{1};
}


void setup(CLI::App& app) {
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "push",
      "Push recovery of a standing biped (poise-push/1 spec; lib/poise/sim/README.md): MuJoCo plant, poise::ctrl "
      "controller. Exit 0 recovered, 1 fell, 2 bad input.");
  cmd->add_option("spec", opts->spec, "push spec (JSON, format poise-push/1)")->required();
  cmd->add_flag("--json", opts->json, "JSON output (deterministic)");
  cmd->add_option("--plot", opts->plot, "write the figures (SVG and PNG) into this directory");
  cmd->add_option("--controller", opts->controller, "override the spec's controller: momentum, posture_hold, capture_point");
  cmd->add_flag("--capacity", opts->capacity,
                "largest recoverable impulse per horizontal direction for each controller (bisection)");
  cmd->add_option("--directions", opts->directions, "--capacity: number of directions (default 16)");
  cmd->add_option("--threads", opts->threads, "--capacity: worker threads (default: all cores)");
  cmd->callback([opts]() { run(*opts); });
}

POISE_REGISTER_COMMAND("push", setup);

}  // namespace
