#pragma once
// Random tree models and states for the dyn/sim tests (shared by tests/dyn and tests/sim).

#include <random>
#include <string>

#include <Eigen/Geometry>

#include "poise/dyn/model.hpp"

namespace poise::dyn::testing {

inline Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::Quaterniond q(N(rng), N(rng), N(rng), N(rng));
  return q.normalized().toRotationMatrix();
}

inline Eigen::Vector3d random_vector(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> U(lo, hi);
  return {U(rng), U(rng), U(rng)};
}

/// A random tree of n links (several roots allowed), 75 % revolute joints, physical mass properties
/// (solid-ellipsoid principal moments, so the triangle inequality holds), optional floating base.
inline Model random_tree(int n, unsigned seed, bool floating = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Model model;
  model.name = "random_" + std::to_string(n) + "_" + std::to_string(seed);
  model.gravity_W = random_vector(rng, -1.0, 1.0).normalized() * 9.81;
  auto mass_props = [&](Link& l) {
    l.mass = 0.3 + 2.0 * U(rng);
    l.com_L = random_vector(rng, -0.2, 0.2);
    const Eigen::Vector3d s = random_vector(rng, 0.05, 0.3);  // ellipsoid semi-axes
    const Eigen::Vector3d p(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(), s.x() * s.x() + s.y() * s.y());
    const Eigen::Matrix3d R = random_rotation(rng);
    l.inertia_C_L = R * (0.2 * l.mass * p).asDiagonal() * R.transpose();
    l.inertia_C_L = 0.5 * (l.inertia_C_L + l.inertia_C_L.transpose()).eval();
  };
  int first = 0;
  if (floating) {
    Link body;
    body.name = "base";
    mass_props(body);
    add_floating_base(model, body);
    first = 6;
  }
  for (int i = 0; i < n; ++i) {
    Link l;
    l.name = "L" + std::to_string(i);
    l.joint_name = "J" + std::to_string(i);
    const int k = first + i;
    if (floating) {
      l.parent = 5 + static_cast<int>(U(rng) * (k - 5));
      if (l.parent >= k) l.parent = k - 1;
    } else {
      l.parent = static_cast<int>(U(rng) * (k + 1)) - 1;
      if (l.parent >= k) l.parent = k - 1;
    }
    l.type = U(rng) < 0.75 ? JointType::revolute : JointType::prismatic;
    l.R_PL = random_rotation(rng);
    l.p_PL = random_vector(rng, -0.5, 0.5);
    l.axis_L = random_vector(rng, -1.0, 1.0).normalized();
    mass_props(l);
    add_link(model, l);
  }
  finalize(model);
  return model;
}

/// Random state q in [-pi, pi], qd in [-2, 2], qdd in [-3, 3] (SI units).
struct State {
  Eigen::VectorXd q, qd, qdd;
};
inline State random_state(int nv, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State s{Eigen::VectorXd(nv), Eigen::VectorXd(nv), Eigen::VectorXd(nv)};
  for (int i = 0; i < nv; ++i) {
    s.q[i] = 3.14159 * U(rng);
    s.qd[i] = 2.0 * U(rng);
    s.qdd[i] = 3.0 * U(rng);
  }
  return s;
}

/// max-norm relative difference |a - b| / max(|b|, floor).
inline double rel_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor = 1e-12) {
  const double scale = std::max(b.cwiseAbs().maxCoeff(), floor);
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace poise::dyn::testing
