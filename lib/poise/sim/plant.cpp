#include "poise/sim/plant.hpp"

#include <string>

#include <mujoco/mujoco.h>

#include "poise/core/check.hpp"

namespace poise::sim {

namespace {
// MuJoCo prints warnings to stdout by default, which would corrupt a command's JSON; the plant counts them in
// mjData::warning instead (Plant::warnings) and a run treats any as a failed simulation
void quiet_warning(const char*) {}
}  // namespace

Plant::Plant(const dyn::Model& model, MjcfWorld world) : model_(&model), world_(std::move(world)) {
  // a process-wide MuJoCo hook: installed once (thread-safe static initialisation), so that
  // push --capacity's worker threads constructing plants do not race on it
  static const bool quiet_installed = (mju_user_warning = quiet_warning, true);
  (void)quiet_installed;
  mj_ = std::make_unique<MujocoReference>(model, to_mjcf(model, world_));
  const mjModel* m = mj_->mj_model();
  POISE_CHECK_ARG(model.num_floating == 6 || model.num_floating == 0, "fixed or 6-dof floating base");
  const int body_link = model.num_floating == 6 ? 5 : 0;
  base_body_ = mj_name2id(m, mjOBJ_BODY, model.links[body_link].name.c_str());
  floor_geom_ = mj_name2id(m, mjOBJ_GEOM, "floor");
  box_geom_ = mj_name2id(m, mjOBJ_GEOM, "box");
  sole_of_geom_.assign(m->ngeom, -1);
  part_of_geom_.assign(m->ngeom, -1);
  for (std::size_t k = 0; k < world_.soles.size(); ++k) {
    const int g = mj_name2id(m, mjOBJ_GEOM, ("sole" + std::to_string(k)).c_str());
    POISE_CHECK_ARG(g >= 0, "sole " + std::to_string(k) + " is not on a body of the model");
    sole_of_geom_[g] = static_cast<int>(k);
  }
  for (std::size_t k = 0; k < world_.parts.size(); ++k) {
    const int g = mj_name2id(m, mjOBJ_GEOM, ("part" + std::to_string(k)).c_str());
    if (g >= 0) part_of_geom_[g] = static_cast<int>(k);
  }
}


void Plant::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  mjData* d = mj_->mj_data();
  mj_resetData(mj_->mj_model(), d);
  mj_->set_state(q, qd);
  mj_forward(mj_->mj_model(), d);
}


void Plant::step(const Eigen::VectorXd& tau, const Eigen::Vector3d& f_push_W, const Eigen::Vector3d& p_W) {
  POISE_CHECK_SIZE(tau.size(), model_->nv());
  const mjModel* m = mj_->mj_model();
  mjData* d = mj_->mj_data();
  mju_zero(d->qfrc_applied, m->nv);
  for (int i = model_->num_floating; i < model_->nv(); ++i) d->qfrc_applied[mj_->dof(i)] = tau[i];
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  if (base_body_ >= 0) {
    // xfrc_applied acts at the body's CoM (xipos): add the moment of the force about it
    const Eigen::Map<const Eigen::Vector3d> c(d->xipos + 3 * base_body_);
    const Eigen::Vector3d n = (p_W - c).cross(f_push_W);
    for (int k = 0; k < 3; ++k) {
      d->xfrc_applied[6 * base_body_ + k] = f_push_W[k];
      d->xfrc_applied[6 * base_body_ + 3 + k] = n[k];
    }
  }
  mj_step(m, d);
}


void Plant::step(const Eigen::VectorXd& tau, const Eigen::Vector3d& f_push_W) {
  POISE_CHECK_SIZE(tau.size(), model_->nv());
  const mjModel* m = mj_->mj_model();
  mjData* d = mj_->mj_data();
  mju_zero(d->qfrc_applied, m->nv);
  for (int i = model_->num_floating; i < model_->nv(); ++i) d->qfrc_applied[mj_->dof(i)] = tau[i];
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  if (base_body_ >= 0) {
    for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * base_body_ + k] = f_push_W[k];
  }
  mj_step(m, d);
}


double Plant::time() const { return mj_->mj_data() ? static_cast<const mjData*>(mj_->mj_data())->time : 0.0; }


int Plant::warnings() const {
  const mjData* d = mj_->mj_data();
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}


std::vector<PlantContact> Plant::contacts() const {
  const mjModel* m = mj_->mj_model();
  mjData* d = mj_->mj_data();
  std::vector<PlantContact> out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.efc_address < 0) continue;  // excluded or inactive
    mjtNum f6[6];
    mj_contactForce(m, d, i, f6);
    // contact frame: rows of c.frame are the normal (from geom1 to geom2) and two tangents
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) f[k] += c.frame[3 * r + k] * f6[r];
    }
    // mj_contactForce gives the force of geom1 on geom2
    int robot = c.geom2, other = c.geom1;
    if (sole_of_geom_[c.geom1] >= 0 || part_of_geom_[c.geom1] >= 0) {
      robot = c.geom1;
      other = c.geom2;
      f = -f;
    }
    PlantContact pc;
    pc.p_W = Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
    pc.f_W = f;
    pc.sole = sole_of_geom_[robot];
    pc.part = part_of_geom_[robot];
    pc.plane = other == box_geom_ ? 1 : 0;
    out.push_back(pc);
  }
  return out;
}

}  // namespace poise::sim
