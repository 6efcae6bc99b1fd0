#pragma once
// A polyline through points with strictly increasing x (a terrain profile: the ground lies below, on the
// right of the direction of travel), with an optional circular fillet of radius r at each interior vertex,
// tangent to both legs. With the turning angle φ at a vertex and the legs' unit directions d̂_in, d̂_out, the
// tangent points are V ∓ r·tan(φ/2)·d̂ and the centre lies at distance r from both legs on the inside of the
// turn. Everything is exact: tan(φ/2) = (|d_in||d_out| − d_in·d_out)/|d_in × d_out| and d̂ = d/|d| lie in the
// field Q(√(d_in·d_in), √(d_out·d_out)) of the legs' lengths (geom::Root), rational when both legs have
// rational length (`rational`). A point on a fillet at a parameter has its unit normal and the point in that
// field too: on irrational legs on_fillet gives both exactly (the contact's n_root and p_root).
// Frame: W (terrain), metres.

#include <vector>

#include "poise/geom/algebraic.hpp"
#include "poise/geom/curves/jet.hpp"

namespace poise::geom::curves {

/// The fillet at one vertex (radius 0: a sharp vertex, the other fields then describe the corner only).
struct Fillet {
  FT radius = FT(0);   ///< r [m], ≥ 0
  bool convex = false; ///< the polyline turns clockwise here (a hill corner: the centre lies in the ground)
  bool rational = true;  ///< both legs have rational length: every datum below is rational
  bool straight = false;  ///< the legs are collinear (no corner; radius must be 0)
  RootPoint u_in, u_out; ///< unit left normals (into the body) of the incoming and outgoing leg [-], exact
  Root tan_half = Root(0); ///< tan(φ/2) ≥ 0 of the turning angle φ [-], exact
  RootPoint t_in, t_out; ///< tangent points on the incoming and outgoing leg [m] (the vertex when r = 0), exact
  RootPoint centre;      ///< centre of the fillet circle [m] (r > 0), exact
};

struct FilletPolyline {
  std::vector<Point2> points;    ///< vertices [m], x strictly increasing
  std::vector<Fillet> fillets;   ///< one per point; the two ends have radius 0
};

/// Builds the polyline. radii has one entry per interior vertex (points.size() − 2 of them), 0 for a sharp
/// vertex. \throws poise::InvalidArgument for fewer than 2 points, x not strictly increasing, a negative
/// radius, a nonzero radius at a straight vertex, or fillets that do not fit on a leg (the tangent
/// distances r·tan(φ/2) of its two ends exceed its length).
FilletPolyline make_fillet_polyline(std::vector<Point2> points, const std::vector<FT>& radii);

/// A point of the ground with its left normal (into the body) and the ground side: straight (centre nullopt)
/// or the fillet circle (centre, radius; convex: centre inside the ground).
struct GroundPoint {
  Point2 p;                          ///< the point; a rational within 1e-15 m of p_root when that is set
  std::optional<RootPoint> p_root;   ///< the exact point when it is irrational (a fillet on irrational legs)
  /// the normal (any length); a rational unit vector within 1e-15 rad of n_root when that is set
  Vector2 n;
  std::optional<RootPoint> n_root;   ///< the exact unit normal when it is irrational (a fillet on irrational legs)
  std::optional<RootPoint> centre;   ///< the fillet circle's centre, exact
  FT radius = FT(0);
  bool convex = false;               ///< on a fillet: convex (the centre inside the ground)
};

/// The leg point at abscissa x (rational: the leg's vertices are). \throws poise::InvalidArgument outside [x_0, x_n], at a sharp vertex (no
/// normal), at a tangent point (the curvature jumps there), or inside a fillet's span (place on the fillet).
GroundPoint at_x(const FilletPolyline& p, const FT& x);

/// The fillet point of vertex i at s ∈ (0, 1): the unit normal u turns from u_in to u_out by θ with
/// tan(θ/2) = s·tan(φ/2), a rotation in the field of tan(φ/2), so the point C ∓ r·u is rational on rational
/// legs. On irrational legs u (u·u = 1) and the point are exact in the legs' field: n_root = u and p_root
/// (each only where irrational), n then the rational unit vector within 1e-15 rad of u and p the rational
/// point within 1e-15 m of p_root, for drawing.
/// \throws poise::InvalidArgument for a vertex without a fillet, s outside (0, 1), or a point beyond double
/// range.
GroundPoint on_fillet(const FilletPolyline& p, std::size_t i, const FT& s);

/// The outline, legs and fillets (n points per fillet), left to right, for drawing.
std::vector<Sample> sample(const FilletPolyline& p, int n);

}  // namespace poise::geom::curves
