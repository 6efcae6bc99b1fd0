// Kinematic disturbance classification, theory §5 T7 (disc r = 1 on a floor, contact at the origin). The
// expected (C_Δ, D_Δ) are the theory's exact gap series (label L there: exact gap functions); the twist and
// its rate are derived here by hand from each pose law (a(t), b(t), θ(t)): v = (ȧ, ḃ), ω = θ̇,
// a = (ä, b̈), α = θ̈ at t = 0.
#include "poise/stability/kinematic_disturbance.hpp"

#include <catch2/catch.hpp>

#include "poise/core/check.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
using poise::stability::GapClass;
using poise::stability::kinematic_disturbance;
using poise::stability::Twist;
using poise::stability::TwistRate;

namespace {
Contact disc_on(Curve ground) { return point_contact(0, 0, 0, 1, 0, Curve::arc(1), ground); }

void require_gap(const Contact& c, const Twist& xi, const TwistRate& z, const FT& C, const FT& D, GapClass k) {
  auto g = kinematic_disturbance(c, xi, z);
  REQUIRE(g.C);
  REQUIRE(g.D);
  CHECK(*g.C == C);
  if (C == FT(0)) {
    CHECK(*g.D == D);
  }
  CHECK(g.kind == k);
}
}  // namespace

TEST_CASE("kinematic_disturbance: T7 disc on a floor", "[stability]") {
  const Contact floor = disc_on(Curve::line());
  // pivot as if hinged at the contact: θ = t → (0, −1/2), penetration
  require_gap(floor, {Vector2(0, 0), 1}, {Vector2(0, 0), 0}, 0, q("-1/2"), GapClass::Penetration);
  // true rolling: a = sin t − t, b = 1 − cos t, θ = t → v = 0, a = (0, 1): (0, 0) persistence
  require_gap(floor, {Vector2(0, 0), 1}, {Vector2(0, 1), 0}, 0, 0, GapClass::Persistence);
  // spin about the centre (0, 1): v = −ω k×(0,1) = (1, 0), a = ω² (0, 1): persistence
  require_gap(floor, {Vector2(1, 0), 1}, {Vector2(0, 1), 0}, 0, 0, GapClass::Persistence);
  // vertical lift b = t: C_Δ = 1, separation
  require_gap(floor, {Vector2(0, 1), 0}, {Vector2(0, 0), 0}, 1, 0, GapClass::Separation);
  // horizontal slide a = t: persistence
  require_gap(floor, {Vector2(1, 0), 0}, {Vector2(0, 0), 0}, 0, 0, GapClass::Persistence);
}

TEST_CASE("kinematic_disturbance: T7 slide on a bump and in a bowl", "[stability]") {
  // convex bump of radius 2 (ρ_f = −2): (0, +1/6) separation; bowl of radius 3 (ρ_f = +3): (0, −1/4)
  require_gap(disc_on(Curve::arc(-2)), {Vector2(1, 0), 0}, {Vector2(0, 0), 0}, 0, q("1/6"),
              GapClass::Separation);
  require_gap(disc_on(Curve::arc(3)), {Vector2(1, 0), 0}, {Vector2(0, 0), 0}, 0, q("-1/4"),
              GapClass::Penetration);
}

TEST_CASE("kinematic_disturbance: flat and corner limits match the radius form", "[stability]") {
  // a corner pivoting on a floor keeps contact to second order with zero normal acceleration
  Contact corner = point_contact(0, 0, 0, 1, 0, Curve::corner(), Curve::line());
  require_gap(corner, {Vector2(0, 0), 1}, {Vector2(0, 0), 0}, 0, 0, GapClass::Persistence);
  // a flat body edge on a ground corner (peg) sliding with v_C·t = 1, ω = 1: a_req = 2PN = 2 (radius form
  // limit m flat, f corner), so a_C·n = 0 gives D = −1: penetration
  Contact edge = point_contact(0, 0, 0, 1, 0, Curve::line(), Curve::corner());
  require_gap(edge, {Vector2(1, 0), 1}, {Vector2(0, 0), 0}, 0, -1, GapClass::Penetration);
  // a non-unit normal (0, 2) gives the same series along n̂
  Contact scaled = point_contact(0, 0, 0, 2, 0, Curve::arc(1), Curve::line());
  require_gap(scaled, {Vector2(0, 0), 1}, {Vector2(0, 0), 0}, 0, q("-1/2"), GapClass::Penetration);
}

TEST_CASE("kinematic_disturbance: invalid curvature pairs throw", "[stability]") {
  Contact cc = point_contact(0, 0, 0, 1, 0, Curve::corner(), Curve::corner());
  CHECK_THROWS_AS(kinematic_disturbance(cc, {Vector2(0, 0), 1}, {}), poise::InvalidArgument);
  // convex body arc of radius 3/10 inside a concave ground arc of radius 1/5 interpenetrates
  Contact bad = point_contact(0, 0, 0, 1, 0, Curve::arc(q("3/10")), Curve::arc(q("1/5")));
  CHECK_THROWS_AS(kinematic_disturbance(bad, {Vector2(0, 0), 1}, {}), poise::InvalidArgument);
}

TEST_CASE("kinematic_disturbance: an arc of rational radius on a normal of irrational length is exact in Q(sqrt 2)",
          "[stability]") {
  // body arc ρ = 1 on flat ground at C = O, normal (1, 1), spin ω = 1 about O, ζ = 0: a_C = 0, v_C = 0, so
  // C_Δ = 0 and D_Δ = ½(0 − ρ ω²) = −1/2 along n̂ (statics.md §3, flat ground a_req = ρ_m N²): |n|·D_Δ = −√2/2
  Contact irr = point_contact(0, 0, 1, 1, 0, Curve::arc(1), Curve::line());
  auto g = kinematic_disturbance(irr, {Vector2(0, 0), 1}, {});
  CHECK(g.C_scaled == FT(0));
  REQUIRE(g.D_scaled_root);
  CHECK(*g.D_scaled_root == poise::geom::Root(FT(0), FT(-1) / FT(2), FT(2)));
  CHECK(g.kind == GapClass::Penetration);
}
