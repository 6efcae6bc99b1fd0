#pragma once
// Field-by-field comparison of two stability verdicts of one geometry given in two number forms (rational
// and algebraic points or normals), and the random scenes the algebraic stability tests compare on.
#include <catch2/catch.hpp>

#include <optional>
#include <random>

#include "poise/core/check.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/stability_at.hpp"

#include "scene_builders.hpp"

namespace poise::test {

/// The kinematic verdict with the equilibrium region and verdict given (by hand, or by another engine).
inline stability::StabilityVerdict verdict_with(const Scene& s, const stability::EquilibriumRegion& R,
                                                const stability::EquilibriumVerdict& e, const Point2& G) {
  return stability::stability_at(s, R, G, stability::Criterion::Kinematic, e);
}

/// A second-order sample's value in either form.
inline geom::Root sample_value(const stability::StabilityVerdict::SecondOrderSample& smp) {
  return smp.value_root ? *smp.value_root : geom::Root(smp.value);
}

/// The value of a rational field or its algebraic mirror.
inline std::optional<geom::Root> either(const std::optional<FT>& r, const std::optional<geom::Root>& a) {
  if (a) return a;
  if (r) return geom::Root(*r);
  return std::nullopt;
}

/// Whether two points, each given in a rational field and/or its algebraic mirror, are the same (or both
/// absent).
inline bool same_point(const std::optional<Point2>& p, const std::optional<geom::RootPoint>& pr,
                       const std::optional<Point2>& q, const std::optional<geom::RootPoint>& qr) {
  std::optional<geom::RootPoint> a = pr, b = qr;
  if (!a && p) a = geom::RootPoint{p->x(), p->y()};
  if (!b && q) b = geom::RootPoint{q->x(), q->y()};
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->x == b->x && a->y == b->y);
}

/// CHECKs that every field of two verdicts of one geometry agrees exactly (either number form): verdict,
/// reason, symmetry, modes (name, key, pole, inflection pole, J_g), second-order samples and margins. When b's
/// twist rows are a's times a common λ (λ² = form_scale), a sector's form may be scaled by λ²: its edge twists
/// are lifts of perpendiculars to the other contacts' rows (unscaled when no row constrains the plane).
inline void check_same(const stability::StabilityVerdict& a, const stability::StabilityVerdict& b,
                       const FT& form_scale = FT(1)) {
  using geom::Root;
  CHECK(a.stability == b.stability);
  CHECK(a.reason == b.reason);
  CHECK(a.neutral == b.neutral);
  CHECK(a.deciding_mode == b.deciding_mode);
  REQUIRE(a.modes.size() == b.modes.size());
  for (std::size_t i = 0; i < a.modes.size(); ++i) {
    const stability::MotionMode &m = a.modes[i], &n = b.modes[i];
    CHECK(m.name == n.name);
    CHECK(m.key.persisting == n.key.persisting);
    CHECK(m.key.lifting == n.key.lifting);
    CHECK(m.key.grazing == n.key.grazing);
    CHECK(same_point(m.pole_W, m.pole_root, n.pole_W, n.pole_root));
    CHECK(same_point(m.inflection_pole_W, m.inflection_pole_root, n.inflection_pole_W, n.inflection_pole_root));
    CHECK(same_point(m.J_g_W, m.J_g_root, n.J_g_W, n.J_g_root));
  }
  REQUIRE(a.second_order.size() == b.second_order.size());
  for (std::size_t i = 0; i < a.second_order.size(); ++i) {
    const auto &x = a.second_order[i], &y = b.second_order[i];
    CHECK(x.key == y.key);
    CHECK(x.dim == y.dim);
    if (x.dim == 1) {
      CHECK(sample_value(x) == sample_value(y));
      continue;
    }
    bool one = true, scaled = true;
    for (std::size_t k = 0; k < 3; ++k) {
      const Root fx = x.form_root ? (*x.form_root)[k] : Root(x.form[k]);
      const Root fy = y.form_root ? (*y.form_root)[k] : Root(y.form[k]);
      one = one && fx == fy;
      scaled = scaled && fx * form_scale == fy;
    }
    CHECK((one || scaled));
  }
  CHECK(either(a.s_lim_minus_s, a.s_lim_minus_s_root) == either(b.s_lim_minus_s, b.s_lim_minus_s_root));
  CHECK(either(a.strip_margin_squared, a.strip_margin_squared_root) ==
        either(b.strip_margin_squared, b.strip_margin_squared_root));
}

/// Calls visit(scene, region, G, equilibrium verdict, rational verdict) at five CGs across the equilibrium
/// region of each of `count` random rational scenes of 2–5 contacts (corners and arcs by radius or by centre,
/// on lines and round ground, frictional and frictionless, normals (a, b) with b > 0, mostly of irrational
/// length), or refused(scene, region, G, equilibrium verdict) where the rational engine refuses the CG.
template <class Visit, class Refused>
void for_random_verdicts(std::mt19937& rng, std::size_t count, Visit visit, Refused refused) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::size_t scenes = 0;
  while (scenes < count) {
    Scene s = unit_weight_scene();
    const int k = pick(2, 5);
    for (int i = 0; i < k; ++i) {
      const FT x = FT(pick(-6, 6)) / FT(4), y = FT(pick(-2, 2)) / FT(4);
      const FT nx = FT(pick(-2, 2)), ny = FT(pick(1, 3));
      const FT mu = pick(0, 2) == 0 ? FT(0) : FT(pick(1, 4)) / FT(2);
      Curve body = pick(0, 1) ? Curve::corner() : (pick(0, 1) ? Curve::arc(FT(pick(1, 4)) / FT(2))
                                                              : Curve::centred(FT(pick(1, 4)) / FT(2)));
      Curve ground = pick(0, 2) ? Curve::line() : Curve::arc(-FT(pick(1, 4)));
      add(s, point_contact(x, y, nx, ny, mu, body, ground));
    }
    stability::EquilibriumRegion R;
    try {
      R = stability::equilibrium_region(s);
    } catch (const poise::InvalidArgument&) {
      continue;
    }
    ++scenes;
    if (R.kind == stability::EquilibriumRegion::Kind::Empty) {
      continue;
    }
    // CGs on lines across the region (s = W x for the vertical load)
    const FT lo = R.s_lo.value_or(FT(-2)), hi = R.s_hi.value_or(FT(2));
    for (int j = 0; j <= 4; ++j) {
      const Point2 G(lo + (hi - lo) * FT(j) / FT(4), FT(pick(-2, 6)) / FT(2));
      const stability::EquilibriumVerdict e = stability::equilibrium_at(s, R, G);
      stability::StabilityVerdict v;
      try {
        v = stability::stability_at(s, R, G, stability::Criterion::Kinematic, e);
      } catch (const poise::InvalidArgument&) {
        refused(s, R, G, e);
        continue;
      }
      visit(s, R, G, e, v);
    }
  }
}

}  // namespace poise::test
