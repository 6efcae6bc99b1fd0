#include "poise/ctrl/push_controller.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "poise/core/check.hpp"
#include "poise/ctrl/momentum_null_space.hpp"

namespace poise::ctrl {

std::string to_string(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::momentum: return "momentum";
    case ControllerKind::posture_hold: return "posture_hold";
    case ControllerKind::capture_point: return "capture_point";
  }
  return "?";
}


bool parse_controller_kind(const std::string& name, ControllerKind& kind) {
  for (ControllerKind k : {ControllerKind::momentum, ControllerKind::posture_hold, ControllerKind::capture_point}) {
    if (name == to_string(k)) {
      kind = k;
      return true;
    }
  }
  return false;
}


double kappa_at(const std::vector<KappaStep>& schedule, double t_rel) {
  double kappa = 0.0;
  if (t_rel < 0.0) return 0.0;
  for (const KappaStep& s : schedule) {
    if (t_rel >= s.t_from) kappa = s.kappa;
  }
  return kappa;
}


double ankle_torque_a6(const Eigen::Vector3d& e, const Eigen::Vector3d& a, const std::vector<ContactForce>& foot,
                       const Eigen::Vector3d& c, double weight) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const ContactForce& k : foot) n += (k.p_WC - a).cross(k.f_W);
  return -e.dot(n) + e.dot((c - a).cross(Eigen::Vector3d(0.0, 0.0, 0.5 * weight)));
}


PushController::PushController(const dyn::Model& model, ControllerKind kind, PushControlParams params,
                               std::vector<FootJoints> feet, Eigen::VectorXd q_hold, double push_start,
                               std::vector<int> support)
    : model_(&model), data_(dyn::make_data(model)), kind_(kind), params_(std::move(params)), feet_(std::move(feet)),
      q_hold_(std::move(q_hold)), support_(std::move(support)), push_start_(push_start) {
  for (int k : support_) POISE_CHECK_ARG(k >= 0 && k < static_cast<int>(feet_.size()), "support foot index out of range");
  const int nj = model.nv() - model.num_floating;
  POISE_CHECK_SIZE(q_hold_.size(), nj);
  POISE_CHECK_ARG(nj >= 3, "the momentum controller needs at least 3 actuated joints");
  for (const FootJoints& f : feet_) {
    POISE_CHECK_ARG(f.link >= 0 && f.link < model.nv(), "foot link index out of range");
    POISE_CHECK_ARG(f.ankle_pitch < model.nv() && f.ankle_roll < model.nv(), "ankle joint index out of range");
  }
  qd_prev_ = Eigen::VectorXd::Zero(nj);
}


