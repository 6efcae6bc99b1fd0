#include "poise/gait/stick.hpp"

#include <cmath>

#include "poise/gait/chain.hpp"

namespace poise::gait {

std::vector<Eigen::Vector2d> stick_points(const Walker& w, const Sample& s) {
  std::vector<Eigen::Vector2d> pts{s.p_WS};
  if (w.model == ModelType::Simplest) {
    // slope frame (x downhill in the walking direction, y normal) → W, walking toward −x
    const double g = w.simplest.slope, th = s.theta(0), ph = s.theta(1);
    const Eigen::Vector2d hip_s(-std::sin(th), std::cos(th));
    const Eigen::Vector2d foot_s = hip_s + Eigen::Vector2d(-std::sin(ph - th), -std::cos(ph - th));
    auto to_w = [&](const Eigen::Vector2d& q) {
      // slope descends toward −x: x̂ = (−cos γ, −sin γ), n̂ = (−sin γ, cos γ)
      return Eigen::Vector2d(-std::cos(g) * q.x() - std::sin(g) * q.y(), -std::sin(g) * q.x() + std::cos(g) * q.y());
    };
    const Eigen::Vector2d base = to_w(Eigen::Vector2d(s.p_WS.x(), 0));
    pts[0] = base;
    pts.push_back(base + to_w(hip_s));
    pts.push_back(base + to_w(foot_s));
    return pts;
  }
  const Chain& ch = w.model == ModelType::Kneed ? w.kneed.phase1 : w.compass.chain;
  for (int i = 0; i < static_cast<int>(ch.links.size()); ++i) {
    pts.push_back(s.p_WS + joint_position(ch, s.theta, i));
  }
  return pts;
}

double walker_ground_y(const Walker& w, double x) {
  return w.model == ModelType::Simplest ? std::tan(w.simplest.slope) * x : ground_y(w.ground, x);
}

Eigen::Vector2d contact_in_world(const Walker& w, const Eigen::Vector2d& c) {
  if (w.model == ModelType::Simplest) {
    return {-std::cos(w.simplest.slope) * c.x(), -std::sin(w.simplest.slope) * c.x()};
  }
  return c;
}

}  // namespace poise::gait
