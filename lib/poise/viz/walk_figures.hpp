#pragma once
// Gait figures of a walk (thesis Figs 4.6–4.33): stick diagram over the ground, phase planes of one step,
// step length, swing-foot clearance and hip velocity. gait computes the walk and the joint positions
// (gait/stick.hpp); this file draws them with the plotting layer (chart.hpp, stick_figure.hpp).
// Output is deterministic: same input, same bytes.

#include <string>
#include <vector>

#include "poise/gait/walker.hpp"

namespace poise::viz {

/// Stick diagram of a walk: snapshots every `every` seconds (model time) over the ground, contact points.
/// \throws poise::InvalidArgument without recorded samples or when the file cannot be written.
void write_stick_diagram(const std::string& path, const gait::Walker& walker, const gait::WalkResult& walk,
                         double every, const std::string& title);

/// Writes the figure set of a walk into dir as <prefix>_<quantity>.svg (stick, phase_stance, phase_swing,
/// step_length, clearance, hip_velocity); phase planes are drawn for step `phase_step` (0-based; clamped to
/// the last completed step). Needs walk.samples (StepOptions::record). \return the paths written.
std::vector<std::string> write_walk_figures(const std::string& dir, const std::string& prefix,
                                            const gait::Walker& walker, const gait::WalkResult& walk,
                                            int phase_step, const std::string& title);

}  // namespace poise::viz
