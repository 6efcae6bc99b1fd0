#pragma once
// Builders for generic curves: terrain pieces (polynomial graph, cubic spline through points or a CSV
// profile, conic arc as a rational quadratic Bézier, ellipse, polyline with fillets) and curve soles (ellipse, polynomial, spline
// in the foot frame F), placed on a terrain piece. The builder derives each contact's point, common normal
// and both centres of curvature (the sides in centre form σ, Curve::centred: rational at rational
// parameters, so the analysis stays rational even where |n| is irrational; algebraic where a sole is
// rotated onto the terrain normal or touches an ellipse at its tangent point). Internal to io/: the JSON half
// (read_*) fills the structs of stance_builder.hpp, the geometry half is called by build_stance. Fields:
// README.md, sections "Scene builders" and "Generic curves". Frame W (x right, y up), metres.

#include <optional>
#include <string>

#include "poise/io/json_exact.hpp"
#include "poise/io/stance_builder.hpp"

namespace poise::io {

// ---- JSON → specs ----------------------------------------------------------------------------------------

/// "polynomial", "spline", "conic", "ellipse", "polyline".
bool is_curve_piece_type(const std::string& type);

/// Reads a curve terrain piece whose `type` is a curve piece type; `piece_id` names it in notes.
/// \throws InputError (via j.fail).
CurveTerrain read_curve_piece(JsonChecker& j, const JsonValue& v, const std::string& path, const std::string& type,
                              const std::string& piece_id);

/// "ellipse", "polynomial", "spline": the curve soles.
bool is_curve_sole_type(const std::string& type);

/// Reads the sole of a foot whose `type` is a curve sole type: the curve (`semi_axes`/`center`, or
/// `coefficients`/`points`/`csv` in the foot or its `sole` object), `tangency`/`angle_deg` and the sole point
/// (`sole_deg`, `sole_t`, `sole_x`); `foot_id` names the foot in notes. \throws InputError.
CurveSole read_curve_sole(JsonChecker& j, const JsonValue& foot, const std::string& path, const std::string& type,
                          const std::string& foot_id);

// ---- geometry (build_stance) -------------------------------------------------------------------------------

/// The JSON type of a curve piece or sole: "polynomial", ...
std::string curve_piece_type(const CurveTerrain& t);
std::string curve_sole_type(const CurveSole& s);

/// The drawing of a curve piece: sampled points (an Outline for the ellipse).
void draw_curve_piece(const CurveTerrain& t, TerrainPiece& draw);

/// A placement point on the terrain: contact point, normal (ground into body) and the ground's side.
struct GroundPlacement {
  geom::Point2 p_W = geom::Point2(0, 0);  ///< the point; a rational within 1e-15 m of p_root when that is set
  std::optional<geom::RootPoint> p_root;  ///< the exact point when it is irrational (a fillet on irrational legs)
  /// the normal (ground into body); a rational unit vector within 1e-15 rad of n_root when that is set
  geom::Vector2 n_W = geom::Vector2(0, 0);
  std::optional<geom::RootPoint> n_root;  ///< the exact unit normal when it is irrational (a fillet on irrational legs)
  stability::Curve ground;
  std::string note;  ///< what the placement had to choose, or ""
};

/// The placement on a curve piece given by the foot's `x` (graphs, polyline legs), `t` (conic, ellipse),
/// `angle` (ellipse) or `vertex` + `t` (a polyline's fillet). \throws InputError.
GroundPlacement place_on_curve(const Diagnostics& d, const CurveTerrain& t, const FootSpec& foot,
                               const std::string& path);

/// Places the curve sole of `foot` at the placement g: by its given sole point or by tangency (on an
/// irrational normal g.n_root: the tangent point of the rational stand-in g.n_W, noted; the exact pose then
/// turns the sole by less than 1e-15 rad to touch along g.n_root, and σ depends on |n| only). Sets
/// f.outline_W, f.centre_W (foot frame origin in W, for drawing: a rounded rotation or doubles where the exact
/// pose is irrational) and returns the body side at the contact: exact, with an algebraic σ
/// (Curve::sigma_root) where the sole is rotated onto an irrational direction (σ in Q(√(N_F²·n²))) or touches
/// at an irrational ellipse point (σ in Q(√D)).
/// \throws InputError (bad input, or a sole that interpenetrates the terrain locally).
stability::Curve place_sole(Diagnostics& d, const FootSpec& foot, const std::string& foot_id, const std::string& path,
                            const GroundPlacement& g, FootShape& f);

// ---- shared by the builders ----------------------------------------------------------------------------------

/// An arc side of contact c in centre form along c's exact normal: σ = ρ/|n| (and ρ kept) when |n| is
/// rational, else σ = (ρ/q)·√q (q = n·n, Curve::sigma_root); other sides and centre-form arcs unchanged.
/// For contacts with an irrational normal (Contact::n_root), so that no engine path meets ρ with n_W.
stability::Curve centred_on_normal(const stability::Contact& c, const stability::Curve& side);

/// The placement field of `foot` named by its JSON key ("x", "step", "at", "vertex", "t", "tilt_deg", "at_deg") as text
/// for "found ...", or nullopt when it is not set.
std::optional<std::string> placement_field(const FootSpec& foot, const std::string& key);

/// A value for "found ...": its decimal when that is exact ("0.5"), else "n/d".
std::string exact_text(const geom::FT& x);

/// "point", "flat", "arc" or the curve sole's type.
std::string foot_type_name(const FootSpec& foot);

}  // namespace poise::io
