// Equilibrium regions of theory §5 T14/T15 and the closed forms of §2.3. Expected values are the theory's
// exact numbers (label E there: exact generator enumeration, cross-checked by Monte-Carlo) or the closed forms
// quoted next to each check, computed by hand.
#include "poise/stability/equilibrium_region.hpp"

#include <catch2/catch.hpp>

#include "scene_builders.hpp"

using namespace poise::test;
using poise::stability::EquilibriumRegion;
using poise::stability::equilibrium_at;
using poise::stability::equilibrium_region;
using Kind = EquilibriumRegion::Kind;

namespace {
void require_strip(const Scene& s, const FT& lo, const FT& hi) {
  EquilibriumRegion r = equilibrium_region(s);
  REQUIRE(r.is_vertical());
  REQUIRE(r.x_lo());
  REQUIRE(r.x_hi());
  CHECK(poise::geom::to_rational_string(*r.x_lo()) == poise::geom::to_rational_string(lo));
  CHECK(poise::geom::to_rational_string(*r.x_hi()) == poise::geom::to_rational_string(hi));
  CHECK(r.kind == (lo == hi ? Kind::Line : Kind::Strip));
}

// independent check of a witness: force and moment balance recomputed here, forces inside the cones
void check_witness(const Scene& s, const Point2& G) {
  EquilibriumRegion r = equilibrium_region(s);
  auto v = equilibrium_at(s, r, G);
  REQUIRE(v.equilibrium);
  Vector2 sumf(0, 0);
  FT moment(0);
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const auto& c = s.contacts[i];
    const Vector2& f = v.f_W[i];
    sumf = sumf + f;
    moment += poise::geom::cross(c.p_WC - CGAL::ORIGIN, f);
    FT fn = f * c.n_W, ft = f * c.t_W();
    CHECK(fn >= 0);
    CHECK(ft * ft <= c.mu * c.mu * fn * fn);
  }
  Vector2 grav(0, -s.weight());
  Vector2 total = sumf + grav;
  moment += poise::geom::cross(G - CGAL::ORIGIN, grav);
  for (const auto& a : s.applied) {
    Point2 p = a.at_cg ? G : a.p_WP;
    total = total + a.f_W;
    moment += poise::geom::cross(p - CGAL::ORIGIN, a.f_W);
  }
  CHECK(total == Vector2(0, 0));
  CHECK(moment == FT(0));
}
}  // namespace

TEST_CASE("equilibrium_region: T15a two point feet on flat ground", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, 0, 1, q("1/2")));
  add(s, point_contact(1, 0, 0, 1, q("1/2")));
  require_strip(s, 0, 1);  // support interval [min x_i, max x_i]
  check_witness(s, Point2(q("0.3"), 5));
  auto v = equilibrium_at(s, equilibrium_region(s), Point2(q("0.3"), 5));
  CHECK_FALSE(v.friction_saturated);
  CHECK_FALSE(v.on_boundary);
  CHECK(v.active[0]);
  CHECK(v.active[1]);
  // frictionless vertical supports: ν = lever-rule shares 0.7, 0.3 (the interior witness may add a squeeze, so
  // only the sum of normal forces is fixed: ν1 + ν2 = 1 for vertical normals)
  CHECK(v.normal_part[0] + v.normal_part[1] == FT(1));
  CHECK_FALSE(equilibrium_at(s, equilibrium_region(s), Point2(q("-0.01"), 0)).equilibrium);
  auto b = equilibrium_at(s, equilibrium_region(s), Point2(1, 0));
  CHECK(b.equilibrium);
  CHECK(b.on_boundary);
}

TEST_CASE("equilibrium_region: T15b incline of slope 3/4", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, -3, 4, q("4/5")));
  add(s, point_contact(1, q("3/4"), -3, 4, q("4/5")));
  require_strip(s, 0, 1);  // ends are single supports x_i (R = ŷ inside both cones since 3/4 < 4/5)
  check_witness(s, Point2(q("0.5"), 1));
  Scene t = unit_weight_scene();
  add(t, point_contact(0, 0, -3, 4, q("7/10")));
  add(t, point_contact(1, q("3/4"), -3, 4, q("7/10")));
  CHECK(equilibrium_region(t).kind == Kind::Empty);  // μ = 7/10 < tan β = 3/4
  add_force(s, q("1/5"), 0, 0, q("0.1"));
  require_strip(s, q("-1/50"), q("113/100"));  // x_i + (y_i − y_F) F/W at both feet
  check_witness(s, Point2(q("1.1"), 0));
}

TEST_CASE("equilibrium_region: T15c authors' stairs with and without F", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, 0, 1, q("0.4")));
  add(s, point_contact(1, 1, 0, 1, q("0.41")));
  require_strip(s, 0, 1);
  add_force(s, q("0.2"), 0, 0, q("0.1"));
  require_strip(s, q("-1/50"), q("59/50"));  // single supports x_i + (y_i − y_F) F/W
  check_witness(s, Point2(q("1.17"), q("0.4")));
}

