// Support polygon, VHP projection and the two VZMP forms of A7 on hand-computed cases.
#include <catch2/catch.hpp>

#include "poise/ctrl/support_polygon.hpp"

using namespace poise::ctrl;
using Catch::Matchers::WithinAbs;

TEST_CASE("vhp_projection: contacts already on the plane project onto themselves", "[ctrl]") {
  const Eigen::Vector3d c(0.1, -0.2, 0.3);
  for (const Eigen::Vector3d& a : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(-0.05, 0.07, 0.0)}) {
    const Eigen::Vector2d p = vhp_projection(c, a, 0.0);
    CHECK(p.x() == a.x());
    CHECK(p.y() == a.y());
  }
}

TEST_CASE("vhp_projection: a hand-computed case of (A-5)", "[ctrl]") {
  // c = (0, 0, 1), a = (1, 0, 0.5), z_V = 0: p = c + (0 - 1)/(0.5 - 1) (a - c) = c + 2 (a - c) = (2, 0, 0)
  const Eigen::Vector2d p = vhp_projection(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0.5), 0.0);
  CHECK_THAT(p.x(), WithinAbs(2.0, 1e-15));
  CHECK_THAT(p.y(), WithinAbs(0.0, 1e-15));
  // a box-top contact at z = 0.05 under a CoM 0.15 m up, 0.02 m behind: scale (0 - 0.15)/(0.05 - 0.15) = 1.5
  const Eigen::Vector2d q = vhp_projection(Eigen::Vector3d(0, -0.02, 0.15), Eigen::Vector3d(0.04, 0.06, 0.05), 0.0);
  CHECK_THAT(q.x(), WithinAbs(0.06, 1e-15));
  CHECK_THAT(q.y(), WithinAbs(-0.02 + 1.5 * 0.08, 1e-15));
}

TEST_CASE("vzmp: the consistent form is the CoP on one plane and corrects for heights (hand case)", "[ctrl]") {
  const std::vector<ContactForce> flat{{{0.0, 0.0, 0.0}, {1.0, 0.0, 10.0}}, {{0.1, 0.0, 0.0}, {0.0, 0.0, 30.0}}};
  // CoP = (0 * 10 + 0.1 * 30) / 40 = 0.075 for both forms
  CHECK_THAT(vzmp_coded(flat).x(), WithinAbs(0.075, 1e-15));
  CHECK_THAT(vzmp_consistent(flat, 0.0).x(), WithinAbs(0.075, 1e-15));
  const std::vector<ContactForce> two{{{0.0, 0.0, 0.05}, {1.0, 0.0, 10.0}}, {{0.1, 0.0, 0.0}, {0.0, 0.0, 10.0}}};
  // consistent: (0 * 10 - 0.05 * 1 + 0.1 * 10 - 0) / 20 = 0.0475; coded: (0 + 1) / 20 = 0.05
  CHECK_THAT(vzmp_consistent(two, 0.0).x(), WithinAbs(0.0475, 1e-15));
  CHECK_THAT(vzmp_coded(two).x(), WithinAbs(0.05, 1e-15));
}

TEST_CASE("convex_hull_xy / polygon_margin: a square, its inside and outside", "[ctrl]") {
  const std::vector<Eigen::Vector2d> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}};
  const std::vector<Eigen::Vector2d> hull = convex_hull_xy(pts);
  REQUIRE(hull.size() == 4);
  CHECK_THAT(polygon_margin(hull, {0.5, 0.5}), WithinAbs(0.5, 1e-15));
  CHECK_THAT(polygon_margin(hull, {0.5, 0.1}), WithinAbs(0.1, 1e-15));
  CHECK_THAT(polygon_margin(hull, {2.0, 0.5}), WithinAbs(-1.0, 1e-15));
  CHECK_THAT(polygon_margin({{0, 0}}, {3.0, 4.0}), WithinAbs(-5.0, 1e-15));
}
