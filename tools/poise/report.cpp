// poise-module: io
#include "report.hpp"

#include <iostream>
#include <cmath>
#include <sstream>

#include "command.hpp"
#include "poise/geom/exact_input.hpp"

namespace poise::cli {

nlohmann::json exact(const FT& x) { return geom::to_rational_string(x); }
nlohmann::json decimal(const FT& x) { return geom::to_double(x); }
nlohmann::json exact_point(const geom::Point2& p) { return {exact(p.x()), exact(p.y())}; }
nlohmann::json decimal_point(const geom::Point2& p) { return {decimal(p.x()), decimal(p.y())}; }
nlohmann::json exact_vector(const geom::Vector2& v) { return {exact(v.x()), exact(v.y())}; }
nlohmann::json decimal_vector(const geom::Vector2& v) { return {decimal(v.x()), decimal(v.y())}; }


io::SceneReadResult load_scene(const std::string& path) {
  try {
    io::SceneReadResult r = io::read_scene_file(path);
    for (const std::string& w : r.warnings) {
      std::cerr << "poise: warning: " << w << "\n";
    }
    return r;
  } catch (const io::SceneError& e) {
    throw BadInput(e.what());
  }
}


geom::Point2 parse_point_option(const std::string& text, const std::string& option) {
  std::vector<std::string> parts = split_commas(text);
  if (parts.size() != 2) {
    throw BadInput(option + ": expected two numbers x,y, found '" + text + "'");
  }
  auto x = geom::parse_exact(parts[0]), y = geom::parse_exact(parts[1]);
  if (!x || !y) {
    throw BadInput(option + ": expected exact numbers (decimal or a/b) x,y, found '" + text + "'");
  }
  return geom::Point2(*x, *y);
}


geom::Point2 query_cg(const io::SceneReadResult& scene, const std::string& cg_option, const std::string& file) {
  if (!cg_option.empty()) {
    return parse_point_option(cg_option, "--cg");
  }
  if (scene.scene.p_WG) {
    return *scene.scene.p_WG;
  }
  throw BadInput(file + ": cg: expected a query CG (the scene's `cg` field or --cg x,y), found missing");
}


nlohmann::json region_json(const stability::EquilibriumRegion& r) {
  using Kind = stability::EquilibriumRegion::Kind;
  nlohmann::json j;
  j["kind"] = stability::to_string(r.kind);
  j["load"] = exact_vector(r.L_W);
  j["load_decimal"] = decimal_vector(r.L_W);
  j["coordinate"] = "s(G) = L x G = L_x*y_G - L_y*x_G [N m]; the region is s_lo <= s(G) <= s_hi";
  auto bound = [&](const std::optional<FT>& s) -> nlohmann::json {
    if (!s) {
      return nullptr;
    }
    return exact(*s);
  };
  j["s_lo"] = bound(r.s_lo);
  j["s_hi"] = bound(r.s_hi);
  if (r.kind != Kind::Empty && r.is_vertical()) {
    auto xl = r.x_lo(), xh = r.x_hi();
    j["x_lo"] = xl ? nlohmann::json(exact(*xl)) : nlohmann::json(nullptr);
    j["x_hi"] = xh ? nlohmann::json(exact(*xh)) : nlohmann::json(nullptr);
    j["x_lo_decimal"] = xl ? decimal(*xl) : nlohmann::json(nullptr);
    j["x_hi_decimal"] = xh ? decimal(*xh) : nlohmann::json(nullptr);
  }
  nlohmann::json lines = nlohmann::json::array();
  if (r.kind != Kind::Empty && r.kind != Kind::Plane && !CGAL::is_zero(r.L_W.squared_length())) {
    for (const auto& [side, s] : {std::pair{"lo", r.s_lo}, std::pair{"hi", r.s_hi}}) {
      if (s) {
        geom::Point2 p = r.point_on_bound(*s);
        lines.push_back({{"side", side}, {"point", exact_point(p)}, {"point_decimal", decimal_point(p)},
                         {"direction", exact_vector(r.L_W)}});
      }
    }
  }
  j["bounding_lines"] = lines;
  return j;
}


std::string region_text(const stability::EquilibriumRegion& r) {
  using Kind = stability::EquilibriumRegion::Kind;
  std::ostringstream os;
  os << "equilibrium region: " << stability::to_string(r.kind);
  if (r.kind == Kind::Empty || r.kind == Kind::Plane) {
    os << (r.kind == Kind::Empty ? " (no CG position is in equilibrium)" : " (every CG position)");
    return os.str();
  }
  auto show = [](const std::optional<FT>& v, const char* inf) {
    return v ? geom::to_rational_string(*v) + " (" + geom::to_decimal_string(*v) + ")" : std::string(inf);
  };
  if (r.is_vertical()) {
    os << "\n  " << show(r.x_lo(), "-inf") << " <= x_G <= " << show(r.x_hi(), "+inf") << "   [m]";
  } else {
    os << " between lines parallel to the CG load L = (" << geom::to_rational_string(r.L_W.x()) << ", "
       << geom::to_rational_string(r.L_W.y()) << ") N"
       << "\n  " << show(r.s_lo, "-inf") << " <= L x G <= " << show(r.s_hi, "+inf") << "   [N m]";
  }
  return os.str();
}


nlohmann::json witness_json(const stability::Scene& scene, const stability::EquilibriumVerdict& v) {
  nlohmann::json arr = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    nlohmann::json c;
    c["id"] = scene.contacts[i].id;
    c["active"] = v.active[i];
    c["force"] = exact_vector(v.f_W[i]);
    c["force_decimal"] = decimal_vector(v.f_W[i]);
    c["nu"] = stability::nu_text(v.nu_squared[i]);
    c["nu_decimal"] = std::sqrt(geom::to_double(v.nu_squared[i]));
    arr.push_back(c);
  }
  return arr;
}

}  // namespace poise::cli
