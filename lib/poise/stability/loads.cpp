#include "poise/stability/loads.hpp"

namespace poise::stability {

LoadResultants load_resultants(const Scene& scene) {
  LoadResultants r;
  r.L_W = Vector2(0, -scene.weight());
  r.F_fixed_W = Vector2(0, 0);
  r.m_F = FT(0);
  r.w_F = FT(0);
  for (const AppliedForce& a : scene.applied) {
    if (a.at_cg) {
      r.L_W = r.L_W + a.f_W;
    } else {
      const Vector2 P = a.p_WP - CGAL::ORIGIN;
      r.F_fixed_W = r.F_fixed_W + a.f_W;
      r.m_F += geom::cross(P, a.f_W);
      r.w_F += a.f_W * P;
    }
  }
  r.R_W = -(r.L_W + r.F_fixed_W);
  return r;
}

}  // namespace poise::stability
