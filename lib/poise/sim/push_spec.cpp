#include "poise/sim/push_spec.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <nlohmann/json.hpp>

#include "poise/core/check.hpp"
#include "poise/core/input_file.hpp"
#include "poise/core/limits.hpp"
#include "poise/core/spec_reader.hpp"
#include "poise/dyn/model_io.hpp"

namespace poise::sim {

namespace {
using nlohmann::json;

// limits (core/limits.hpp, README of the module): checked before the model is loaded or anything is simulated
constexpr double kMaxDuration = limits::max_push_sim_duration;
constexpr double kMaxPlantSteps = limits::max_push_plant_steps;
constexpr double kMaxForce = limits::max_push_force;
constexpr std::size_t kMaxKappaSteps = limits::max_push_kappa_steps;
constexpr std::size_t kMaxPosture = limits::max_push_posture_joints;
constexpr std::size_t kMaxText = limits::max_push_text;

std::string join(const std::string& path, const std::string& key) { return spec_member(path, key); }
std::string idx(const std::string& path, std::size_t i) { return spec_index(path, i); }
std::string describe(const json& j) { return describe_spec_value(j); }
std::string fmt(double x) { return spec_number_text(x); }

// the shared checks under the names this reader uses; strings are of 1..kMaxText characters
struct Reader : SpecReader {
  using SpecReader::SpecReader;