ControllerOutput PushController::step(const ControllerInput& in) {
  const dyn::Model& model = *model_;
  const int nb = model.num_floating, nj = model.nv() - nb;
  POISE_CHECK_SIZE(in.q.size(), model.nv());
  POISE_CHECK_SIZE(in.qd.size(), model.nv());
  POISE_CHECK_SIZE(in.feet.size(), feet_.size());
  ControllerOutput out;
  out.momentum = centroidal_momentum(model, data_, in.q, in.qd);
  const CentroidalMomentum& cm = out.momentum;
  const double weight = cm.mass * model.gravity_W.norm();
  const Eigen::VectorXd qd_j = in.qd.tail(nj), q_j = in.q.tail(nj);

  // stance feet and the total contact force (the friction check)
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  std::vector<StanceFoot> stance_feet;
  for (int k : support_) stance_feet.push_back({feet_[k].link, feet_[k].sole_L});
  for (std::size_t k = 0; k < feet_.size(); ++k) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (const ContactForce& c : in.feet[k]) f += c.f_W;
    F += f;
    if (f.z() > 0.02 * weight) out.stance.push_back(static_cast<int>(k));
  }
  const double muN = params_.mu * std::max(F.z(), 0.0);
  const bool viol_x = std::abs(F.x()) > muN, viol_y = std::abs(F.y()) > muN;
  out.friction_violation = F.z() > 0.0 && (viol_x || viol_y);

  // A6 ankle torque, logged for every controller
  for (std::size_t k = 0; k < feet_.size(); ++k) {
    const int a = feet_[k].ankle_pitch;
    const bool on = std::find(out.stance.begin(), out.stance.end(), static_cast<int>(k)) != out.stance.end();
    out.ankle_a6.push_back(on && a >= 0 ? ankle_torque_a6(data_.e_W[a], data_.p_WO[a], in.feet[k], cm.p_WG, weight)
                                        : 0.0);
  }

  // momentum Jacobian and its null space (A-2, SVD). With feet on the ground the base rates follow from the
  // joint rates, qd_b = B theta-dot, so b of is not independent of theta-dot: the controller uses the
  // stance-consistent J_s = J_h + A_b B (L = J_s theta-dot + b_res, b_res the momentum the stance kinematics do not
  // explain, e.g. a sliding sole); without stance J_s = J_h and b_res = b.
  out.v_d = Eigen::VectorXd::Zero(nj);
  const double t_rel = in.t - push_start_;
  const bool active = kind_ == ControllerKind::momentum && t_rel >= 0.0 && t_rel < params_.active_time;
  if (active) {
    const StanceKinematics sk = stance_kinematics(model, data_, stance_feet);
    const Eigen::MatrixXd J_s = cm.A_lin.rightCols(nj) + cm.A_lin.leftCols(nb) * sk.B;
    const Eigen::Vector3d b_res = cm.L_W - J_s * qd_j;
    const MomentumNullSpace ns = momentum_null_space(J_s);
    out.rank = ns.rank;
    out.null_residual = ns.V.cols() > 0 ? (J_s * ns.V).cwiseAbs().maxCoeff() : 0.0;
    // L_d = 0; the null-space vector nearest the previous joint rate, either sign
    const Eigen::Vector3d L_d = Eigen::Vector3d::Zero();
    Eigen::VectorXd theta_d = -ns.J_pinv * (b_res - L_d);
    const double kappa = kappa_at(params_.kappa, t_rel);
    if (ns.V.cols() > 0 && kappa != 0.0) {
      Eigen::Index best = 0;
      double best_d = 1e300, best_s = 1.0;
      for (Eigen::Index c = 0; c < ns.V.cols(); ++c) {
        for (double s : {1.0, -1.0}) {
          const double d = (s * kappa * ns.V.col(c) - qd_prev_).norm();
          if (d < best_d) {
            best_d = d;
            best = c;
            best_s = s;
          }
        }
      }
      theta_d += best_s * kappa * ns.V.col(best);
    }
    // the box clamp in closed form
    const Eigen::Vector3d L_joints = J_s * qd_j;
    Eigen::Vector3d X = Eigen::Vector3d::Zero();
    X.x() = std::clamp(L_joints.x(), -params_.clamp, params_.clamp);
    X.y() = std::clamp(L_joints.y(), -params_.clamp, params_.clamp);
    Eigen::VectorXd v_d = theta_d - ns.J_pinv * X;
    // friction check (A4): cap the commanded horizontal momentum change on a violated axis
    if (out.friction_violation) {
      const double cap = std::max(muN - params_.friction_margin, 0.0) * params_.control_period;
      const Eigen::Vector3d L_cmd = J_s * v_d + b_res;
      Eigen::Vector3d dL = L_cmd - cm.L_W;
      if (viol_x) dL.x() = std::clamp(dL.x(), -cap, cap);
      if (viol_y) dL.y() = std::clamp(dL.y(), -cap, cap);
      v_d += ns.J_pinv * (cm.L_W + dL - L_cmd);
    }
    // angular momentum about G toward k_d = 0 inside null(J_s) (linear momentum keeps priority)
    if (params_.angular_gain > 0.0 && ns.V.cols() > 0) {
      const Eigen::MatrixXd K_s = cm.A_ang.rightCols(nj) + cm.A_ang.leftCols(nb) * sk.B;
      const Eigen::MatrixXd AV = K_s * ns.V;
      const Eigen::Vector3d k_cmd = cm.k_G_W + K_s * (v_d - qd_j);
      const Eigen::Vector3d k_target = (1.0 - params_.angular_gain) * cm.k_G_W;
      // damped least squares: the angular rows seen through null(J_s) can be nearly singular
      const double lambda2 = 1e-6;  // (1e-3 kg m^2)^2
      const Eigen::Matrix3d G = AV * AV.transpose() + lambda2 * Eigen::Matrix3d::Identity();
      v_d += ns.V * (AV.transpose() * G.ldlt().solve(k_target - k_cmd));
    }
    // joint rates the stance allows (with both feet down the closed chain admits only n_j - 6 of them)
    out.v_d = sk.P * v_d;
  }
  qd_prev_ = qd_j;

  // CTC (A5): posture of the push start held, v_d as the rate reference, zero acceleration reference
  const Eigen::VectorXd a_bar = ctc_acceleration(params_.ctc, q_hold_, out.v_d, Eigen::VectorXd::Zero(nj), q_j, qd_j);
  out.tau = computed_torque(model, data_, in.q, in.qd, a_bar, stance_feet);

  // ankle strategy: move each stance foot's CoP toward the capture point
  if (kind_ == ControllerKind::capture_point && !out.stance.empty() && cm.p_WG.z() > 0.0) {
    dyn::forward_kinematics(model, data_, in.q);
    const double omega0 = std::sqrt(model.gravity_W.norm() / cm.p_WG.z());
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    shift.head<2>() = params_.capture_gain * cm.v_WG.head<2>() / omega0;
    const Eigen::Vector3d f_share(0.0, 0.0, weight / static_cast<double>(out.stance.size()));
    for (int k : out.stance) {
      // the ankle torque on the foot that moves its CoP by `shift`: -e . (shift x f_share)
      for (int j : {feet_[k].ankle_pitch, feet_[k].ankle_roll}) {
        if (j >= 0) out.tau[j] -= data_.e_W[j].dot(shift.cross(f_share));
      }
    }
  }
  return out;
}

}  // namespace poise::ctrl
