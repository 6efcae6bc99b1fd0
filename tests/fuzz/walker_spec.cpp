// libFuzzer harness: the walker spec reader and the work-budget check every walk runs first. Allowed
// outcomes: a spec, or poise::InputError; anything else aborts.
#include <cstdint>
#include <string>

#include "poise/core/input_error.hpp"
#include "poise/gait/walker_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const poise::gait::WalkerSpec spec = poise::gait::read_walker_spec_string(text, "fuzz.json");
    poise::gait::check_walk_budget(spec, spec.steps, true);
    (void)poise::gait::initial_state(spec);
  } catch (const poise::InputError&) {
  }
  return 0;
}
