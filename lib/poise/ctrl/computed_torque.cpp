#include "poise/ctrl/computed_torque.hpp"

#include <algorithm>

#include <Eigen/SVD>

#include "poise/core/check.hpp"
#include "poise/dyn/inertia_matrix.hpp"
#include "poise/dyn/inverse_dynamics.hpp"

namespace poise::ctrl {

namespace {
using Vector6 = Eigen::Matrix<double, 6, 1>;
}  // namespace


Eigen::VectorXd ctc_acceleration(const CtcGains& g, const Eigen::VectorXd& q_d, const Eigen::VectorXd& qd_d,
                                 const Eigen::VectorXd& qdd_d, const Eigen::VectorXd& q_j,
                                 const Eigen::VectorXd& qd_j) {
  const Eigen::Index n = q_j.size();
  POISE_CHECK_SIZE(q_d.size(), n);
  POISE_CHECK_SIZE(qd_d.size(), n);
  POISE_CHECK_SIZE(qdd_d.size(), n);
  POISE_CHECK_SIZE(qd_j.size(), n);
  return qdd_d + g.kp * (q_d - q_j) + g.kd * (qd_d - qd_j);
}


Eigen::MatrixXd contact_jacobian_transpose(const dyn::Model& model, const dyn::Data& data, int link,
                                           const Eigen::Vector3d& p) {
  POISE_CHECK_ARG(link >= 0 && link < model.nv(), "link index out of range");
  Eigen::MatrixXd Jt = Eigen::MatrixXd::Zero(model.nv(), 6);
  for (int j = link; j >= 0; j = model.links[j].parent) {
    const Eigen::Vector3d& e = data.e_W[j];
    if (model.links[j].type == dyn::JointType::revolute) {
      // tau_j = e . (n + (p - o_j) x f)
      Jt.block<1, 3>(j, 0) = e.transpose();
      Jt.block<1, 3>(j, 3) = e.cross(p - data.p_WO[j]).transpose();  // e . (r x f) = (e x r) . f
    } else {
      Jt.block<1, 3>(j, 3) = e.transpose();
    }
  }
  return Jt;
}


Eigen::MatrixXd stance_rate_projector(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q,
                                      const std::vector<StanceFoot>& stance) {
  const int nv = model.nv(), nb = model.num_floating, nj = nv - nb;
  POISE_CHECK_ARG(nb == 6, "a floating base");
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(nj, nj);
  if (stance.empty()) return I;
  dyn::forward_kinematics(model, data, q);
  const int nc = 6 * static_cast<int>(stance.size());
  Eigen::MatrixXd J(nc, nv);
  for (std::size_t k = 0; k < stance.size(); ++k) {
    const int l = stance[k].link;
    const Eigen::Vector3d p = data.p_WO[l] + data.R_WL[l] * stance[k].p_L;
    J.middleRows(6 * static_cast<Eigen::Index>(k), 6) = contact_jacobian_transpose(model, data, l, p).transpose();
  }
  // Q = I - J_b J_b^+ removes what a base twist can do; theta-dot must satisfy Q J_j theta-dot = 0
  const Eigen::MatrixXd Jb = J.leftCols(nb);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(nc, nc) - Jb * Jb.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::MatrixXd C = Q * J.rightCols(nj);
  // P = I - (row space of C): an absolute rank cut (relative to |J|), since C is 0 up to rounding in single
  // stance, where a relative cut would keep rounding noise as rank
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(C, Eigen::ComputeFullV);
  const double cut = 1e-9 * std::max(1.0, J.norm());
  Eigen::MatrixXd P = I;
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) {
    if (svd.singularValues()[k] > cut) P -= svd.matrixV().col(k) * svd.matrixV().col(k).transpose();
  }
  return P;
}


Eigen::VectorXd computed_torque(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& qd, const Eigen::VectorXd& a_bar,
                                const std::vector<StanceFoot>& stance, double moment_scale) {
  const int nv = model.nv(), nb = model.num_floating, nj = nv - nb;
  POISE_CHECK_SIZE(q.size(), nv);
  POISE_CHECK_SIZE(qd.size(), nv);
  POISE_CHECK_SIZE(a_bar.size(), nj);
  const Eigen::MatrixXd M = dyn::generalized_inertia(model, data, q);
  const Eigen::VectorXd h_conv = dyn::convective_torque(model, data, q, qd);
  POISE_CHECK_ARG(moment_scale > 0.0, "moment scale > 0");
  // bias accelerations J-dot qd of the wrench points: the qdd = 0 pass just run (gravity-free)
  std::vector<Vector6> bias;
  std::vector<Eigen::Vector3d> p_W;
  for (const StanceFoot& s : stance) {
    POISE_CHECK_ARG(s.link >= 0 && s.link < nv, "stance link index out of range");
    const int l = s.link;
    const Eigen::Vector3d r = data.R_WL[l] * s.p_L;
    const Eigen::Vector3d& w = data.w_W[l];
    Vector6 b;
    b << data.wd_W[l], data.a_W[l] + data.wd_W[l].cross(r) + w.cross(w.cross(r));
    bias.push_back(b);
    p_W.push_back(data.p_WO[l] + r);
  }
  const Eigen::VectorXd h = h_conv + dyn::gravity_torque(model, data, q);
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(nv);
  qdd.tail(nj) = a_bar;
  Eigen::VectorXd tau;
  if (nb > 0 && !stance.empty()) {
    // stance feet do not accelerate: J_c,b qdd_b = -(J_c,j a_bar + J-dot qd) (least squares in double stance)
    const int nc = 6 * static_cast<int>(stance.size());
    Eigen::MatrixXd Jt(nv, nc);
    Eigen::VectorXd jdqd(nc), scale(nc);
    for (std::size_t k = 0; k < stance.size(); ++k) {
      const Eigen::Index c = 6 * static_cast<Eigen::Index>(k);
      Jt.middleCols(c, 6) = contact_jacobian_transpose(model, data, stance[k].link, p_W[k]);
      jdqd.segment<6>(c) = bias[k];
      scale.segment<6>(c) << moment_scale, moment_scale, moment_scale, 1.0, 1.0, 1.0;
    }
    const Eigen::MatrixXd J = Jt.transpose();
    qdd.head(nb) = J.leftCols(nb).completeOrthogonalDecomposition().solve(-(J.rightCols(nj) * a_bar + jdqd));
    tau = M * qdd + h;
    // weighted minimum-norm stance wrenches that balance the base rows: f = D (A D)^+ b
    const Eigen::MatrixXd AD = Jt.topRows(nb) * scale.asDiagonal();
    const Eigen::VectorXd f = scale.asDiagonal() * AD.completeOrthogonalDecomposition().solve(tau.head(nb));
    tau -= Jt * f;
  } else {
    tau = M * qdd + h;
  }
  tau.head(nb).setZero();
  return tau;
}

}  // namespace poise::ctrl
