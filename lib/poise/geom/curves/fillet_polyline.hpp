#pragma once
// A polyline through points with strictly increasing x (a terrain profile: the ground lies below, on the
// right of the direction of travel), with an optional circular fillet of radius r at each interior vertex,
// tangent to both legs. With the turning angle φ at a vertex and the legs' unit directions d̂_in, d̂_out, the
// tangent points are V ∓ r·tan(φ/2)·d̂ and the centre lies at distance r from both legs on the inside of the
// turn. Everything is exact: tan(φ/2) = (|d_in||d_out| − d_in·d_out)/|d_in × d_out| and d̂ = d/|d| lie in the
// field Q(√(d_in·d_in), √(d_out·d_out)) of the legs' lengths (geom::Root), rational when both legs have
// rational length (`rational`). A point on a fillet at a parameter has a normal in that field; a contact
// needs a rational normal direction, so on irrational legs on_fillet places the point whose normal is a
// rational unit vector within kFilletNormalBound of the requested one (the point itself exact, in the field).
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

/// The bound on the angle between the normal on_fillet places and the requested one, on irrational legs [rad].
constexpr double kFilletNormalBound = 1e-14;

struct FilletPolyline {
  std::vector<Point2> points;    ///< vertices [m], x strictly increasing
  std::vector<Fillet> fillets;   ///< one per point; the two ends have radius 0
};

/// Builds the polyline. radii has one entry per interior vertex (points.size() − 2 of them), 0 for a sharp
/// vertex. \throws poise::InvalidArgument for fewer than 2 points, x not strictly increasing, a negative
/// radius, a nonzero radius at a straight vertex, or fillets that do not fit on a leg (the tangent
/// distances r·tan(φ/2) of its two ends exceed its length).
FilletPolyline make_fillet_polyline(std::vector<Point2> points, const std::vector<FT>& radii);

/// A point of the ground with its left normal (into the body, any length, rational) and the ground side:
/// straight (centre nullopt) or the fillet circle (centre, radius; convex: centre inside the ground).
struct GroundPoint {
  Point2 p;                          ///< the point; a rational within 1e-15 m of p_root when that is set
  std::optional<RootPoint> p_root;   ///< the exact point when it is irrational (a fillet on irrational legs)
  Vector2 n;
  std::optional<RootPoint> centre;   ///< the fillet circle's centre, exact
  FT radius = FT(0);
  bool convex = false;               ///< on a fillet: convex (the centre inside the ground)
  /// on_fillet on irrational legs: n is a rational unit vector within kFilletNormalBound of the normal at the
  /// requested parameter (the point is the exact fillet point of normal n)
  bool normal_rounded = false;
};

/// The leg point at abscissa x (rational: the leg's vertices are). \throws poise::InvalidArgument outside [x_0, x_n], at a sharp vertex (no
/// normal), at a tangent point (the curvature jumps there), or inside a fillet's span (place on the fillet).
GroundPoint at_x(const FilletPolyline& p, const FT& x);

/// The fillet point of vertex i at s ∈ (0, 1): the normal turns from u_in to u_out by θ with
/// tan(θ/2) = s·tan(φ/2), a rational rotation, so on rational legs the point C ∓ r·u is rational. On
/// irrational legs u is irrational: n is then the rational unit vector m of half-angle tangent within
/// kFilletNormalBound/2 of u's (so m within kFilletNormalBound rad of u) and the point the exact C ∓ r·m
/// (normal_rounded; within r·kFilletNormalBound m of the requested point along the fillet).
/// \throws poise::InvalidArgument for a vertex without a fillet, s outside (0, 1), or an s so close to an end
/// that the rounded normal leaves the fillet.
GroundPoint on_fillet(const FilletPolyline& p, std::size_t i, const FT& s);

/// The outline, legs and fillets (n points per fillet), left to right, for drawing.
std::vector<Sample> sample(const FilletPolyline& p, int n);

}  // namespace poise::geom::curves
