#pragma once
// MJCF generation from a poise::dyn::Model, so that MuJoCo sees exactly the same multibody system
// (MuJoCo's own URDF importer rejects ../shared/models/biped12).

#include <string>

#include "poise/dyn/model.hpp"

namespace poise::sim {

/// MJCF text for `model`: one MuJoCo body per massive link (nested as the tree), hinge/slide joints with the
/// link's axis through the body origin, <inertial> with the full inertia about the COM, gravity from the
/// model, contacts/limits/passive forces disabled. Massless links whose single child has an identity
/// placement (the 6 joints of a floating base) are merged into that child's body, which is exact because
/// MuJoCo composes the joints of one body in order. Throws poise::InvalidArgument for a massless link that
/// cannot be merged (MuJoCo rejects massless moving bodies).
std::string to_mjcf(const dyn::Model& model);

}  // namespace poise::sim
