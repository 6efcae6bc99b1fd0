#include "poise/io/result_json.hpp"

#include <cmath>

namespace poise::io {

using geom::FT;

nlohmann::json exact_json(const FT& x) { return geom::to_rational_string(x); }
nlohmann::json decimal_json(const FT& x) { return geom::to_double(x); }
nlohmann::json exact_json(const geom::Point2& p) { return {exact_json(p.x()), exact_json(p.y())}; }
nlohmann::json decimal_json(const geom::Point2& p) { return {decimal_json(p.x()), decimal_json(p.y())}; }
nlohmann::json exact_json(const geom::Vector2& v) { return {exact_json(v.x()), exact_json(v.y())}; }
nlohmann::json decimal_json(const geom::Vector2& v) { return {decimal_json(v.x()), decimal_json(v.y())}; }

namespace {

// a bound or end given exactly as a rational or, on a scene with irrational curvature terms, as an algebraic
// number ("1/2 - 2/5*sqrt(5)", geom::to_exact_string); null when absent (unbounded)
nlohmann::json opt_exact(const std::optional<FT>& q, const std::optional<geom::Root>& r) {
  return q ? exact_json(*q) : r ? nlohmann::json(geom::to_exact_string(*r)) : nlohmann::json(nullptr);
}
nlohmann::json opt_decimal(const std::optional<FT>& q, const std::optional<geom::Root>& r) {
  return q ? decimal_json(*q) : r ? nlohmann::json(geom::to_double(*r)) : nlohmann::json(nullptr);
}
nlohmann::json opt_exact(const std::optional<geom::Point2>& q, const std::optional<geom::RootPoint>& r) {
  if (q) return exact_json(*q);
  if (r) return {geom::to_exact_string(r->x), geom::to_exact_string(r->y)};
  return nullptr;
}
nlohmann::json opt_decimal(const std::optional<geom::Point2>& q, const std::optional<geom::RootPoint>& r) {
  if (q) return decimal_json(*q);
  if (r) return {geom::to_double(r->x), geom::to_double(r->y)};
  return nullptr;
}

}  // namespace


nlohmann::json equilibrium_region_json(const stability::EquilibriumRegion& r) {
  using Kind = stability::EquilibriumRegion::Kind;
  nlohmann::json j;
  j["kind"] = stability::to_string(r.kind);
  j["load"] = exact_json(r.L_W);
  j["load_decimal"] = decimal_json(r.L_W);
  j["coordinate"] = "s(G) = L x G = L_x*y_G - L_y*x_G [N m]; the region is s_lo <= s(G) <= s_hi";
  // bounds rational, or algebraic ("4/5*sqrt(5)") on a scene with irrational contact points or normals
  j["s_lo"] = opt_exact(r.s_lo, r.s_lo_root);
  j["s_hi"] = opt_exact(r.s_hi, r.s_hi_root);
  if (r.algebraic) {
    j["s_lo_decimal"] = opt_decimal(r.s_lo, r.s_lo_root);
    j["s_hi_decimal"] = opt_decimal(r.s_hi, r.s_hi_root);
  }
  if (r.kind != Kind::Empty && r.is_vertical()) {
    if (r.algebraic) {
      auto root_x = [](const std::optional<geom::Root>& x, bool exact) -> nlohmann::json {
        if (!x) return nullptr;
        return exact ? nlohmann::json(geom::to_exact_string(*x)) : nlohmann::json(geom::to_double(*x));
      };
      const auto xl = r.x_lo_root(), xh = r.x_hi_root();
      j["x_lo"] = root_x(xl, true);
      j["x_hi"] = root_x(xh, true);
      j["x_lo_decimal"] = root_x(xl, false);
      j["x_hi_decimal"] = root_x(xh, false);
    } else {
      auto xl = r.x_lo(), xh = r.x_hi();
      j["x_lo"] = xl ? nlohmann::json(exact_json(*xl)) : nlohmann::json(nullptr);
      j["x_hi"] = xh ? nlohmann::json(exact_json(*xh)) : nlohmann::json(nullptr);
      j["x_lo_decimal"] = xl ? decimal_json(*xl) : nlohmann::json(nullptr);
      j["x_hi_decimal"] = xh ? decimal_json(*xh) : nlohmann::json(nullptr);
    }
  }
  nlohmann::json lines = nlohmann::json::array();
  if (r.kind != Kind::Empty && r.kind != Kind::Plane && !CGAL::is_zero(r.L_W.squared_length())) {
    for (const auto& [side, s] : {std::pair{"lo", r.lo()}, std::pair{"hi", r.hi()}}) {
      if (!s) {
        continue;
      }
      if (const std::optional<FT> q = geom::rational_value(*s)) {
        geom::Point2 p = r.point_on_bound(*q);
        lines.push_back({{"side", side}, {"point", exact_json(p)}, {"point_decimal", decimal_json(p)},
                         {"direction", exact_json(r.L_W)}});
      } else {
        const geom::RootPoint p = r.point_on_bound_root(*s);
        lines.push_back({{"side", side}, {"point", opt_exact(std::nullopt, p)},
                         {"point_decimal", opt_decimal(std::nullopt, p)}, {"direction", exact_json(r.L_W)}});
      }
    }
  }
  j["bounding_lines"] = lines;
  return j;
}


nlohmann::json witness_json(const stability::Scene& scene, const stability::EquilibriumVerdict& v) {
  nlohmann::json arr = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    nlohmann::json c;
    c["id"] = scene.contacts[i].id;
    c["active"] = v.active[i];
    if (!v.f_root.empty()) {
      // irrational contact points or normals: the witness in the scene's field, exactly
      c["force"] = opt_exact(std::nullopt, v.f_root[i]);
      c["force_decimal"] = opt_decimal(std::nullopt, v.f_root[i]);
      c["nu"] = stability::nu_text(v.nu_squared_root[i]);
      c["nu_decimal"] = std::sqrt(geom::to_double(v.nu_squared_root[i]));
      arr.push_back(c);
      continue;
    }
    c["force"] = exact_json(v.f_W[i]);
    c["force_decimal"] = decimal_json(v.f_W[i]);
    c["nu"] = stability::nu_text(v.nu_squared[i]);
    c["nu_decimal"] = std::sqrt(geom::to_double(v.nu_squared[i]));
    arr.push_back(c);
  }
  return arr;
}


