#pragma once
// Push capacity (ours; the thesis' EDR/EDSR definitions are not recoverable): for each horizontal direction
// phi (W, from +x toward +y) and controller, the largest push impulse I = |F| duration (the spec's duration,
// force along phi) that the biped recovers from, by bisection; reported also as the ratio
//   rho = I_max / (M sqrt(g h_G))
// (the impulse over the momentum of a CoM falling from its own height h_G: rho = 1 gives the CoM a speed
// of sqrt(g h_G)). A capture-point reading: a speed dv = I/M at CoM height h moves the instantaneous capture
// point by dv / omega_0 = rho h, so rho is also the capture-point shift in CoM heights.

#include <functional>
#include <vector>

#include "poise/sim/push_scenario.hpp"

namespace poise::sim {

/// Capacity of one direction and controller.
struct CapacityEntry {
  ctrl::ControllerKind controller = ctrl::ControllerKind::momentum;
  double phi = 0.0;         ///< direction in W [rad]
  double impulse = 0.0;     ///< largest recovered impulse found [N s]
  double impulse_fail = 0.0;  ///< smallest impulse found to fail [N s] (the bisection bracket's top)
  double ratio = 0.0;       ///< impulse / (M sqrt(g h_G)) [-]
  int runs = 0;             ///< simulations used
};

struct PushCapacity {
  std::string name;
  double mass = 0.0, com_height = 0.0, reference = 0.0;  ///< M [kg], h_G [m], M sqrt(g h_G) [N s]
  double duration = 0.0;                                 ///< push duration [s]
  std::vector<CapacityEntry> entries;                    ///< controller-major, then direction
};

/// Each run pushes at min(spec start, 0.5 s), lasts until 1 s after the push end (or the spec's end, if
/// earlier) and stops at a fall; a controller that does not stand without a push gets capacity 0.
/// Bisection of each (controller, direction) on its own thread pool of `threads` workers; `progress` (may be
/// empty) is called after each finished entry with (done, total). `bisection_steps` halvings after the bracket.
PushCapacity push_capacity(const PushScenario& scenario, const std::vector<ctrl::ControllerKind>& controllers,
                           int directions, unsigned threads, int bisection_steps = 7,
                           const std::function<void(int, int)>& progress = {});

}  // namespace poise::sim
