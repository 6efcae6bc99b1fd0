#include "poise/gait/walker_spec.hpp"

#include <initializer_list>
#include <optional>

#include <nlohmann/json.hpp>
#include "poise/core/constants.hpp"
#include "poise/core/input_file.hpp"
#include "poise/core/limits.hpp"
#include "poise/core/spec_reader.hpp"

namespace poise::gait {

namespace {
using nlohmann::json;

// the walker's own checks on top of the shared ones
struct Reader : SpecReader {
  using SpecReader::SpecReader;

  // a number field, with the alternative KEY_deg in degrees; nullopt when both are absent
  std::optional<double> angle(const json& obj, const std::string& key, const std::string& path) const {
    const bool has_rad = obj.contains(key), has_deg = obj.contains(key + "_deg");
    if (has_rad && has_deg) {
      fail(spec_member(path, key), "either " + key + " or " + key + "_deg", "both");
    }
    if (has_rad) {
      return number(obj.at(key), spec_member(path, key));
    }
    if (has_deg) {
      return number(obj.at(key + "_deg"), spec_member(path, key + "_deg")) * kPi / 180;
    }
    return std::nullopt;
  }

  double positive(const json& obj, const std::string& key, const std::string& path, double def,
                  bool allow_zero = false) const {
    if (!obj.contains(key)) {
      return def;
    }
    const double v = number(obj.at(key), spec_member(path, key));
    if (allow_zero ? v < 0 : v <= 0) {
      fail(spec_member(path, key), allow_zero ? "a number >= 0" : "a positive number", obj.at(key).dump());
    }
    return v;
  }

