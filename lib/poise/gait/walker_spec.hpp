#pragma once
// Reader of walker spec files, format "poise-walker/1" (JSON, SI units, angles in radians unless the field
// name ends in _deg). The format is documented in lib/poise/gait/README.md. Bad input throws SpecError naming
// the file, the JSON path, what was expected and what was found; unknown fields become warnings.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "poise/gait/walker.hpp"

namespace poise::gait {

/// Bad walker spec; what() is "FILE: PATH: expected EXPECTED, found FOUND".
class SpecError : public std::runtime_error {
 public:
  SpecError(std::string file, std::string json_path, std::string expected, std::string found);
  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }  ///< e.g. "gains.kp"; "" = whole document
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  std::string file_, json_path_, expected_, found_;
};

/// A parsed walker spec.
struct WalkerSpec {
  std::string name;                  ///< "name" field, else the file stem
  Walker walker;
  std::optional<WalkState> initial;  ///< "initial", when given
  int steps = 10;                    ///< "steps"
  StepOptions options;               ///< "options" (tolerances, fall threshold)
  std::string params_preset;         ///< "table-4.1-normal", "table-4.1-curved" or "" (explicit object)
  std::vector<std::string> warnings; ///< e.g. "FILE: gains.kq: unknown field (ignored)"
};

/// Reads and validates a walker spec file.
/// \throws SpecError on unreadable files, invalid JSON, wrong format tag, missing/mistyped/out-of-range fields.
WalkerSpec read_walker_spec_file(const std::string& path);

/// Same, from text; `source_name` stands for the file name in messages.
WalkerSpec read_walker_spec_string(const std::string& text, const std::string& source_name);

/// The initial state of a spec: its "initial" field or the model's default.
WalkState initial_state(const WalkerSpec& spec);

}  // namespace poise::gait
