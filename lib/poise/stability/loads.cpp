#include "poise/stability/loads.hpp"

namespace poise::stability {

LoadResultants load_resultants(const Scene& scene) {
  LoadResultants r;
  r.L_W = Vector2(0, -scene.weight());
  r.F_fixed_W = Vector2(0, 0);
  r.m_F = FT(0);
  r.w_F = FT(0);
  geom::Root m_root(0), w_root(0);  // the irrational points' part (AppliedForce::p_root)
  bool irrational = false;
  for (const AppliedForce& a : scene.applied) {
    if (a.at_cg) {
      r.L_W = r.L_W + a.f_W;
    } else if (a.has_root_point()) {
      // P × F and F · P on the exact point, never on the stand-in p_WP
      const geom::RootPoint& P = *a.p_root;
      r.F_fixed_W = r.F_fixed_W + a.f_W;
      m_root += P.x * a.f_W.y() - P.y * a.f_W.x();
      w_root += a.f_W.x() * P.x + a.f_W.y() * P.y;
      irrational = true;
    } else {
      const Vector2 P = a.p_WP - CGAL::ORIGIN;
      r.F_fixed_W = r.F_fixed_W + a.f_W;
      r.m_F += geom::cross(P, a.f_W);
      r.w_F += a.f_W * P;
    }
  }
  if (irrational) {
    r.m_F_root = m_root + r.m_F;
    r.w_F_root = w_root + r.w_F;
    r.m_F = FT(0);
    r.w_F = FT(0);
  }
  r.R_W = -(r.L_W + r.F_fixed_W);
  return r;
}

}  // namespace poise::stability
