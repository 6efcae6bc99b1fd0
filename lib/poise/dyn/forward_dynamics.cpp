#include "poise/dyn/forward_dynamics.hpp"

#include <Eigen/Cholesky>

#include "poise/core/check.hpp"
#include "poise/dyn/dual.hpp"
#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"

namespace poise::dyn {

namespace {

// A^T X A for the twist propagation A = [[1, 0], [-skew(r), 1]] (X symmetric 6x6 about O_i -> about O_parent)
inline Matrix6d shift_inertia(const Matrix6d& X, const Eigen::Vector3d& r) {
  const Eigen::Matrix3d R = -skew(r);
  const Eigen::Matrix3d A = X.topLeftCorner<3, 3>(), B = X.topRightCorner<3, 3>(), D = X.bottomRightCorner<3, 3>();
  Matrix6d Y;
  const Eigen::Matrix3d BR = B * R;
  const Eigen::Matrix3d DR = D * R;
  Y.topLeftCorner<3, 3>() = A + BR + BR.transpose() + R.transpose() * DR;
  Y.topRightCorner<3, 3>() = B + R.transpose() * D;
  Y.bottomLeftCorner<3, 3>() = Y.topRightCorner<3, 3>().transpose();
  Y.bottomRightCorner<3, 3>() = D;
  return Y;
}

// A^T w (wrench about O_i -> about O_parent): [n + r x f; f]
inline Vector6d shift_wrench(const Vector6d& w, const Eigen::Vector3d& r) {
  Vector6d y;
  y.head<3>() = w.head<3>() + r.cross(w.tail<3>());
  y.tail<3>() = w.tail<3>();
  return y;
}

// A t (twist of O_parent -> O_i on the same body): [w; v + w x r]
inline Vector6d shift_twist(const Vector6d& t, const Eigen::Vector3d& r) {
  Vector6d y;
  y.head<3>() = t.head<3>();
  y.tail<3>() = t.tail<3>() + t.head<3>().cross(r);
  return y;
}

}  // namespace

const Eigen::VectorXd& forward_dynamics(const Model& model, Data& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                        const Matrix6Xd* w_ext_W) {
  const int n = model.nv();
  POISE_CHECK_SIZE(tau.size(), n);
  // phi = tau - ID(q, qd, 0): removes VCI, gravity and external wrenches
  forward_kinematics(model, data, q);
  detail::rnea(model, data, qd, nullptr, model.gravity_W, w_ext_W);
  for (int i = 0; i < n; ++i) {
    const Link& l = model.links[i];
    const Eigen::Vector3d& d = data.d_W[i];
    const double m = l.mass;
    Matrix6d& M = data.articulated_inertia[i];
    const Eigen::Matrix3d dx = skew(d);
    M.topLeftCorner<3, 3>() = data.I_C_W[i] - m * dx * dx;
    M.topRightCorner<3, 3>() = m * dx;
    M.bottomLeftCorner<3, 3>() = -m * dx;
    M.bottomRightCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
    data.articulated_bias_wrench[i].setZero();
  }
  // backward: articulated inertias, D = diag(mhat), reduced forces
  for (int i = n - 1; i >= 0; --i) {
    const Link& l = model.links[i];
    const Eigen::Vector3d& e = data.e_W[i];
    const Matrix6d& M = data.articulated_inertia[i];
    Vector6d& psi = data.articulated_axis_wrench[i];
    // psi = M p_i, mhat = p_i^T psi, phihat = phi_i - p_i^T eta_i
    double pe;
    if (l.type == JointType::revolute) {
      psi = M.leftCols<3>() * e;
      data.articulated_joint_inertia[i] = e.dot(psi.head<3>());
      pe = e.dot(data.articulated_bias_wrench[i].head<3>());
    } else {
      psi = M.rightCols<3>() * e;
      data.articulated_joint_inertia[i] = e.dot(psi.tail<3>());
      pe = e.dot(data.articulated_bias_wrench[i].tail<3>());
    }
    POISE_CHECK_ARG(data.articulated_joint_inertia[i] > 0.0,
                    "link '" + l.name + "': zero articulated inertia (massless subtree)");
    data.reduced_joint_force[i] = tau[i] - data.tau[i] - pe;
    if (l.parent >= 0) {
      const Eigen::Vector3d r = data.p_WO[i] - data.p_WO[l.parent];
      const Vector6d psihat = psi / data.articulated_joint_inertia[i];
      const Matrix6d Mbar = M - psihat * psi.transpose();
      data.articulated_inertia[l.parent] += shift_inertia(Mbar, r);
      data.articulated_bias_wrench[l.parent] +=
          shift_wrench(psihat * data.reduced_joint_force[i] + data.articulated_bias_wrench[i], r);
    }
  }
  // forward: accelerations, mu_i = p_i qdd_i + A mu_parent
  for (int i = 0; i < n; ++i) {
    const Link& l = model.links[i];
    Vector6d mup = Vector6d::Zero();
    if (l.parent >= 0) mup = shift_twist(data.joint_rate_twist[l.parent], data.p_WO[i] - data.p_WO[l.parent]);
    const double qddi = (data.reduced_joint_force[i] - data.articulated_axis_wrench[i].dot(mup)) /
                        data.articulated_joint_inertia[i];
    data.qdd[i] = qddi;
    Vector6d& mu = data.joint_rate_twist[i];
    mu = mup;
    if (l.type == JointType::revolute) {
      mu.head<3>() += data.e_W[i] * qddi;
    } else {
      mu.tail<3>() += data.e_W[i] * qddi;
    }
  }
  return data.qdd;
}

const Eigen::VectorXd& forward_dynamics_cholesky(const Model& model, Data& data, const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                                 const Matrix6Xd* w_ext_W) {
  POISE_CHECK_SIZE(tau.size(), model.nv());
  forward_kinematics(model, data, q);
  detail::rnea(model, data, qd, nullptr, model.gravity_W, w_ext_W);
  const Eigen::VectorXd rhs = tau - data.tau;
  generalized_inertia(model, data, q);
  Eigen::LLT<Eigen::MatrixXd> llt(data.mass_matrix);
  POISE_CHECK_ARG(llt.info() == Eigen::Success, "GIM is not positive definite (massless subtree?)");
  data.qdd = llt.solve(rhs);
  return data.qdd;
}

}  // namespace poise::dyn
