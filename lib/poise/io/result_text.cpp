#include "poise/io/result_text.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace poise::io {

using geom::FT;

namespace {

std::string decimal12(double d) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", d);
  return b;
}

// the decimal and, when asked and different, the exact text after it
std::string with_exact(const std::string& decimal, const std::string& exact, const TextOptions& o) {
  return o.exact && exact != decimal ? decimal + " (= " + exact + ")" : decimal;
}

std::string pair_text(const FT& x, const FT& y, const TextOptions& o) {
  const std::string d = "(" + geom::to_decimal_string(x) + ", " + geom::to_decimal_string(y) + ")";
  const std::string e = "(" + geom::to_rational_string(x) + ", " + geom::to_rational_string(y) + ")";
  return o.exact && e != d ? d + " = " + e : d;
}

// a point with algebraic coordinates (irrational curvature terms)
std::string root_point_text(const geom::RootPoint& p, const TextOptions& o) {
  const std::string d = "(" + geom::to_decimal_string(p.x) + ", " + geom::to_decimal_string(p.y) + ")";
  const std::string e = "(" + geom::to_exact_string(p.x) + ", " + geom::to_exact_string(p.y) + ")";
  return o.exact && e != d ? d + " = " + e : d;
}

// a number in a field of square roots: decimal, and with exact the exact text
std::string root_number_text(const geom::Root& x, const TextOptions& o) {
  return with_exact(geom::to_decimal_string(x), geom::to_exact_string(x), o);
}

// the two-parameter family of one frictionless contact has no single pole (its poles lie on the normal);
// other modes without a pole are translations
bool is_two_parameter_family(const stability::MotionMode& m) {
  return m.key.family == stability::ModeKey::Family::TwoParameter;
}

// ν_i: decimal, and with exact the exact text ("p/q" or "sqrt(p/q)")
std::string nu(const FT& nu_squared, const TextOptions& o) {
  return with_exact(decimal12(std::sqrt(geom::to_double(nu_squared))), stability::nu_text(nu_squared), o);
}

}  // namespace

std::string number_text(const FT& x, const TextOptions& o) {
  return with_exact(geom::to_decimal_string(x), geom::to_rational_string(x), o);
}
std::string point_text(const geom::Point2& p, const TextOptions& o) { return pair_text(p.x(), p.y(), o); }
std::string vector_text(const geom::Vector2& v, const TextOptions& o) { return pair_text(v.x(), v.y(), o); }


std::string equilibrium_region_text(const stability::EquilibriumRegion& r, const TextOptions& o) {
  using Kind = stability::EquilibriumRegion::Kind;
  std::ostringstream os;
  os << "equilibrium region: " << stability::to_string(r.kind);
  if (r.kind == Kind::Empty || r.kind == Kind::Plane) {
    os << (r.kind == Kind::Empty ? " (no CG position is in equilibrium)" : " (every CG position)");
    return os.str();
  }
  auto show = [&](const std::optional<FT>& v, const char* inf) { return v ? number_text(*v, o) : std::string(inf); };
  if (r.algebraic) {
    // irrational contact points or normals: a bound may be algebraic (exact text in the scene's field)
    auto show_root = [&](const std::optional<geom::Root>& v, const char* inf) {
      if (!v) return std::string(inf);
      const std::optional<FT> q = geom::rational_value(*v);
      return q ? number_text(*q, o) : root_number_text(*v, o);
    };
    if (r.is_vertical()) {
      os << "\n  " << show_root(r.x_lo_root(), "-inf") << " <= x_G <= " << show_root(r.x_hi_root(), "+inf")
         << "   [m]";
    } else {
      os << " between lines parallel to the CG load L = " << vector_text(r.L_W, o) << " N"
         << "\n  " << show_root(r.lo(), "-inf") << " <= L x G <= " << show_root(r.hi(), "+inf") << "   [N m]";
    }
    return os.str();
  }
  if (r.is_vertical()) {
    os << "\n  " << show(r.x_lo(), "-inf") << " <= x_G <= " << show(r.x_hi(), "+inf") << "   [m]";
  } else {
    os << " between lines parallel to the CG load L = " << vector_text(r.L_W, o) << " N"
       << "\n  " << show(r.s_lo, "-inf") << " <= L x G <= " << show(r.s_hi, "+inf") << "   [N m]";
  }
  return os.str();
}


