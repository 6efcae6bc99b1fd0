#include "poise/stability/inflection_circle.hpp"

#include <array>

#include "poise/core/check.hpp"
#include "poise/stability/equilibrium_region.hpp"
#include "poise/stability/kinematic_disturbance.hpp"
#include "poise/stability/lazy_number.hpp"

namespace poise::stability {

namespace {

using geom::cross;

// σ of an arc side: rational (FT), or exact in the scene's field of square roots (Root) for an arc given
// by radius on a normal of irrational length
template <class NT>
NT sigma_of(const Contact& c, const Curve& cv);
template <>
FT sigma_of<FT>(const Contact& c, const Curve& cv) {
  return arc_sigma(c, cv);
}
template <>
geom::Root sigma_of<geom::Root>(const Contact& c, const Curve& cv) {
  return arc_sigma_root(c, cv);
}

// J·N for a conjugate pair on the normal line through O = C + τ N (statics.md §4.4, rational form, with
// the straight-edge and corner limits of §4.1); NT = Root when a σ is irrational (ρ on an irrational |n|)
template <class NT, class TT = FT>
NT inflection_intercept_scaled(const Contact& c, const TT& tau) {
  POISE_CHECK_ARG(contact_curvature(c) == ContactCurvature::Admissible,
                  "contact " + c.id + ": conforming or interpenetrating curves");
  const FT nn = c.normal_squared_length();  // the exact normal's, rational also for Contact::n_root
  const Curve &m = c.body, &f = c.ground;
  if (m.is_arc() && f.is_arc()) {
    NT sm = sigma_of<NT>(c, m), sf = sigma_of<NT>(c, f);
    return (sm - tau) * (sf - tau) * nn / (sf - sm);
  }
  if (f.is_line()) {
    NT sm = m.is_arc() ? sigma_of<NT>(c, m) : NT(0);  // m corner: σ_m = 0
    return (sm - tau) * nn;
  }
  if (m.is_line()) {
    NT sf = f.is_arc() ? sigma_of<NT>(c, f) : NT(0);  // f corner: σ_f = 0
    return (NT(tau) - sf) * nn;
  }
  if (m.is_corner()) {
    NT sf = sigma_of<NT>(c, f);
    return -(sf - tau) * tau * nn / sf;
  }
  POISE_ASSERT(f.is_corner() && m.is_arc());
  NT sm = sigma_of<NT>(c, m);
  return (sm - tau) * tau * nn / sm;
}

// the pole O of the four-bar of c1, c2 and the offsets τ_i of O = C_i + τ_i N_i
struct FourBarPole {
  Point2 O;
  FT tau1, tau2;
};
FourBarPole four_bar_pole(const Contact& c1, const Contact& c2) {
  POISE_CHECK_ARG(!c1.has_root_point() && !c2.has_root_point(),
                  "four-bar: irrational contact points (Contact::p_root): use four_bar_inflection_circle_root");
  const Vector2 &N1 = c1.n_W, &N2 = c2.n_W;
  FT d = cross(N1, N2);
  POISE_CHECK_ARG(!detail::is_zero(d), "four-bar: parallel normals (the pole is at infinity)");
  // O = C1 + τ1 N1 = C2 + τ2 N2
  FT tau1 = cross(c2.p_WC - c1.p_WC, N2) / d;
  Point2 O = c1.p_WC + tau1 * N1;
  FT tau2 = ((O - c2.p_WC) * N2) / N2.squared_length();
  return {O, tau1, tau2};
}

// the same at exact points and normals (irrational contact points or normals: O and the τ_i in their field;
// N_i·N_i is rational by the n_root contract)
struct FourBarPoleRoot {
  geom::RootPoint O;
  geom::Root tau1, tau2;
};
FourBarPoleRoot four_bar_pole_root(const Contact& c1, const Contact& c2) {
  const geom::RootPoint N1 = c1.normal_root(), N2 = c2.normal_root();
  const geom::Root d = N1.x * N2.y - N1.y * N2.x;
  POISE_CHECK_ARG(!CGAL::is_zero(d), "four-bar: parallel normals (the pole is at infinity)");
  const geom::RootPoint C1 = c1.point_root(), C2 = c2.point_root();
  const geom::Root dx = C2.x - C1.x, dy = C2.y - C1.y;
  const geom::Root tau1 = (dx * N2.y - dy * N2.x) / d;  // O = C1 + τ1 N1 = C2 + τ2 N2
  const geom::RootPoint O{C1.x + tau1 * N1.x, C1.y + tau1 * N1.y};
  const geom::Root tau2 = ((O.x - C2.x) * N2.x + (O.y - C2.y) * N2.y) / c2.normal_squared_length();
  return {O, tau1, tau2};
}

// J from J·N1 = w1, J·N2 = w2 (Cramer), on rational normals or exact ones (geom::RootPoint)
template <class NT>
std::array<NT, 2> solve_J(const Vector2& N1, const Vector2& N2, const NT& w1, const NT& w2) {
  const FT det = N1.x() * N2.y() - N1.y() * N2.x();
  return {(w1 * N2.y() - w2 * N1.y()) / det, (w2 * N1.x() - w1 * N2.x()) / det};
}
std::array<geom::Root, 2> solve_J(const geom::RootPoint& N1, const geom::RootPoint& N2, const geom::Root& w1,
                                  const geom::Root& w2) {
  const geom::Root det = N1.x * N2.y - N1.y * N2.x;
  return {(w1 * N2.y - w2 * N1.y) / det, (w2 * N1.x - w1 * N2.x) / det};
}

// signed curvature k = 1/ρ along n̂ [1/m]; corners as ±infinity flags
struct K {
  bool infinite = false;  // corner
  FT k = FT(0);
};
K curvature(const Contact& c, const Curve& cv, bool body) {
  if (cv.is_corner()) {
    return {true, FT(body ? 1 : -1)};
  }
  if (cv.is_line()) {
    return {false, FT(0)};
  }
  return {false, FT(1) / arc_rho(c, cv)};
}

// q = k_m k_f/(k_m − k_f): ÿ_G-contribution per unit sliding speed² (statics.md §4.4 degenerate case 1)
FT sliding_q(const Contact& c) {
  K km = curvature(c, c.body, true), kf = curvature(c, c.ground, false);
  if (km.infinite) {
    return kf.k;  // m corner: q → k_f
  }
  if (kf.infinite) {
    return -km.k;  // f corner: q → −k_m
  }
  return km.k * kf.k / (km.k - kf.k);
}

template <class NT>
Stability compare_below(const NT& y, const NT& y_lim, bool saturated) {
  switch (CGAL::compare(y, y_lim)) {
    case CGAL::SMALLER: return saturated ? Stability::Critical : Stability::Stable;
    case CGAL::EQUAL: return Stability::Critical;
    default: return Stability::Unstable;
  }
}

// y_G against the height of J_g of rolling on c (exactly, in the field of c's σ when it is irrational)
Stability below_rolling_jg(const Point2& G, const Contact& c, bool saturated) {
  if (sigma_rational(c)) {
    return compare_below(G.y(), rolling_inflection_circle(c).J_g().y(), saturated);
  }
  return compare_below(geom::Root(G.y()), rolling_inflection_circle_root(c).J_g().y, saturated);
}

bool has_conforming(const Scene& s) {
  for (const Contact& c : s.contacts) {
    if (contact_curvature(c) != ContactCurvature::Admissible) {
      return true;
    }
  }
  return false;
}

}  // namespace


geom::Circle2 InflectionCircle::circle() const {
  return geom::Circle2(pole_W + J_W / FT(2), J_W.squared_length() / FT(4));
}


Point2 InflectionCircle::J_g() const { return Point2(pole_W.x(), pole_W.y() + J_W.y()); }


InflectionCircle rolling_inflection_circle(const Contact& c) {
  POISE_CHECK_ARG(!c.has_root_normal(), "contact " + c.id + ": irrational normal (Contact::n_root): use "
                                        "rolling_inflection_circle_root");
  POISE_CHECK_ARG(!c.has_root_point(), "contact " + c.id + ": irrational contact point (Contact::p_root): use "
                                       "rolling_inflection_circle_root");
  // J = a_C/ω² = d n̂; |n| d = J·N/|n|... in rational form J = (J·N/|N|²) N with τ = 0
  FT JN = inflection_intercept_scaled<FT>(c, FT(0));
  return {c.p_WC, (JN / c.n_W.squared_length()) * c.n_W};
}


InflectionCircle four_bar_inflection_circle(const Contact& c1, const Contact& c2) {
  POISE_CHECK_ARG(!c1.has_root_normal() && !c2.has_root_normal(),
                  "irrational contact normal (Contact::n_root): use four_bar_inflection_circle_root");
  const FourBarPole p = four_bar_pole(c1, c2);
  const auto J = solve_J<FT>(c1.n_W, c2.n_W, inflection_intercept_scaled<FT>(c1, p.tau1),
                             inflection_intercept_scaled<FT>(c2, p.tau2));
  return {p.O, Vector2(J[0], J[1])};
}


geom::RootPoint InflectionCircleRoot::inflection_pole() const { return {pole_W.x + J_W.x, pole_W.y + J_W.y}; }


geom::RootPoint InflectionCircleRoot::centre() const { return {pole_W.x + J_W.x / FT(2), pole_W.y + J_W.y / FT(2)}; }


geom::Root InflectionCircleRoot::squared_radius() const { return (J_W.x * J_W.x + J_W.y * J_W.y) / FT(4); }


geom::RootPoint InflectionCircleRoot::J_g() const { return {pole_W.x, pole_W.y + J_W.y}; }


InflectionCircleRoot rolling_inflection_circle_root(const Contact& c) {
  // as rolling_inflection_circle, with J·N in the field of the contact's σ, along the exact normal
  const geom::Root k = inflection_intercept_scaled<geom::Root>(c, FT(0)) / c.normal_squared_length();
  const geom::RootPoint n = c.normal_root();
  return {c.point_root(), {k * n.x, k * n.y}};
}


InflectionCircleRoot four_bar_inflection_circle_root(const Contact& c1, const Contact& c2) {
  if (c1.has_root_normal() || c2.has_root_normal()) {
    const FourBarPoleRoot p = four_bar_pole_root(c1, c2);
    const auto J = solve_J(c1.normal_root(), c2.normal_root(), inflection_intercept_scaled<geom::Root>(c1, p.tau1),
                           inflection_intercept_scaled<geom::Root>(c2, p.tau2));
    return {p.O, {J[0], J[1]}};
  }
  if (c1.has_root_point() || c2.has_root_point()) {
    const FourBarPoleRoot p = four_bar_pole_root(c1, c2);
    const auto J = solve_J<geom::Root>(c1.n_W, c2.n_W, inflection_intercept_scaled<geom::Root>(c1, p.tau1),
                                       inflection_intercept_scaled<geom::Root>(c2, p.tau2));
    return {p.O, {J[0], J[1]}};
  }
  const FourBarPole p = four_bar_pole(c1, c2);
  const auto J = solve_J<geom::Root>(c1.n_W, c2.n_W, inflection_intercept_scaled<geom::Root>(c1, p.tau1),
                                     inflection_intercept_scaled<geom::Root>(c2, p.tau2));
  return {{p.O.x(), p.O.y()}, {J[0], J[1]}};
}


DenFamily den_family(const Contact& c, const FT& h) {
  const geom::RootPoint n = c.normal_root();  // exact (a stand-in n_W of an n_root is never quite vertical)
  POISE_CHECK_ARG(CGAL::is_zero(n.x) && CGAL::is_positive(n.y), "den_family: the normal must be vertical, pointing up");
  POISE_CHECK_ARG(contact_curvature(c) == ContactCurvature::Admissible,
                  "contact " + c.id + ": conforming or interpenetrating curves");
  K km = curvature(c, c.body, true), kf = curvature(c, c.ground, false);
  // Den(λ) = (k_m k_f λ² − 2 k_f λ + 1)/(k_m − k_f) − h, with the corner limits
  if (km.infinite) {
    return {kf.k, FT(0), -h};  // k_m → ∞: k_f λ² − h
  }
  if (kf.infinite) {
    return {-km.k, FT(2), -h};  // k_f → −∞: −k_m λ² + 2λ − h
  }
  FT den = km.k - kf.k;
  return {km.k * kf.k / den, FT(-2) * kf.k / den, FT(1) / den - h};
}


std::optional<Stability> closed_form_stability(const Scene& scene, const Point2& G) {
  if (!scene.applied.empty() || scene.contacts.empty() || scene.contacts.size() > 2 || has_conforming(scene) ||
      scene.has_root_points() || scene.has_root_normals()) {
    return std::nullopt;
  }
  EquilibriumRegion region = equilibrium_region(scene);
  EquilibriumVerdict eq = equilibrium_at(scene, region, G);
  if (!eq.equilibrium) {
    return Stability::None;
  }
  const Contact& c1 = scene.contacts[0];
  if (scene.contacts.size() == 1) {
    if (!c1.is_frictionless()) {
      // §4.2: J_g = C + d cosβ ŷ; the equilibrium is marginal when |β| = atan μ
      const FT ty = c1.t_W().y(), ny = c1.n_W.y();
      bool saturated = ty * ty == c1.mu * c1.mu * ny * ny;
      return below_rolling_jg(G, c1, saturated);
    }
    // §4.3: stable iff k_m k_f > 0 and h < ρ_m; flat ground: sliding is neutral, stable iff h < ρ_m
    const FT h = G.y() - c1.p_WC.y();
    if (c1.ground.is_line()) {
      FT rho_m = c1.body.is_arc() ? arc_rho(c1, c1.body) : FT(0);
      return compare_below(h, rho_m, false);
    }
    DenFamily den = den_family(c1, h);
    K km = curvature(c1, c1.body, true), kf = curvature(c1, c1.ground, false);
    if (CGAL::sign(km.k) * CGAL::sign(kf.k) != CGAL::POSITIVE) {
      return Stability::Unstable;
    }
    (void)den;
    FT rho_m = km.infinite ? FT(0) : arc_rho(c1, c1.body);
    return compare_below(h, rho_m, false);
  }
  const Contact& c2 = scene.contacts[1];
  if (c1.is_frictionless() && c2.is_frictionless()) {
    if (detail::is_zero(cross(c1.n_W, c2.n_W))) {
      // §4.4 degenerate case 1: parallel vertical normals, translation mode; interior of the strip only
      if (!detail::is_zero(c1.n_W.x()) || !detail::is_zero(c2.n_W.x()) || c1.p_WC.x() == c2.p_WC.x()) {
        return std::nullopt;
      }
      FT x1 = c1.p_WC.x(), x2 = c2.p_WC.x();
      if (!(CGAL::compare(G.x(), x1) * CGAL::compare(G.x(), x2) < 0)) {
        return std::nullopt;
      }
      FT q1 = sliding_q(c1), q2 = sliding_q(c2);
      FT y2 = (q1 * (x2 - G.x()) + q2 * (G.x() - x1)) / (x2 - x1);
      switch (CGAL::sign(y2)) {
        case CGAL::POSITIVE: return Stability::Stable;
        case CGAL::NEGATIVE: return Stability::Unstable;
        default:
          return (c1.ground.is_line() && c2.ground.is_line()) ? Stability::Stable : Stability::Critical;
      }
    }
    // §4.4: both contacts loaded (ν_i > 0: neither normal vertical), stable iff y_G < y(J_g)
    if (detail::is_zero(c1.n_W.x()) || detail::is_zero(c2.n_W.x())) {
      return std::nullopt;
    }
    if (sigma_rational(c1) && sigma_rational(c2)) {
      return compare_below(G.y(), four_bar_inflection_circle(c1, c2).J_g().y(), false);
    }
    return compare_below(geom::Root(G.y()), four_bar_inflection_circle_root(c1, c2).J_g().y, false);
  }
  if (c1.is_frictionless() || c2.is_frictionless()) {
    return std::nullopt;
  }
  // §4.6 (first order, pivot-and-lift): rolling about C_i lifts C_j for ω σ_ij > 0, σ_ij =
  // sign((C_j − C_i) × n_j); the CG rises iff σ_ij (x_G − x_i) > 0; second order (§4.2 at C_i) on x_G = x_i
  Stability out = eq.friction_saturated ? Stability::Critical : Stability::Stable;
  for (int k = 0; k < 2; ++k) {
    const Contact& ci = scene.contacts[k];
    const Contact& cj = scene.contacts[1 - k];
    CGAL::Sign sigma = CGAL::sign(cross(cj.p_WC - ci.p_WC, cj.n_W));
    if (sigma == CGAL::ZERO) {
      return std::nullopt;  // C_j slides on its tangent at first order: outside the closed form
    }
    CGAL::Sign first = sigma * CGAL::sign(G.x() - ci.p_WC.x());
    if (first == CGAL::NEGATIVE) {
      return Stability::Unstable;
    }
    if (first == CGAL::ZERO) {
      Stability s = below_rolling_jg(G, ci, false);
      if (s == Stability::Unstable) {
        return s;
      }
      if (s == Stability::Critical) {
        out = Stability::Critical;
      }
    }
  }
  return out;
}

}  // namespace poise::stability
