#pragma once
// Model readers: the JSON DH model format (lib/poise/dyn/README.md) and URDF (urdfdom; fixed joints
// merged into their parent body).

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/core/input_error.hpp"
#include "poise/dyn/model.hpp"

namespace poise::dyn {

/// Parses a JSON DH model from text; `source` names it in errors. Throws InputError.
Model parse_dh_json(const std::string& text, const std::string& source = "<string>");

/// Reads a JSON DH model file. Throws InputError.
Model read_dh_json(const std::string& path);

/// Reads a URDF file: revolute/continuous and prismatic joints become links, fixed joints are merged
/// (mass, COM, inertia combined into the moving parent body), the root link is the fixed base, or carries a
/// 6-dof floating base when `floating_base`. Gravity (0, 0, -9.81). Throws InputError.
Model read_urdf(const std::string& path, bool floating_base = false);

/// Which mass properties a URDF reader accepts: masses >= 0 and positive semi-definite inertias always;
/// principal moments violating the triangle inequalities (frequent in CAD exports, e.g. biped12) only with
/// `allow_triangle_violation` (`poise dynamics --allow-unphysical-inertia`).
enum class InertiaPolicy { physical, allow_triangle_violation };

/// read_urdf with an explicit inertia policy.
Model read_urdf(const std::string& path, bool floating_base, InertiaPolicy policy);

/// A URDF mesh collision element, placed in the moving body that carries it (fixed joints merged as read_urdf
/// merges them).
struct UrdfCollisionMesh {
  std::string urdf_link;     ///< URDF link of the element
  int link = -1;             ///< index of the carrying body in read_urdf's model (-1: the fixed base)
  std::string filename;      ///< mesh file name as written in the URDF
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Matrix3d R_BM = Eigen::Matrix3d::Identity();  ///< mesh frame in the body frame
  Eigen::Vector3d p_BM = Eigen::Vector3d::Zero();      ///< [m]
};

/// The mesh collision elements of a URDF, read with the same checks and the same body numbering as
/// read_urdf(path, floating_base, policy). Throws InputError.
std::vector<UrdfCollisionMesh> read_urdf_collision_meshes(const std::string& path, bool floating_base,
                                                          InertiaPolicy policy);

/// Reads a model by extension: ".urdf" (URDF) or ".json" (JSON DH). Throws InputError.
Model read_model(const std::string& path, bool floating_base = false,
                 InertiaPolicy policy = InertiaPolicy::physical);

}  // namespace poise::dyn
