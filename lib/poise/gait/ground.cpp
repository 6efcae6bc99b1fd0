#include "poise/gait/ground.hpp"

#include <cmath>
#include <sstream>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"

namespace poise::gait {

double ground_height_world(const Ground& ground, const Eigen::Vector2d& p_WP) {
  switch (ground.type) {
    case GroundType::Level:
      return p_WP.y();
    case GroundType::Incline: {
      // descending toward −x: surface y = tan(α) x, unit normal (−sin α, cos α)
      const double s = ground.descending ? std::sin(ground.slope) : -std::sin(ground.slope);
      return -s * p_WP.x() + std::cos(ground.slope) * p_WP.y();
    }
    case GroundType::Circle: {
      const double R = ground.radius;
      if (ground.side == CircleSide::Hill) {
        return std::hypot(p_WP.x(), p_WP.y() + R) - R;
      }
      return R - std::hypot(p_WP.x(), p_WP.y() - R);
    }
  }
  return 0;
}


double ground_height(const Ground& ground, const Eigen::Vector2d& p_WS, const Eigen::Vector2d& p_SF) {
  if (ground.type == GroundType::Circle && ground.thesis_circle_event) {
    // the thesis code's expression: support (P, Q) enters with the wrong sign after the first step
    const double R = ground.radius;
    return std::hypot(p_SF.x() - p_WS.x(), p_SF.y() + R - p_WS.y()) - R;
  }
  return ground_height_world(ground, p_WS + p_SF);
}


double ground_y(const Ground& ground, double x) {
  switch (ground.type) {
    case GroundType::Level:
      return 0;
    case GroundType::Incline:
      return (ground.descending ? 1.0 : -1.0) * std::tan(ground.slope) * x;
    case GroundType::Circle: {
      const double R = ground.radius;
      const double xx = std::min(std::abs(x), R);
      const double dy = std::sqrt(R * R - xx * xx);
      return ground.side == CircleSide::Hill ? dy - R : R - dy;
    }
  }
  return 0;
}


std::string describe(const Ground& ground) {
  std::ostringstream os;
  switch (ground.type) {
    case GroundType::Level:
      os << "level";
      break;
    case GroundType::Incline:
      os << "incline " << ground.slope * 180 / kPi << " deg " << (ground.descending ? "descending" : "ascending");
      break;
    case GroundType::Circle:
      os << "circle R=" << ground.radius << " m " << (ground.side == CircleSide::Hill ? "hill" : "valley");
      if (ground.thesis_circle_event) {
        os << " (thesis event expression)";
      }
      break;
  }
  return os.str();
}

}  // namespace poise::gait
