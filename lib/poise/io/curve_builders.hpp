#pragma once
// Builders for generic curves: terrain pieces (polynomial graph, cubic spline through points or a CSV
// profile, conic arc as a rational quadratic Bézier, ellipse, polyline with fillets) and curve soles (ellipse, polynomial, spline
// in the foot frame F), placed on a terrain piece. The builder derives each contact's point, common normal
// and both centres of curvature (the sides in centre form σ, Curve::centred: rational at rational
// parameters, so the analysis stays rational even where |n| is irrational). Fields: README.md, sections
// "Scene builders" and "Generic curves". Frame W (x right, y up), metres; angles only in `*_deg` fields.

#include <memory>
#include <string>

#include "poise/geom/curves/conic_bezier.hpp"
#include "poise/geom/curves/cubic_spline.hpp"
#include "poise/geom/curves/ellipse.hpp"
#include "poise/geom/curves/fillet_polyline.hpp"
#include "poise/geom/curves/polynomial.hpp"
#include "poise/io/json_exact.hpp"
#include "poise/io/stance_builder.hpp"

namespace poise::io {

/// A terrain piece given by a curve, in W.
struct CurveTerrain {
  enum class Kind { Polynomial, Spline, Conic, Ellipse, Polyline };
  Kind kind = Kind::Polynomial;
  geom::curves::PolynomialGraph polynomial;
  geom::curves::CubicSpline spline;
  geom::curves::ConicBezier conic;
  geom::curves::Ellipse ellipse;
  geom::curves::FilletPolyline polyline;
  bool hill = true;  ///< Ellipse: the ground is the ellipse's inside (hill) or its outside (valley)
};

/// "polynomial", "spline", "conic", "ellipse", "polyline".
bool is_curve_piece_type(const std::string& type);

/// Reads a curve terrain piece (its `type` already known to be a curve type) and fills its drawing.
/// \throws InputError (via j.fail) on bad input.
std::shared_ptr<const CurveTerrain> read_curve_piece(JsonChecker& j, const JsonValue& v, const std::string& path,
                                                     TerrainPiece& draw);

/// A placement point on the terrain: contact point, normal (ground into body) and the ground's side.
struct GroundPlacement {
  geom::Point2 p_W;
  geom::Vector2 n_W;
  stability::Curve ground;
};

/// The placement on a curve piece given by the foot's `x` (graphs, polyline legs), `t` (conic, ellipse),
/// `at_deg` (ellipse) or `vertex` + `t` (a polyline's fillet). \throws InputError.
GroundPlacement place_on_curve(JsonChecker& j, const CurveTerrain& t, const JsonValue& foot, const std::string& path);

/// "ellipse", "polynomial", "spline": the curve soles.
bool is_curve_sole_type(const std::string& type);

/// Places a curve sole (its `type` a curve sole type) at the placement g: by its `sole_deg`/`sole_t`
/// (ellipse) or `sole_x` (graphs), or by tangency (`tangency: true`, foot frame at `angle_deg`, default 0).
/// Sets f.outline_W, f.centre_W (foot frame origin in W) and returns the body side at the contact.
/// \throws InputError (bad input, or a sole that interpenetrates the terrain locally).
stability::Curve place_sole(JsonChecker& j, const JsonValue& foot, const std::string& path, const GroundPlacement& g,
                            FootShape& f);

}  // namespace poise::io
