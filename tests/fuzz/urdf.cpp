// libFuzzer harness: a URDF file through dyn::read_model (the path `poise dynamics MODEL.urdf` takes, file
// reading and urdfdom included), then one inverse-dynamics call at rest. Allowed outcomes: a model, or
// poise::InputError; anything else aborts.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "poise/core/input_error.hpp"
#include "poise/dyn/inverse_dynamics.hpp"
#include "poise/dyn/model_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/dev/shm/poise-fuzz-" + std::to_string(getpid()) + ".urdf";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  // the floating base only when the file reads at all: it changes nothing before the tree walk
  for (bool floating : {false, true}) {
    poise::dyn::Model model;
    try {
      model = poise::dyn::read_model(path, floating);
    } catch (const poise::InputError&) {
      break;
    }
    poise::dyn::Data d = poise::dyn::make_data(model);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.nv());
    (void)poise::dyn::inverse_dynamics(model, d, z, z, z);
  }
  return 0;
}
