#pragma once
// Scene builders: terrain (flat, stairs, incline, circular hill/valley, piecewise) and feet (point, flat, arc)
// placed on it; the builder derives the low-level contacts of scene-format.md exactly (points, normals,
// signed radii of curvature, friction) and keeps the exact geometry for drawing. Fields are documented in
// README.md, section "Scene builders". Frame W (x right, y up), metres; angles only in `*_deg` fields.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "poise/io/scene_reader.hpp"
#include "poise/stability/scene.hpp"

namespace poise::io {

/// One fixed piece of terrain, exactly, for drawing (the contacts are derived from it separately).
struct TerrainPiece {
  enum class Kind {
    Polyline,  ///< straight segments through `points` (flat ground, stairs, incline); ground lies below
    Circle,    ///< circle (centre, radius); Hill: the ground is the disc, Valley: the ground is outside it
    Outline,   ///< closed curve through `points` (sampled, e.g. an ellipse); Hill: ground inside, else outside
  };
  Kind kind = Kind::Polyline;
  std::string id;                   ///< "t1", ... or the piece's `id`
  std::string type;                 ///< the JSON `type`: "flat", "stairs", "incline", "circle"
  std::vector<geom::Point2> points; ///< Polyline vertices in W [m], left to right (Outline: sampled, CCW)
  geom::Point2 centre;              ///< Circle centre in W [m]
  geom::FT radius = geom::FT(0);    ///< Circle radius [m], > 0
  bool hill = true;                 ///< Circle: convex hill (true) or concave valley (false)
};

/// One foot of the body as placed, exactly, for drawing.
struct FootShape {
  enum class Kind { Point, Flat, Arc, Sole };  ///< Sole: a curve sole (ellipse, polynomial, spline)
  Kind kind = Kind::Point;
  std::string id;                    ///< the foot's id ("f1", ... by default)
  geom::Point2 p_W;                  ///< placement point in W [m] (Point/Arc: the contact; Flat: foot centre)
  geom::Vector2 n_W;                 ///< terrain normal at the placement point (into the body) [-], any length
  geom::Point2 heel_W, toe_W;        ///< Flat: the foot's two ends in W [m] (heel = left end)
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

/// A scene read with builders: the reader's result (contacts given + contacts derived) and the geometry.
struct BuiltScene {
  SceneReadResult read;
  StanceGeometry geometry;
};

/// Reads a scene whose JSON may give `terrain` + `feet` instead of (or besides) `contacts`: the builder
/// fields are read here, everything else by read_scene_string; the derived contacts follow the given ones.
/// \throws InputError (file, JSON path, expected, found) on bad input, as the reader does.
BuiltScene read_scene_with_builders_string(const std::string& text, const std::string& source_name);

/// Same, from a file.
BuiltScene read_scene_with_builders_file(const std::string& path);

}  // namespace poise::io
