#include "poise/sim/statics_link.hpp"

#include <string>

#include "poise/core/check.hpp"
#include "poise/stability/equilibrium_region.hpp"

namespace poise::sim {

stability::Scene sagittal_scene(const std::vector<StaticsContact>& contacts, double mass, double gravity,
                                int forward_axis) {
  POISE_CHECK_ARG(forward_axis == 0 || forward_axis == 1, "forward axis is W x (0) or W y (1)");
  POISE_CHECK_ARG(mass > 0.0 && gravity > 0.0, "positive mass and gravity");
  stability::Scene s;
  s.name = "sagittal stance";
  s.mass = stability::FT(mass);
  s.gravity = stability::FT(gravity);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const StaticsContact& c = contacts[k];
    POISE_CHECK_ARG(c.p_W.allFinite() && c.mu >= 0.0, "finite contact point, mu >= 0");
    stability::Contact sc;
    sc.id = "c" + std::to_string(k + 1);
    sc.p_WC = stability::Point2(stability::FT(c.p_W[forward_axis]), stability::FT(c.p_W.z()));
    sc.n_W = stability::Vector2(0, 1);
    sc.mu = stability::FT(c.mu);
    sc.body = stability::Curve::corner();
    sc.ground = stability::Curve::line();
    s.contacts.push_back(sc);
  }
  return s;
}


CGAL::Bounded_side com_in_equilibrium_strip(const std::vector<StaticsContact>& contacts, const Eigen::Vector3d& p_WG,
                                            double mass, double gravity, int forward_axis) {
  if (contacts.empty()) return CGAL::ON_UNBOUNDED_SIDE;
  POISE_CHECK_ARG(p_WG.allFinite(), "finite CoM");
  const stability::Scene s = sagittal_scene(contacts, mass, gravity, forward_axis);
  const stability::EquilibriumRegion region = stability::equilibrium_region(s);
  return region.side_of(stability::Point2(stability::FT(p_WG[forward_axis]), stability::FT(p_WG.z())));
}

}  // namespace poise::sim
