#pragma once
// Reader of push-experiment specs, format "poise-push/1" (JSON, SI units, angles in radians; documented in
// lib/poise/sim/README.md). Bad input throws PushSpecError naming the file, the JSON path, what was expected
// and what was found; every number is finite and inside a documented range, checked before any simulation.

#include <stdexcept>
#include <string>
#include <vector>

#include "poise/sim/push_scenario.hpp"

namespace poise::sim {

/// Bad push spec; what() is "FILE: PATH: expected EXPECTED, found FOUND".
class PushSpecError : public std::runtime_error {
 public:
  PushSpecError(std::string file, std::string json_path, std::string expected, std::string found);
  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  std::string file_, json_path_, expected_, found_;
};

/// A parsed spec: the scenario and the warnings (unknown fields).
struct PushSpec {
  PushScenario scenario;
  std::string model_path;             ///< resolved URDF path
  std::vector<std::string> warnings;  ///< "FILE: PATH: unknown field (ignored)"
};

/// Reads and validates a spec file (the model is loaded and its feet checked).
PushSpec read_push_spec_file(const std::string& path);
/// Same from text; relative model paths resolve against `base_dir`.
PushSpec read_push_spec_string(const std::string& text, const std::string& source_name, const std::string& base_dir);

}  // namespace poise::sim
