#pragma once
// The thesis' start of a kneed walk (theory dynamics.md §5.1): θ = (π − 0.14, 0.14, 0.14) rad,
// θ̇ = (1.0542, 0, 0) rad/s, written out (not default_initial_state, whose rate is computed as 7.53 · 0.14).
#include "poise/core/constants.hpp"
#include "poise/gait/walker.hpp"

namespace poise::test {

inline gait::WalkState thesis_start() {
  gait::WalkState s;
  s.theta = gait::VecN(3);
  s.theta << kPi - 0.14, 0.14, 0.14;
  s.theta_dot = gait::VecN(3);
  s.theta_dot << 1.0542, 0, 0;
  return s;
}

}  // namespace poise::test
