#include "poise/dyn/denoc.hpp"

#include "poise/dyn/dual.hpp"

namespace poise::dyn {

Matrix6d propagation_matrix(const Eigen::Vector3d& r_ij) {
  return twist_propagation(r_ij).real_image();
}

Matrix6d duality_matrix() {
  Matrix6d D = Matrix6d::Zero();
  D.bottomLeftCorner<3, 3>().setIdentity();
  return D;
}

DenocMatrices denoc_matrices(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const int n = model.nv();
  forward_kinematics(model, data, q);
  forward_velocities(model, data, qd);
  DenocMatrices D;
  D.N_l.setZero(6 * n, 6 * n);
  D.Nl_dot.setZero(6 * n, 6 * n);
  D.N_d.setZero(6 * n, n);
  D.Nc_d.setZero(6 * n, n);
  D.Nd_dot.setZero(6 * n, n);
  D.M.setZero(6 * n, 6 * n);
  D.b.setZero(6 * n);
  const Matrix6d Delta = duality_matrix();
  for (int i = 0; i < n; ++i) {
    const Link& l = model.links[i];
    for (int j = i; j >= 0; j = model.links[j].parent) {
      D.N_l.block<6, 6>(6 * i, 6 * j) = propagation_matrix(data.p_WO[i] - data.p_WO[j]);
      // d/dt A_ij = [[O, O], [-skew(v_Oi - v_Oj), O]] (both origins are material points of their links)
      D.Nl_dot.block<3, 3>(6 * i + 3, 6 * j) = -skew(data.v_W[i] - data.v_W[j]);
    }
    Vector6d p = Vector6d::Zero(), pd = Vector6d::Zero();
    const Eigen::Vector3d ed = data.w_W[i].cross(data.e_W[i]);
    if (l.type == JointType::revolute) {
      p.head<3>() = data.e_W[i];
      pd.head<3>() = ed;
    } else {
      p.tail<3>() = data.e_W[i];
      pd.tail<3>() = ed;
    }
    D.N_d.block<6, 1>(6 * i, i) = p;
    D.Nc_d.block<6, 1>(6 * i, i) = Delta * p + (l.type == JointType::prismatic ? Vector6d(Delta.transpose() * p) : Vector6d::Zero());
    D.Nd_dot.block<6, 1>(6 * i, i) = pd;
    const Eigen::Vector3d& d = data.d_W[i];
    const Eigen::Matrix3d dx = skew(d);
    const Eigen::Matrix3d IO = data.I_C_W[i] - l.mass * dx * dx;
    D.M.block<3, 3>(6 * i, 6 * i) = IO;
    D.M.block<3, 3>(6 * i, 6 * i + 3) = l.mass * dx;
    D.M.block<3, 3>(6 * i + 3, 6 * i) = -l.mass * dx;
    D.M.block<3, 3>(6 * i + 3, 6 * i + 3) = l.mass * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d& w = data.w_W[i];
    D.b.segment<3>(6 * i) = w.cross(IO * w);
    D.b.segment<3>(6 * i + 3) = l.mass * w.cross(w.cross(d));
  }
  D.t = D.N_l * (D.N_d * qd);
  return D;
}

}  // namespace poise::dyn
