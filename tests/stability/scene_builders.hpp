#pragma once
// Terse scene construction for tests (W = 1 unless a test sets mass/gravity).
#include <string>

#include "poise/geom/exact_input.hpp"
#include "poise/stability/scene.hpp"

namespace poise::test {

using stability::Contact;
using stability::Curve;
using stability::Scene;
using geom::FT;
using geom::Point2;
using geom::Vector2;

inline FT q(const char* text) { return *geom::parse_exact(text); }

inline Scene unit_weight_scene() {
  Scene s;
  s.mass = FT(1);
  s.gravity = FT(1);
  return s;
}

/// Point foot (corner) on straight ground: the usual stance contact.
inline Contact point_contact(const FT& x, const FT& y, const FT& nx, const FT& ny, const FT& mu,
                             Curve body = Curve::corner(), Curve ground = Curve::line()) {
  Contact c;
  c.p_WC = Point2(x, y);
  c.n_W = Vector2(nx, ny);
  c.mu = mu;
  c.body = body;
  c.ground = ground;
  return c;
}

inline void add(Scene& s, Contact c) {
  c.id = "c" + std::to_string(s.contacts.size() + 1);
  s.contacts.push_back(c);
}

/// A unit-weight scene with one contact, or with two.
inline Scene one(const Contact& c) {
  Scene s = unit_weight_scene();
  add(s, c);
  return s;
}

inline Scene two(const Contact& a, const Contact& b) {
  Scene s = unit_weight_scene();
  add(s, a);
  add(s, b);
  return s;
}

inline void add_force(Scene& s, const FT& fx, const FT& fy, const FT& px, const FT& py) {
  stability::AppliedForce f;
  f.f_W = Vector2(fx, fy);
  f.p_WP = Point2(px, py);
  s.applied.push_back(f);
}

inline void add_force_at_cg(Scene& s, const FT& fx, const FT& fy) {
  stability::AppliedForce f;
  f.f_W = Vector2(fx, fy);
  f.at_cg = true;
  s.applied.push_back(f);
}

}  // namespace poise::test
