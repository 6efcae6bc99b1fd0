// libFuzzer harness: the JSON DH model reader, then one inverse-dynamics call at rest as `poise dynamics`
// makes it. Allowed outcomes: a model, or poise::InputError; anything else aborts.
#include <cstdint>
#include <string>

#include "poise/core/input_error.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  poise::dyn::Model model;
  try {
    model = poise::dyn::parse_dh_json(text, "fuzz.json");
  } catch (const poise::InputError&) {
    return 0;
  }
  poise::dyn::Data d = poise::dyn::make_data(model);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.nv());
  (void)poise::dyn::inverse_dynamics(model, d, z, z, z);
  return 0;
}