nlohmann::json motion_mode_json(const stability::Scene& scene, const stability::MotionMode& m) {
  nlohmann::json j;
  j["name"] = m.name;
  nlohmann::json ids = nlohmann::json::array();
  for (std::size_t i : m.persisting) {
    ids.push_back(scene.contacts[i].id);
  }
  j["persisting"] = ids;
  // a point with algebraic coordinates (irrational curvature terms) as exact texts "a + b*sqrt(m)"
  auto opt_point = [&](const char* key, const std::optional<geom::Point2>& p,
                       const std::optional<geom::RootPoint>& r) {
    if (r) {
      j[key] = {geom::to_exact_string(r->x), geom::to_exact_string(r->y)};
      j[std::string(key) + "_decimal"] = {geom::to_double(r->x), geom::to_double(r->y)};
      return;
    }
    j[key] = p ? exact_json(*p) : nlohmann::json(nullptr);
    j[std::string(key) + "_decimal"] = p ? decimal_json(*p) : nlohmann::json(nullptr);
  };
  opt_point("pole", m.pole_W, m.pole_root);
  opt_point("inflection_pole", m.inflection_pole_W, m.inflection_pole_root);
  if (m.inflection_centre_root && m.inflection_radius_squared_root) {
    const geom::RootPoint& c = *m.inflection_centre_root;
    const geom::Root& r2 = *m.inflection_radius_squared_root;
    j["inflection_circle"] = {{"center", {geom::to_exact_string(c.x), geom::to_exact_string(c.y)}},
                              {"center_decimal", {geom::to_double(c.x), geom::to_double(c.y)}},
                              {"squared_radius", geom::to_exact_string(r2)},
                              {"radius_decimal", std::sqrt(geom::to_double(r2))}};
  } else if (m.inflection_circle_W) {
    const auto& c = *m.inflection_circle_W;
    j["inflection_circle"] = {{"center", exact_json(c.center())},
                              {"center_decimal", decimal_json(c.center())},
                              {"squared_radius", exact_json(c.squared_radius())},
                              {"radius_decimal", std::sqrt(geom::to_double(c.squared_radius()))}};
  } else {
    j["inflection_circle"] = nullptr;
  }
  opt_point("J_g", m.J_g_W, m.J_g_root);
  return j;
}