  std::vector<double> vector(const json& obj, const std::string& key, const std::string& path, int size,
                             double scale) const {
    const json& j = obj.at(key);
    const std::string p = spec_member(path, key);
    if (!j.is_array()) {
      fail(p, "an array of " + std::to_string(size) + " numbers", describe_spec_value(j));
    }
    if (static_cast<int>(j.size()) != size) {
      fail(p, "an array of " + std::to_string(size) + " numbers", "an array of " + std::to_string(j.size()));
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < j.size(); ++i) {
      v.push_back(number(j[i], spec_index(p, i)) * scale);
    }
    return v;
  }
};

KneedParams read_kneed_params(const Reader& rd, const json& doc, std::string& preset) {
  if (!doc.contains("params")) {
    preset = "table-4.1-normal";
    return table41_normal();
  }
  const json& j = doc.at("params");
  if (j.is_string()) {
    preset = j.get<std::string>();
    if (preset == "table-4.1-normal") {
      return table41_normal();
    }
    if (preset == "table-4.1-curved") {
      return table41_curved();
    }
    rd.fail("params", "\"table-4.1-normal\", \"table-4.1-curved\" or an object", describe_spec_value(j));
  }
  if (!j.is_object()) {
    rd.fail("params", "\"table-4.1-normal\", \"table-4.1-curved\" or an object", describe_spec_value(j));
  }
  rd.warn_unknown(j, "params", {"m1", "m2", "m3", "l1", "l2", "l3", "a1", "a2", "a3", "I1", "I2", "I3", "g",
                                "knee_damping", "locked_m", "locked_I", "locked_b"});
  KneedParams d = table41_normal(), p;
  p.m1 = rd.positive(j, "m1", "params", d.m1);
  p.m2 = rd.positive(j, "m2", "params", d.m2);
  p.m3 = rd.positive(j, "m3", "params", d.m3);
  p.l1 = rd.positive(j, "l1", "params", d.l1);
  p.l2 = rd.positive(j, "l2", "params", d.l2);
  p.l3 = rd.positive(j, "l3", "params", d.l3);
  p.a1 = rd.positive(j, "a1", "params", d.a1, true);
  p.a2 = rd.positive(j, "a2", "params", d.a2, true);
  p.a3 = rd.positive(j, "a3", "params", d.a3, true);
  p.I1 = rd.positive(j, "I1", "params", d.I1, true);
  p.I2 = rd.positive(j, "I2", "params", d.I2, true);
  p.I3 = rd.positive(j, "I3", "params", d.I3, true);
  p.g = rd.positive(j, "g", "params", d.g);
  p.knee_damping = rd.positive(j, "knee_damping", "params", d.knee_damping, true);
  p.locked_m = rd.positive(j, "locked_m", "params", p.m1);
  p.locked_I = rd.positive(j, "locked_I", "params", p.I1, true);
  p.locked_b = rd.positive(j, "locked_b", "params", p.l1 - p.a1, true);
  preset.clear();
  return p;
}

Ground read_ground(const Reader& rd, const json& doc) {
  Ground g;
  if (!doc.contains("ground")) {
    return g;
  }
  const json& j = rd.object(doc, "ground", "", true);
  const std::string type = rd.string(j, "type", "ground");
  if (type == "level") {
    rd.warn_unknown(j, "ground", {"type"});
  } else if (type == "incline") {
    rd.warn_unknown(j, "ground", {"type", "slope", "slope_deg", "descending"});
    g.type = GroundType::Incline;
    const auto s = rd.angle(j, "slope", "ground");
    if (!s) {
      rd.fail("ground.slope_deg", "a number (slope_deg or slope)", "nothing (missing field)");
    }
    if (!(*s > 0 && *s < kPi / 4)) {
      rd.fail(j.contains("slope") ? "ground.slope" : "ground.slope_deg", "a slope in (0°, 45°)",
              std::to_string(*s * 180 / kPi) + "°");
    }
    g.slope = *s;
    g.descending = rd.boolean(j, "descending", "ground", true);
  } else if (type == "circle") {
    rd.warn_unknown(j, "ground", {"type", "radius", "side", "thesis_event"});
    g.type = GroundType::Circle;
    if (!j.contains("radius")) {
      rd.fail("ground.radius", "a positive number [m]", "nothing (missing field)");
    }
    g.radius = rd.positive(j, "radius", "ground", 0);
    if (g.radius < 2) {
      rd.fail("ground.radius", "a radius >= 2 m (well above the leg length)", j.at("radius").dump());
    }
    const std::string side = j.contains("side") ? rd.string(j, "side", "ground") : "hill";
    if (side == "hill") {
      g.side = CircleSide::Hill;
    } else if (side == "valley") {
      g.side = CircleSide::Valley;
    } else {
      rd.fail("ground.side", "\"hill\" or \"valley\"", describe_spec_value(j.at("side")));
    }
    g.thesis_circle_event = rd.boolean(j, "thesis_event", "ground", false);
    if (g.thesis_circle_event && g.side != CircleSide::Hill) {
      rd.fail("ground.thesis_event", "false for a valley (the thesis' expression is a hill)", "true");
    }
  } else {
    rd.fail("ground.type", "\"level\", \"incline\" or \"circle\"", describe_spec_value(j.at("type")));
  }
  return g;
}
}  // namespace


WalkerSpec read_walker_spec_string(const std::string& text, const std::string& source_name) {
  WalkerSpec spec;
  spec.source = source_name;
  Reader rd{source_name, &spec.warnings};
  const json doc = rd.parse(text);
  rd.warn_unknown(doc, "", {"format", "name", "model", "params", "ground", "gains", "initial", "steps", "options",
                            "comment"});
  rd.require_format(doc, "poise-walker/1");
  if (doc.contains("name")) {
    spec.name = rd.string(doc, "name", "");
  } else {
    spec.name = spec_file_stem(source_name);
  }
  const std::string model = rd.string(doc, "model", "");
  Walker& w = spec.walker;
  if (model == "kneed") {
    w.model = ModelType::Kneed;
    w.kneed = make_kneed_model(read_kneed_params(rd, doc, spec.params_preset));
    if (!doc.contains("gains")) {
      rd.fail("gains", "an object {\"kp\": ..., \"kd\": ...}", "nothing (missing field)");
    }
    const json& g = rd.object(doc, "gains", "", true);
    rd.warn_unknown(g, "gains", {"kp", "kd"});
    for (const char* k : {"kp", "kd"}) {
      if (!g.contains(k)) {
        rd.fail(std::string("gains.") + k, "a number", "nothing (missing field)");
      }
    }
    w.gains.kp = rd.number(g.at("kp"), "gains.kp");
    w.gains.kd = rd.number(g.at("kd"), "gains.kd");
  } else if (model == "compass") {
    w.model = ModelType::Compass;
    CompassParams p;
    if (doc.contains("params")) {
      const json& j = rd.object(doc, "params", "", true);
      rd.warn_unknown(j, "params", {"m", "mH", "a", "b", "g"});
      p.m = rd.positive(j, "m", "params", p.m, true);
      p.mH = rd.positive(j, "mH", "params", p.mH, true);
      p.a = rd.positive(j, "a", "params", p.a);
      p.b = rd.positive(j, "b", "params", p.b);
      p.g = rd.positive(j, "g", "params", p.g);
      if (p.m + p.mH <= 0) {
        rd.fail("params", "a positive total mass (m or mH > 0)", "m = mH = 0");
      }
    }
    w.compass = make_compass_model(p);
  } else if (model == "simplest") {
    w.model = ModelType::Simplest;
    if (doc.contains("params")) {
      const json& j = rd.object(doc, "params", "", true);
      rd.warn_unknown(j, "params", {"slope", "slope_deg"});
      const auto s = rd.angle(j, "slope", "params");
      if (s) {
        if (!(*s > 0 && *s < 0.2)) {
          rd.fail(j.contains("slope") ? "params.slope" : "params.slope_deg", "a slope in (0, 0.2) rad",
                  std::to_string(*s) + " rad");
        }
        w.simplest.slope = *s;
      }
    }
    if (doc.contains("ground")) {
      rd.warn("ground", "ignored for the simplest walker (its slope is params.slope)");
    }
  } else {
    rd.fail("model", "\"kneed\", \"compass\" or \"simplest\"", describe_spec_value(doc.at("model")));
  }
  if (w.model != ModelType::Simplest) {
    w.ground = read_ground(rd, doc);
  }
  if (w.model != ModelType::Kneed && doc.contains("gains")) {
    rd.warn("gains", "ignored (kneed walker only)");
  }

  if (doc.contains("initial")) {
    const json& j = rd.object(doc, "initial", "", true);
    rd.warn_unknown(j, "initial", {"theta", "theta_deg", "theta_dot", "theta_dot_deg"});
    const int n = w.model == ModelType::Kneed ? 3 : 2;
    WalkState s;
    for (const std::string key : {"theta", "theta_dot"}) {
      const bool r = j.contains(key), d = j.contains(key + "_deg");
      if (r == d) {
        rd.fail("initial." + key, "exactly one of " + key + " [rad] or " + key + "_deg",
                r ? "both" : "nothing (missing field)");
      }
      const std::vector<double> v = rd.vector(j, r ? key : key + "_deg", "initial", n, r ? 1.0 : kPi / 180);
      VecN x(n);
      for (int i = 0; i < n; ++i) {
        x(i) = v[i];
      }
      (key == "theta" ? s.theta : s.theta_dot) = x;
    }
    spec.initial = s;
  }
  if (doc.contains("steps")) {
    const json& j = doc.at("steps");
    if (!j.is_number_integer() || (j.is_number_unsigned() && j.get<unsigned long long>() > limits::max_walk_steps) ||
        j.get<long long>() < 0 || j.get<long long>() > limits::max_walk_steps) {
      rd.fail("steps", "an integer in [0, " + std::to_string(limits::max_walk_steps) + "]", describe_spec_value(j));
    }
    spec.steps = j.get<int>();
  }
  if (doc.contains("options")) {
    const json& j = rd.object(doc, "options", "", true);
    rd.warn_unknown(j, "options", {"abs_tol", "rel_tol", "max_dt", "event_tol", "t_max", "hip_min_fraction",
                                   "sample_dt"});
    StepOptions& o = spec.options;
    o.ode.abs_tol = rd.positive(j, "abs_tol", "options", o.ode.abs_tol);
    o.ode.rel_tol = rd.positive(j, "rel_tol", "options", o.ode.rel_tol);
    o.ode.max_dt = rd.positive(j, "max_dt", "options", o.ode.max_dt);
    o.ode.event_tol = rd.positive(j, "event_tol", "options", o.ode.event_tol);
    o.ode.t_max = rd.positive(j, "t_max", "options", o.ode.t_max);
    o.hip_min_fraction = rd.positive(j, "hip_min_fraction", "options", o.hip_min_fraction, true);
    o.sample_dt = rd.positive(j, "sample_dt", "options", o.sample_dt);
    // below these the adaptive integrator cannot finish a phase in bounded work
    auto at_least = [&](const char* key, double value, double min, const char* unit) {
      if (j.contains(key) && value < min) {
        rd.fail(spec_member("options", key), "a number >= " + spec_number_text(min) + unit + " (limit)", j.at(key).dump());
      }
    };
    at_least("abs_tol", o.ode.abs_tol, limits::min_ode_tolerance, "");
    at_least("rel_tol", o.ode.rel_tol, limits::min_ode_tolerance, "");
    at_least("event_tol", o.ode.event_tol, limits::min_ode_tolerance, " s");
    at_least("max_dt", o.ode.max_dt, limits::min_ode_max_dt, " s");
    if (j.contains("t_max") && o.ode.t_max > limits::max_ode_t_max) {
      rd.fail("options.t_max", "a number <= " + spec_number_text(limits::max_ode_t_max) + " s (limit)", j.at("t_max").dump());
    }
    if (o.ode.t_max / o.ode.max_dt > limits::max_ode_steps) {
      rd.fail(j.contains("max_dt") ? "options.max_dt" : "options.t_max",
              "t_max / max_dt <= " + spec_number_text(limits::max_ode_steps) + " integrator steps per phase (limit)",
              spec_number_text(o.ode.t_max) + " s / " + spec_number_text(o.ode.max_dt) + " s");
    }
  }
  return spec;
}


WalkerSpec read_walker_spec_file(const std::string& path) {
  return read_walker_spec_string(read_input_file(path, "a readable walker spec file"), path);
}


void check_walk_budget(const WalkerSpec& spec, int steps, bool record) {
  if (steps < 0 || steps > limits::max_walk_steps) {
    throw InputError(spec.source, "steps", "an integer in [0, " + std::to_string(limits::max_walk_steps) + "]",
                     std::to_string(steps));
  }
  // a phase ends by t_max at the latest: two phases per step bound the recorded model time
  const double samples = 2.0 * steps * spec.options.ode.t_max / spec.options.sample_dt;
  if (record && samples > limits::max_walk_samples) {
    throw InputError(spec.source, "options.sample_dt",
                     "at most " + spec_number_text(limits::max_walk_samples) + " recorded samples (steps x 2 x t_max / sample_dt "
                     "with --svg): sample_dt >= " + spec_number_text(2.0 * steps * spec.options.ode.t_max / limits::max_walk_samples) +
                         " s for " + std::to_string(steps) + " steps",
                     spec_number_text(spec.options.sample_dt) + " s");
  }
}


WalkState initial_state(const WalkerSpec& spec) {
  return spec.initial ? *spec.initial : default_initial_state(spec.walker);
}

}  // namespace poise::gait