TEST_CASE("equilibrium_region: T15d authors' 30 degree incline", "[stability]") {
  // normal 120° from +x (30° from vertical), a rational unit vector within 1e-15 rad; C2 on the incline line
  Vector2 n = poise::geom::unit_vector_from_deg(120);
  // the incline line's direction (the tangent), oriented towards +x
  Vector2 dir(n.y(), -n.x());
  if (dir.x() < 0) dir = -dir;
  FT k = FT(1) / dir.x();
  Point2 C2 = Point2(0, 0) + k * dir;  // x = 1 exactly, y = tan 30° to within 1e-15
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, n.x(), n.y(), q("0.6")));
  add(s, point_contact(C2.x(), C2.y(), n.x(), n.y(), q("0.61")));
  add_force(s, q("0.2"), 0, 0, q("0.1"));
  EquilibriumRegion r = equilibrium_region(s);
  REQUIRE(r.kind == Kind::Strip);
  // closed form of single supports: x_lo = 0 − 0.1·0.2, x_hi = 1 + (tan 30° − 0.1)·0.2 ≈ 1.0955 (theory)
  CHECK(*r.x_lo() == q("-1/50"));
  CHECK(*r.x_hi() == FT(1) + (C2.y() - q("0.1")) * q("0.2"));
  CHECK(std::abs(poise::geom::to_double(*r.x_hi()) - (1 + (std::tan(M_PI / 6) - 0.1) * 0.2)) < 1e-14);
}

TEST_CASE("equilibrium_region: T15e authors' curve (normals 10 and 30 degrees)", "[stability]") {
  Vector2 n1 = poise::geom::unit_vector_from_deg(100), n2 = poise::geom::unit_vector_from_deg(120);
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, n1.x(), n1.y(), q("0.6"), Curve::arc(q("0.2")), Curve::arc(-1)));
  add(s, point_contact(1, q("0.6"), n2.x(), n2.y(), q("0.61"), Curve::arc(q("0.2")), Curve::arc(-1)));
  require_strip(s, 0, 1);
  add_force(s, q("0.1"), 0, 0, q("0.1"));
  require_strip(s, q("-1/100"), q("21/20"));  // x_i + (y_i − y_F) F/W: 0 − 0.01, 1 + 0.05
}

TEST_CASE("equilibrium_region: T15f steep stairs where friction widens the region", "[stability]") {
  // closed form [(L − μH)/2, (L + μH)/2] for μH > L, here L = H = 1
  for (int mu : {2, 3}) {
    Scene s = unit_weight_scene();
    add(s, point_contact(0, 0, 0, 1, FT(mu)));
    add(s, point_contact(1, 1, 0, 1, FT(mu)));
    require_strip(s, FT(1 - mu) / 2, FT(1 + mu) / 2);
    check_witness(s, Point2(FT(1 - mu) / 2 + q("0.01"), 0));
  }
}

TEST_CASE("equilibrium_region: T15g V-groove walls at 45 degrees", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(-1, 1, 1, 1, q("1/5")));
  add(s, point_contact(1, 1, -1, 1, q("1/5")));
  require_strip(s, q("-5/13"), q("5/13"));  // edge-pair intersections only (vertical in neither cone)
  check_witness(s, Point2(q("0.38"), 3));
  auto v = equilibrium_at(s, equilibrium_region(s), Point2(q("5/13"), 0));
  CHECK(v.on_boundary);
  CHECK(v.friction_saturated);  // the end of the strip needs both forces on cone edges
}

TEST_CASE("equilibrium_region: T15h floor plus ceiling, frictionless", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, 0, 1, 0));
  add(s, point_contact(2, 1, 0, -1, 0));
  EquilibriumRegion r = equilibrium_region(s);
  CHECK(r.kind == Kind::HalfPlane);
  CHECK_FALSE(r.x_lo());
  REQUIRE(r.x_hi());
  CHECK(*r.x_hi() == 0);  // (−∞, 0]
  check_witness(s, Point2(-7, 2));
}

TEST_CASE("equilibrium_region: T15i antipodal squeeze is force closure", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, 1, 0, q("1/2")));
  add(s, point_contact(1, 0, -1, 0, q("1/2")));
  CHECK(equilibrium_region(s).kind == Kind::Plane);
  check_witness(s, Point2(40, -3));
}

TEST_CASE("equilibrium_region: T15j single contact with a fixed applied force", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, 0, 1, q("0.3")));
  add_force(s, q("0.2"), 0, 5, q("0.1"));
  require_strip(s, q("-1/50"), q("-1/50"));  // x_C + (y_C − y_F) F/W
  Scene t = unit_weight_scene();
  add(t, point_contact(0, 0, 0, 1, q("0.3")));
  add_force(t, q("0.4"), 0, 0, q("0.1"));
  CHECK(equilibrium_region(t).kind == Kind::Empty);  // |F|/W = 0.4 > μ
}

