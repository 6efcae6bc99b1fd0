#pragma once
// The load resultants of a scene (statics.md §2.2, §6.3), computed in one place for the equilibrium region
// and the twist model. Frame W, SI units, exact.

#include "poise/stability/scene.hpp"

namespace poise::stability {

/// Resultants of gravity and the applied forces.
struct LoadResultants {
  Vector2 L_W;        ///< forces that travel with the CG: −W ŷ plus the applied forces "at": "cg" [N]
  Vector2 F_fixed_W;  ///< sum of the forces at fixed body points [N]
  Vector2 R_W;        ///< total contact force required, −(L + F_fixed) [N]
  /// Moment of the fixed forces about the W origin, Σ P × F [N m], and Σ F · P over them (their part of the
  /// potential's second order) [N m], when every fixed point is rational (!irrational()); else 0, never a
  /// stand-in: the exact values are then in m_F_root, w_F_root. Read m_F_exact() / w_F_exact() on the
  /// algebraic paths; the rational paths refuse such scenes (Scene::has_root_points).
  FT m_F;
  FT w_F;
  std::optional<geom::Root> m_F_root, w_F_root;  ///< the same exactly when some point is (AppliedForce::p_root)

  bool irrational() const { return m_F_root.has_value(); }
  /// m_F, w_F exactly in either case [N m].
  geom::Root m_F_exact() const { return m_F_root ? *m_F_root : geom::Root(m_F); }
  geom::Root w_F_exact() const { return w_F_root ? *w_F_root : geom::Root(w_F); }
};

LoadResultants load_resultants(const Scene& scene);

}  // namespace poise::stability
