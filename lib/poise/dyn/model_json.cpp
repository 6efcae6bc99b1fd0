// JSON DH model reader (format: lib/poise/dyn/README.md).
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "poise/core/check.hpp"
#include "poise/core/input_file.hpp"
#include "poise/core/limits.hpp"
#include "poise/dyn/model_io.hpp"

namespace poise::dyn {

namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& field, const std::string& expected, const std::string& found) const {
    throw InputError(file, field, expected, found);
  }
  static std::string shown(const json& j) {
    std::string s = j.dump();
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
  }
  // a number, or a string "[-][k*]pi[/m]" for angles; finite, |x| <= limits::max_model_abs
  double number(const json& j, const std::string& field) const {
    const double x = any_number(j, field);
    if (!std::isfinite(x) || std::abs(x) > limits::max_model_abs) {
      std::ostringstream lim;
      lim << limits::max_model_abs;
      fail(field, "a finite number of magnitude at most " + lim.str(), shown(j));
    }
    return x;
  }
  double any_number(const json& j, const std::string& field) const {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
      std::string s = j.get<std::string>();
      double sign = 1.0;
      if (!s.empty() && s[0] == '-') {
        sign = -1.0;
        s = s.substr(1);
      }
      double k = 1.0, m = 1.0;
      const auto star = s.find('*');
      try {
        if (star != std::string::npos) {
          k = std::stod(s.substr(0, star));
          s = s.substr(star + 1);
        }
        const auto slash = s.find('/');
        if (slash != std::string::npos) {
          m = std::stod(s.substr(slash + 1));
          s = s.substr(0, slash);
        }
      } catch (const std::exception&) {
        fail(field, "a number or \"[-][k*]pi[/m]\"", shown(j));
      }
      if (s == "pi" && m != 0.0) return sign * k * kPi / m;
    }
    fail(field, "a number or \"[-][k*]pi[/m]\"", shown(j));
  }
  // member `key` of the given JSON type, or `dflt` when absent (json::value would throw a library type_error)
  std::string string_or(const json& obj, const char* key, const std::string& dflt, const std::string& path) const {
    if (!obj.contains(key)) return dflt;
    if (!obj.at(key).is_string()) fail(path.empty() ? key : path + "." + key, "a string", shown(obj.at(key)));
    return obj.at(key).get<std::string>();
  }
  bool bool_or(const json& obj, const char* key, bool dflt, const std::string& path) const {
    if (!obj.contains(key)) return dflt;
    if (!obj.at(key).is_boolean()) fail(path + "." + key, "true or false", shown(obj.at(key)));
    return obj.at(key).get<bool>();
  }
  double number_or(const json& obj, const char* key, double dflt, const std::string& path) const {
    return obj.contains(key) ? number(obj.at(key), path + "." + key) : dflt;
  }
  Eigen::Vector3d vec3(const json& obj, const char* key, const std::string& path) const {
    const std::string f = path + "." + key;
    if (!obj.contains(key)) return Eigen::Vector3d::Zero();
    const json& j = obj.at(key);
    if (!j.is_array() || j.size() != 3) fail(f, "an array of 3 numbers", shown(j));
    return {number(j[0], f + "[0]"), number(j[1], f + "[1]"), number(j[2], f + "[2]")};
  }
  Eigen::Matrix3d inertia(const json& obj, const std::string& path) const {
    const std::string f = path + ".inertia";
    if (!obj.contains("inertia")) return Eigen::Matrix3d::Zero();
    const json& j = obj.at("inertia");
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    if (j.is_array() && (j.size() == 3 || j.size() == 6)) {
      double v[6] = {0, 0, 0, 0, 0, 0};
      for (std::size_t k = 0; k < j.size(); ++k) v[k] = number(j[k], f + "[" + std::to_string(k) + "]");
      I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    } else {
      fail(f, "[Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg m^2", shown(j));
    }
    const std::string problem = inertia_problem(I);
    if (!problem.empty())
      fail(f, "a physical inertia (positive semi-definite, principal moments satisfying the triangle inequalities)",
           problem);
    return I;
  }
};


Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

