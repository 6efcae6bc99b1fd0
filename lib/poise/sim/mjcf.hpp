#pragma once
// MJCF generation from a poise::dyn::Model, so that MuJoCo sees exactly the same multibody system
// (MuJoCo's own URDF importer rejects ../shared/models/biped12).

#include <optional>
#include <string>
#include <vector>

#include "poise/dyn/model.hpp"
#include "poise/sim/collision_box.hpp"

namespace poise::sim {

/// MJCF text for `model`: one MuJoCo body per massive link (nested as the tree), hinge/slide joints with the
/// link's axis through the body origin, <inertial> with the full inertia about the COM, gravity from the
/// model, contacts/limits/passive forces disabled (the second overload turns contacts on). Massless links whose single child has an identity
/// placement (the 6 joints of a floating base) are merged into that child's body, which is exact because
/// MuJoCo composes the joints of one body in order. Throws poise::InvalidArgument for a massless link that
/// cannot be merged (MuJoCo rejects massless moving bodies).
std::string to_mjcf(const dyn::Model& model);

/// A box resting on the floor whose top face is the second, higher plane.
struct PlaneBox {
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();  ///< top-face centre in W [m] (z = top height Δz > 0)
  Eigen::Vector2d half_xy = Eigen::Vector2d(0.04, 0.15);  ///< top-face half sizes along W x, y [m]
  double friction = 0.7;                                 ///< Coulomb coefficient of the top [-]
};

/// The world around the model: a floor at z = 0, an optional box, collision boxes on the bodies.
struct MjcfWorld {
  double timestep = 0.001;       ///< plant step [s]
  double floor_friction = 0.5;   ///< Coulomb coefficient of the floor [-]
  std::optional<PlaneBox> box;   ///< second plane
  std::vector<CollisionBox> soles;  ///< foot boxes (geoms named "sole<k>")
  std::vector<CollisionBox> parts;  ///< other bodies' boxes (geoms named "part<k>"), fall detection only
};

/// MJCF text of `model` in `world`, contacts on: the robot's boxes collide with the floor and the box only
/// (not with each other), with friction from the planes (MuJoCo takes the larger coefficient of a pair and the
/// robot's geoms have 0). Same bodies, joints and inertials as to_mjcf(model).
std::string to_mjcf(const dyn::Model& model, const MjcfWorld& world);

}  // namespace poise::sim
