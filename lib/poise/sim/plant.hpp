#pragma once
// The MuJoCo 2.2.2 plant of a push experiment: the model in a world (floor, optional box, collision boxes
// on the bodies; mjcf.hpp), joint torques as generalized forces on the actuated joints, the push as a force on
// the base body's CoM, and the measured contacts (point, force on the robot, which sole or part, which plane).
// It is the plant only: controllers get q, qd and the contacts, never MuJoCo's dynamics quantities.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "poise/dyn/model.hpp"
#include "poise/sim/mjcf.hpp"
#include "poise/sim/mujoco_reference.hpp"

namespace poise::sim {

/// One MuJoCo contact, resolved to the robot's side.
struct PlantContact {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< contact point [m]
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< force on the robot [N]
  int sole = -1;   ///< index into MjcfWorld::soles, -1 = another part of the robot
  int part = -1;   ///< index into MjcfWorld::parts when sole == -1
  int plane = 0;   ///< 0 floor, 1 box top (or side)
};

class Plant {
 public:
  /// Compiles to_mjcf(model, world). \throws poise::InvalidArgument when MuJoCo rejects it.
  Plant(const dyn::Model& model, MjcfWorld world);

  /// Sets q, qd (nv, our joint order), time 0, and runs mj_forward.
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// One mj_step with joint torques `tau` (nv; floating-base entries ignored) [N m] and the force `f_push_W` [N]
  /// on the base body's CoM.
  void step(const Eigen::VectorXd& tau, const Eigen::Vector3d& f_push_W);
  /// The same with the push acting at the point p_W [m] of the base body instead of its CoM.
  void step(const Eigen::VectorXd& tau, const Eigen::Vector3d& f_push_W, const Eigen::Vector3d& p_W);

  Eigen::VectorXd q() const { return mj_->q(); }
  Eigen::VectorXd qd() const { return mj_->qd(); }
  double time() const;
  /// Active contacts with their forces (mj_contactForce), in MuJoCo's contact order.
  std::vector<PlantContact> contacts() const;
  /// Number of MuJoCo warnings raised so far (instability, contact buffer).
  int warnings() const;
  const MjcfWorld& world() const { return world_; }
  MujocoReference& mujoco() { return *mj_; }

 private:
  const dyn::Model* model_;
  MjcfWorld world_;
  std::unique_ptr<MujocoReference> mj_;
  int base_body_ = -1;
  int floor_geom_ = -1, box_geom_ = -1;
  std::vector<int> sole_of_geom_, part_of_geom_;
};

}  // namespace poise::sim
