#include "poise/stability/mode_enumeration.hpp"

#include "poise/core/check.hpp"
#include "poise/stability/lazy_number.hpp"

namespace poise::stability::detail {

using geom::Root;

template <class RT>
bool same_normal_line(const TwistModelT<RT>& c, std::size_t lo, std::size_t hi) {
  const Vec3T<RT> &a = c.rn[lo], &b = c.rn[hi];
  return detail::is_zero(a[0] * b[1] - a[1] * b[0]) && detail::is_zero(a[0] * b[2] - a[2] * b[0]) &&
         detail::is_zero(a[1] * b[2] - a[2] * b[1]);
}

template <class RT>
std::vector<PersistingSetT<RT>> persisting_sets(const TwistModelT<RT>& c) {
  std::vector<PersistingSetT<RT>> out;
  for_each_persisting_set(c, [&](const Mask& S) {
    out.push_back({S.ids, nullspace(first_order_rows(c, S, true))});
  });
  return out;
}

template <class RT>
std::vector<PieceT<RT>> cone_pieces(const std::vector<Vec2T<RT>>& constraints) {
  using Vec2 = Vec2T<RT>;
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
  const Vec2 e1{RT(1), RT(0)}, e2{RT(0), RT(1)};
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

template bool same_normal_line<FT>(const TwistModelT<FT>&, std::size_t, std::size_t);
template bool same_normal_line<Root>(const TwistModelT<Root>&, std::size_t, std::size_t);
template std::vector<PersistingSetT<FT>> persisting_sets<FT>(const TwistModelT<FT>&);
template std::vector<PersistingSetT<Root>> persisting_sets<Root>(const TwistModelT<Root>&);
template std::vector<PieceT<FT>> cone_pieces<FT>(const std::vector<Vec2T<FT>>&);
template std::vector<PieceT<Root>> cone_pieces<Root>(const std::vector<Vec2T<Root>>&);

}  // namespace poise::stability::detail
