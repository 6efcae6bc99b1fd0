#pragma once
// MuJoCo 2.2.2 as the independent reference for the dyn module: the same Model (through to_mjcf) and
// MuJoCo's mj_inverse, mj_fullM, qfrc_bias, mj_forward and the joint-axis projection of cfrc_int after
// mj_rnePostConstraint. All vectors in the joint order of the dyn::Model.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/dyn/model.hpp"

struct mjModel_;
struct mjData_;

namespace poise::sim {

/// A compiled MuJoCo model and its data for one dyn::Model (RAII). Not copyable.
class MujocoReference {
 public:
  /// Compiles to_mjcf(model). Throws poise::InvalidArgument with MuJoCo's message when it rejects it.
  explicit MujocoReference(const dyn::Model& model);
  /// Compiles the given MJCF text of `model` (e.g. to_mjcf(model, world)); its joints must carry the model's
  /// joint names. Throws poise::InvalidArgument with MuJoCo's message when it rejects it.
  MujocoReference(const dyn::Model& model, std::string mjcf);
  ~MujocoReference();
  MujocoReference(const MujocoReference&) = delete;
  MujocoReference& operator=(const MujocoReference&) = delete;

  /// mj_inverse: qfrc_inverse (nv) [N m | N].
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);
  /// JARF from cfrc_int after mj_inverse + mj_rnePostConstraint: revolute joints axis . force, prismatic
  /// joints axis . moment about the joint anchor (nv).
  Eigen::VectorXd jarf(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);
  /// mj_fullM after mj_fwdPosition (nv x nv).
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q);
  /// qfrc_bias = C qd + gravity after mj_fwdPosition + mj_fwdVelocity (nv).
  Eigen::VectorXd bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// mj_forward with qfrc_applied = tau: qacc (nv).
  Eigen::VectorXd forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau);

  /// Sets qpos/qvel from our q, qd (our joint order) without computing anything.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// qpos / qvel in our joint order (nv each).
  Eigen::VectorXd q() const;
  Eigen::VectorXd qd() const;
  /// Sets qacc from our qdd.
  void set_acceleration(const Eigen::VectorXd& qdd);

  const mjModel_* mj_model() const { return m_; }
  mjData_* mj_data() { return d_; }
  /// MuJoCo dof address of our joint i.
  int dof(int i) const { return dof_[i]; }
  const std::string& mjcf() const { return mjcf_; }

 private:
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::vector<int> qpos_, dof_, jnt_;
  std::string mjcf_;
  int nv_ = 0;
  std::vector<dyn::JointType> type_;
};

}  // namespace poise::sim
