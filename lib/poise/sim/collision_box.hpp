#pragma once
// Collision geometry derived from the URDF collision meshes: for each URDF link with a mesh collision
// element, the bounding box of the mesh vertices in the frame of the moving body that carries it (fixed
// joints followed up to it). The feet's boxes are the soles (their bottom faces): MuJoCo collides a box with
// a plane at its four bottom corners, a flat support polygon, instead of the many convex-hull vertices of the
// mesh. The other boxes only detect a fall (any contact of a non-sole box with a plane).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/dyn/model.hpp"

namespace poise::sim {

/// One box in the frame of dyn link `link` (for a foot: its bottom face is the sole).
struct CollisionBox {
  std::string urdf_link;  ///< URDF link of the mesh (e.g. "Foot_L1")
  int link = -1;          ///< index of the carrying dyn::Model link (for a foot the ankle-roll body)
  Eigen::Vector3d center_L = Eigen::Vector3d::Zero();  ///< box centre in the link frame [m]
  Eigen::Vector3d half_L = Eigen::Vector3d::Zero();    ///< box half sizes along the link axes [m]
};

/// Reads the collision meshes (binary or ASCII STL with their URDF scale) of the URDF links of `urdf_path`
/// and returns their bounding boxes in the carrying bodies of `model` (read_urdf of the same file): the named
/// `links`, or every link with a mesh collision element when `links` is empty (massless bodies skipped).
/// \throws poise::InvalidArgument naming the link when a named link is missing or has no mesh collision
///         element, a mesh cannot be read, or the carrying body is not in `model`.
std::vector<CollisionBox> collision_boxes_from_urdf(const std::string& urdf_path, const dyn::Model& model,
                                                    const std::vector<std::string>& links = {});

/// Vertices of a binary or ASCII STL file (as written, no scale) [file units].
/// \throws poise::InvalidArgument when the file cannot be read or is not STL.
std::vector<Eigen::Vector3d> read_stl_vertices(const std::string& path);

/// The four bottom corners of a sole box in W (needs forward_kinematics on `data`) [m].
std::vector<Eigen::Vector3d> sole_corners_W(const CollisionBox& sole, const dyn::Data& data);

}  // namespace poise::sim
