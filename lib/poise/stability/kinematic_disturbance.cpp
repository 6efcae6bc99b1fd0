#include "poise/stability/kinematic_disturbance.hpp"

#include "poise/core/check.hpp"

namespace poise::stability {

namespace {

using geom::cross;

// k×X = (−X_y, X_x)
Vector2 perp(const Vector2& x) { return Vector2(-x.y(), x.x()); }

FT norm_of_normal(const Contact& c) {
  FT r;
  POISE_CHECK_ARG(geom::exact_sqrt(c.n_W.squared_length(), r),
                  "contact " + c.id +
                      ": an arc given by its radius needs a normal of rational length, e.g. (3,4) or normal_deg; "
                      "give the arc by its centre of curvature instead (scene-format.md)");
  return r;
}

}  // namespace


std::string to_string(GapClass g) {
  switch (g) {
    case GapClass::Separation: return "separation";
    case GapClass::Persistence: return "persistence";
    case GapClass::Penetration: return "penetration";
  }
  return "?";
}


FT arc_sigma(const Contact& c, const Curve& curve) {
  POISE_CHECK_ARG(curve.is_arc() && !CGAL::is_zero(curve.sigma.value_or(curve.rho)), "contact " + c.id + ": not an arc");
  return curve.sigma ? *curve.sigma : curve.rho / norm_of_normal(c);
}


FT arc_rho(const Contact& c, const Curve& curve) {
  POISE_CHECK_ARG(curve.is_arc() && !CGAL::is_zero(curve.sigma.value_or(curve.rho)), "contact " + c.id + ": not an arc");
  return curve.sigma ? *curve.sigma * norm_of_normal(c) : curve.rho;
}


ContactCurvature contact_curvature(const Contact& c) {
  const Curve &m = c.body, &f = c.ground;
  if ((m.is_corner() && f.is_corner()) || (m.is_line() && f.is_line())) {
    return ContactCurvature::Invalid;
  }
  // k_m = +∞ for a body corner, k_f = −∞ for a ground corner: always admissible
  if (m.is_corner() || f.is_corner()) {
    return ContactCurvature::Admissible;
  }
  // k = 1/(σ|n|): sign(k_m − k_f) = sign(1/σ_m − 1/σ_f)
  FT km = m.is_line() ? FT(0) : FT(1) / arc_sigma(c, m);
  FT kf = f.is_line() ? FT(0) : FT(1) / arc_sigma(c, f);
  switch (CGAL::sign(km - kf)) {
    case CGAL::POSITIVE: return ContactCurvature::Admissible;
    case CGAL::ZERO: return ContactCurvature::Conforming;
    default: return ContactCurvature::Invalid;
  }
}


RequiredAcceleration required_acceleration(const Contact& c) {
  ContactCurvature k = contact_curvature(c);
  POISE_CHECK_ARG(k != ContactCurvature::Invalid,
                  "contact " + c.id + ": the body and ground curves interpenetrate (need k_m - k_f > 0; " +
                      "corner on corner and line on line are not point contacts)");
  POISE_CHECK_ARG(k != ContactCurvature::Conforming,
                  "contact " + c.id + ": conforming curves (equal curvatures): second order is inconclusive");
  const FT nn = c.n_W.squared_length();
  const Curve &m = c.body, &f = c.ground;
  RequiredAcceleration q;
  // statics.md §3, radius form scaled by |n| with ρ = σ|n|, P = p/|n|
  if (m.is_arc() && f.is_arc()) {
    FT sm = arc_sigma(c, m), sf = arc_sigma(c, f), d = sf - sm;
    q.pp = FT(1) / (nn * d);
    q.pN = FT(-2) * sm / d;
    q.NN = sm * sf * nn / d;
  } else if (m.is_arc() && f.is_line()) {
    q.NN = arc_sigma(c, m) * nn;  // f flat: ρ_m N²
  } else if (m.is_line() && f.is_arc()) {
    q.pN = FT(2);  // m flat: 2PN − ρ_f N²
    q.NN = -arc_sigma(c, f) * nn;
  } else if (m.is_corner() && f.is_arc()) {
    q.pp = FT(1) / (nn * arc_sigma(c, f));  // m corner: P²/ρ_f
  } else if (m.is_corner() && f.is_line()) {
    // zero
  } else if (m.is_arc() && f.is_corner()) {
    q.pN = FT(2);  // f corner: 2PN − P²/ρ_m
    q.pp = FT(-1) / (nn * arc_sigma(c, m));
  } else {
    POISE_ASSERT(m.is_line() && f.is_corner());
    q.pN = FT(2);
  }
  return q;
}


FT scaled_required_normal_acceleration(const Contact& c, const FT& p, const FT& N) {
  const RequiredAcceleration q = required_acceleration(c);
  return q.pp * p * p + q.pN * p * N + q.NN * N * N;
}


GapSeries kinematic_disturbance(const Contact& c, const Twist& xi, const TwistRate& zeta) {
  const Vector2 C = c.p_WC - CGAL::ORIGIN;
  const Vector2 v_C = xi.v_W + xi.omega * perp(C);
  const Vector2 a_C = zeta.a_W + zeta.alpha * perp(C) - (xi.omega * xi.omega) * C;
  GapSeries g;
  g.C_scaled = v_C * c.n_W;
  const FT p = v_C * c.t_W();
  g.D_scaled = (a_C * c.n_W - scaled_required_normal_acceleration(c, p, xi.omega)) / FT(2);
  FT len;
  if (geom::exact_sqrt(c.n_W.squared_length(), len)) {
    g.C = g.C_scaled / len;
    g.D = g.D_scaled / len;
  }
  CGAL::Sign s = CGAL::sign(g.C_scaled);
  if (s == CGAL::ZERO) {
    s = CGAL::sign(g.D_scaled);
  }
  g.kind = s == CGAL::POSITIVE ? GapClass::Separation
                               : (s == CGAL::ZERO ? GapClass::Persistence : GapClass::Penetration);
  return g;
}

}  // namespace poise::stability
