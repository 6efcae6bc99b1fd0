// The second-order rule of the dynamic criterion on closed forms where the first order vanishes. At rest a
// first-order neutral motion ξ (g·ξ = 0) starts only through a kick; along it the contacts that separate
// (r_j·ξ > 0) carry nothing, so it is a motion only if the contacts it keeps hold the body alone (otherwise the
// missing force gives an O(1) acceleration: a start from rest, which the start enumeration decides, or one
// that pushes back into the separating contact, so ξ is no motion). For the motions kept, the thesis'
// second-order (curvature) test decides, under both criteria alike.
#include <catch2/catch.hpp>

#include "poise/stability/dynamic_realizability.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"
#include "scene_builders.hpp"

using namespace poise::test;
namespace st = poise::stability;

namespace {

st::Stability verdict(const Scene& s, const Point2& G, st::Criterion c) {
  return st::stability_at(s, st::equilibrium_region(s), G, c).stability;
}

}  // namespace

TEST_CASE("dynamic second order: a disc rolling on a floor", "[stability][dynamic]") {
  // disc of radius r = 1 touching the floor y = 0 at the origin, μ = 1/2; the CG on the normal line x = 0 at
  // height y. Rolling by θ carries the CG to height r − (r − y) cos θ: V̈ ∝ W (r − y), so rolling is first-order
  // neutral and raises the CG at second order iff y < r. No start from rest: rolling needs f_t = −m α y and
  // I α = y f_t, i.e. α (I + m y²) = 0 (derived in the comment of dynamic_realizability.cpp's tests).
  const Scene s = one(point_contact(0, 0, 0, 1, q("1/2"), Curve::arc(FT(1)), Curve::line()));
  for (const char* y : {"1/2", "-1"}) {
    const Point2 G(0, q(y));
    CHECK(st::realizable_starts(s, G, st::InertiaModel{}).empty());
    CHECK(verdict(s, G, st::Criterion::Kinematic) == st::Stability::Stable);
    CHECK(verdict(s, G, st::Criterion::Dynamic) == st::Stability::Stable);
  }
  for (const char* y : {"2", "3/2"}) {
    const Point2 G(0, q(y));
    CHECK(st::realizable_starts(s, G, st::InertiaModel{}).empty());
    CHECK(verdict(s, G, st::Criterion::Kinematic) == st::Stability::Unstable);
    CHECK(verdict(s, G, st::Criterion::Dynamic) == st::Stability::Unstable);  // the second order is kept
  }
}

TEST_CASE("dynamic second order: a disc in a smooth V-groove", "[stability][dynamic]") {
  // disc of radius 1 centred at O = (0, 5/4) in the frictionless groove of faces with unit normals (3/5, 4/5)
  // and (−3/5, 4/5), touching at C = O − n = (∓3/5, 9/20). Both normal lines pass through O, so the equilibrium
  // region is the line x = 0 and turning the disc about O keeps both contacts (the surface slides in place):
  // first-order neutral on x = 0, the CG at height O_y + (y − O_y) cos θ, V̈ ∝ −W (y − O_y): stable below
  // the centre, unstable above it. The kept contacts hold the body (both stay), so the second order stands.
  const Scene s = two(point_contact(q("-3/5"), q("9/20"), q("3/5"), q("4/5"), 0, Curve::arc(FT(1)), Curve::line()),
                      point_contact(q("3/5"), q("9/20"), q("-3/5"), q("4/5"), 0, Curve::arc(FT(1)), Curve::line()));
  REQUIRE(st::equilibrium_region(s).kind == st::EquilibriumRegion::Kind::Line);
  const Point2 below(0, q("1/2")), above(0, 2);
  CHECK(st::realizable_starts(s, below, st::InertiaModel{}).empty());
  CHECK(verdict(s, below, st::Criterion::Kinematic) == st::Stability::Stable);
  CHECK(verdict(s, below, st::Criterion::Dynamic) == st::Stability::Stable);
  CHECK(verdict(s, above, st::Criterion::Kinematic) == st::Stability::Unstable);
  CHECK(verdict(s, above, st::Criterion::Dynamic) == st::Stability::Unstable);
}

TEST_CASE("dynamic second order: a neutral pivot that unloads a needed contact is no motion",
          "[stability][dynamic]") {
  // a box on a floor with corners A = (−1, 0), B = (1, 0), μ = 1/2, the CG straight above A at (−1, 1): the
  // pivot about A lifting B is first-order neutral (v_G horizontal) and lowers the CG at second order; A alone
  // holds the body (the weight through A), so the second order stands: unstable under both criteria.
  const Scene box = two(point_contact(-1, 0, 0, 1, q("1/2")), point_contact(1, 0, 0, 1, q("1/2")));
  const Point2 G(-1, 1);
  CHECK(verdict(box, G, st::Criterion::Kinematic) == st::Stability::Unstable);
  CHECK(verdict(box, G, st::Criterion::Dynamic) == st::Stability::Unstable);
}

TEST_CASE("dynamic second order: a neutral slip of a loaded frictional contact is no escape", "[stability][dynamic]") {
  // the ladder (foot (1, 0), μ = 1/4; top (0, 2) on a smooth wall) at the strip end x_G = d − μh = 1/2: the
  // slip about the normals' intersection O = (1, 2) is first-order neutral there (α (I + m(h − y)²) =
  // ν_A (d − x − μh) = 0: no start), with the foot sliding under the load N = W. Along it friction dissipates
  // μ N |Δs|, first order in the displacement, against a second-order release of V: no escape, so the rule
  // drops it (the top alone cannot hold the body). What is left is the saturated foot: `critical`.
  const Scene s = two(point_contact(1, 0, 0, 1, q("1/4")), point_contact(0, 2, 1, 0, 0, Curve::arc(FT(1) / FT(10)), Curve::line()));
  const Point2 G(q("1/2"), 1);
  CHECK(st::realizable_starts(s, G, st::InertiaModel{}).empty());
  const auto v = st::stability_at(s, st::equilibrium_region(s), G, st::Criterion::Dynamic);
  CHECK(v.stability == st::Stability::Critical);
  CHECK(v.reason.find("friction-cone edge") != std::string::npos);
}
