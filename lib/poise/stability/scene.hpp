#pragma once
// The scene: one planar rigid body touching fixed curves in one configuration (scene-format.md, v1).
// An immutable value (Model-like); every algorithm takes it by const reference.
//
// Frames: everything is in the world frame W (x right, y up, gravity along −y), metres and newtons.

#include <optional>
#include <string>
#include <vector>

#include "poise/core/check.hpp"
#include "poise/geom/algebraic.hpp"
#include "poise/geom/kernel.hpp"

namespace poise::stability {

using geom::FT;
using geom::Point2;
using geom::Vector2;

/// Local shape of a contact curve at the contact point.
enum class CurveShape {
  Corner,  ///< a vertex: radius of curvature 0
  Line,    ///< straight: radius infinite
  Arc,     ///< circular arc with a finite nonzero signed radius
};

/// One side's curve at a contact, as a signed radius of curvature along the contact normal n (which points
/// from the fixed curve into the body): the centre of curvature is C + rho·n̂.
/// Body (m-curve): convex → rho = +r, concave → rho = −r.  Ground (f-curve): convex → rho = −r,
/// concave → rho = +r.  (Signed curvature k = 1/rho, the thesis' k_m, k_f of statics.md §2.1.)
///
/// An arc may instead be given by its centre of curvature C + σ·n along the contact's own normal n (any
/// length): σ = ρ/|n| is rational for any polynomial or rational curve at a rational parameter, even where
/// |n| (and so ρ) is irrational, and the analysis only ever needs σ (kinematic_disturbance.hpp).
/// An arc given by a rational ρ on a normal of irrational length carries the algebraic σ = (ρ/q)·√q
/// (q = n·n): the second order decides it exactly in Q(√q) (arc_sigma_root, second_order.hpp).
/// Any arc may also be given by an algebraic σ itself (`sigma_root`, the centre C + σ n irrational while
/// C and n are rational): a sole rotated onto the terrain normal (σ = λ|N_F|/|n| in Q(√(N_F²·n²))), an
/// ellipse touching at its tangent point, a centre written as "a + b*sqrt(m)" in a scene file.
struct Curve {
  CurveShape shape = CurveShape::Line;
  FT rho = FT(0);  ///< signed radius along n [m]; meaningful for Arc only (nonzero) unless sigma is given
  std::optional<FT> sigma;  ///< centre-of-curvature form σ = ρ/|n| [m per unit of |n|]; Arc only, nonzero
  /// the same form with an irrational σ (then sigma and rho are unset/0); Arc only, nonzero
  std::optional<geom::Root> sigma_root;

  static Curve corner() { return {CurveShape::Corner, FT(0), std::nullopt, std::nullopt}; }
  static Curve line() { return {CurveShape::Line, FT(0), std::nullopt, std::nullopt}; }
  /// \pre rho ≠ 0
  static Curve arc(const FT& rho_signed) { return {CurveShape::Arc, rho_signed, std::nullopt, std::nullopt}; }
  /// The arc whose centre of curvature is C + sigma·n (rho left 0: use arc_rho where a radius is needed).
  /// \pre sigma ≠ 0
  static Curve centred(const FT& sigma_along_n) { return {CurveShape::Arc, FT(0), sigma_along_n, std::nullopt}; }
  /// The same with an algebraic σ: `sigma` when it is rational, else `sigma_root`. \pre sigma ≠ 0
  static Curve centred(const geom::Root& sigma_along_n) {
    if (std::optional<FT> r = geom::rational_value(sigma_along_n)) {
      return centred(*r);
    }
    return {CurveShape::Arc, FT(0), std::nullopt, sigma_along_n};
  }
  /// Whether the arc is given in centre form (σ rational or algebraic).
  bool is_centred() const { return sigma.has_value() || sigma_root.has_value(); }
  bool is_corner() const { return shape == CurveShape::Corner; }
  bool is_line() const { return shape == CurveShape::Line; }
  bool is_arc() const { return shape == CurveShape::Arc; }
};

/// One point contact C_i between the body and a fixed curve.
struct Contact {
  std::string id;          ///< name used in output ("c1", ...)
  Point2 p_WC;             ///< contact point C in W [m]
  Vector2 n_W;             ///< contact normal in W, from the fixed curve into the body; nonzero, any length [-]
  FT mu = FT(0);           ///< static Coulomb coefficient μ ≥ 0 (0: frictionless) [-]
  Curve body;              ///< m-curve (moves with the body)
  Curve ground;            ///< f-curve (fixed)
  bool normal_from_deg = false;  ///< normal came from `normal_deg`: a rational unit vector within 1e-15 rad
  /// The contact point exactly when it is irrational, with coordinates in a multi-quadratic field (the ends
  /// of a flat sole on an incline whose direction has irrational length, a point on a fillet between legs
  /// of irrational length, an algebraic point of a scene file). Then p_WC is a rational point within 1e-15 m
  /// of it for drawing and double modules only: every certified computation uses point_root().
  std::optional<geom::RootPoint> p_root;

