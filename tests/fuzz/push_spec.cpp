// libFuzzer harness: the push spec reader (the path `poise push SPEC.json` takes before any simulation: the
// spec, then its URDF model, feet meshes and ankle joints). Relative model paths resolve against
// examples/push/, as for the bundled specs the seeds come from. Allowed outcomes: a spec, or
// poise::InputError; anything else aborts.
#include <cstdint>
#include <string>

#include "poise/core/input_error.hpp"
#include "poise/sim/push_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)poise::sim::read_push_spec_string(text, "fuzz.json", POISE_SOURCE_DIR "/examples/push");
  } catch (const poise::InputError&) {
  }
  return 0;
}
