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
  POISE_CHECK_SIZE(q.size(), n);
  POISE_CHECK_SIZE(qd.size(), n);
  dyn::forward_kinematics(model, data, q);
  CentroidalMomentum cm;
  // subtree sums (children come after parents: one backward pass): mass m, first moment s = sum m_i c_i,
  // second moment S = sum m_i c_i c_i^T, rotational inertia I = sum I_C,i
  std::vector<double> m(n);
  std::vector<Eigen::Vector3d> s1(n);
  std::vector<Eigen::Matrix3d> S2(n), I(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d c = data.p_WO[i] + data.d_W[i];
    m[i] = model.links[i].mass;
    s1[i] = m[i] * c;
    S2[i] = m[i] * c * c.transpose();
    I[i] = data.I_C_W[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.links[i].parent;
    if (p < 0) continue;
    m[p] += m[i];
    s1[p] += s1[i];
    S2[p] += S2[i];
    I[p] += I[i];
  }
  for (int i = 0; i < n; ++i) {
    if (model.links[i].parent < 0) {
      cm.mass += m[i];
      cm.p_WG += s1[i];
    }
  }
  POISE_CHECK_ARG(cm.mass > 0.0, "the model has no mass");
  cm.p_WG /= cm.mass;
  const Eigen::Vector3d& G = cm.p_WG;
  cm.A_lin.setZero(3, n);
  cm.A_ang.setZero(3, n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d& e = data.e_W[j];
    const Eigen::Vector3d& o = data.p_WO[j];
    if (model.links[j].type == dyn::JointType::revolute) {
      // sum over the subtree of m_i e x (c_i - o) = e x (s - m o)
      cm.A_lin.col(j) = e.cross(s1[j] - m[j] * o);
      // sum I_C,i e + m_i (c_i - G) x (e x (c_i - o)); with X = sum m_i (c_i - G)(c_i - o)^T,
      // sum m_i a x (e x b) = tr(X) e - X^T e ... as a x (e x b) = e (a . b) - b (a . e)
      const Eigen::Matrix3d X = S2[j] - s1[j] * o.transpose() - G * s1[j].transpose() + m[j] * G * o.transpose();
      cm.A_ang.col(j) = I[j] * e + X.trace() * e - X.transpose() * e;
    } else {
      cm.A_lin.col(j) = m[j] * e;
      cm.A_ang.col(j) = (s1[j] - m[j] * G).cross(e);
    }
  }
  cm.L_W = cm.A_lin * qd;
  cm.v_WG = cm.L_W / cm.mass;
  cm.k_G_W = cm.A_ang * qd;
  return cm;
}

}  // namespace poise::ctrl
