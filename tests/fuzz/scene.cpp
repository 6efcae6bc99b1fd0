// libFuzzer harness: the scene reader with builders (the path of every scene-reading command), then the
// writer round trip. Allowed outcomes: a scene, or poise::InputError; anything else aborts.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "poise/core/input_error.hpp"
#include "poise/io/scene_writer.hpp"
#include "poise/io/scene_reader.hpp"
#include "poise/io/stance_builder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  poise::io::BuiltScene built;
  try {
    built = poise::io::read_scene_with_builders_string(text, "fuzz.json");
  } catch (const poise::InputError&) {
    return 0;
  }
  // what was read is written exactly: writing the re-read scene gives the same text
  const std::string once = poise::io::scene_to_json(built.read.scene);
  const std::string twice = poise::io::scene_to_json(poise::io::read_scene_string(once, "fuzz.json").scene);
  if (once != twice) {
    std::abort();
  }
  return 0;
}