  /// The contact normal exactly when its direction is irrational (coordinates in a multi-quadratic field):
  /// the normal of a fillet between legs of irrational length at a parameter t, an algebraic normal of a
  /// scene file. Its squared length n·n is rational (checked where it is made: a unit normal has n·n = 1),
  /// so that σ = ρ/|n| stays in a multi-quadratic field. Then n_W is a rational direction within 1e-15 rad
  /// of it, for drawing and double modules only: every certified computation uses normal_root().
  std::optional<geom::RootPoint> n_root;

  bool has_root_point() const { return p_root.has_value(); }
  /// The exact contact point, irrational or not [m, W].
  geom::RootPoint point_root() const { return p_root ? *p_root : geom::RootPoint{p_WC.x(), p_WC.y()}; }
  bool has_root_normal() const { return n_root.has_value(); }
  /// The exact contact normal (a vector, any length), irrational or not [-, W].
  geom::RootPoint normal_root() const { return n_root ? *n_root : geom::RootPoint{n_W.x(), n_W.y()}; }
  /// The exact tangent (n_y, −n_x) of normal_root() [-, W].
  geom::RootPoint tangent_root() const {
    const geom::RootPoint n = normal_root();
    return {n.y, -n.x};
  }
  /// n·n of the exact normal, rational by the contract of n_root [-].
  FT normal_squared_length() const {
    if (!n_root) return n_W.squared_length();
    const std::optional<FT> q = geom::rational_value(n_root->x * n_root->x + n_root->y * n_root->y);
    POISE_CHECK_ARG(q.has_value(), "contact " + id + ": the squared length of its algebraic normal is irrational");
    return *q;
  }

  bool is_frictionless() const { return CGAL::is_zero(mu); }
  /// Tangent t = (n_y, −n_x): (t, n) right-handed, |t| = |n|. The rational stand-in when n_root is set.
  Vector2 t_W() const { return Vector2(n_W.y(), -n_W.x()); }
};

/// A constant external force besides gravity.
struct AppliedForce {
  Vector2 f_W;            ///< force in W [N]
  bool at_cg = false;     ///< true: acts at the CG wherever it is; false: at the fixed body point p_WP
  Point2 p_WP = Point2(0, 0);  ///< point of application in W [m] (this configuration), when !at_cg
  /// The point of application exactly when it is irrational (engine-internal: a scene translated by an
  /// algebraic offset, translated_scene.hpp; scene files never carry it). Then p_WP is a rational point within
  /// 1e-15 m of it for drawing and double modules only: every certified computation uses point_root().
  std::optional<geom::RootPoint> p_root;

  bool has_root_point() const { return !at_cg && p_root.has_value(); }
  /// The exact point of application, irrational or not [m, W] (meaningful when !at_cg).
  geom::RootPoint point_root() const { return p_root ? *p_root : geom::RootPoint{p_WP.x(), p_WP.y()}; }
};

/// The whole scene (immutable input).
struct Scene {
  std::string name;                    ///< shown in figures; defaults to the file name
  FT mass = FT(1);                     ///< body mass [kg], > 0
  FT gravity = FT(981) / FT(100);      ///< gravitational acceleration [m/s²] along −y, > 0
  std::optional<FT> inertia;           ///< rotational inertia about the CG [kg m²], > 0, if given (dynamic criterion)
  std::vector<Contact> contacts;       ///< may be empty
  std::vector<AppliedForce> applied;   ///< external forces besides gravity
  std::optional<Point2> p_WG;          ///< a query CG in W [m], if given

  /// Weight W = m g [N].
  FT weight() const { return mass * gravity; }
  /// Some contact point, or the point of some force at a fixed body point, is irrational (Contact::p_root,
  /// AppliedForce::p_root).
  bool has_root_points() const {
    for (const Contact& c : contacts) {
      if (c.p_root) return true;
    }
    for (const AppliedForce& a : applied) {
      if (a.has_root_point()) return true;
    }
    return false;
  }
  /// Some contact normal has an irrational direction (Contact::n_root).
  bool has_root_normals() const {
    for (const Contact& c : contacts) {
      if (c.n_root) return true;
    }
    return false;
  }
};

}  // namespace poise::stability
