// `poise walk SPEC.json [--steps N] [--limit-cycle] [--json] [--svg DIR]`: simulates a walker spec (kneed
// biped of thesis ch. 4, compass gait, simplest walker) step by step; optionally finds its period-one limit
// cycle and Floquet multipliers, and writes the gait figures.
// poise-module: gait
// poise-module: viz
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "poise/core/check.hpp"
#include "poise/gait/limit_cycle.hpp"
#include "poise/gait/walker_spec.hpp"
#include "poise/viz/walk_figures.hpp"

namespace {

namespace gait = poise::gait;

struct WalkCliOptions {
  std::string spec, svg_dir, prefix, title;
  int steps = -1;
  bool limit_cycle = false, json = false;
  std::string hip_rate, kp, kd;  // empty: not given
  int phase_step = 1;
  int period = 1;
};

gait::WalkerSpec load_spec(const std::string& path) {
  try {
    gait::WalkerSpec s = gait::read_walker_spec_file(path);
    for (const std::string& w : s.warnings) {
      std::cerr << "poise: warning: " << w << "\n";
    }
    return s;
  } catch (const poise::InputError& e) {
    throw poise::cli::BadInput(e.what());
  }
}

// an optional numeric option: nullopt when not given, else finite and of magnitude <= 1e6 (gains [N m/rad],
// rates [rad/s]: far beyond any walking gait)
std::optional<double> option_number(const std::string& text, const std::string& option) {
  if (text.empty()) {
    return std::nullopt;
  }
  return poise::cli::parse_finite(text, option, 1e6);
}

std::string num(double v, int prec = 6) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

nlohmann::json limit_cycle_json(const gait::LimitCycle& lc) {
  nlohmann::json j;
  j["applicable"] = lc.applicable;
  j["converged"] = lc.converged;
  if (!lc.converged) {
    j["message"] = lc.message;
    return j;
  }
  const gait::CycleStatistics t = gait::cycle_statistics(lc);
  j["steps_per_cycle"] = lc.steps.size();
  j["cycle_steps"] = nlohmann::json::array();
  for (const auto& s : lc.steps) {
    j["cycle_steps"].push_back({{"time", s.time}, {"length", s.length}});
  }
  j["period"] = lc.period;
  j["step_length"] = t.mean_step_length;
  if (!std::isnan(lc.step.knee_strike)) {
    j["knee_strike"] = lc.step.knee_strike;
  }
  j["state"] = {{"theta", std::vector<double>(lc.state.theta.data(), lc.state.theta.data() + lc.state.theta.size())},
                {"theta_dot", std::vector<double>(lc.state.theta_dot.data(),
                                                  lc.state.theta_dot.data() + lc.state.theta_dot.size())}};
  j["floquet"] = nlohmann::json::array();
  for (const auto& l : lc.floquet) {
    j["floquet"].push_back({{"re", l.real()}, {"im", l.imag()}, {"abs", std::abs(l)}});
  }
  j["clearance"] = t.clearance;
  j["hip_vx"] = {t.hip_vx_min, t.hip_vx_max};
  j["mean_speed"] = t.mean_speed;
  if (!std::isnan(lc.step.knee_strike)) {
    j["power_repo"] = t.power_repo;
    j["power_hip"] = t.power_hip;
    j["hip_work_per_step"] = t.hip_work_per_step;
  }
  j["max_abs"] = lc.max_abs;
  j["stable"] = lc.stable;
  j["residual"] = lc.residual;
  return j;
}

void run_walk(const WalkCliOptions& o) {
  gait::WalkerSpec spec = load_spec(o.spec);
  const int steps = o.steps >= 0 ? o.steps : spec.steps;
  gait::WalkState init = gait::initial_state(spec);
  const std::optional<double> hip_rate = option_number(o.hip_rate, "--hip-rate"), kp = option_number(o.kp, "--kp"),
                              kd = option_number(o.kd, "--kd");
  if (hip_rate) {
    init.theta_dot(0) = *hip_rate;
  }
  if (kp || kd) {
    if (spec.walker.model != gait::ModelType::Kneed) {
      throw poise::cli::BadInput("--kp/--kd: expected a kneed walker spec, found model \"" +
                                 gait::to_string(spec.walker.model) + "\"");
    }
    spec.walker.gains.kp = kp.value_or(spec.walker.gains.kp);
    spec.walker.gains.kd = kd.value_or(spec.walker.gains.kd);
  }
  gait::StepOptions opt = spec.options;
  opt.record = !o.svg_dir.empty();
  try {
    gait::check_walk_budget(spec, steps, opt.record);
  } catch (const poise::InputError& e) {
    throw poise::cli::BadInput(e.what());
  }
  const gait::WalkResult w = gait::walk(spec.walker, init, steps, opt);
  const bool simplest = spec.walker.model == gait::ModelType::Simplest;

  gait::LimitCycle lc;
  if (o.limit_cycle) {
    gait::LimitCycleOptions lo;
    lo.step = spec.options;
    lo.warmup_steps = 10;
    lo.period = o.period;
    lc = gait::find_limit_cycle(spec.walker, init, lo);
  }

  std::vector<std::string> figures;
  if (!o.svg_dir.empty()) {
    std::filesystem::create_directories(o.svg_dir);
    const std::string prefix = o.prefix.empty() ? spec.name : o.prefix;
    const std::string title = o.title.empty() ? spec.name : o.title;
    try {
      figures = poise::viz::write_walk_figures(o.svg_dir, prefix, spec.walker, w, o.phase_step, title);
    } catch (const poise::InvalidArgument& e) {
      throw poise::cli::BadInput(std::string("--svg: ") + e.what());
    }
  }

  if (o.json) {
    nlohmann::json j;
    j["name"] = spec.name;
    j["model"] = gait::to_string(spec.walker.model);
    if (!simplest) {
      j["ground"] = gait::describe(spec.walker.ground);
    }
    j["units"] = simplest ? "nondimensional (g = l = 1)" : "SI";
    j["steps"] = nlohmann::json::array();
    for (const auto& s : w.steps) {
      nlohmann::json r{{"time", s.time}, {"length", s.length}, {"clearance", s.clearance},
                       {"hip_vx_min", s.hip_vx_min}, {"hip_vx_max", s.hip_vx_max}};
      r["knee_strike"] = std::isnan(s.knee_strike) ? nlohmann::json(nullptr) : nlohmann::json(s.knee_strike);
      if (spec.walker.model == gait::ModelType::Kneed) {
        r["work_repo"] = s.work_repo;
        r["work_hip_abs"] = s.work_hip_abs;
        r["work_hip"] = s.work_hip;
      }
      r["contact"] = {s.p_WS_next.x(), s.p_WS_next.y()};
      j["steps"].push_back(r);
    }
    j["fell"] = w.fell;
    j["fall_reason"] = gait::to_string(w.fall);
    if (spec.walker.model == gait::ModelType::Kneed) {
      j["actuation_power"] = {{"repo_formula", w.power_repo}, {"hip_abs", w.power_hip}};
    }
    j["limit_cycle"] = o.limit_cycle ? limit_cycle_json(lc) : nlohmann::json(nullptr);
    if (!figures.empty()) {
      j["figures"] = figures;
    }
    std::cout << j.dump(2) << "\n";
  } else {
    const std::string tu = simplest ? "" : " s", lu = simplest ? "" : " m";
    std::cout << spec.name << ": " << gait::to_string(spec.walker.model) << " walker";
    if (!simplest) {
      std::cout << " on " << gait::describe(spec.walker.ground);
    } else {
      std::cout << " on slope " << spec.walker.simplest.slope << " rad (nondimensional units)";
    }
    if (spec.walker.model == gait::ModelType::Kneed) {
      std::cout << ", kp = " << spec.walker.gains.kp << ", kd = " << spec.walker.gains.kd;
    }
    std::cout << "\n";
    std::cout << " step  knee strike   step time   step length   clearance   hip vx min..max\n";
    for (std::size_t k = 0; k < w.steps.size(); ++k) {
      const auto& s = w.steps[k];
      std::printf("%5zu  %11s  %10s  %12s  %10s   %s .. %s\n", k + 1,
                  std::isnan(s.knee_strike) ? "-" : num(s.knee_strike).c_str(), num(s.time).c_str(),
                  num(s.length).c_str(), num(s.clearance, 4).c_str(), num(s.hip_vx_min, 3).c_str(),
                  num(s.hip_vx_max, 3).c_str());
    }
    std::cout << (w.fell ? "FELL in step " + std::to_string(w.fall_step + 1) + " (" + gait::to_string(w.fall) + ")"
                         : "walked " + std::to_string(w.steps.size()) + " steps")
              << "\n";
    if (spec.walker.model == gait::ModelType::Kneed && !w.steps.empty()) {
      std::cout << "actuation power: " << num(w.power_repo, 4) << " W (thesis formula sum|u dθ2/dt|dt / t), "
                << num(w.power_hip, 4) << " W (physical |u (dθ1/dt - dθ2/dt)|)\n";
    }
    if (o.limit_cycle) {
      if (!lc.converged) {
        std::cout << "limit cycle: " << lc.message << "\n";
      } else {
        std::cout << "limit cycle: period " << num(lc.period) << tu;
        if (lc.steps.size() > 1) {
          std::cout << " (" << lc.steps.size() << " steps:";
          for (const auto& s : lc.steps) {
            std::cout << " " << num(s.time) << tu << "/" << num(s.length) << lu;
          }
          std::cout << ")";
        }
        std::cout << ", first step length " << num(lc.step.length) << lu;
        if (!std::isnan(lc.step.knee_strike)) {
          std::cout << ", knee strike " << num(lc.step.knee_strike) << tu;
        }
        const gait::CycleStatistics t = gait::cycle_statistics(lc);
        std::cout << "\n  mean speed " << num(t.mean_speed, 4) << (simplest ? "" : " m/s")
                  << ", max clearance " << num(t.clearance, 5) << lu << ", hip vx " << num(t.hip_vx_min, 4)
                  << " .. " << num(t.hip_vx_max, 4);
        if (!std::isnan(lc.step.knee_strike)) {
          std::cout << "\n  actuation power " << num(t.power_repo, 4) << " W (thesis formula), "
                    << num(t.power_hip, 4) << " W (physical), net hip work " << num(t.hip_work_per_step, 4)
                    << " J/step";
        }
        std::cout << "\n  Floquet multipliers |λ|:";
        for (const auto& l : lc.floquet) {
          std::cout << " " << num(std::abs(l), 4);
        }
        std::cout << "\n  " << (lc.stable ? "stable" : "UNSTABLE") << " (max |λ| = " << num(lc.max_abs, 4)
                  << "), Newton residual " << lc.residual << "\n";
      }
    }
    for (const auto& f : figures) {
      std::cout << "wrote " << f << "\n";
    }
  }
  if (w.fell || (o.limit_cycle && lc.applicable && !(lc.converged && lc.stable))) {
    throw poise::cli::ExitStatus{1};
  }
}

void setup_walk(CLI::App& app) {
  auto o = std::make_shared<WalkCliOptions>();
  auto* cmd = app.add_subcommand(
      "walk",
      "simulate a walker spec (kneed biped, compass gait, simplest walker) step by step; exit 1 if it falls "
      "or, with --limit-cycle, has no stable period-one cycle (where one can exist: not on circles)");
  cmd->add_option("SPEC", o->spec, "walker spec (poise-walker/1 JSON, see lib/poise/gait/README.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--steps", o->steps, "number of steps (half cycles) to simulate; default: the spec's steps")
      ->check(CLI::Range(0, 100000));
  cmd->add_flag("--limit-cycle", o->limit_cycle,
                "also find the period-one limit cycle (Newton on the step-to-step map, after 10 warm-up steps) "
                "and its Floquet multipliers");
  cmd->add_flag("--json", o->json, "print JSON: {steps: [{time, knee_strike, length, clearance, ...}], fell, "
                                   "limit_cycle: {period, step_length, floquet, stable}}");
  cmd->add_option("--period", o->period,
                  "steps per cycle for --limit-cycle (2: a period-two gait, fixed point of the two-step map)")
      ->check(CLI::Range(1, 16));
  cmd->add_option("--svg", o->svg_dir,
                  "write the gait figures (stick diagram, phase planes, step length, clearance, hip velocity) "
                  "as SVG into this directory");
  cmd->add_option("--prefix", o->prefix, "file-name prefix of the figures; default: the spec's name");
  cmd->add_option("--title", o->title, "figure title; default: the spec's name");
  cmd->add_option("--phase-step", o->phase_step, "1-based step drawn in the phase planes (default 1)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--hip-rate", o->hip_rate,
                  "override the initial stance-leg (hip joint) rate dθ1/dt(0) [rad/s] (thesis Figs 4.26-4.33)");
  cmd->add_option("--kp", o->kp, "override the spec's proportional hip gain kp [N m/rad] (kneed only)");
  cmd->add_option("--kd", o->kd, "override the spec's derivative hip gain kd [N m s/rad] (kneed only)");
  cmd->callback([o] {
    WalkCliOptions c = *o;
    c.phase_step = std::max(0, o->phase_step - 1);
    run_walk(c);
  });
}

}  // namespace

POISE_REGISTER_COMMAND("walk", setup_walk);
