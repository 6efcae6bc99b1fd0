#pragma once
// Two descriptions of one scene (a real curve and its osculating circle, a radius and a centre) must give the
// same verdict, modes and J_g exactly: the check shared by the curve-builder and the algebraic tests.
#include <catch2/catch.hpp>

#include "poise/geom/kernel.hpp"
#include "poise/stability/stability_at.hpp"

namespace poise::test {

/// CHECKs that stability_at of a and b at G agree: verdict, reason, modes (key, name, J_g rational and
/// algebraic) and the second-order values.
inline void check_same_verdict(const stability::Scene& a, const stability::Scene& b, const geom::Point2& G) {
  INFO("G = (" << geom::to_double(G.x()) << ", " << geom::to_double(G.y()) << ")");
  auto va = stability::stability_at(a, G), vb = stability::stability_at(b, G);
  CHECK(va.stability == vb.stability);
  CHECK(va.reason == vb.reason);
  REQUIRE(va.modes.size() == vb.modes.size());
  for (std::size_t k = 0; k < va.modes.size(); ++k) {
    CHECK(va.modes[k].key == vb.modes[k].key);
    CHECK(va.modes[k].name == vb.modes[k].name);
    CHECK(va.modes[k].J_g_W == vb.modes[k].J_g_W);
    REQUIRE(va.modes[k].J_g_root.has_value() == vb.modes[k].J_g_root.has_value());
    if (va.modes[k].J_g_root) {
      CHECK(va.modes[k].J_g_root->x == vb.modes[k].J_g_root->x);
      CHECK(va.modes[k].J_g_root->y == vb.modes[k].J_g_root->y);
    }
  }
  REQUIRE(va.second_order.size() == vb.second_order.size());
  for (std::size_t k = 0; k < va.second_order.size(); ++k) {
    CHECK(va.second_order[k].value_root == vb.second_order[k].value_root);
  }
}

}  // namespace poise::test
