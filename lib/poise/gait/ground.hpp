#pragma once
// Walking surfaces of the gait module. The walker moves toward −x of W; the first stance foot is at the
// origin of W. Heights are exact signed distances to the surface (positive above it).

#include <string>

#include <Eigen/Dense>

namespace poise::gait {

/// Kind of ground.
enum class GroundType { Level, Incline, Circle };

/// Which side of a circular ground the walker is on.
enum class CircleSide {
  Hill,   ///< outside a convex bump: centre at (0, −R) in W
  Valley  ///< inside a concave dip: centre at (0, +R) in W
};

/// A ground surface (value type).
struct Ground {
  GroundType type = GroundType::Level;
  double slope = 0;          ///< incline angle [rad], > 0 (Incline only)
  bool descending = true;    ///< incline descends in the walking direction −x (the thesis' "inclines")
  double radius = 0;         ///< circle radius R [m] (Circle only)
  CircleSide side = CircleSide::Hill;
  /// reproduce the thesis code's circle event, (y_rel + R − Q)² + (x_rel − P)² − R² = 0, which mirrors the
  /// accumulated support (P, Q) after the first step (theory §5.1 caution); Circle + Hill only
  bool thesis_circle_event = false;
};

/// Signed height [m] of the point p_SF (relative to the stance foot S, in W) above the ground, when S is at
/// p_WS (in W). Exact for every ground (distance to line / circle). With thesis_circle_event the thesis'
/// expression is used instead (its zero set, scaled to a distance for the first step).
double ground_height(const Ground& ground, const Eigen::Vector2d& p_WS, const Eigen::Vector2d& p_SF);

/// Ground height at the world point p_WP [m] (thesis_circle_event ignored: the true surface).
double ground_height_world(const Ground& ground, const Eigen::Vector2d& p_WP);

/// Point of the true ground surface below/above the abscissa x [m], y in W [m] (for drawing).
double ground_y(const Ground& ground, double x);

/// Short human-readable description, e.g. "incline 2° descending", "circle R=8 m hill".
std::string describe(const Ground& ground);

}  // namespace poise::gait
