#pragma once
// Figures of a push experiment (poise push --plot DIR), through the plotting layer: CoM and momentum versus
// time, joint torques, the VZMP path inside the support (or VHP) polygon, stick-figure snapshots in the
// sagittal (W y-z) and frontal (W x-z) planes; and the polar push-capacity figure of --capacity.

#include <string>
#include <vector>

#include "poise/sim/push_capacity.hpp"
#include "poise/sim/push_scenario.hpp"

namespace poise::viz {

/// Writes DIR/<name>_{com_momentum,torques,vzmp,sticks}.{svg,png}; returns the paths written.
/// \pre `result` was logged (run_push with log = true). \throws poise::InvalidArgument when a file cannot
/// be written or there are no samples.
std::vector<std::string> write_push_figures(const sim::PushScenario& scenario, const sim::PushResult& result,
                                            const std::string& dir);

/// Writes DIR/<name>_capacity.{svg,png}: the capacity ratio per direction, one closed curve per controller.
std::vector<std::string> write_capacity_figure(const sim::PushCapacity& capacity, const std::string& dir);

}  // namespace poise::viz
