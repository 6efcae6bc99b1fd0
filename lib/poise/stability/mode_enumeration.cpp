#include "poise/stability/mode_enumeration.hpp"

#include "poise/core/check.hpp"
#include "poise/stability/lazy_number.hpp"

namespace poise::stability::detail {

bool same_normal_line(const TwistModel& c, std::size_t lo, std::size_t hi) {
  const Vec3 &a = c.rn[lo], &b = c.rn[hi];
  return detail::is_zero(a[0] * b[1] - a[1] * b[0]) && detail::is_zero(a[0] * b[2] - a[2] * b[0]) &&
         detail::is_zero(a[1] * b[2] - a[2] * b[1]);
}

std::vector<PersistingSet> persisting_sets(const TwistModel& c) {
  std::vector<PersistingSet> out;
  for_each_persisting_set(c, [&](const Mask& S) {
    out.push_back({S.ids, nullspace(first_order_rows(c, S, true))});
  });
  return out;
}

std::vector<Piece> cone_pieces(const std::vector<Vec2>& constraints) {
  std::vector<Vec2> a;
  for (const Vec2& x : constraints) {
    if (!is_zero2(x)) {
      a.push_back(x);
    }
  }
  auto feasible_dir = [&](const Vec2& d) {
    for (const Vec2& x : a) {
      if (CGAL::is_negative(dot2(x, d))) {
        return false;
      }
    }
    return true;
  };
  const Vec2 e1{FT(1), FT(0)}, e2{FT(0), FT(1)};
  if (a.empty()) {
    return {{true, e1, e2}, {true, e2, neg2(e1)}, {true, neg2(e1), neg2(e2)}, {true, neg2(e2), e1}};
  }
  std::vector<Vec2> rays;
  for (const Vec2& x : a) {
    for (const Vec2& d : {perp2(x), neg2(perp2(x))}) {
      if (!feasible_dir(d)) {
        continue;
      }
      bool dup = false;
      for (const Vec2& r : rays) {
        dup = dup || same_direction2(r, d);
      }
      if (!dup) {
        rays.push_back(d);
      }
    }
  }
  POISE_ASSERT(rays.size() <= 2);
  if (rays.empty()) {
    return {};
  }
  if (rays.size() == 1) {
    return {{false, rays[0], rays[0]}};
  }
  const Vec2 &u = rays[0], &w = rays[1];
  if (detail::is_zero(cross2(u, w))) {
    // opposite: a line or a half-plane
    for (const Vec2& v : {perp2(u), neg2(perp2(u))}) {
      if (feasible_dir(v)) {
        return {{true, u, v}, {true, v, w}};
      }
    }
    return {{false, u, u}, {false, w, w}};
  }
  return {{true, u, w}};
}

}  // namespace poise::stability::detail
