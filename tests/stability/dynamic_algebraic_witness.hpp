#pragma once
// The exact check of a dynamic witness on an algebraic scene (irrational contact points or normals), shared by
// the algebraic dynamic tests: Newton–Euler in the field, each force against its status and each contact
// acceleration against its status, along the exact point_root(), normal_root() and tangent_root().
#include <catch2/catch.hpp>

#include "poise/geom/algebraic.hpp"
#include "poise/stability/dynamic_realizability.hpp"

namespace poise::test {

/// CHECKs that d satisfies m a_G = F, I α = τ_G exactly, every force fits its contact's status (no force when
/// separating, along the normal when sliding, inside the cone when sticking, on the edge opposing the slip)
/// and every contact acceleration its status (recomputed here from the exact points and normals); the applied
/// forces at their exact points.
inline void require_valid_witness(const stability::Scene& s, const geom::Point2& G, const stability::DynamicStart& d) {
  using CS = stability::ContactStart;
  using geom::Root;
  using geom::RootPoint;
  REQUIRE(d.zeta_G_root);
  REQUIRE(d.I_G_root);
  REQUIRE(d.f_W_root.size() == s.contacts.size());
  Root Fx(0), Fy(-s.weight()), tau(0);
  for (const stability::AppliedForce& a : s.applied) {  // at the exact point when irrational (AppliedForce::p_root)
    Fx += a.f_W.x();
    Fy += a.f_W.y();
    if (!a.at_cg) {
      const RootPoint P = a.point_root();
      tau += (P.x - Root(G.x())) * a.f_W.y() - (P.y - Root(G.y())) * a.f_W.x();
    }
  }
  const Root ax = (*d.zeta_G_root)[0], ay = (*d.zeta_G_root)[1], alpha = (*d.zeta_G_root)[2];
  REQUIRE(CGAL::is_positive(*d.I_G_root));
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const stability::Contact& c = s.contacts[i];
    const RootPoint C = c.point_root(), n = c.normal_root(), t = c.tangent_root();
    const RootPoint& f = d.f_W_root[i];
    const Root rx = C.x - Root(G.x()), ry = C.y - Root(G.y());
    Fx += f.x;
    Fy += f.y;
    tau += rx * f.y - ry * f.x;
    const Root acx = ax - alpha * ry, acy = ay + alpha * rx;
    const Root an = acx * n.x + acy * n.y, at = acx * t.x + acy * t.y;
    const Root fn = f.x * n.x + f.y * n.y, ft = f.x * t.x + f.y * t.y;
    const CS k = d.start.contacts[i];
    if (k == CS::Separates) {
      CHECK((CGAL::is_positive(an) && CGAL::is_zero(fn) && CGAL::is_zero(ft)));
      continue;
    }
    CHECK((CGAL::is_zero(an) && !CGAL::is_negative(fn)));
    if (k == CS::Slides) CHECK(CGAL::is_zero(ft));
    if (k == CS::Sticks) CHECK((CGAL::is_zero(at) && CGAL::abs(ft) <= fn * c.mu));
    if (k == CS::SlipsPositive || k == CS::SlipsNegative) {
      const geom::FT sg = k == CS::SlipsPositive ? geom::FT(1) : geom::FT(-1);
      CHECK((CGAL::is_positive(at * sg) && ft == -(fn * (sg * c.mu))));
    }
  }
  CHECK(ax * s.mass == Fx);
  CHECK(ay * s.mass == Fy);
  CHECK(*d.I_G_root * alpha == tau);
}

}  // namespace poise::test
