#pragma once
// Where a walker's joints are, for drawing: the stick-figure points of a recorded sample and the ground
// height under it, in W [m] (simplest walker: leg lengths). Pure kinematics; viz/walk_figures draws them.

#include <vector>

#include <Eigen/Dense>

#include "poise/gait/walker.hpp"

namespace poise::gait {

/// Joint positions of `sample` in W: stance foot, hip, then (kneed) knee and swing foot, or (compass,
/// simplest) the swing foot.
std::vector<Eigen::Vector2d> stick_points(const Walker& walker, const Sample& sample);

/// Height of the walker's ground at x in W (the simplest walker's slope descends toward −x).
double walker_ground_y(const Walker& walker, double x);

/// A contact point of WalkResult::contacts in W (the simplest walker records slope coordinates).
Eigen::Vector2d contact_in_world(const Walker& walker, const Eigen::Vector2d& contact);

}  // namespace poise::gait
