#include "poise/stability/kinematic_disturbance.hpp"

#include <vector>

#include "poise/core/check.hpp"

namespace poise::stability {

namespace {

using geom::cross;

// k×X = (−X_y, X_x)
Vector2 perp(const Vector2& x) { return Vector2(-x.y(), x.x()); }

FT norm_of_normal(const Contact& c) {
  FT r;
  POISE_CHECK_ARG(geom::exact_sqrt(c.normal_squared_length(), r),
                  "contact " + c.id + ": the normal has irrational length, so this arc's radius is irrational "
                  "(its centre of curvature is exact: use the centre form)");
  return r;
}

void check_arc(const Contact& c, const Curve& curve) {
  POISE_CHECK_ARG(curve.is_arc() && (curve.sigma_root || !CGAL::is_zero(curve.sigma.value_or(curve.rho))),
                  "contact " + c.id + ": not an arc");
}

// whether the σ of side k of contact c is irrational: an algebraic σ, or a radius on an irrational |n|
// (|n|² = normal_squared_length(): rational also for an irrational normal, Contact::n_root)
bool sigma_irrational(const Contact& c, const Curve& k) {
  FT len;
  return k.sigma_root.has_value() || (k.is_arc() && !k.sigma && !geom::exact_sqrt(c.normal_squared_length(), len));
}

// the curvature terms from the σ of the arc sides (statics.md §3, radius form scaled by |n| with ρ = σ|n|,
// P = p/|n|); sigma(curve) gives σ in NT; n·n is the exact normal's (rational by the n_root contract)
template <class NT, class Sigma>
RequiredAccelerationT<NT> required_from(const Contact& c, Sigma sigma) {
  const FT nn = c.normal_squared_length();
  const Curve &m = c.body, &f = c.ground;
  RequiredAccelerationT<NT> q;
  if (m.is_arc() && f.is_arc()) {
    NT sm = sigma(m), sf = sigma(f), d = sf - sm;
    q.pp = NT(1) / (NT(nn) * d);
    q.pN = NT(-2) * sm / d;
    q.NN = sm * sf * NT(nn) / d;
  } else if (m.is_arc() && f.is_line()) {
    q.NN = sigma(m) * NT(nn);  // f flat: ρ_m N²
  } else if (m.is_line() && f.is_arc()) {
    q.pN = NT(2);  // m flat: 2PN − ρ_f N²
    q.NN = -sigma(f) * NT(nn);
  } else if (m.is_corner() && f.is_arc()) {
    q.pp = NT(1) / (NT(nn) * sigma(f));  // m corner: P²/ρ_f
  } else if (m.is_corner() && f.is_line()) {
    // zero
  } else if (m.is_arc() && f.is_corner()) {
    q.pN = NT(2);  // f corner: 2PN − P²/ρ_m
    q.pp = NT(-1) / (NT(nn) * sigma(m));
  } else {
    POISE_ASSERT(m.is_line() && f.is_corner());
    q.pN = NT(2);
  }
  return q;
}

void check_admissible(const Contact& c) {
  ContactCurvature k = contact_curvature(c);
  POISE_CHECK_ARG(k != ContactCurvature::Invalid,
                  "contact " + c.id + ": the body and ground curves interpenetrate (need k_m - k_f > 0; " +
                      "corner on corner and line on line are not point contacts)");
  POISE_CHECK_ARG(k != ContactCurvature::Conforming,
                  "contact " + c.id + ": conforming curves (equal curvatures): second order is inconclusive");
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
  check_arc(c, curve);
  POISE_CHECK_ARG(!curve.sigma_root, "contact " + c.id + ": its centre of curvature is irrational (arc_sigma_root)");
  return curve.sigma ? *curve.sigma : curve.rho / norm_of_normal(c);
}


geom::Root arc_sigma_root(const Contact& c, const Curve& curve) {
  check_arc(c, curve);
  if (curve.sigma) {
    return geom::Root(*curve.sigma);
  }
  if (curve.sigma_root) {
    return *curve.sigma_root;
  }
  const FT q = c.normal_squared_length();
  return geom::sqrt_root(q) * (curve.rho / q);  // ρ/√q = (ρ/q)·√q
}


FT arc_rho(const Contact& c, const Curve& curve) {
  check_arc(c, curve);
  POISE_CHECK_ARG(!curve.sigma_root, "contact " + c.id + ": its radius of curvature is irrational");
  return curve.sigma ? *curve.sigma * norm_of_normal(c) : curve.rho;
}


bool sigma_rational(const Contact& c) { return !sigma_irrational(c, c.body) && !sigma_irrational(c, c.ground); }


geom::FieldPtr scene_field(const Scene& scene) {
  std::vector<FT> q;  // n·n of the radius arcs on irrational |n|
  geom::FieldPtr f;   // the fields of the algebraic σ
  for (const Contact& k : scene.contacts) {
    if (k.p_root) {
      f = geom::join(f, geom::join(k.p_root->x.field(), k.p_root->y.field()));
    }
    if (k.n_root) {
      f = geom::join(f, geom::join(k.n_root->x.field(), k.n_root->y.field()));
    }
    const FT nn = k.normal_squared_length();
    if (CGAL::is_zero(nn)) {
      continue;
    }
    for (const Curve* side : {&k.body, &k.ground}) {
      if (side->sigma_root) {
        f = geom::join(f, side->sigma_root->field());
      } else if (sigma_irrational(k, *side)) {
        q.push_back(nn);
      }
    }
  }
  for (const AppliedForce& a : scene.applied) {  // m_F, w_F of irrational force points (loads.hpp)
    if (a.has_root_point()) {
      f = geom::join(f, geom::join(a.p_root->x.field(), a.p_root->y.field()));
    }
  }
  return q.empty() ? f : geom::join(f, geom::field_of(q));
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
  // k = 1/(σ|n|): sign(k_m − k_f) = sign(1/σ_m − 1/σ_f), both sides on the contact's own √(n·n) (in
  // rationals when σ is rational: the common case keeps its cost)
  CGAL::Sign s;
  if (sigma_rational(c)) {
    FT km = m.is_line() ? FT(0) : FT(1) / arc_sigma(c, m);
    FT kf = f.is_line() ? FT(0) : FT(1) / arc_sigma(c, f);
    s = CGAL::sign(km - kf);
  } else {
    geom::Root km = m.is_line() ? geom::Root(0) : geom::Root(1) / arc_sigma_root(c, m);
    geom::Root kf = f.is_line() ? geom::Root(0) : geom::Root(1) / arc_sigma_root(c, f);
    s = CGAL::sign(km - kf);
  }
  switch (s) {
    case CGAL::POSITIVE: return ContactCurvature::Admissible;
    case CGAL::ZERO: return ContactCurvature::Conforming;
    default: return ContactCurvature::Invalid;
  }
}


RequiredAcceleration required_acceleration(const Contact& c) {
  check_admissible(c);
  return required_from<FT>(c, [&](const Curve& k) { return arc_sigma(c, k); });
}


RequiredAccelerationT<geom::Root> required_acceleration_root(const Contact& c, const geom::FieldPtr& field) {
  check_admissible(c);
  return required_from<geom::Root>(c, [&](const Curve& k) { return geom::in_field(arc_sigma_root(c, k), field); });
}


FT scaled_required_normal_acceleration(const Contact& c, const FT& p, const FT& N) {
  const RequiredAcceleration q = required_acceleration(c);
  return q.pp * p * p + q.pN * p * N + q.NN * N * N;
}


GapSeries kinematic_disturbance(const Contact& c, const Twist& xi, const TwistRate& zeta) {
  POISE_CHECK_ARG(!c.has_root_point(), "kinematic_disturbance: contact " + c.id +
                                          " has an irrational point (Contact::p_root): its gap series is not "
                                          "rational; the stability analysis handles it in the scene's field");
  POISE_CHECK_ARG(!c.has_root_normal(), "kinematic_disturbance: contact " + c.id +
                                           " has an irrational normal (Contact::n_root): its gap series is not "
                                           "rational; the stability analysis handles it in the scene's field");
  const Vector2 C = c.p_WC - CGAL::ORIGIN;
  const Vector2 v_C = xi.v_W + xi.omega * perp(C);
  const Vector2 a_C = zeta.a_W + zeta.alpha * perp(C) - (xi.omega * xi.omega) * C;
  GapSeries g;
  g.C_scaled = v_C * c.n_W;
  const FT p = v_C * c.t_W();
  CGAL::Sign sd;
  if (sigma_rational(c)) {
    g.D_scaled = (a_C * c.n_W - scaled_required_normal_acceleration(c, p, xi.omega)) / FT(2);
    sd = CGAL::sign(g.D_scaled);
  } else {
    const RequiredAccelerationT<geom::Root> q = required_acceleration_root(c, nullptr);
    const FT& N = xi.omega;
    const geom::Root D = (geom::Root(a_C * c.n_W) - (q.pp * (p * p) + q.pN * (p * N) + q.NN * (N * N))) / FT(2);
    g.D_scaled_root = D;
    sd = CGAL::sign(D);
  }
  FT len;
  if (geom::exact_sqrt(c.n_W.squared_length(), len)) {
    g.C = g.C_scaled / len;
    g.D = g.D_scaled / len;
  }
  CGAL::Sign s = CGAL::sign(g.C_scaled);
  if (s == CGAL::ZERO) {
    s = sd;
  }
  g.kind = s == CGAL::POSITIVE ? GapClass::Separation
                               : (s == CGAL::ZERO ? GapClass::Persistence : GapClass::Penetration);
  return g;
}

}  // namespace poise::stability
