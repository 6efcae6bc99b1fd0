#include "poise/ctrl/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "poise/core/check.hpp"

namespace poise::ctrl {

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}
}  // namespace

std::vector<Eigen::Vector2d> convex_hull_xy(std::vector<Eigen::Vector2d> pts) {
  // Andrew's monotone chain
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  for (const auto& p : pts) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0.0) --k;
    h[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0.0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}


double polygon_margin(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  POISE_CHECK_ARG(!poly.empty(), "empty support polygon");
  if (poly.size() == 1) return -(poly[0] - p).norm();
  double dmin = std::numeric_limits<double>::infinity();
  bool inside = poly.size() >= 3;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    dmin = std::min(dmin, segment_distance(a, b, p));
    if (cross(a, b, p) < 0.0) inside = false;
  }
  return inside ? dmin : -dmin;
}


Eigen::Vector2d vhp_projection(const Eigen::Vector3d& c, const Eigen::Vector3d& a, double z_V) {
  POISE_CHECK_ARG(a.z() != c.z(), "contact at the CoM height: no central projection");
  // p = c + s (a - c), written as a + (s - 1)(a - c) so that a contact on the plane (s = 1) is exact
  const double s = (z_V - c.z()) / (a.z() - c.z());
  const Eigen::Vector3d p = a + (s - 1.0) * (a - c);
  return p.head<2>();
}


Eigen::Vector2d vzmp_coded(const std::vector<ContactForce>& contacts) {
  double n = 0.0;
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (const ContactForce& c : contacts) {
    n += c.f_W.z();
    s += c.f_W.z() * c.p_WC.head<2>();
  }
  POISE_CHECK_ARG(n > 0.0, "no normal force: no VZMP");
  return s / n;
}


Eigen::Vector2d vzmp_consistent(const std::vector<ContactForce>& contacts, double z_V) {
  double n = 0.0;
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (const ContactForce& c : contacts) {
    n += c.f_W.z();
    s += c.f_W.z() * c.p_WC.head<2>() - (c.p_WC.z() - z_V) * c.f_W.head<2>();
  }
  POISE_CHECK_ARG(n > 0.0, "no normal force: no VZMP");
  return s / n;
}

}  // namespace poise::ctrl
