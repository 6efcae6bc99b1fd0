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
  FT m_F;             ///< moment of the fixed forces about the W origin, Σ P × F [N m]
  FT w_F;             ///< Σ F · P over the fixed forces (their part of the potential's second order) [N m]
};

LoadResultants load_resultants(const Scene& scene);

}  // namespace poise::stability
