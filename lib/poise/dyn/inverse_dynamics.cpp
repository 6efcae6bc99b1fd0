#include "poise/dyn/inverse_dynamics.hpp"

#include <Eigen/Cholesky>

#include "poise/core/check.hpp"
#include "poise/dyn/inertia_matrix.hpp"

namespace poise::dyn {

namespace detail {

void rnea(const Model& model, Data& data, const Eigen::VectorXd& qd, const Eigen::VectorXd* qdd,
          const Eigen::Vector3d& g_W, const Matrix6Xd* w_ext_W) {
  const int n = model.nv();
  POISE_CHECK_SIZE(qd.size(), n);
  if (qdd) POISE_CHECK_SIZE(qdd->size(), n);
  if (w_ext_W) POISE_CHECK_SIZE(w_ext_W->cols(), n);
  // forward pass: omega, omega-dot, a_O of every link origin (gravity as base acceleration -g)
  for (int i = 0; i < n; ++i) {
    const Link& l = model.links[i];
    const Eigen::Vector3d& e = data.e_W[i];
    const double qdi = qd[i];
    const double qddi = qdd ? (*qdd)[i] : 0.0;
    Eigen::Vector3d w, wd, a;
    if (l.parent >= 0) {
      const int p = l.parent;
      const Eigen::Vector3d r = data.p_WO[i] - data.p_WO[p];
      const Eigen::Vector3d& wp = data.w_W[p];
      w = wp;
      wd = data.wd_W[p];
      a = data.a_W[p] + wd.cross(r) + wp.cross(wp.cross(r));
      if (l.type == JointType::revolute) {
        w += e * qdi;
        wd += e * qddi + wp.cross(e) * qdi;
      } else {
        a += 2.0 * qdi * wp.cross(e) + e * qddi;
      }
    } else {
      w.setZero();
      wd.setZero();
      a = -g_W;
      if (l.type == JointType::revolute) {
        w = e * qdi;
        wd = e * qddi;
      } else {
        a += e * qddi;
      }
    }
    data.w_W[i] = w;
    data.wd_W[i] = wd;
    data.a_W[i] = a;
    // Newton-Euler wrench of the link about O_i: f = m a_C, n_O = I_C wd + w x I_C w + d x f
    const Eigen::Vector3d& d = data.d_W[i];
    const Eigen::Vector3d aC = a + wd.cross(d) + w.cross(w.cross(d));
    const Eigen::Vector3d f = l.mass * aC;
    const Eigen::Matrix3d& I = data.I_C_W[i];
    Eigen::Vector3d nO = I * wd + w.cross(I * w) + d.cross(f);
    data.f_W[i] = f;
    data.n_W[i] = nO;
    if (w_ext_W) {
      data.n_W[i] -= w_ext_W->col(i).head<3>();
      data.f_W[i] -= w_ext_W->col(i).tail<3>();
    }
  }
  // backward pass: accumulate the subtree wrench, project on p_i (torque) and p'_i (JARF)
  for (int i = n - 1; i >= 0; --i) {
    const Link& l = model.links[i];
    const Eigen::Vector3d& e = data.e_W[i];
    const double en = e.dot(data.n_W[i]), ef = e.dot(data.f_W[i]);
    if (l.type == JointType::revolute) {
      data.tau[i] = en;
      data.joint_reaction[i] = ef;
    } else {
      data.tau[i] = ef;
      data.joint_reaction[i] = en;
    }
    if (l.parent >= 0) {
      const int p = l.parent;
      data.f_W[p] += data.f_W[i];
      data.n_W[p] += data.n_W[i] + (data.p_WO[i] - data.p_WO[p]).cross(data.f_W[i]);
    }
  }
}

}  // namespace detail

const Eigen::VectorXd& inverse_dynamics(const Model& model, Data& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                        const Matrix6Xd* w_ext_W) {
  forward_kinematics(model, data, q);
  detail::rnea(model, data, qd, &qdd, model.gravity_W, w_ext_W);
  return data.tau;
}

const Eigen::VectorXd& gravity_torque(const Model& model, Data& data, const Eigen::VectorXd& q) {
  forward_kinematics(model, data, q);
  data.scratch.setZero(model.nv());
  detail::rnea(model, data, data.scratch, nullptr, model.gravity_W, nullptr);
  return data.tau;
}

const Eigen::VectorXd& convective_torque(const Model& model, Data& data, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd) {
  forward_kinematics(model, data, q);
  detail::rnea(model, data, qd, nullptr, Eigen::Vector3d::Zero(), nullptr);
  return data.tau;
}

const Eigen::VectorXd& floating_base_inverse_dynamics(const Model& model, Data& data, const Eigen::VectorXd& q,
                                                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                                      const Matrix6Xd* w_ext_W) {
  POISE_CHECK_ARG(model.num_floating == 6, "model '" + model.name + "' has no floating base");
  POISE_CHECK_SIZE(qdd.size(), model.nv());
  Eigen::VectorXd acc = qdd;
  acc.head<6>().setZero();
  inverse_dynamics(model, data, q, qd, acc, w_ext_W);
  const Eigen::Matrix<double, 6, 1> rhs = -data.tau.head<6>();
  generalized_inertia(model, data, q);
  const Eigen::Matrix<double, 6, 6> Ibb = data.mass_matrix.topLeftCorner<6, 6>();
  acc.head<6>() = Ibb.ldlt().solve(rhs);
  inverse_dynamics(model, data, q, qd, acc, w_ext_W);
  data.qdd = acc;
  return data.tau;
}

}  // namespace poise::dyn
