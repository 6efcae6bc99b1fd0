#pragma once
// Scene builders: terrain (flat, stairs, incline, circular hill/valley, curve pieces (polynomial, spline, conic,
// ellipse, polyline with fillets), several pieces side by
// side) and feet (point, flat, arc, curve soles) placed on it; build_stance derives the low-level contacts of
// scene-format.md exactly (points, normals, signed radii of curvature, friction) and keeps the exact geometry
// for drawing. A C++ API: plain structs in frame W (x right, y up), metres, exact rationals; directions are
// exact vectors (an angle is given as a rational unit vector, e.g. geom::unit_vector_from_deg). The JSON fields
// (README.md, section "Scene builders") are read into these structs and built by the same build_stance.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "poise/geom/curves/conic_bezier.hpp"
#include "poise/geom/curves/cubic_spline.hpp"
#include "poise/geom/curves/ellipse.hpp"
#include "poise/geom/curves/fillet_polyline.hpp"
#include "poise/geom/curves/polynomial.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/stability/scene.hpp"

namespace poise::io {

// ---- what the builder is given ---------------------------------------------------------------------------

/// A terrain piece given by a curve, in W.
struct CurveTerrain {
  enum class Kind { Polynomial, Spline, Conic, Ellipse, Polyline };
  Kind kind = Kind::Polynomial;
  geom::curves::PolynomialGraph polynomial;  ///< the ground is below the graph
  geom::curves::CubicSpline spline;          ///< the ground is below the graph
  geom::curves::ConicBezier conic;           ///< the body is on the curve's left (from p0 to p2)
  geom::curves::Ellipse ellipse;
  geom::curves::FilletPolyline polyline;     ///< the ground is below it
  bool hill = true;  ///< Ellipse: the ground is the ellipse's inside (hill) or its outside (valley)
};

/// One terrain piece, in W.
struct TerrainPieceSpec {
  enum class Type { Flat, Stairs, Incline, Circle, Curve };
  Type type = Type::Flat;
  std::string id;                   ///< "" → "t1", "t2", ... by position
  /// Flat: the line y = height; Flat/Incline: optional drawing extent in x [m] (default: the feet's span)
  geom::FT height = geom::FT(0);
  std::optional<geom::FT> from, to;
  /// Stairs: the lower left corner of tread 0; Incline: a point of the line [m]
  geom::Point2 origin = geom::Point2(0, 0);
  /// Stairs: tread k at height origin.y + k·rise over [origin.x + k·run, origin.x + (k+1)·run], k = 0..steps
  geom::FT rise = geom::FT(0), run = geom::FT(0);
  long steps = 0;
  /// Incline: the direction uphill to the right (x > 0), any length; `direction_from_deg`: it is the rational unit
  /// vector of a slope in degrees (the contacts then say so)
  geom::Vector2 direction_W = geom::Vector2(1, 0);
  bool direction_from_deg = false;
  /// Circle: centre [m], radius [m] > 0; a hill (the ground is the disc) or a valley (the ground is outside)
  geom::Point2 centre = geom::Point2(0, 0);
  geom::FT radius = geom::FT(0);
  bool hill = true;
  /// Circle: the default normal of feet without one (a rational unit vector), e.g. the normal at the point
  /// the circle was given through
  std::optional<geom::Vector2> default_normal_W;
  bool default_normal_from_deg = false;  ///< default_normal_W is the rounded unit vector of an angle in degrees
  /// Curve: the curve
  CurveTerrain curve;
};

/// The terrain: one piece or several (feet name theirs by `on`).
struct TerrainSpec {
  std::vector<TerrainPieceSpec> pieces;
};

/// A curve sole in the foot frame F, and which of its points touches the terrain.
struct CurveSole {
  enum class Kind { Ellipse, Polynomial, Spline };
  Kind kind = Kind::Ellipse;
  geom::curves::Ellipse ellipse;             ///< the foot is the ellipse's inside
  geom::curves::PolynomialGraph polynomial;  ///< the foot is above the graph
  geom::curves::CubicSpline spline;          ///< the foot is above the graph
  /// the sole point: found by tangency with the foot frame's orientation `frame_rotation` (cos, sin), a rational
  /// unit vector; else given: ellipse by `point_t` (= tan(θ/2)) or `point_angle` (cos θ, sin θ), default the
  /// bottom vertex; graphs by the abscissa `point_x` (default 0)
  bool tangency = false;
  std::optional<geom::Vector2> frame_rotation;
  std::optional<geom::FT> point_t;
  std::optional<geom::Vector2> point_angle;
  std::optional<geom::FT> point_x;
};

/// One foot and where it stands. Only the placement fields of its piece's type may be set.
struct FootSpec {
  enum class Type { Point, Flat, Arc, Sole };
  Type type = Type::Point;
  std::string id;                       ///< "" → "f1", "f2", ... by position; a flat foot's contacts are ID.heel, ID.toe
  geom::FT friction = geom::FT(0);      ///< Coulomb μ >= 0 of its contacts
  std::optional<geom::FT> length;       ///< Flat: the sole length [m] > 0 (centred on the placement point)
  std::optional<geom::FT> radius;       ///< Arc: the sole radius [m] > 0
  CurveSole sole;                       ///< Sole: the curve sole
  /// the piece: by id or by index; neither with one piece only
  std::optional<std::string> on_id;
  std::optional<long> on_index;
  // placement, by the piece's type
  std::optional<geom::FT> x;            ///< flat, incline, polynomial, spline, a polyline's legs: the abscissa [m]
  std::optional<long> step;             ///< stairs: the tread index in [0, steps]
  std::optional<geom::FT> at;           ///< stairs: the position on the tread in [0, run] (default run/2)
  std::optional<geom::Vector2> normal_W;  ///< circle: the terrain normal at the foot, a rational unit vector
  bool normal_from_deg = false;         ///< normal_W is the rounded unit vector of an angle in degrees
  std::optional<long> vertex;           ///< polyline: the interior vertex whose fillet the foot stands on (with t)
  std::optional<geom::FT> t;            ///< conic: the Bézier parameter in [0, 1]; ellipse: tan(θ/2); fillet: in (0, 1)
  std::optional<geom::Vector2> angle;   ///< ellipse: the point's angle θ as the rational unit vector (cos θ, sin θ)
};

// ---- what the builder makes ------------------------------------------------------------------------------

/// One fixed piece of terrain, exactly, for drawing (the contacts are derived from it separately).
struct TerrainPiece {
  enum class Kind {
    Polyline,  ///< straight segments through `points` (flat ground, stairs, incline); ground lies below
    Circle,    ///< circle (centre, radius); Hill: the ground is the disc, Valley: the ground is outside it
    Outline,   ///< closed curve through `points` (sampled, e.g. an ellipse); Hill: ground inside, else outside
  };
  Kind kind = Kind::Polyline;
  std::string id;                   ///< "t1", ... or the piece's `id`
  std::string type;                 ///< the JSON `type`: "flat", "stairs", "incline", "circle", "polynomial", ...
  std::vector<geom::Point2> points; ///< Polyline vertices in W [m], left to right (Outline: sampled, CCW)
  geom::Point2 centre = geom::Point2(0, 0);  ///< Circle centre in W [m] (CGAL leaves a default point uninitialised)
  geom::FT radius = geom::FT(0);    ///< Circle radius [m], > 0
  bool hill = true;                 ///< Circle: convex hill (true) or concave valley (false)
};

/// One foot of the body as placed, exactly, for drawing.
struct FootShape {
  enum class Kind { Point, Flat, Arc, Sole };  ///< Sole: a curve sole (ellipse, polynomial, spline)
  Kind kind = Kind::Point;
  std::string id;                    ///< the foot's id ("f1", ... by default)
  geom::Point2 p_W = geom::Point2(0, 0);  ///< placement point in W [m] (Point/Arc: the contact; Flat: foot centre)
  /// terrain normal at the placement point (into the body) [-], any length; for drawing, a rational unit vector
  /// within 1e-15 rad of the contacts' exact n_root where that is set (a fillet between irrational legs)
  geom::Vector2 n_W = geom::Vector2(0, 0);
  /// Flat: the foot's two ends in W [m] (heel = left end); on an incline whose direction has irrational length
  /// rational points within 1e-15 m of the exact ends (the contacts' p_root), for drawing
  geom::Point2 heel_W = geom::Point2(0, 0), toe_W = geom::Point2(0, 0);
  geom::FT radius = geom::FT(0);     ///< Arc: sole radius [m]; its centre is p_W + radius n̂
  std::optional<geom::Point2> centre_W;  ///< Arc: centre of the sole circle in W [m] when rational
  std::vector<std::size_t> contacts; ///< indices into Scene::contacts of the contacts this foot made
  /// Sole: the placed sole curve sampled in W [m] (drawing only), closed when `outline_closed`;
  /// centre_W is then the origin of the foot frame F in W.
  std::vector<std::array<double, 2>> outline_W;
  bool outline_closed = false;
};

/// What the builder adds to a scene: the drawing geometry (contacts go into the scene itself).
struct StanceGeometry {
  std::vector<TerrainPiece> terrain;
  std::vector<FootShape> feet;
  bool empty() const { return terrain.empty() && feet.empty(); }
};

/// The contacts of the feet on the terrain, in the order of the feet, and the geometry that made them.
struct BuiltStance {
  std::vector<stability::Contact> contacts;
  StanceGeometry geometry;  ///< FootShape::contacts index the given contacts followed by `contacts`
  /// facts the output must state ("FILE: PATH: ..."), e.g. that a foot on a fillet between irrational legs
  /// stands where the fillet's normal is a rational direction near the requested one
  std::vector<std::string> notes;
};

/// Places the feet on the terrain and derives their contacts exactly.
/// \param[in] source  names the input in errors and notes (a file name, or e.g. "stance")
/// \param[in] given   contacts the scene has already: the derived ids must differ from theirs, and all together
///                    count against limits::max_contacts
/// \throws InputError(source, path, expected, found) on bad input; `path` names the field as the JSON does
///         ("terrain[1].radius", "feet[0].step", "feet[2].on").
BuiltStance build_stance(const TerrainSpec& terrain, const std::vector<FootSpec>& feet,
                         const std::string& source = "stance", const std::vector<stability::Contact>& given = {});

// ---- the JSON route ----------------------------------------------------------------------------------------

/// A scene read with builders: the reader's result (contacts given + contacts derived) and the geometry.
struct BuiltScene {
  SceneReadResult read;
  StanceGeometry geometry;
};

/// Reads a scene whose JSON may give `terrain` + `feet` instead of (or besides) `contacts`: the builder
/// fields are read into TerrainSpec and FootSpec, everything else by read_scene_string; build_stance derives
/// the contacts, which follow the given ones.
/// \throws InputError (file, JSON path, expected, found) on bad input, as the reader does.
BuiltScene read_scene_with_builders_string(const std::string& text, const std::string& source_name);

/// Same, from a file.
BuiltScene read_scene_with_builders_file(const std::string& path);

}  // namespace poise::io