nlohmann::json stability_verdict_json(const stability::Scene& scene, const stability::StabilityVerdict& v) {
  nlohmann::json j;
  j["criterion"] = stability::to_string(v.criterion);
  if (v.criterion == stability::Criterion::Dynamic) {
    j["inertia_basis"] = v.inertia_basis;
  }
  j["stability"] = stability::to_string(v.stability);
  j["reason"] = v.stability == stability::Stability::None ? v.equilibrium.reason : v.reason;
  j["neutral"] = v.neutral;
  nlohmann::json modes = nlohmann::json::array();
  for (const auto& m : v.modes) {
    modes.push_back(motion_mode_json(scene, m));
  }
  j["modes"] = modes;
  j["deciding_mode"] = v.deciding_mode ? nlohmann::json(v.modes[*v.deciding_mode].name) : nlohmann::json(nullptr);
  nlohmann::json mg;
  if (v.strip_margin_squared_root && !v.strip_margin_squared) {  // an irrational strip bound
    mg["strip_margin_squared"] = geom::to_exact_string(*v.strip_margin_squared_root);
    mg["strip_margin_decimal"] = std::sqrt(geom::to_double(*v.strip_margin_squared_root));
  } else if (v.strip_margin_squared) {
    mg["strip_margin_squared"] = exact_json(*v.strip_margin_squared);
    mg["strip_margin_decimal"] = std::sqrt(geom::to_double(*v.strip_margin_squared));
  } else {
    mg["strip_margin_squared"] = nullptr;
    mg["strip_margin_decimal"] = nullptr;
  }
  if (v.s_lim_minus_s_root) {
    mg["s_lim_minus_s"] = geom::to_exact_string(*v.s_lim_minus_s_root);
    mg["s_lim_minus_s_decimal"] = geom::to_double(*v.s_lim_minus_s_root);
  } else {
    mg["s_lim_minus_s"] = v.s_lim_minus_s ? exact_json(*v.s_lim_minus_s) : nlohmann::json(nullptr);
    mg["s_lim_minus_s_decimal"] = v.s_lim_minus_s ? decimal_json(*v.s_lim_minus_s) : nlohmann::json(nullptr);
  }
  mg["min_eigenvalue_decimal"] = v.min_eigenvalue ? nlohmann::json(*v.min_eigenvalue) : nlohmann::json(nullptr);
  mg["min_eigenvalue_note"] =
      "smallest eigenvalue of the second-order form of y_G (V/W) on the examined modes, twist coordinates "
      "(v of the body point at the W origin, omega); for people, never used for the verdict";
  j["margins"] = mg;
  return j;
}


nlohmann::json stability_region_json(const stability::Scene& scene, const stability::StabilityRegion& r) {
  using K = stability::StabilityPiece::Kind;
  nlohmann::json j;
  nlohmann::json pieces = nlohmann::json::array();
  for (const auto& p : r.pieces) {
    nlohmann::json q;
    q["kind"] = stability::describe_kind(p);
    if (p.kind == K::Band) {
      q["s_lo"] = opt_exact(p.s_lo, p.s_lo_root);
      q["s_hi"] = opt_exact(p.s_hi, p.s_hi_root);
      q["s_lo_decimal"] = opt_decimal(p.s_lo, p.s_lo_root);
      q["s_hi_decimal"] = opt_decimal(p.s_hi, p.s_hi_root);
      q["x_lo"] = opt_exact(p.x_lo, p.x_lo_root);
      q["x_hi"] = opt_exact(p.x_hi, p.x_hi_root);
      q["x_lo_decimal"] = opt_decimal(p.x_lo, p.x_lo_root);
      q["x_hi_decimal"] = opt_decimal(p.x_hi, p.x_hi_root);
      q["ends"] = "open";
    } else {
      // s and x exactly: rational, or algebraic on a line decided in the translated scene (s_root)
      const std::optional<FT> s_rational = p.s_root ? std::nullopt : std::optional<FT>(p.s);
      q["s"] = opt_exact(s_rational, p.s_root);
      q["s_decimal"] = opt_decimal(s_rational, p.s_root);
      q["x"] = opt_exact(p.x, p.x_root);
      q["x_decimal"] = opt_decimal(p.x, p.x_root);
      q["direction"] = exact_json(p.up_W);
      const bool from = p.from_W || p.from_root, to = p.to_W || p.to_root;
      q["from"] = opt_exact(p.from_W, p.from_root);
      q["from_decimal"] = opt_decimal(p.from_W, p.from_root);
      q["from_closed"] = from ? nlohmann::json(p.from_closed) : nlohmann::json(nullptr);
      q["to"] = opt_exact(p.to_W, p.to_root);
      q["to_decimal"] = opt_decimal(p.to_W, p.to_root);
      q["to_closed"] = to ? nlohmann::json(p.to_closed) : nlohmann::json(nullptr);
    }
    pieces.push_back(q);
  }
  j["pieces"] = pieces;
  j["empty"] = r.pieces.empty();
  j["complete"] = r.complete;
  j["notes"] = r.notes;
  nlohmann::json modes = nlohmann::json::array();
  for (const auto& m : r.modes) {
    modes.push_back(motion_mode_json(scene, m));
  }
  j["modes"] = modes;
  j["coordinate"] = "s(G) = L x G [N m]; line pieces run along 'direction' (against the load) from 'from' to 'to'; "
                    "bounds and ends are exact rationals, or exact algebraic numbers such as \"1/2 - 2/5*sqrt(5)\" "
                    "on scenes with irrational curvature terms";
  return j;
}


