#pragma once
// A polyline through points with strictly increasing x (a terrain profile: the ground lies below, on the
// right of the direction of travel), with an optional circular fillet of radius r at each interior vertex,
// tangent to both legs. With the turning angle φ at a vertex and the legs' unit directions d̂_in, d̂_out, the
// tangent points are V ∓ r·tan(φ/2)·d̂ and the centre lies at distance r from both legs on the inside of the
// turn. tan(φ/2) = |d̂_in × d̂_out| / (1 + d̂_in·d̂_out) and the unit normals are rational exactly when both
// legs have rational length (|d|² a square): then every fillet datum is exact. Otherwise the legs' directions
// are rounded to rational unit vectors within 1e-15 rad (geom::unit_vector_from_deg) and the fillet is built
// exactly on those directions: it is tangent to the legs turned about the vertex by less than 1e-15 rad
// (`exact` false: the builders say so). Frame: W (terrain), metres.

#include <vector>

#include "poise/geom/curves/jet.hpp"

namespace poise::geom::curves {

/// The fillet at one vertex (radius 0: a sharp vertex, the other fields then describe the corner only).
struct Fillet {
  FT radius = FT(0);   ///< r [m], ≥ 0
  bool convex = false; ///< the polyline turns clockwise here (a hill corner: the centre lies in the ground)
  bool exact = true;   ///< both legs have rational length: nothing below is rounded
  bool straight = false;  ///< the legs are collinear (no corner; radius must be 0)
  Vector2 u_in, u_out; ///< unit left normals (into the body) of the incoming and outgoing leg [-]
  FT tan_half = FT(0); ///< tan(φ/2) ≥ 0 of the turning angle φ [-]
  Point2 t_in, t_out;  ///< tangent points on the incoming and outgoing leg [m] (the vertex when r = 0)
  Point2 centre;       ///< centre of the fillet circle [m] (r > 0)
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

/// A point of the ground with its left normal (into the body, any length) and the ground side: straight
/// (centre nullopt) or the fillet circle (centre, radius; convex: centre inside the ground).
struct GroundPoint {
  Point2 p;
  Vector2 n;
  std::optional<Point2> centre;
  FT radius = FT(0);
};

/// The leg point at abscissa x. \throws poise::InvalidArgument outside [x_0, x_n], at a sharp vertex (no
/// normal), at a tangent point (the curvature jumps there), or inside a fillet's span (place on the fillet).
GroundPoint at_x(const FilletPolyline& p, const FT& x);

/// The fillet point of vertex i at s ∈ (0, 1): the normal turns from u_in to u_out by θ with
/// tan(θ/2) = s·tan(φ/2), a rational rotation, so the point C ∓ r·u is rational.
/// \throws poise::InvalidArgument for a vertex without a fillet or s outside (0, 1).
GroundPoint on_fillet(const FilletPolyline& p, std::size_t i, const FT& s);

/// The outline, legs and fillets (n points per fillet), left to right, for drawing.
std::vector<Sample> sample(const FilletPolyline& p, int n);

}  // namespace poise::geom::curves
