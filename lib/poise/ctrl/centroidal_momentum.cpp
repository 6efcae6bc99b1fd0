#include "poise/ctrl/centroidal_momentum.hpp"

#include <vector>

#include "poise/core/check.hpp"

namespace poise::ctrl {

Eigen::Vector3d center_of_mass(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q) {
  POISE_CHECK_SIZE(q.size(), model.nv());
  dyn::forward_kinematics(model, data, q);
  double m = 0.0;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int i = 0; i < model.nv(); ++i) {
    m += model.links[i].mass;
    s += model.links[i].mass * (data.p_WO[i] + data.d_W[i]);
  }
  POISE_CHECK_ARG(m > 0.0, "the model has no mass");
  return s / m;
}


CentroidalMomentum centroidal_momentum(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& qd) {
  const int n = model.nv();
  POISE_CHECK_SIZE(qd.size(), n);
  CentroidalMomentum cm;
  cm.p_WG = center_of_mass(model, data, q);
  std::vector<Eigen::Vector3d> c(n);
  for (int i = 0; i < n; ++i) {
    c[i] = data.p_WO[i] + data.d_W[i];
    cm.mass += model.links[i].mass;
  }
  const Eigen::Vector3d& G = cm.p_WG;
  cm.A_lin.setZero(3, n);
  cm.A_ang.setZero(3, n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d& e = data.e_W[j];
    const Eigen::Vector3d& o = data.p_WO[j];
    // links distal to joint j (its subtree, j included): children come after parents
    for (int i = j; i < n; ++i) {
      if (!dyn::is_ancestor(model, j, i)) continue;
      const double m = model.links[i].mass;
      if (model.links[j].type == dyn::JointType::revolute) {
        const Eigen::Vector3d v_i = e.cross(c[i] - o);  // CoM velocity of link i per unit rate
        cm.A_lin.col(j) += m * v_i;
        cm.A_ang.col(j) += data.I_C_W[i] * e + m * (c[i] - G).cross(v_i);
      } else {
        cm.A_lin.col(j) += m * e;
        cm.A_ang.col(j) += m * (c[i] - G).cross(e);
      }
    }
  }
  cm.L_W = cm.A_lin * qd;
  cm.v_WG = cm.L_W / cm.mass;
  cm.k_G_W = cm.A_ang * qd;
  return cm;
}

}  // namespace poise::ctrl
