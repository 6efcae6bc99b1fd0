#pragma once
// Support polygon, virtual horizontal plane (VHP) and virtual ZMP (push-recovery §A7). Floating point (for
// control and drawing); the certified statics are in poise::stability.

#include <vector>

#include <Eigen/Core>

namespace poise::ctrl {

/// One measured contact: point and force on the robot, both in W.
struct ContactForce {
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();  ///< contact point [m]
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();   ///< force on the robot [N]
};

/// Convex hull (counter-clockwise, no repeated or collinear points) of points in the xy plane [m].
std::vector<Eigen::Vector2d> convex_hull_xy(std::vector<Eigen::Vector2d> points);

/// Signed distance of p to the boundary of a convex counter-clockwise polygon: > 0 inside, < 0 outside [m].
/// A polygon of one point or a segment has no inside: the result is minus the distance.
double polygon_margin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

/// the central projection of a contact point a_W from the CoM p_WG onto the plane z = z_V,
///   p = c + (z_V - c_z) / (a_z - c_z) (a - c); returns its xy [m]. \pre a_z != c_z.
Eigen::Vector2d vhp_projection(const Eigen::Vector3d& p_WG, const Eigen::Vector3d& a_W, double z_V);

/// VZMP as the released code computes it: the normal-force-weighted mean of the raw contact xy [m]
/// (ignores heights; the "coded" form of A7). \pre some contact pushes (sum f_z > 0).
Eigen::Vector2d vzmp_coded(const std::vector<ContactForce>& contacts);

/// VZMP, consistent form: the ZMP of the contact wrench on the plane z = z_V,
///   x = sum(x_k f_z,k - (z_k - z_V) f_x,k) / sum f_z,k, same for y; the CoP when all z_k = z_V [m].
Eigen::Vector2d vzmp_consistent(const std::vector<ContactForce>& contacts, double z_V);

}  // namespace poise::ctrl