Model parse_dh_json(const std::string& text, const std::string& source) {
  Reader rd{source};
  json root;
  // nesting beyond the limit stops the parser at once (the callback sees every depth first)
  const json::parser_callback_t depth_limit = [&rd](int depth, json::parse_event_t, json&) {
    if (depth > static_cast<int>(limits::max_json_depth))
      rd.fail("", "arrays/objects nested at most " + std::to_string(limits::max_json_depth) + " deep", "deeper nesting");
    return true;
  };
  try {
    root = json::parse(text, depth_limit);
  } catch (const json::exception& e) {
    rd.fail("", "valid JSON", without_library_tag(e.what()));
  }
  if (!root.is_object()) rd.fail("", "a JSON object", Reader::shown(root));
  Model model;
  model.name = rd.string_or(root, "name", "model", "");
  std::string conv = "modified";
  if (root.contains("dh")) {
    if (!root["dh"].is_string()) rd.fail("dh", "\"standard\" or \"modified\"", Reader::shown(root["dh"]));
    conv = root["dh"].get<std::string>();
  }
  if (conv != "standard" && conv != "modified") rd.fail("dh", "\"standard\" or \"modified\"", "\"" + conv + "\"");
  const bool standard = conv == "standard";
  std::string base = "fixed";
  if (root.contains("base")) {
    if (!root["base"].is_string()) rd.fail("base", "\"fixed\" or \"floating\"", Reader::shown(root["base"]));
    base = root["base"].get<std::string>();
  }
  if (base != "fixed" && base != "floating") rd.fail("base", "\"fixed\" or \"floating\"", "\"" + base + "\"");
  const bool floating = base == "floating";
  if (root.contains("gravity")) model.gravity_W = rd.vec3(root, "gravity", "");
  if (!root.contains("links") || !root["links"].is_array() || root["links"].empty())
    rd.fail("links", "a non-empty array of link objects", root.contains("links") ? Reader::shown(root["links"]) : "nothing");
  const json& links = root["links"];
  if (links.size() > limits::max_model_links)
    rd.fail("links", "at most " + std::to_string(limits::max_model_links) + " links", std::to_string(links.size()));
  const int nl = static_cast<int>(links.size());
  // per JSON link: model index, and (standard DH) the distal transform in its link frame
  std::vector<int> index(nl, -1);
  std::vector<Eigen::Matrix3d> R_dist(nl);
  std::vector<Eigen::Vector3d> p_dist(nl);
  for (int k = 0; k < nl; ++k) {
    const json& L = links[k];
    const std::string path = "links[" + std::to_string(k) + "]";
    if (!L.is_object()) rd.fail(path, "a link object", Reader::shown(L));
    Link link;
    link.name = rd.string_or(L, "name", "link" + std::to_string(k + 1), path);
    link.joint_name = rd.string_or(L, "joint_name", link.name + "_joint", path);
    if (!L.contains("parent") || !L["parent"].is_number_integer())
      rd.fail(path + ".parent", "an integer 0 (base) or 1..k (an earlier link, 1-based)",
              L.contains("parent") ? Reader::shown(L["parent"]) : "nothing");
    const json& P = L["parent"];
    if ((P.is_number_unsigned() && P.get<std::uint64_t>() > static_cast<std::uint64_t>(k)) || P.get<long long>() < 0 ||
        P.get<long long>() > k)
      rd.fail(path + ".parent", "0 (base) or 1.." + std::to_string(k) + " (an earlier link)", Reader::shown(P));
    const int parent = P.get<int>();
    std::string joint = rd.string_or(L, "joint", "revolute", path);
    if (joint != "revolute" && joint != "prismatic" && joint != "floating")
      rd.fail(path + ".joint", "\"revolute\", \"prismatic\" or \"floating\"", "\"" + joint + "\"");
    if (joint == "floating" && (!floating || parent != 0 || k != 0))
      rd.fail(path + ".joint", "\"floating\" only for the first link (parent 0) with \"base\": \"floating\"", "\"floating\"");
    if (floating && k == 0 && joint != "floating")
      rd.fail(path + ".joint", "\"floating\" (the model has \"base\": \"floating\")", "\"" + joint + "\"");
    if (floating && k > 0 && parent == 0)
      rd.fail(path + ".parent", "1.." + std::to_string(k) + " (a floating base has a single root link)", "0");
    const double theta = rd.number_or(L, "theta", 0.0, path);
    const double b = rd.number_or(L, "b", 0.0, path);
    const double a = rd.number_or(L, "a", 0.0, path);
    const double alpha = rd.number_or(L, "alpha", 0.0, path);
    link.mass = rd.number_or(L, "mass", 0.0, path);
    if (link.mass < 0.0) rd.fail(path + ".mass", "a mass >= 0 kg", std::to_string(link.mass));
    Eigen::Vector3d com = rd.vec3(L, "com", path);
    Eigen::Matrix3d I = rd.inertia(L, path);
    link.actuated = rd.bool_or(L, "actuated", true, path);
    link.type = joint == "prismatic" ? JointType::prismatic : JointType::revolute;
    link.axis_L = Eigen::Vector3d::UnitZ();
    if (standard) {
      // link frame = proximal frame i rotated by theta about z_i; distal frame i+1 = Tz(b) Tx(a) Rx(alpha)
      R_dist[k] = rot_x(alpha);
      p_dist[k] = Eigen::Vector3d(a, 0.0, b);
      if (link.type == JointType::prismatic) p_dist[k].z() = 0.0;  // b is the joint variable offset
      com = p_dist[k] + R_dist[k] * com;
      I = R_dist[k] * I * R_dist[k].transpose();
      if (parent > 0) {
        link.R_PL = R_dist[parent - 1] * rot_z(theta);
        link.p_PL = p_dist[parent - 1];
      } else {
        link.R_PL = rot_z(theta);
      }
      if (link.type == JointType::prismatic) link.p_PL += link.R_PL * Eigen::Vector3d(0, 0, b);
    } else {
      // modified (Craig): frame i in frame i-1 is Rx(alpha) Tx(a) Rz(theta) Tz(b)
      link.R_PL = rot_x(alpha) * rot_z(theta);
      link.p_PL = Eigen::Vector3d(a, -b * std::sin(alpha), b * std::cos(alpha));
    }
    link.com_L = com;
    link.inertia_C_L = I;
    try {
      if (joint == "floating") {
        index[k] = add_floating_base(model, link);
      } else {
        link.parent = parent == 0 ? -1 : index[parent - 1];
        index[k] = add_link(model, link);
      }
    } catch (const poise::InvalidArgument& e) {
      rd.fail(path, "a consistent link", e.what());
    }
  }
  finalize(model);
  return model;
}

Model read_dh_json(const std::string& path) {
  return parse_dh_json(read_input_file(path, "a readable JSON DH model file"), path);
}

Model read_model(const std::string& path, bool floating_base, InertiaPolicy policy) {
  auto ends_with = [&](const std::string& s) {
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (ends_with(".urdf") || ends_with(".URDF")) return read_urdf(path, floating_base, policy);
  if (ends_with(".json")) {
    if (floating_base) throw InputError(path, "", "a URDF when a floating base is requested (JSON models say \"base\")", "a .json file");
    return read_dh_json(path);
  }
  throw InputError(path, "", "a .urdf or .json model file", "another file name ending");
}

}  // namespace poise::dyn
