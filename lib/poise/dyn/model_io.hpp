#pragma once
// Model readers: the JSON DH model format (lib/poise/dyn/README.md) and URDF (urdfdom; fixed joints
// merged into their parent body).

#include <stdexcept>
#include <string>

#include "poise/dyn/model.hpp"

namespace poise::dyn {

/// A model file that cannot be used: which file, which field (JSON path / URDF element), what was
/// expected and what was found.
class ModelFileError : public std::runtime_error {
 public:
  ModelFileError(std::string file, std::string field, std::string expected, std::string found);
  std::string file, field, expected, found;
};

/// Parses a JSON DH model from text; `source` names it in errors. Throws ModelFileError.
Model parse_dh_json(const std::string& text, const std::string& source = "<string>");

/// Reads a JSON DH model file. Throws ModelFileError.
Model read_dh_json(const std::string& path);

/// Reads a URDF file: revolute/continuous and prismatic joints become links, fixed joints are merged
/// (mass, COM, inertia combined into the moving parent body), the root link is the fixed base, or carries a
/// 6-dof floating base when `floating_base`. Gravity (0, 0, -9.81). Throws ModelFileError.
Model read_urdf(const std::string& path, bool floating_base = false);

/// Reads a model by extension: ".urdf" (URDF) or ".json" (JSON DH). Throws ModelFileError.
Model read_model(const std::string& path, bool floating_base = false);

}  // namespace poise::dyn
