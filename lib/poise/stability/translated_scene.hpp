#pragma once
// The scene seen from another origin: the verdict at an algebraic CG G (a point of an irrational band line,
// where no rational CG lies to ask stability_at) is the verdict at the origin of the scene translated by −G.
// Frame W, SI units, exact.
//
// Translating the world by −P moves every contact point to point_root() − P (exact, Contact::p_root) and
// keeps the normals (n_W, n_root), μ and the curves (ρ, σ, sigma_root: the centre C + σ n moves with C); a
// force applied at the CG moves with the CG, a force applied at a fixed body point moves to point_root() − P
// (exact, AppliedForce::p_root): every scene translates exactly by every algebraic offset.

#include "poise/geom/algebraic.hpp"
#include "poise/stability/stability_at.hpp"

namespace poise::stability {

/// The scene in the frame whose origin is the point P of W [m]: every contact at point_root() − P (p_root;
/// p_WC a rational point within 1e-15 m of it, for drawing only), every force at a fixed point at
/// point_root() − P (AppliedForce::p_root, p_WP likewise), normals, μ, curves and forces unchanged, the query
/// CG moved when P is rational (else dropped).
Scene translated_scene(const Scene& scene, const geom::RootPoint& P);

/// A motion mode of the scene translated by −P, back in W: every pole, inflection pole, circle centre and
/// J_g plus P (the *_root fields; the rational fields only where the sum is rational).
void translate_back(MotionMode& mode, const geom::RootPoint& P);

/// The exact verdict at the algebraic CG G [m, W] under the criterion: stability_at at the origin of
/// translated_scene(scene, G). Its modes are translated back to W (translate_back); p_WG is the origin of the
/// translated frame (0, 0), and every other field is translation invariant (forces, margins, second-order
/// samples, the reason's text).
/// \throws poise::InvalidArgument as stability_at and translated_scene.
StabilityVerdict stability_at_root(const Scene& scene, const geom::RootPoint& G,
                                   Criterion criterion = Criterion::Kinematic);

}  // namespace poise::stability
