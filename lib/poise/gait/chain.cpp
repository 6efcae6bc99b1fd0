#include "poise/gait/chain.hpp"

#include <cmath>

#include "poise/core/check.hpp"

namespace poise::gait {

namespace {

// lever r_ki of body k (link k's centre of mass) on link i: l_i if i < k, a_k if i = k, else 0
double lever(const std::vector<ChainLink>& links, int k, int i) {
  if (i < k) {
    return links[i].l;
  }
  return i == k ? links[k].a : 0.0;
}

Eigen::Vector2d link_rate_direction(double phi) { return {std::cos(phi), std::sin(phi)}; }

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace


Chain make_chain(const std::vector<ChainLink>& links, double g) {
  POISE_CHECK_ARG(!links.empty() && links.size() <= 3, "a chain has 1 to 3 links");
  for (const auto& L : links) {
    POISE_CHECK_ARG(L.m >= 0 && L.I >= 0 && L.l > 0 && L.tip_mass >= 0,
                    "link masses, inertias, lengths must be non-negative (length positive)");
  }
  Chain ch;
  ch.links = links;
  ch.g = g;
  const int n = static_cast<int>(links.size());
  ch.c = MatN::Zero(n, n);
  ch.d = VecN::Zero(n);
  // link masses at their centres, tip masses at the distal joints (lever l_i for every i ≤ k)
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      ch.d(i) += links[k].m * lever(links, k, i) + links[k].tip_mass * (i <= k ? links[i].l : 0.0);
      for (int j = 0; j < n; ++j) {
        ch.c(i, j) += links[k].m * lever(links, k, i) * lever(links, k, j);
        ch.c(i, j) += links[k].tip_mass * (i <= k ? links[i].l : 0.0) * (j <= k ? links[j].l : 0.0);
      }
    }
    ch.total_mass += links[k].m + links[k].tip_mass;
  }
  return ch;
}


Eigen::Vector2d link_direction(double phi) { return {std::sin(phi), -std::cos(phi)}; }


MatN mass_matrix(const Chain& chain, const VecN& theta) {
  const int n = static_cast<int>(chain.links.size());
  // one sine/cosine per link; cos(θi − θj) = ci cj + si sj
  double s[3], c[3];
  for (int i = 0; i < n; ++i) {
    s[i] = std::sin(theta(i));
    c[i] = std::cos(theta(i));
  }
  MatN M(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      M(i, j) = chain.c(i, j) * (c[i] * c[j] + s[i] * s[j]);
    }
    M(i, i) += chain.links[i].I;
  }
  return M;
}


VecN bias_forces(const Chain& chain, const VecN& theta, const VecN& theta_dot) {
  const int n = static_cast<int>(chain.links.size());
  double s[3], c[3];
  for (int i = 0; i < n; ++i) {
    s[i] = std::sin(theta(i));
    c[i] = std::cos(theta(i));
  }
  // sin(θi − θj) = si cj − ci sj
  VecN h(n);
  for (int i = 0; i < n; ++i) {
    double acc = chain.g * chain.d(i) * s[i];
    for (int j = 0; j < n; ++j) {
      acc += chain.c(i, j) * (s[i] * c[j] - c[i] * s[j]) * theta_dot(j) * theta_dot(j);
    }
    h(i) = acc;
  }
  return h;
}


double kinetic_energy(const Chain& chain, const VecN& theta, const VecN& theta_dot) {
  return 0.5 * theta_dot.dot(mass_matrix(chain, theta) * theta_dot);
}


double potential_energy(const Chain& chain, const VecN& theta) {
  double v = 0;
  for (int i = 0; i < static_cast<int>(chain.links.size()); ++i) {
    v -= chain.g * chain.d(i) * std::cos(theta(i));
  }
  return v;
}


Eigen::Vector2d joint_position(const Chain& chain, const VecN& theta, int link) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int i = 0; i <= link; ++i) {
    p += chain.links[i].l * link_direction(theta(i));
  }
  return p;
}


Eigen::Vector2d joint_velocity(const Chain& chain, const VecN& theta, const VecN& theta_dot, int link) {
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  for (int i = 0; i <= link; ++i) {
    v += chain.links[i].l * theta_dot(i) * link_rate_direction(theta(i));
  }
  return v;
}


Eigen::Vector2d centre_of_mass(const Chain& chain, const VecN& theta) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int i = 0; i < static_cast<int>(chain.links.size()); ++i) {
    p += chain.d(i) * link_direction(theta(i));
  }
  return p / chain.total_mass;
}


double angular_momentum_about(const Chain& chain, const VecN& theta, const VecN& theta_dot,
                              const Eigen::Vector2d& p_SO, const Eigen::Vector2d& v_S) {
  const int n = static_cast<int>(chain.links.size());
  double h = 0;
  Eigen::Vector2d p_joint = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_joint = v_S;
  for (int k = 0; k < n; ++k) {
    const ChainLink& L = chain.links[k];
    const Eigen::Vector2d u = link_direction(theta(k));
    const Eigen::Vector2d du = link_rate_direction(theta(k)) * theta_dot(k);
    // link body: spin about its centre plus the moment of its linear momentum
    const Eigen::Vector2d p_c = p_joint + L.a * u;
    const Eigen::Vector2d v_c = v_joint + L.a * du;
    h += L.I * theta_dot(k) + L.m * cross(p_c - p_SO, v_c);
    p_joint += L.l * u;
    v_joint += L.l * du;
    h += L.tip_mass * cross(p_joint - p_SO, v_joint);
  }
  return h;
}


namespace {
Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, 3> coupling(const Chain& post, const VecN& theta) {
  const int n = static_cast<int>(post.links.size());
  Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, 3> B(2, n);
  for (int i = 0; i < n; ++i) {
    B.col(i) = post.d(i) * link_rate_direction(theta(i));
  }
  return B;
}
}  // namespace


VecN pinned_impact(const Chain& post, const VecN& theta_post, const VecN& theta_dot_minus,
                   const Eigen::Vector2d& v_S_minus) {
  POISE_CHECK_SIZE(theta_post.size(), static_cast<Eigen::Index>(post.links.size()));
  POISE_CHECK_SIZE(theta_dot_minus.size(), static_cast<Eigen::Index>(post.links.size()));
  const MatN M = mass_matrix(post, theta_post);
  const auto B = coupling(post, theta_post);
  // rows of the floating-base impact equation without the contact impulse
  const VecN rhs = B.transpose() * v_S_minus + M * theta_dot_minus;
  return M.ldlt().solve(rhs);
}


Eigen::Vector2d pinned_impact_impulse(const Chain& post, const VecN& theta_post,
                                      const VecN& theta_dot_minus, const Eigen::Vector2d& v_S_minus,
                                      const VecN& theta_dot_plus) {
  const auto B = coupling(post, theta_post);
  // linear momentum rows: m v_S + B θ̇ jumps by the ground impulse
  const Eigen::Vector2d before = post.total_mass * v_S_minus + B * theta_dot_minus;
  const Eigen::Vector2d after = B * theta_dot_plus;
  return after - before;
}

}  // namespace poise::gait
