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
  } catch (const poise::InputError& e) {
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


// ---- stability verdicts and regions (issue 3) ----

namespace poise::cli {

namespace {

std::string pt(const geom::Point2& p) {
  return "(" + geom::to_rational_string(p.x()) + ", " + geom::to_rational_string(p.y()) + ")";
}
std::string pt_dec(const geom::Point2& p) {
  return "(" + geom::to_decimal_string(p.x()) + ", " + geom::to_decimal_string(p.y()) + ")";
}
std::string num(const FT& x) {
  std::string e = geom::to_rational_string(x), d = geom::to_decimal_string(x);
  return e == d ? e : e + " (" + d + ")";
}

}  // namespace


nlohmann::json mode_json(const stability::Scene& scene, const stability::MotionMode& m) {
  nlohmann::json j;
  j["name"] = m.name;
  nlohmann::json ids = nlohmann::json::array();
  for (std::size_t i : m.persisting) {
    ids.push_back(scene.contacts[i].id);
  }
  j["persisting"] = ids;
  auto opt_point = [&](const char* key, const std::optional<geom::Point2>& p) {
    j[key] = p ? exact_point(*p) : nlohmann::json(nullptr);
    j[std::string(key) + "_decimal"] = p ? decimal_point(*p) : nlohmann::json(nullptr);
  };
  opt_point("pole", m.pole_W);
  opt_point("inflection_pole", m.inflection_pole_W);
  if (m.inflection_circle_W) {
    const auto& c = *m.inflection_circle_W;
    j["inflection_circle"] = {{"center", exact_point(c.center())},
                              {"center_decimal", decimal_point(c.center())},
                              {"squared_radius", exact(c.squared_radius())},
                              {"radius_decimal", std::sqrt(geom::to_double(c.squared_radius()))}};
  } else {
    j["inflection_circle"] = nullptr;
  }
  opt_point("J_g", m.J_g_W);
  return j;
}


std::string mode_text(const stability::Scene&, const stability::MotionMode& m) {
  std::ostringstream os;
  os << "  mode: " << m.name;
  if (m.pole_W) {
    os << "\n    pole O = " << pt(*m.pole_W) << " = " << pt_dec(*m.pole_W);
  } else if (m.name.find("family") == std::string::npos) {
    os << "\n    pole at infinity (translation)";
  }
  if (m.inflection_circle_W) {
    const auto& c = *m.inflection_circle_W;
    os << "\n    inflection circle: centre " << pt(c.center()) << ", squared radius "
       << num(c.squared_radius()) << " (radius " << std::sqrt(geom::to_double(c.squared_radius())) << ")";
  }
  if (m.J_g_W) {
    os << "\n    J_g = " << pt(*m.J_g_W) << " = " << pt_dec(*m.J_g_W);
  }
  return os.str();
}


void add_verdict_json(nlohmann::json& j, const stability::Scene& scene, const stability::StabilityVerdict& v) {
  j["stability"] = stability::to_string(v.stability);
  j["reason"] = v.stability == stability::Stability::None ? v.equilibrium.reason : v.reason;
  j["neutral"] = v.neutral;
  nlohmann::json modes = nlohmann::json::array();
  for (const auto& m : v.modes) {
    modes.push_back(mode_json(scene, m));
  }
  j["modes"] = modes;
  j["deciding_mode"] = v.deciding_mode ? nlohmann::json(v.modes[*v.deciding_mode].name) : nlohmann::json(nullptr);
  nlohmann::json mg;
  if (v.strip_margin_squared) {
    mg["strip_margin_squared"] = exact(*v.strip_margin_squared);
    mg["strip_margin_decimal"] = std::sqrt(geom::to_double(*v.strip_margin_squared));
  } else {
    mg["strip_margin_squared"] = nullptr;
    mg["strip_margin_decimal"] = nullptr;
  }
  mg["s_lim_minus_s"] = v.s_lim_minus_s ? exact(*v.s_lim_minus_s) : nlohmann::json(nullptr);
  mg["s_lim_minus_s_decimal"] = v.s_lim_minus_s ? decimal(*v.s_lim_minus_s) : nlohmann::json(nullptr);
  mg["min_eigenvalue_decimal"] = v.min_eigenvalue ? nlohmann::json(*v.min_eigenvalue) : nlohmann::json(nullptr);
  mg["min_eigenvalue_note"] =
      "smallest eigenvalue of the second-order form of y_G (V/W) on the examined modes, twist coordinates "
      "(v of the body point at the W origin, omega); for people, never used for the verdict";
  j["margins"] = mg;
}


std::string verdict_text(const stability::Scene& scene, const stability::StabilityVerdict& v) {
  std::ostringstream os;
  os << "stability: " << stability::to_string(v.stability) << "\nreason: "
     << (v.stability == stability::Stability::None ? v.equilibrium.reason : v.reason);
  for (const std::string& n : v.neutral) {
    os << "\nneutral: " << n;
  }
  if (v.stability != stability::Stability::None) {
    if (v.strip_margin_squared) {
      os << "\nmargin to the strip ends: " << std::sqrt(geom::to_double(*v.strip_margin_squared))
         << " m (squared " << geom::to_rational_string(*v.strip_margin_squared) << ")";
    }
    if (v.s_lim_minus_s) {
      os << "\ns_lim - s: " << num(*v.s_lim_minus_s) << " m";
    }
    if (v.min_eigenvalue) {
      os << "\nsmallest eigenvalue of the second-order form: " << *v.min_eigenvalue << " m (decimal, for people)";
    }
    for (const auto& m : v.modes) {
      os << "\n" << mode_text(scene, m);
    }
  }
  return os.str();
}


namespace {

nlohmann::json opt_exact(const std::optional<FT>& x) { return x ? exact(*x) : nlohmann::json(nullptr); }
nlohmann::json opt_decimal(const std::optional<FT>& x) { return x ? decimal(*x) : nlohmann::json(nullptr); }

}  // namespace


nlohmann::json stability_region_json(const stability::Scene& scene, const stability::StabilityRegion& r) {
  using K = stability::StabilityPiece::Kind;
  nlohmann::json j;
  nlohmann::json pieces = nlohmann::json::array();
  for (const auto& p : r.pieces) {
    nlohmann::json q;
    q["kind"] = stability::describe_kind(p);
    if (p.kind == K::Band) {
      q["s_lo"] = opt_exact(p.s_lo);
      q["s_hi"] = opt_exact(p.s_hi);
      q["x_lo"] = opt_exact(p.x_lo);
      q["x_hi"] = opt_exact(p.x_hi);
      q["x_lo_decimal"] = opt_decimal(p.x_lo);
      q["x_hi_decimal"] = opt_decimal(p.x_hi);
      q["ends"] = "open";
    } else {
      q["s"] = exact(p.s);
      q["x"] = opt_exact(p.x);
      q["x_decimal"] = opt_decimal(p.x);
      q["direction"] = exact_vector(p.up_W);
      q["from"] = p.from_W ? exact_point(*p.from_W) : nlohmann::json(nullptr);
      q["from_decimal"] = p.from_W ? decimal_point(*p.from_W) : nlohmann::json(nullptr);
      q["from_closed"] = p.from_W ? nlohmann::json(p.from_closed) : nlohmann::json(nullptr);
      q["to"] = p.to_W ? exact_point(*p.to_W) : nlohmann::json(nullptr);
      q["to_decimal"] = p.to_W ? decimal_point(*p.to_W) : nlohmann::json(nullptr);
      q["to_closed"] = p.to_W ? nlohmann::json(p.to_closed) : nlohmann::json(nullptr);
    }
    pieces.push_back(q);
  }
  j["pieces"] = pieces;
  j["empty"] = r.pieces.empty();
  j["complete"] = r.complete;
  j["notes"] = r.notes;
  nlohmann::json modes = nlohmann::json::array();
  for (const auto& m : r.modes) {
    modes.push_back(mode_json(scene, m));
  }
  j["modes"] = modes;
  j["coordinate"] = "s(G) = L x G [N m]; line pieces run along 'direction' (against the load) from 'from' to 'to'";
  return j;
}


std::string stability_region_text(const stability::Scene& scene, const stability::StabilityRegion& r) {
  using K = stability::StabilityPiece::Kind;
  std::ostringstream os;
  os << "stability region:";
  if (r.pieces.empty()) {
    os << " empty (no CG position is stable)";
  }
  for (const auto& p : r.pieces) {
    os << "\n  " << stability::describe_kind(p) << ": ";
    if (p.kind == K::Band) {
      if (p.x_lo || p.x_hi || (!p.s_lo && !p.s_hi)) {
        os << (p.x_lo ? num(*p.x_lo) : std::string("-inf")) << " < x_G < "
           << (p.x_hi ? num(*p.x_hi) : std::string("+inf")) << "   [m]";
      } else {
        os << (p.s_lo ? num(*p.s_lo) : std::string("-inf")) << " < L x G < "
           << (p.s_hi ? num(*p.s_hi) : std::string("+inf")) << "   [N m]";
      }
      continue;
    }
    if (p.x) {
      os << "x_G = " << num(*p.x);
    } else {
      os << "L x G = " << num(p.s);
    }
    if (p.kind == K::Point) {
      os << ", the point " << pt(*p.from_W);
      continue;
    }
    if (p.from_W) {
      os << ", from " << pt(*p.from_W) << (p.from_closed ? " (included)" : " (excluded)");
    } else {
      os << ", from infinitely far below";
    }
    if (p.to_W) {
      os << " up to " << pt(*p.to_W) << (p.to_closed ? " (included)" : " (excluded)");
    } else {
      os << " up to infinitely far above";
    }
  }
  for (const auto& n : r.notes) {
    os << "\n  note: " << n;
  }
  if (!r.modes.empty()) {
    os << "\nmotion modes on the region's boundary lines:";
    for (const auto& m : r.modes) {
      os << "\n" << mode_text(scene, m);
    }
  }
  return os.str();
}

}  // namespace poise::cli