std::string motion_mode_text(const stability::Scene&, const stability::MotionMode& m, const TextOptions& o) {
  std::ostringstream os;
  os << "  mode: " << m.name;
  if (m.pole_root) {
    os << "\n    pole O = " << root_point_text(*m.pole_root, o);
  } else if (m.pole_W) {
    os << "\n    pole O = " << point_text(*m.pole_W, o);
  } else if (!is_two_parameter_family(m)) {
    os << "\n    pole at infinity (translation)";
  }
  if (m.inflection_centre_root && m.inflection_radius_squared_root) {
    const geom::Root& r2 = *m.inflection_radius_squared_root;
    os << "\n    inflection circle: centre " << root_point_text(*m.inflection_centre_root, o) << ", radius "
       << decimal12(std::sqrt(geom::to_double(r2)));
    if (o.exact) {
      os << " (squared radius " << geom::to_exact_string(r2) << ")";
    }
  } else if (m.inflection_circle_W) {
    const auto& c = *m.inflection_circle_W;
    os << "\n    inflection circle: centre " << point_text(c.center(), o) << ", radius "
       << decimal12(std::sqrt(geom::to_double(c.squared_radius())));
    if (o.exact) {
      os << " (squared radius " << geom::to_rational_string(c.squared_radius()) << ")";
    }
  }
  if (m.J_g_root) {
    os << "\n    J_g = " << root_point_text(*m.J_g_root, o);
  } else if (m.J_g_W) {
    os << "\n    J_g = " << point_text(*m.J_g_W, o);
  }
  return os.str();
}


std::string stability_verdict_text(const stability::Scene& scene, const stability::StabilityVerdict& v,
                                   const TextOptions& o) {
  std::ostringstream os;
  os << "stability: " << stability::to_string(v.stability)
     << (v.criterion == stability::Criterion::Dynamic ? " (dynamic criterion, for " + v.inertia_basis + ")" : "")
     << "\nreason: " << (v.stability == stability::Stability::None ? v.equilibrium.reason : v.reason);
  for (const std::string& n : v.neutral) {
    os << "\nneutral: " << n;
  }
  if (v.stability != stability::Stability::None) {
    if (v.strip_margin_squared_root && !v.strip_margin_squared) {  // an irrational strip bound
      os << "\nmargin to the strip ends: " << decimal12(std::sqrt(geom::to_double(*v.strip_margin_squared_root)))
         << " m";
      if (o.exact) {
        os << " (squared " << geom::to_exact_string(*v.strip_margin_squared_root) << ")";
      }
    } else if (v.strip_margin_squared) {
      os << "\nmargin to the strip ends: " << decimal12(std::sqrt(geom::to_double(*v.strip_margin_squared))) << " m";
      if (o.exact) {
        os << " (squared " << geom::to_rational_string(*v.strip_margin_squared) << ")";
      }
    }
    if (v.s_lim_minus_s_root) {
      os << "\ns_lim - s: "
         << with_exact(geom::to_decimal_string(*v.s_lim_minus_s_root), geom::to_exact_string(*v.s_lim_minus_s_root), o)
         << " m";
    } else if (v.s_lim_minus_s) {
      os << "\ns_lim - s: " << number_text(*v.s_lim_minus_s, o) << " m";
    }
    if (v.min_eigenvalue) {
      os << "\nsmallest eigenvalue of the second-order form: " << decimal12(*v.min_eigenvalue)
         << " m (decimal, for people)";
    }
    for (const auto& m : v.modes) {
      os << "\n" << motion_mode_text(scene, m, o);
    }
  }
  return os.str();
}


std::string stability_region_text(const stability::Scene& scene, const stability::StabilityRegion& r,
                                  const TextOptions& o) {
  using K = stability::StabilityPiece::Kind;
  std::ostringstream os;
  os << "stability region:";
  if (r.pieces.empty()) {
    os << (r.complete ? " empty (no CG position is stable)" : " none found (not resolved exactly: see the notes)");
  }
  // a bound: rational, or algebraic on a scene with irrational curvature terms
  auto bound = [&](const std::optional<FT>& v, const std::optional<geom::Root>& a, const char* inf) {
    if (v) return number_text(*v, o);
    return a ? root_number_text(*a, o) : std::string(inf);
  };
  auto end_text = [&](const std::optional<geom::Point2>& q, const std::optional<geom::RootPoint>& a) {
    return q ? point_text(*q, o) : root_point_text(*a, o);
  };
  for (const auto& p : r.pieces) {
    os << "\n  " << stability::describe_kind(p) << ": ";
    if (p.kind == K::Band) {
      if (p.x_lo || p.x_hi || p.x_lo_root || p.x_hi_root || (!stability::band_lo(p) && !stability::band_hi(p))) {
        os << bound(p.x_lo, p.x_lo_root, "-inf") << " < x_G < " << bound(p.x_hi, p.x_hi_root, "+inf") << "   [m]";
      } else {
        os << bound(p.s_lo, p.s_lo_root, "-inf") << " < L x G < " << bound(p.s_hi, p.s_hi_root, "+inf")
           << "   [N m]";
      }
      continue;
    }
    if (p.x || p.x_root) {
      os << "x_G = " << bound(p.x, p.x_root, "");
    } else {
      os << "L x G = " << bound(p.s_root ? std::nullopt : std::optional<FT>(p.s), p.s_root, "");
    }
    if (p.kind == K::Point) {
      os << ", the point " << end_text(p.from_W, p.from_root);
      continue;
    }
    if (p.from_W || p.from_root) {
      os << ", from " << end_text(p.from_W, p.from_root) << (p.from_closed ? " (included)" : " (excluded)");
    } else {
      os << ", from infinitely far below";
    }
    if (p.to_W || p.to_root) {
      os << " up to " << end_text(p.to_W, p.to_root) << (p.to_closed ? " (included)" : " (excluded)");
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
      os << "\n" << motion_mode_text(scene, m, o);
    }
  }
  return os.str();
}


