#include "poise/ctrl/computed_torque.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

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


StanceKinematics stance_kinematics(const dyn::Model& model, const dyn::Data& data,
                                   const std::vector<StanceFoot>& stance) {
  const int nv = model.nv(), nb = model.num_floating, nj = nv - nb;
  POISE_CHECK_ARG(nb == 6, "a floating base");
  StanceKinematics sk;
  sk.P = Eigen::MatrixXd::Identity(nj, nj);
  sk.B = Eigen::MatrixXd::Zero(nb, nj);
  if (stance.empty()) return sk;
  for (const StanceFoot& s : stance) POISE_CHECK_ARG(s.link >= 0 && s.link < nv, "stance link index out of range");
  // every foot's twist at the first foot's wrench point: the base columns are then the same for all feet
  const int l0 = stance[0].link;
  const Eigen::Vector3d p = data.p_WO[l0] + data.R_WL[l0] * stance[0].p_L;
  const Eigen::MatrixXd J0 = contact_jacobian_transpose(model, data, l0, p).transpose();
  // the base block maps a base-rate vector to a twist at p: invertible away from the Euler singularity
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> Jb(J0.leftCols(nb));
  sk.B = -Jb.solve(J0.rightCols(nj));
  if (stance.size() == 1) return sk;
  Eigen::MatrixXd C(6 * (stance.size() - 1), nj);
  for (std::size_t k = 1; k < stance.size(); ++k) {
    const Eigen::MatrixXd Jk = contact_jacobian_transpose(model, data, stance[k].link, p).transpose();
    C.middleRows(6 * static_cast<Eigen::Index>(k - 1), 6) = J0.rightCols(nj) - Jk.rightCols(nj);
  }
  // P = I - C^+ C from the eigenvectors of C C^T; singular values below 1e-7 |C| (straight knees make C
  // exactly rank-deficient; rounding then leaves ~1e-16 |C|^2 eigenvalues whose directions are noise)
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C * C.transpose());
  const double cut = 1e-14 * std::max(1.0, C.squaredNorm());
  for (Eigen::Index k = 0; k < eig.eigenvalues().size(); ++k) {
    const double lambda = eig.eigenvalues()[k];
    if (lambda <= cut) continue;
    const Eigen::VectorXd r = C.transpose() * eig.eigenvectors().col(k) / std::sqrt(lambda);  // unit row-space vector
    sk.P.noalias() -= r * r.transpose();
  }
  return sk;
}


Eigen::MatrixXd stance_rate_projector(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q,
                                      const std::vector<StanceFoot>& stance) {
  POISE_CHECK_ARG(model.num_floating == 6, "a floating base");
  if (stance.empty()) return Eigen::MatrixXd::Identity(model.nv() - 6, model.nv() - 6);
  dyn::forward_kinematics(model, data, q);
  return stance_kinematics(model, data, stance).P;
}


Eigen::VectorXd computed_torque(const dyn::Model& model, dyn::Data& data, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& qd, const Eigen::VectorXd& a_bar,
                                const std::vector<StanceFoot>& stance, double moment_scale) {
  const int nv = model.nv(), nb = model.num_floating, nj = nv - nb;
  POISE_CHECK_SIZE(q.size(), nv);
  POISE_CHECK_SIZE(qd.size(), nv);
  POISE_CHECK_SIZE(a_bar.size(), nj);
  POISE_CHECK_ARG(moment_scale > 0.0, "moment scale > 0");
  const Eigen::MatrixXd& M = dyn::generalized_inertia(model, data, q);  // runs forward_kinematics
  // h = C qd + gamma in one recursive pass (gravity enters as the base acceleration -g, so every a_W is offset
  // by -g: the stance points' bias accelerations J-dot qd are a_W + g)
  dyn::detail::rnea(model, data, qd, nullptr, model.gravity_W, nullptr);
  const Eigen::VectorXd h = data.tau;
  std::vector<Vector6> bias;
  std::vector<Eigen::Vector3d> p_W;
  for (const StanceFoot& s : stance) {
    POISE_CHECK_ARG(s.link >= 0 && s.link < nv, "stance link index out of range");
    const int l = s.link;
    const Eigen::Vector3d r = data.R_WL[l] * s.p_L;
    const Eigen::Vector3d& w = data.w_W[l];
    Vector6 b;
    b << data.wd_W[l], data.a_W[l] + model.gravity_W + data.wd_W[l].cross(r) + w.cross(w.cross(r));
    bias.push_back(b);
    p_W.push_back(data.p_WO[l] + r);
  }
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(nv);
  qdd.tail(nj) = a_bar;
  Eigen::VectorXd tau;
  if (nb > 0 && !stance.empty()) {
    // stance feet do not accelerate: J_c,b qdd_b = -(J_c,j a_bar + J-dot qd) (least squares in double stance;
    // J_c,b has full column rank: it maps base rates to the feet's twists)
    const int nc = 6 * static_cast<int>(stance.size());
    Eigen::MatrixXd Jt(nv, nc);
    Eigen::VectorXd jdqd(nc), scale(nc);
    for (std::size_t k = 0; k < stance.size(); ++k) {
      const Eigen::Index c = 6 * static_cast<Eigen::Index>(k);
      Jt.middleCols(c, 6) = contact_jacobian_transpose(model, data, stance[k].link, p_W[k]);
      jdqd.segment<6>(c) = bias[k];
      scale.segment<6>(c) << moment_scale, moment_scale, moment_scale, 1.0, 1.0, 1.0;
    }
    const Eigen::MatrixXd JbT = Jt.topRows(nb);  // nb x nc
    const Eigen::VectorXd rhs = -(Jt.bottomRows(nj).transpose() * a_bar + jdqd);
    qdd.head(nb) = (JbT * JbT.transpose()).llt().solve(JbT * rhs);
    tau = M * qdd + h;
    // weighted minimum-norm stance wrenches that balance the base rows: f = D^2 A^T (A D^2 A^T)^-1 b, A = J_c,b^T
    const Eigen::MatrixXd AD2 = JbT * scale.cwiseAbs2().asDiagonal();
    const Eigen::VectorXd f = AD2.transpose() * (AD2 * JbT.transpose()).llt().solve(tau.head(nb));
    tau -= Jt * f;
  } else {
    tau = M * qdd + h;
  }
  tau.head(nb).setZero();
  return tau;
}

}  // namespace poise::ctrl
