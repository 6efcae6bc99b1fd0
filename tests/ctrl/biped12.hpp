#pragma once
// The 12-DoF biped URDF of ../shared/models/biped12 (or /work/shared when the checkout is elsewhere).
#include <fstream>
#include <string>

namespace poise::testing {

inline std::string biped12_urdf() {
  const std::string local = std::string(POISE_SOURCE_DIR) + "/../shared/models/biped12/Biped_12DOF_210923.urdf";
  std::ifstream f(local);
  return f ? local : std::string("/work/shared/models/biped12/Biped_12DOF_210923.urdf");
}

}  // namespace poise::testing
