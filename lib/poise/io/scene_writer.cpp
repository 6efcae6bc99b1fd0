#include "poise/io/scene_writer.hpp"

#include <nlohmann/json.hpp>

#include "poise/core/check.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/geom/algebraic_parse.hpp"
#include "poise/geom/kernel.hpp"

namespace poise::io {

namespace {

using geom::FT;
using geom::to_rational_string;
using ojson = nlohmann::ordered_json;

ojson pair(const FT& a, const FT& b) { return ojson::array({to_rational_string(a), to_rational_string(b)}); }

// inverse of the reader's sign convention: body convex → rho = +r, ground convex → rho = −r
ojson curve(const stability::Contact& k, const stability::Curve& c, bool body) {
  const geom::RootPoint P = k.point_root();   // exact, also where the point is algebraic
  const geom::RootPoint n = k.normal_root();  // exact, also where the normal is algebraic
  const FT q = k.normal_squared_length();
  if (c.is_corner()) {
    return ojson{{"shape", "corner"}};
  }
  if (c.is_line()) {
    return ojson{{"shape", "line"}};
  }
  FT rho = c.rho;
  if (c.sigma_root) {
    // an algebraic centre (the extension of scene-format.md): its exact coordinates as "a + b*sqrt(m)"; the
    // reader gives back σ = (C − P)·n/(n·n), the same number
    const geom::Root& sigma = *c.sigma_root;
    const geom::Root x = sigma * n.x + P.x, y = sigma * n.y + P.y;
    return ojson{{"shape", "arc"},
                 {"centre", ojson::array({geom::to_exact_string(x), geom::to_exact_string(y)})},
                 {"derived", ojson{{"sigma", geom::to_exact_string(sigma)},
                                   {"sigma_decimal", geom::to_decimal_string(sigma)},
                                   {"centre_decimal", ojson::array({geom::to_decimal_string(x),
                                                                    geom::to_decimal_string(y)})}}}};
  }
  if (c.sigma) {
    FT len;
    if (!geom::exact_sqrt(q, len)) {
      // centre form (the extension of scene-format.md): exact where |n|, so the radius, is irrational
      const geom::Root x = *c.sigma * n.x + P.x, y = *c.sigma * n.y + P.y;
      return ojson{{"shape", "arc"}, {"centre", ojson::array({geom::to_exact_string(x), geom::to_exact_string(y)})}};
    }
    rho = *c.sigma * len;  // a radius v1 can express: written as v1
  }
  POISE_CHECK_ARG(!CGAL::is_zero(rho), "an arc curve needs a nonzero signed radius rho");
  bool convex = CGAL::is_positive(rho) == body;
  ojson out{{"shape", "arc"}, {"radius", to_rational_string(CGAL::abs(rho))}, {"side", convex ? "convex" : "concave"}};
  FT len;
  if (!c.sigma && !geom::exact_sqrt(q, len)) {
    // |n| irrational: σ = ρ/|n| = (ρ/q)·√q and the centre C + σ n lie in Q(√q); for people (the reader
    // ignores it)
    const geom::Root sigma = geom::sqrt_root(q) * (rho / q);
    const geom::Root x = sigma * n.x + P.x, y = sigma * n.y + P.y;
    out["derived"] = ojson{{"sigma", geom::to_exact_string(sigma)},
                           {"sigma_decimal", geom::to_decimal_string(sigma)},
                           {"centre", ojson::array({geom::to_exact_string(x), geom::to_exact_string(y)})},
                           {"centre_decimal", ojson::array({geom::to_decimal_string(x), geom::to_decimal_string(y)})}};
  }
  return out;
}

}  // namespace


namespace {

// the contact object of the writer ("derived" included)
ojson contact_json(const stability::Contact& c) {
  ojson jc;
  jc["id"] = c.id;
  if (c.p_root) {
    // an algebraic point (the extension of scene-format.md): exact strings "a + b*sqrt(m)", read back as is
    jc["point"] = ojson::array({geom::to_exact_string(c.p_root->x), geom::to_exact_string(c.p_root->y)});
  } else {
    jc["point"] = pair(c.p_WC.x(), c.p_WC.y());
  }
  if (c.n_root) {
    // an algebraic normal (the same extension): exact strings, read back as is (n·n rational)
    jc["normal"] = ojson::array({geom::to_exact_string(c.n_root->x), geom::to_exact_string(c.n_root->y)});
  } else {
    jc["normal"] = pair(c.n_W.x(), c.n_W.y());
  }
  jc["friction"] = to_rational_string(c.mu);
  jc["body"] = curve(c, c.body, true);
  jc["ground"] = curve(c, c.ground, false);
  if (c.p_root || c.n_root) {
    ojson derived = ojson::object();
    if (c.p_root) {
      derived["point_decimal"] =
          ojson::array({geom::to_decimal_string(c.p_root->x), geom::to_decimal_string(c.p_root->y)});
    }
    if (c.n_root) {
      derived["normal_decimal"] =
          ojson::array({geom::to_decimal_string(c.n_root->x), geom::to_decimal_string(c.n_root->y)});
    }
    jc["derived"] = std::move(derived);
  }
  return jc;
}

}  // namespace


std::optional<std::string> unwritable_contact(const stability::Contact& c) {
  const ojson jc = contact_json(c);
  std::optional<std::string> why;
  auto check = [&](const ojson& v, const std::string& field) {
    std::string error;
    if (!why && v.is_string() && !geom::parse_root(v.get<std::string>(), error)) {
      why = field + ": " + error;
    }
  };
  for (const char* key : {"point", "normal"}) {
    check(jc[key][0], std::string(key) + "[0]");
    check(jc[key][1], std::string(key) + "[1]");
  }
  check(jc["friction"], "friction");
  for (const char* side : {"body", "ground"}) {
    const ojson& s = jc[side];
    if (s.contains("centre")) {
      check(s["centre"][0], std::string(side) + ".centre[0]");
      check(s["centre"][1], std::string(side) + ".centre[1]");
    }
    if (s.contains("radius")) {
      check(s["radius"], std::string(side) + ".radius");
    }
  }
  return why;
}


std::string scene_to_json(const stability::Scene& scene) {
  ojson doc;
  doc["format"] = "poise-scene/1";
  doc["name"] = scene.name;
  doc["mass"] = to_rational_string(scene.mass);
  doc["gravity"] = to_rational_string(scene.gravity);
  if (scene.inertia) {
    doc["inertia"] = to_rational_string(*scene.inertia);
  }
  ojson contacts = ojson::array();
  for (const stability::Contact& c : scene.contacts) {
    ojson jc = contact_json(c);
    contacts.push_back(std::move(jc));
  }
  doc["contacts"] = std::move(contacts);
  ojson applied = ojson::array();
  for (const stability::AppliedForce& a : scene.applied) {
    ojson ja;
    ja["force"] = pair(a.f_W.x(), a.f_W.y());
    if (a.at_cg) {
      ja["at"] = "cg";
    } else {
      // engine-internal (a scene translated by an algebraic offset): the format has no algebraic force point,
      // and writing the stand-in p_WP would change the scene
      POISE_CHECK_ARG(!a.has_root_point(), "scene writer: an applied force at the irrational point (" +
                                               geom::to_exact_string(a.p_root->x) + ", " +
                                               geom::to_exact_string(a.p_root->y) +
                                               ") cannot be written (scene files hold rational force points)");
      ja["at"] = pair(a.p_WP.x(), a.p_WP.y());
    }
    applied.push_back(std::move(ja));
  }
  doc["applied"] = std::move(applied);
  if (scene.p_WG) {
    doc["cg"] = pair(scene.p_WG->x(), scene.p_WG->y());
  }
  // names and ids are UTF-8 from the reader; replace anything else rather than throw
  return doc.dump(2, ' ', false, ojson::error_handler_t::replace) + "\n";
}

}  // namespace poise::io