TEST_CASE("equilibrium_region: T15k single tilted contact with friction", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(2, 1, -1, 3, q("1/2")));
  require_strip(s, 2, 2);  // x = x_C since tan β = 1/3 ≤ μ
  auto v = equilibrium_at(s, equilibrium_region(s), Point2(2, 7));
  CHECK(v.equilibrium);
  CHECK_FALSE(v.friction_saturated);
  // f = R = ŷ: a = f·n/|n|² = 3/10, ν² = a²|n|² = 9/10
  CHECK(v.normal_part[0] == q("3/10"));
  CHECK(v.nu_squared[0] == q("9/10"));
  CHECK(poise::stability::nu_text(v.nu_squared[0]) == "sqrt(9/10)");
  // μ = tan β exactly: equilibrium with the force on the cone edge
  Scene t = unit_weight_scene();
  add(t, point_contact(2, 1, -1, 3, q("1/3")));
  auto w = equilibrium_at(t, equilibrium_region(t), Point2(2, 7));
  CHECK(w.equilibrium);
  CHECK(w.friction_saturated);
}

TEST_CASE("equilibrium_region: T15l frictionless V of T8", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, q("3/5"), q("4/5"), 0, Curve::arc(5), Curve::line()));
  add(s, point_contact(3, 0, q("-3/5"), q("4/5"), 0, Curve::arc(4), Curve::line()));
  require_strip(s, q("3/2"), q("3/2"));  // vertical through the pole O = (3/2, 2)
  auto v = equilibrium_at(s, equilibrium_region(s), Point2(q("3/2"), 1));
  CHECK(v.nu_squared[0] == q("25/64"));  // ν1 = ν2 = 5/8 (theory T8)
  CHECK(v.nu_squared[1] == q("25/64"));
}

TEST_CASE("equilibrium_region: T14 no equilibrium line", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, q("3/5"), q("4/5"), 0));
  add(s, point_contact(1, 0, q("4/5"), q("3/5"), 0));
  CHECK(equilibrium_region(s).kind == Kind::Empty);  // both normals lean right
  // authors' curve geometry, frictionless: ν2 = −0.5077 < 0, so empty
  Vector2 n1 = poise::geom::unit_vector_from_deg(100), n2 = poise::geom::unit_vector_from_deg(120);
  Scene t = unit_weight_scene();
  add(t, point_contact(0, 0, n1.x(), n1.y(), 0));
  add(t, point_contact(1, q("0.6"), n2.x(), n2.y(), 0));
  CHECK(equilibrium_region(t).kind == Kind::Empty);
}

TEST_CASE("equilibrium_region: single contact, force attached at the CG (theory 2.3)", "[stability]") {
  // L = F − W ŷ acts at G: G must lie on the line through C parallel to L; it exists iff −L ∈ cone
  Scene s = unit_weight_scene();
  add(s, point_contact(0, 0, 0, 1, q("1/2")));
  add_force_at_cg(s, q("1/5"), 0);
  EquilibriumRegion r = equilibrium_region(s);
  CHECK(r.kind == Kind::Line);
  CHECK_FALSE(r.is_vertical());
  CHECK(r.L_W == Vector2(q("1/5"), -1));
  CHECK(equilibrium_at(s, r, Point2(q("-1/5"), 1)).equilibrium);  // C + (−1)·L
  CHECK_FALSE(equilibrium_at(s, r, Point2(0, 1)).equilibrium);
  check_witness(s, Point2(q("-2/5"), 2));
  Scene t = unit_weight_scene();
  add(t, point_contact(0, 0, 0, 1, q("1/2")));
  add_force_at_cg(t, q("3/5"), 0);  // tilt atan 0.6 > atan 0.5
  CHECK(equilibrium_region(t).kind == Kind::Empty);
}

TEST_CASE("equilibrium_region: single frictionless contact needs a vertical normal", "[stability]") {
  Scene s = unit_weight_scene();
  add(s, point_contact(q("0.5"), 0, 0, 3, 0));
  require_strip(s, q("0.5"), q("0.5"));
  Scene t = unit_weight_scene();
  add(t, point_contact(q("0.5"), 0, q("0.001"), 1, 0));
  CHECK(equilibrium_region(t).kind == Kind::Empty);
}

TEST_CASE("equilibrium_region: no contacts", "[stability]") {
  Scene s = unit_weight_scene();
  CHECK(equilibrium_region(s).kind == Kind::Empty);
  add_force_at_cg(s, 0, 1);  // weightless: L = 0, R = 0, balanced everywhere
  CHECK(equilibrium_region(s).kind == Kind::Plane);
}
