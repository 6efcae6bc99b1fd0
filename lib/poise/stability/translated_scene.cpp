#include "poise/stability/translated_scene.hpp"

#include "poise/core/check.hpp"

namespace poise::stability {

namespace {

using geom::Root;
using geom::RootPoint;

std::optional<Point2> rational_point(const RootPoint& p) {
  const std::optional<FT> x = geom::rational_value(p.x), y = geom::rational_value(p.y);
  return x && y ? std::optional<Point2>(Point2(*x, *y)) : std::nullopt;
}

RootPoint plus(const RootPoint& a, const RootPoint& b) { return {a.x + b.x, a.y + b.y}; }
RootPoint minus(const RootPoint& a, const RootPoint& b) { return {a.x - b.x, a.y - b.y}; }
// the rational stand-in of a translated point: its nearest doubles (relative error 2^-53; the translated
// scene is never drawn, and the engine reads point_root() on it); rational_near's 1e-15 m would cost exact
// brackets per contact on every decided line
Point2 nearest_doubles(const RootPoint& p) { return Point2(FT(geom::to_double(p.x)), FT(geom::to_double(p.y))); }
RootPoint of(const Point2& p) { return {Root(p.x()), Root(p.y())}; }

// a point field pair (rational q, algebraic r; exclusive, as the engine fills them) moved by P
void shift(std::optional<Point2>& q, std::optional<RootPoint>& r, const RootPoint& P) {
  if (!q && !r) return;
  const RootPoint m = plus(r ? *r : of(*q), P);
  q = rational_point(m);
  if (q) {
    r.reset();
  } else {
    r = m;
  }
}

}  // namespace


Scene translated_scene(const Scene& scene, const RootPoint& P) {
  const std::optional<Point2> Pr = rational_point(P);
  Scene t = scene;
  for (Contact& c : t.contacts) {
    c.p_root = minus(c.point_root(), P);
    c.p_WC = nearest_doubles(*c.p_root);
  }
  for (AppliedForce& a : t.applied) {
    if (a.at_cg) continue;
    const RootPoint q = minus(a.point_root(), P);
    if (const std::optional<Point2> qr = rational_point(q)) {  // rational offsets keep rational scenes rational
      a.p_WP = *qr;
      a.p_root.reset();
    } else {
      a.p_root = q;
      a.p_WP = nearest_doubles(q);
    }
  }
  if (t.p_WG) {
    t.p_WG = Pr ? std::optional<Point2>(*t.p_WG - (*Pr - CGAL::ORIGIN)) : std::nullopt;
  }
  return t;
}


void translate_back(MotionMode& m, const RootPoint& P) {
  shift(m.key.pole_W, m.key.pole_root, P);
  shift(m.pole_W, m.pole_root, P);
  shift(m.inflection_pole_W, m.inflection_pole_root, P);
  shift(m.J_g_W, m.J_g_root, P);
  if (m.inflection_circle_W || m.inflection_centre_root) {
    const RootPoint c = plus(m.inflection_centre_root ? *m.inflection_centre_root
                                                      : of(m.inflection_circle_W->center()),
                             P);
    const Root r2 = m.inflection_radius_squared_root ? *m.inflection_radius_squared_root
                                                     : Root(m.inflection_circle_W->squared_radius());
    const std::optional<Point2> cr = rational_point(c);
    const std::optional<FT> r2r = geom::rational_value(r2);
    if (cr && r2r) {
      m.inflection_circle_W = geom::Circle2(*cr, *r2r);
      m.inflection_centre_root.reset();
      m.inflection_radius_squared_root.reset();
    } else {
      m.inflection_circle_W.reset();
      m.inflection_centre_root = c;
      m.inflection_radius_squared_root = r2;
    }
  }
}


StabilityVerdict stability_at_root(const Scene& scene, const RootPoint& G, Criterion criterion) {
  const Scene t = translated_scene(scene, G);
  StabilityVerdict v = stability_at(t, equilibrium_region(t), Point2(0, 0), criterion);
  for (MotionMode& m : v.modes) {
    translate_back(m, G);
  }
  return v;
}

}  // namespace poise::stability