  void known(const json& obj, const std::string& path, std::initializer_list<const char*> keys) const {
    warn_unknown(obj, path, keys);
  }
  double number(const json& j, const std::string& path, double lo, double hi, bool open_lo = false) const {
    return number_in(j, path, lo, hi, open_lo);
  }
  double number(const json& obj, const std::string& key, const std::string& path, double def, double lo, double hi,
                bool open_lo = false) const {
    return number_in(obj, key, path, def, lo, hi, open_lo);
  }
  std::string text(const json& j, const std::string& path) const { return string(j, path, kMaxText); }
  std::string text(const json& obj, const std::string& key, const std::string& path) const {
    return string(obj, key, path, kMaxText);
  }
};

bool exists(const std::string& p) { return static_cast<bool>(std::ifstream(p)); }

// relative to the spec's directory; else under $POISE_MODELS (default /work/shared/models) by the part after
// the last "models/"
std::string resolve_model(const std::string& given, const std::string& base_dir) {
  if (!given.empty() && given[0] == '/') return given;
  const std::string local = (base_dir.empty() ? std::string(".") : base_dir) + "/" + given;
  if (exists(local)) return local;
  const std::size_t m = given.rfind("models/");
  if (m != std::string::npos) {
    const char* env = std::getenv("POISE_MODELS");
    const std::string root = env && *env ? env : "/work/shared/models";
    const std::string alt = root + "/" + given.substr(m + 7);
    if (exists(alt)) return alt;
  }
  return local;
}

int joint_of(const dyn::Model& model, const std::string& name) {
  for (int i = model.num_floating; i < model.nv(); ++i) {
    if (model.links[i].joint_name == name) return i;
  }
  return -1;
}

}  // namespace

PushSpec read_push_spec_string(const std::string& text, const std::string& source, const std::string& base_dir) {
  PushSpec spec;
  Reader r{source, &spec.warnings};
  if (text.size() > (1u << 24)) r.fail("", "a spec of at most 16 MiB", std::to_string(text.size()) + " bytes");
  const json doc = r.parse(text);
  r.known(doc, "", {"format", "name", "description", "model", "stance", "push", "controller", "simulation", "fall",
                    "recovery", "statics"});
  r.require_format(doc, "poise-push/1");
  PushScenario& sc = spec.scenario;
  if (doc.contains("name")) sc.name = r.text(doc.at("name"), "name");
  if (doc.contains("description") && !doc.at("description").is_string()) {
    r.fail("description", "a string", describe(doc.at("description")));
  }

  // simulation first: the push is checked against its duration
  const json& sim = r.object(doc, "simulation", "", false);
  r.known(sim, "simulation", {"duration", "plant_step_max"});
  sc.duration = r.number(sim, "duration", "simulation", 3.0, 0.0, kMaxDuration, true);
  sc.plant_step_max = r.number(sim, "plant_step_max", "simulation", 0.002, 1e-5, 0.002);
  if (sc.duration / sc.plant_step_max > kMaxPlantSteps) {
    r.fail("simulation.plant_step_max", "at most " + fmt(kMaxPlantSteps) + " plant steps in the run",
           fmt(sc.duration / sc.plant_step_max));
  }

  // controller
  const json& c = r.object(doc, "controller", "", false);
  r.known(c, "controller", {"kind", "kp", "kd", "kappa", "clamp", "friction_margin", "mu", "angular_gain",
                            "active_time", "capture_gain", "rate"});
  if (c.contains("kind")) {
    const std::string k = r.text(c.at("kind"), "controller.kind");
    if (!ctrl::parse_controller_kind(k, sc.controller)) {
      r.fail("controller.kind", "\"momentum\", \"posture_hold\" or \"capture_point\"", describe(c.at("kind")));
    }
  }
  ctrl::PushControlParams& p = sc.params;
  p.ctc.kp = r.number(c, "kp", "controller", 10.0, 0.0, 1e4, true);
  p.ctc.kd = r.number(c, "kd", "controller", 2.0 * std::sqrt(10.0), 0.0, 1e4);
  if (c.contains("kappa")) {
    const json& k = c.at("kappa");
    if (!k.is_array() || k.empty() || k.size() > kMaxKappaSteps) {
      r.fail("controller.kappa", "an array of 1.." + std::to_string(kMaxKappaSteps) + " [t_from, kappa] pairs",
             describe(k) + (k.is_array() ? " of " + std::to_string(k.size()) : std::string()));
    }
    p.kappa.clear();
    for (std::size_t i = 0; i < k.size(); ++i) {
      const std::string path = idx("controller.kappa", i);
      if (!k[i].is_array() || k[i].size() != 2) r.fail(path, "a pair [t_from s, kappa rad/s]", describe(k[i]));
      ctrl::KappaStep st;
      st.t_from = r.number(k[i][0], idx(path, 0), 0.0, kMaxDuration);
      st.kappa = r.number(k[i][1], idx(path, 1), -100.0, 100.0);
      if (i > 0 && st.t_from <= p.kappa.back().t_from) {
        r.fail(idx(path, 0), "t_from increasing (> " + fmt(p.kappa.back().t_from) + ")", fmt(st.t_from));
      }
      p.kappa.push_back(st);
    }
  }
  p.clamp = r.number(c, "clamp", "controller", 0.2, 0.0, 100.0);
  p.friction_margin = r.number(c, "friction_margin", "controller", 0.15, 0.0, 1000.0);
  p.angular_gain = r.number(c, "angular_gain", "controller", 0.0, 0.0, 1.0);
  p.active_time = r.number(c, "active_time", "controller", 10.0, 0.0, 1e4);
  p.capture_gain = r.number(c, "capture_gain", "controller", 1.0, 0.0, 10.0);
  const double rate = r.number(c, "rate", "controller", 240.0, limits::min_push_control_rate, limits::max_push_control_rate);
  p.control_period = 1.0 / rate;

  // push
  const json& push = r.object(doc, "push", "", true);
  r.known(push, "push", {"force", "start", "duration", "at"});
  if (push.contains("at")) {
    const std::string at = r.text(push.at("at"), "push.at");
    if (at == "base_com") {
      sc.push_point = PushScenario::PushPoint::base_com;
    } else if (at == "base_origin") {
      sc.push_point = PushScenario::PushPoint::base_origin;
    } else {
      r.fail("push.at", "\"base_com\" or \"base_origin\"", describe(push.at("at")));
    }
  }
  if (!push.contains("force")) r.fail("push.force", "[fx, fy, fz] in N (W)", "nothing (missing field)");
  const json& f = push.at("force");
  if (!f.is_array() || f.size() != 3) r.fail("push.force", "[fx, fy, fz] in N (W)", describe(f));
  for (int i = 0; i < 3; ++i) sc.f_push_W[i] = r.number(f[i], idx("push.force", i), -kMaxForce, kMaxForce);
  if (sc.f_push_W.norm() > kMaxForce) r.fail("push.force", "|F| <= " + fmt(kMaxForce) + " N", fmt(sc.f_push_W.norm()));
  sc.push_duration = r.number(push, "duration", "push", 0.1, 0.0, kMaxDuration, true);
  sc.push_start = r.number(push, "start", "push", 1.0, 0.0, kMaxDuration);
  if (sc.push_start >= sc.duration) {
    r.fail("push.start", "a start before the end of the simulation (< " + fmt(sc.duration) + " s)", fmt(sc.push_start));
  }
  if (sc.push_start + sc.push_duration > sc.duration) {
    r.fail("push.duration", "a push that ends by the end of the simulation (<= " + fmt(sc.duration - sc.push_start) +
           " s)", fmt(sc.push_duration));
  }

  // fall and recovery
  const json& fall = r.object(doc, "fall", "", false);
  r.known(fall, "fall", {"height_ratio", "max_tilt_deg"});
  sc.fall_height_ratio = r.number(fall, "height_ratio", "fall", 0.6, 0.0, 1.0, true);
  sc.fall_tilt = r.number(fall, "max_tilt_deg", "fall", 45.0, 0.0, 90.0, true) * M_PI / 180.0;
  const json& rec = r.object(doc, "recovery", "", false);
  r.known(rec, "recovery", {"momentum_threshold"});
  sc.recovery_threshold = r.number(rec, "momentum_threshold", "recovery", 0.02, 0.0, 100.0, true);
  sc.statics = r.boolean(doc, "statics", "", sc.statics);

  // stance (joint names checked after the model is loaded)
  const json& stance = r.object(doc, "stance", "", true);
  r.known(stance, "stance", {"kind", "posture", "lifted_foot", "delta_z", "ground_friction", "box_friction"});
  const std::string kind = r.text(stance, "kind", "stance");
  if (kind == "double") {
    sc.stance = StanceKind::double_level;
  } else if (kind == "single") {
    sc.stance = StanceKind::single;
  } else if (kind == "two_planes") {
    sc.stance = StanceKind::two_planes;
  } else {
    r.fail("stance.kind", "\"double\", \"single\" or \"two_planes\"", describe(stance.at("kind")));
  }
  if (sc.stance != StanceKind::double_level) {
    if (!stance.contains("lifted_foot")) r.fail("stance.lifted_foot", "0 or 1 (index into model.feet)", "nothing (missing field)");
    const json& lf = stance.at("lifted_foot");
    if (!lf.is_number_integer() || (lf.get<long long>() != 0 && lf.get<long long>() != 1)) {
      r.fail("stance.lifted_foot", "0 or 1 (index into model.feet)", describe(lf));
    }
    sc.lifted_foot = static_cast<int>(lf.get<long long>());
  }
  sc.delta_z = r.number(stance, "delta_z", "stance", 0.05, 0.0, 0.3, true);
  sc.ground_friction = r.number(stance, "ground_friction", "stance", 0.5, 0.0, 5.0);
  sc.box_friction = r.number(stance, "box_friction", "stance", 0.7, 0.0, 5.0);
  p.mu = sc.ground_friction;
  std::vector<std::pair<std::string, std::string>> posture_paths;
  if (stance.contains("posture")) {
    const json& po = stance.at("posture");
    if (!po.is_object() || po.size() > kMaxPosture) {
      r.fail("stance.posture", "an object {joint name: angle rad} of at most " + std::to_string(kMaxPosture) + " joints",
             describe(po));
    }
    for (auto it = po.begin(); it != po.end(); ++it) {
      const std::string path = join("stance.posture", it.key());
      sc.posture[it.key()] = r.number(it.value(), path, -M_PI, M_PI);
      posture_paths.emplace_back(it.key(), path);
    }
  }

  // model: URDF, feet (URDF links with a collision mesh) and ankle joints
  const json& model = r.object(doc, "model", "", true);
  r.known(model, "model", {"urdf", "feet", "ankles"});
  const std::string urdf = r.text(model, "urdf", "model");
  const auto names = [&](const std::string& key) {
    const std::string path = join("model", key);
    if (!model.contains(key)) r.fail(path, "an array of two names", "nothing (missing field)");
    const json& a = model.at(key);
    if (!a.is_array() || a.size() != 2) r.fail(path, "an array of two entries (two feet)", describe(a));
    return path;
  };
  const std::string feet_path = names("feet");
  std::vector<std::string> feet;
  for (std::size_t i = 0; i < 2; ++i) feet.push_back(r.text(model.at("feet")[i], idx(feet_path, i)));
  const std::string ankles_path = names("ankles");
  std::vector<std::pair<std::string, std::string>> ankles;
  for (std::size_t i = 0; i < 2; ++i) {
    const json& a = model.at("ankles")[i];
    const std::string path = idx(ankles_path, i);
    if (!a.is_object()) r.fail(path, "an object {\"pitch\": joint, \"roll\": joint}", describe(a));
    r.known(a, path, {"pitch", "roll"});
    ankles.emplace_back(r.text(a, "pitch", path), r.text(a, "roll", path));
  }
  spec.model_path = resolve_model(urdf, base_dir);
  try {
    // CAD-exported robots (biped12) violate the inertia triangle inequality; accepted as the push model
    sc.model = dyn::read_urdf(spec.model_path, true, dyn::InertiaPolicy::allow_triangle_violation);
  } catch (const poise::InputError& e) {
    r.fail("model.urdf", "a readable URDF", std::string(e.what()));
  }
  for (std::size_t i = 0; i < 2; ++i) {
    try {
      sc.soles.push_back(collision_boxes_from_urdf(spec.model_path, sc.model, {feet[i]}).at(0));
    } catch (const poise::InvalidArgument& e) {
      r.fail(idx(feet_path, i), "a URDF link with a mesh collision element (a foot)", e.what());
    }
    ctrl::FootJoints fj;
    fj.link = sc.soles.back().link;
    fj.sole_L = sc.soles.back().center_L - Eigen::Vector3d(0.0, 0.0, sc.soles.back().half_L.z());
    fj.ankle_pitch = joint_of(sc.model, ankles[i].first);
    fj.ankle_roll = joint_of(sc.model, ankles[i].second);
    if (fj.ankle_pitch < 0) r.fail(idx(ankles_path, i) + ".pitch", "a joint of the model", "\"" + ankles[i].first + "\"");
    if (fj.ankle_roll < 0) r.fail(idx(ankles_path, i) + ".roll", "a joint of the model", "\"" + ankles[i].second + "\"");
    if (!dyn::is_ancestor(sc.model, fj.ankle_pitch, fj.link) || !dyn::is_ancestor(sc.model, fj.ankle_roll, fj.link)) {
      r.fail(idx(ankles_path, i), "joints on the chain of " + feet[i], "joints of another chain");
    }
    sc.feet.push_back(fj);
  }
  if (sc.soles[0].link == sc.soles[1].link) r.fail(feet_path, "two different feet", "the same body twice");
  for (const CollisionBox& b : collision_boxes_from_urdf(spec.model_path, sc.model)) {
    if (b.urdf_link != feet[0] && b.urdf_link != feet[1] && b.link != sc.soles[0].link && b.link != sc.soles[1].link) {
      sc.parts.push_back(b);
    }
  }
  for (const auto& [name, path] : posture_paths) {
    if (joint_of(sc.model, name) < 0) r.fail(path, "a joint name of the model", "\"" + name + "\"");
  }
  return spec;
}


PushSpec read_push_spec_file(const std::string& path) {
  const std::string text = read_input_file(path, "a readable push spec");  // size limit before reading
  std::string dir = ".";
  const std::size_t slash = path.find_last_of('/');
  if (slash != std::string::npos) dir = path.substr(0, slash);
  PushSpec spec = read_push_spec_string(text, path, dir);
  if (spec.scenario.name.empty()) spec.scenario.name = spec_file_stem(path);
  return spec;
}

}  // namespace poise::sim
