#pragma once
// Reader of walker spec files, format "poise-walker/1" (JSON, SI units, angles in radians unless the field
// name ends in _deg). The format is documented in lib/poise/gait/README.md. Bad input throws InputError naming
// the file, the JSON path, what was expected and what was found; unknown fields become warnings.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "poise/core/input_error.hpp"
#include "poise/gait/walker.hpp"

namespace poise::gait {

/// A parsed walker spec.
struct WalkerSpec {
  std::string source;                ///< the file (or stand-in name) it was read from, for messages
  std::string name;                  ///< "name" field, else the file stem
  Walker walker;
  std::optional<WalkState> initial;  ///< "initial", when given
  int steps = 10;                    ///< "steps"
  StepOptions options;               ///< "options" (tolerances, fall threshold)
  std::string params_preset;         ///< "table-4.1-normal", "table-4.1-curved" or "" (explicit object)
  std::vector<std::string> warnings; ///< e.g. "FILE: gains.kq: unknown field (ignored)"
};

/// Reads and validates a walker spec file.
/// \throws InputError on unreadable files, invalid JSON, wrong format tag, missing/mistyped/out-of-range fields.
WalkerSpec read_walker_spec_file(const std::string& path);

/// Same, from text; `source_name` stands for the file name in messages.
WalkerSpec read_walker_spec_string(const std::string& text, const std::string& source_name);

/// Checks a walk of `steps` steps with the spec's options against the limits (core/limits.hpp) before it
/// runs: steps <= max_walk_steps and, when `record` (trajectory samples for figures), steps × 2 × t_max /
/// sample_dt <= max_walk_samples. \throws InputError naming spec.source and the field.
void check_walk_budget(const WalkerSpec& spec, int steps, bool record);

/// The initial state of a spec: its "initial" field or the model's default.
WalkState initial_state(const WalkerSpec& spec);

}  // namespace poise::gait