std::string check_text(const SceneReadResult& read, const geom::Point2& G, const stability::EquilibriumRegion& region,
                       const stability::StabilityVerdict& sv, const TextOptions& o) {
  const stability::Scene& scene = read.scene;
  const stability::EquilibriumVerdict& v = sv.equilibrium;
  std::ostringstream os;
  os << "scene: " << scene.name << "\ncg: " << point_text(G, o) << "\nequilibrium: " << (v.equilibrium ? "yes" : "no");
  if (v.equilibrium) {
    if (v.on_boundary && region.kind != stability::EquilibriumRegion::Kind::Line) {
      os << " (on the boundary of the equilibrium region)";
    }
    if (v.friction_saturated) {
      os << " (needs a contact force on a friction-cone edge)";
    }
  }
  os << "\n" << stability_verdict_text(scene, sv, o) << "\n";
  if (v.equilibrium) {
    for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
      os << "  " << scene.contacts[i].id << ": " << (v.active[i] ? "active" : "unloaded") << ", force ";
      if (!v.f_root.empty()) {  // irrational contact points or normals: the witness in the scene's field
        os << root_point_text(v.f_root[i], o) << " N, nu = "
           << with_exact(decimal12(std::sqrt(geom::to_double(v.nu_squared_root[i]))),
                         stability::nu_text(v.nu_squared_root[i]), o)
           << "\n";
        continue;
      }
      os << vector_text(v.f_W[i], o) << " N, nu = " << nu(v.nu_squared[i], o) << "\n";
    }
  }
  os << equilibrium_region_text(region, o) << "\n";
  for (const std::string& n : read.notes) {
    os << "note: " << n << "\n";
  }
  return os.str();
}


std::string region_text(const SceneReadResult& read, const std::string& file, const stability::EquilibriumRegion& region,
                        const stability::StabilityRegion& sr, const TextOptions& o) {
  std::ostringstream os;
  os << "scene: " << read.scene.name << " (" << file << "), " << read.scene.contacts.size() << " contact(s), weight "
     << number_text(read.scene.weight(), o) << " N"
     << (sr.criterion == stability::Criterion::Dynamic ? ", dynamic criterion" : "") << "\n"
     << equilibrium_region_text(region, o) << "\n"
     << stability_region_text(read.scene, sr, o) << "\n";
  for (const std::string& n : read.notes) {
    os << "note: " << n << "\n";
  }
  return os.str();
}


std::string certificate_text(const std::vector<SceneReadResult>& reads, const std::vector<std::string>& files,
                             const stability::CgBox& box, const stability::Certificate& c, const TextOptions& o) {
  std::ostringstream os;
  os << "cg box: [" << number_text(box.x_min, o) << ", " << number_text(box.x_max, o) << "] x ["
     << number_text(box.y_min, o) << ", " << number_text(box.y_max, o) << "] m\n";
  os << (c.certified ? "certified" : "NOT certified") << ": " << c.explanation << "\n";
  if (!c.certified) {
    os << "failing scene: " << files.at(c.scene_index) << " (" << reads.at(c.scene_index).scene.name << ")\n";
    if (c.counterexample) {
      const auto& v = *c.counterexample;
      os << "counterexample cg: " << point_text(v.p_WG, o) << "\n"
         << "stability there: " << stability::to_string(v.stability) << "\nreason: " << v.reason << "\n";
    }
  }
  for (const auto& in : reads) {
    for (const std::string& n : in.notes) os << "note: " << n << "\n";
  }
  return os.str();
}

}  // namespace poise::io