nlohmann::json check_json(const SceneReadResult& read, const std::string& file, const geom::Point2& G,
                          const stability::EquilibriumRegion& region, const stability::StabilityVerdict& sv) {
  const stability::Scene& scene = read.scene;
  const stability::EquilibriumVerdict& v = sv.equilibrium;
  nlohmann::json j = stability_verdict_json(scene, sv);
  j["scene"] = scene.name;
  j["file"] = file;
  j["cg"] = exact_json(G);
  j["cg_decimal"] = decimal_json(G);
  j["equilibrium"] = v.equilibrium;
  j["equilibrium_reason"] = v.reason;
  j["on_boundary"] = v.on_boundary;
  j["friction_saturated"] = v.friction_saturated;
  if (v.equilibrium) {
    j["contacts"] = witness_json(scene, v);
  }
  j["equilibrium_region"] = equilibrium_region_json(region);
  j["notes"] = read.notes;
  return j;
}


nlohmann::json region_json(const SceneReadResult& read, const std::string& file,
                           const stability::EquilibriumRegion& region, const stability::StabilityRegion& sr) {
  nlohmann::json j;
  j["scene"] = read.scene.name;
  j["file"] = file;
  j["weight"] = exact_json(read.scene.weight());
  j["criterion"] = stability::to_string(sr.criterion);
  j["equilibrium_region"] = equilibrium_region_json(region);
  j["stability_region"] = stability_region_json(read.scene, sr);
  j["notes"] = read.notes;
  return j;
}


nlohmann::json certificate_json(const std::vector<SceneReadResult>& reads, const std::vector<std::string>& files,
                                const stability::CgBox& box, const stability::Certificate& c,
                                stability::Criterion criterion) {
  nlohmann::json j;
  j["certified"] = c.certified;
  j["criterion"] = stability::to_string(criterion);
  j["cg_box"] = {exact_json(box.x_min), exact_json(box.y_min), exact_json(box.x_max), exact_json(box.y_max)};
  j["cg_box_decimal"] = {decimal_json(box.x_min), decimal_json(box.y_min), decimal_json(box.x_max),
                         decimal_json(box.y_max)};
  j["files"] = files;
  j["explanation"] = c.explanation;
  if (!c.certified) {
    j["failing_file"] = files.at(c.scene_index);
    j["failing_scene"] = reads.at(c.scene_index).scene.name;
    if (c.counterexample) {
      const auto& v = *c.counterexample;
      j["counterexample"] = {{"cg", exact_json(v.p_WG)},
                             {"cg_decimal", decimal_json(v.p_WG)},
                             {"equilibrium", v.equilibrium.equilibrium},
                             {"stability", stability::to_string(v.stability)},
                             {"reason", v.reason}};
    }
  }
  nlohmann::json notes = nlohmann::json::array();
  for (const auto& in : reads) {
    for (const std::string& n : in.notes) notes.push_back(n);
  }
  j["notes"] = notes;
  return j;
}

}  // namespace poise::io
