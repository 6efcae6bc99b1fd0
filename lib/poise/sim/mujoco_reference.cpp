#include "poise/sim/mujoco_reference.hpp"

#include <cstring>
#include <utility>

#include <mujoco/mujoco.h>

#include "poise/core/check.hpp"
#include "poise/sim/mjcf.hpp"

namespace poise::sim {

MujocoReference::MujocoReference(const dyn::Model& model) : MujocoReference(model, to_mjcf(model)) {}


MujocoReference::MujocoReference(const dyn::Model& model, std::string mjcf) : mjcf_(std::move(mjcf)), nv_(model.nv()) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "poise_model.xml";
  POISE_ASSERT(mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf_.size())) == 0);
  const int f = mj_findFileVFS(vfs.get(), name);
  POISE_ASSERT(f >= 0);
  std::memcpy(vfs->filedata[f], mjcf_.data(), mjcf_.size());
  char err[1000] = "";
  m_ = mj_loadXML(name, vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  POISE_CHECK_ARG(m_ != nullptr, std::string("MuJoCo rejected the generated MJCF: ") + err);
  POISE_ASSERT(m_->nv == nv_);
  d_ = mj_makeData(m_);
  for (const dyn::Link& l : model.links) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, l.joint_name.c_str());
    POISE_CHECK_ARG(j >= 0, "joint name '" + l.joint_name + "' is not unique or missing in the MJCF");
    jnt_.push_back(j);
    qpos_.push_back(m_->jnt_qposadr[j]);
    dof_.push_back(m_->jnt_dofadr[j]);
    type_.push_back(l.type);
  }
}

MujocoReference::~MujocoReference() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void MujocoReference::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  POISE_CHECK_SIZE(q.size(), nv_);
  POISE_CHECK_SIZE(qd.size(), nv_);
  for (int i = 0; i < nv_; ++i) {
    d_->qpos[qpos_[i]] = q[i];
    d_->qvel[dof_[i]] = qd[i];
  }
}

Eigen::VectorXd MujocoReference::q() const {
  Eigen::VectorXd q(nv_);
  for (int i = 0; i < nv_; ++i) q[i] = d_->qpos[qpos_[i]];
  return q;
}


Eigen::VectorXd MujocoReference::qd() const {
  Eigen::VectorXd qd(nv_);
  for (int i = 0; i < nv_; ++i) qd[i] = d_->qvel[dof_[i]];
  return qd;
}


void MujocoReference::set_acceleration(const Eigen::VectorXd& qdd) {
  POISE_CHECK_SIZE(qdd.size(), nv_);
  for (int i = 0; i < nv_; ++i) d_->qacc[dof_[i]] = qdd[i];
}

Eigen::VectorXd MujocoReference::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                  const Eigen::VectorXd& qdd) {
  set_state(q, qd);
  set_acceleration(qdd);
  mj_inverse(m_, d_);
  Eigen::VectorXd tau(nv_);
  for (int i = 0; i < nv_; ++i) tau[i] = d_->qfrc_inverse[dof_[i]];
  return tau;
}

Eigen::VectorXd MujocoReference::jarf(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  inverse_dynamics(q, qd, qdd);
  mj_rnePostConstraint(m_, d_);
  Eigen::VectorXd r(nv_);
  for (int i = 0; i < nv_; ++i) {
    const int j = jnt_[i];
    const int b = m_->jnt_bodyid[j];
    // cfrc_int: [moment; force] about subtree_com of the root body, world axes
    const Eigen::Map<const Eigen::Vector3d> n_P(d_->cfrc_int + 6 * b), f(d_->cfrc_int + 6 * b + 3);
    const Eigen::Map<const Eigen::Vector3d> P(d_->subtree_com + 3 * m_->body_rootid[b]);
    const Eigen::Map<const Eigen::Vector3d> axis(d_->xaxis + 3 * j), anchor(d_->xanchor + 3 * j);
    if (type_[i] == dyn::JointType::revolute) {
      r[i] = axis.dot(f);
    } else {
      r[i] = axis.dot(n_P + (P - anchor).cross(f));
    }
  }
  return r;
}

Eigen::MatrixXd MujocoReference::mass_matrix(const Eigen::VectorXd& q) {
  set_state(q, Eigen::VectorXd::Zero(nv_));
  mj_fwdPosition(m_, d_);
  std::vector<mjtNum> M(static_cast<std::size_t>(nv_) * nv_);
  mj_fullM(m_, M.data(), d_->qM);
  Eigen::MatrixXd out(nv_, nv_);
  for (int i = 0; i < nv_; ++i)
    for (int k = 0; k < nv_; ++k) out(i, k) = M[static_cast<std::size_t>(dof_[i]) * nv_ + dof_[k]];
  return out;
}

Eigen::VectorXd MujocoReference::bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  set_state(q, qd);
  mj_fwdPosition(m_, d_);
  mj_fwdVelocity(m_, d_);
  Eigen::VectorXd h(nv_);
  for (int i = 0; i < nv_; ++i) h[i] = d_->qfrc_bias[dof_[i]];
  return h;
}

Eigen::VectorXd MujocoReference::forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                  const Eigen::VectorXd& tau) {
  set_state(q, qd);
  POISE_CHECK_SIZE(tau.size(), nv_);
  for (int i = 0; i < nv_; ++i) d_->qfrc_applied[dof_[i]] = tau[i];
  mj_forward(m_, d_);
  Eigen::VectorXd a(nv_);
  for (int i = 0; i < nv_; ++i) a[i] = d_->qacc[dof_[i]];
  return a;
}

}  // namespace poise::sim
