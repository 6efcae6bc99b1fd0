#pragma once
// Statics link of a push experiment: the sagittal-plane stance at one instant as a poise scene (each sole
// contact point -> a contact: a body corner on a straight ground line, normal up, the plane's friction) and
// whether the CoM lies in its exact equilibrium strip (poise::stability, exact rationals on the doubles as
// they are: every double is a rational).

#include <vector>

#include <Eigen/Core>

#include "poise/stability/scene.hpp"

namespace poise::sim {

/// One 3-D support contact for the statics link.
struct StaticsContact {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m]
  double mu = 0.5;                                ///< friction of the plane [-]
};

/// The sagittal scene: planar x = the W coordinate `forward_axis` (0 = x, 1 = y), planar y = W z.
stability::Scene sagittal_scene(const std::vector<StaticsContact>& contacts, double mass, double gravity,
                                int forward_axis);

/// Where the CoM is relative to the exact equilibrium strip of sagittal_scene: ON_BOUNDED_SIDE strictly
/// inside, ON_BOUNDARY on a bounding line, ON_UNBOUNDED_SIDE outside (or no contact).
CGAL::Bounded_side com_in_equilibrium_strip(const std::vector<StaticsContact>& contacts, const Eigen::Vector3d& p_WG,
                                            double mass, double gravity, int forward_axis);

}  // namespace poise::sim
